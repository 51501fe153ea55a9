"""Every command's figures, as the command draws them, keep their result in view (issue 19).

Each command runs through typer's CliRunner on a small grid with ``save_figure`` replaced
by a recorder, and each Figure is laid out as Agg draws it (its layout engine, every
artist's extent; no pixels: nothing here reads them) and read back in display coordinates:

- a title (axes title or suptitle) has at most 2 lines and lies inside the figure;
- the requirement and every limit line (margin 1, ``|L| = 1``, -180 deg, the note's
  -40 dB) lie inside their axes;
- no legend covers plotted data: the legend box, within an axes, meets none of its lines,
  filled areas or bars;
- a noise figure's y range spans the ground, the requirement and the table ASDs, with
  less than a decade to spare;
- a phase curve has no wrap (a NaN break) inside a shaded band.
"""

from __future__ import annotations

import re

import h5py
import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.path import Path as MplPath
from matplotlib.transforms import Bbox
from typer.testing import CliRunner

from hamsas_cli.cli import commands, fit, montecarlo, studies
from hamsas_cli.cli.app import app

runner = CliRunner()

SMALL_NOISE_GRID = "noise.frequency_grid.points=150"
COMMANDS = {
    "transmissibility": ["transmissibility", "--points", "150"],
    "noise": ["noise", "--set", SMALL_NOISE_GRID],
    "tune": ["tune", "--ip-freq", "0.03", "--notch-at", "gas-horizontal", "--set",
             SMALL_NOISE_GRID],
    "damp": ["damp", "--ip-freq", "0.03", "--sensor", "inertial", "--gain", "3000", "--set",
             SMALL_NOISE_GRID],
    "sweep": ["sweep", "--set", "ip.frequency_hz=0.01:0.05:3", "--set", SMALL_NOISE_GRID],
    "montecarlo": ["montecarlo", "--tolerances", "configs/tolerances.yaml", "-n", "40",
                   "--seed", "1", "--points", "120", "--workers", "1"],
}
FIT_POINTS = "80"
FITS = {
    "fit": ["fit", "{z}", "--max-effects", "1"],
    "fit_set": ["fit", "{set}", "--max-effects", "0"],
}
"""Each command on a small grid (a few seconds in all), ``damp`` as issue 19 ran it;
``tune`` and ``damp`` for one IP variant (each variant's figures are drawn alike); the fit
of one file with an effect to find (declared, refitted and final drawn) and of a set of three
side by side (``{z}``, ``{set}``: files the fixture synthesizes, 80 points each). The set
is z, rx, z (a rotation panel beside two translations): its fit took 2.2 s of CPU, 5.5 s with
an x file in the middle (x fits try a frame's modes), for the same figure. 80 points (20 a
decade) find the z file's calibration as 150 did (final error 0.19 dB either way) in half the
CPU (1.7 s for both fits, 3.6 s at 150): what is checked here is where titles, legends and
limits fall, which the density of the measured dots does not move."""

REQUIREMENT = r"requirement( / \S+ m lever arm)?$"
LIMITS = {
    "noise_": (REQUIREMENT,), "tune_noise_x": (REQUIREMENT,), "damp_noise_x": (REQUIREMENT,),
    "damp_loop_gain": (r"\|L\| = 1$", r"-180 deg"),
    "sweep_margin": (r"requirement \(margin 1\)$",),
    "montecarlo_margins": (r"requirement \(margin 1\)$", r"nominal design$"),
    "montecarlo_cross_coupling": (r"the note's 1 %",),
}
"""Figure file name (its beginning) -> the lines (patterns of their legend labels) it must
draw inside its axes: the requirement and the limits its result is read against."""


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """(command, file name, Figure) of every figure each command saves, and each command's
    run folder."""
    saved, folders = [], {}
    data = tmp_path_factory.mktemp("measured")
    for name, dof, effect, seed in (("z", "z", "sensor_calibration", "0"),
                                    ("rx", "rx", "none", "0"), ("z2", "z", "none", "3")):
        result = runner.invoke(app, ["synth", "--dof", dof, "--effect", effect, "--points",
                                     FIT_POINTS, "--seed", seed, "-o", str(data / f"{name}.csv")])
        assert result.exit_code == 0, result.output
    (data / "set.yaml").write_text("measurements:\n  - {file: z.csv, dof: z}\n"
                                   "  - {file: rx.csv, dof: rx}\n  - {file: z2.csv, dof: z}\n")
    files = {"z": str(data / "z.csv"), "set": str(data / "set.yaml")}
    patch = pytest.MonkeyPatch()
    for module in (commands, fit, montecarlo, studies):
        patch.setattr(module, "save_figure",
                      lambda fig, path: saved.append((path.name, fig)))
    try:
        out = []
        for name, args in {**COMMANDS, **{name: [a.format(**files) for a in args]
                                           for name, args in FITS.items()}}.items():
            folder = folders[name] = tmp_path_factory.mktemp(name)
            result = runner.invoke(app, [*args, "--out", str(folder)])
            assert result.exit_code == 0, (name, result.output)
            out += [(name, file, fig) for file, fig in saved]
            saved.clear()
    finally:
        patch.undo()
    for *_, fig in out:
        # The draw without its pixels: the layout engine, ticks and text extents as Agg
        # computes them (a quarter of the CPU the drawing took is the rasterizing, which
        # no check here reads; saving for real is tested in test_figures.py).
        FigureCanvasAgg(fig)
        fig.draw_without_rendering()
    return out, folders


@pytest.fixture(scope="module")
def figures(runs):
    return runs[0]


def test_every_command_draws_its_figures(figures):
    names = {(command, file) for command, file, _ in figures}
    for command, file in [("transmissibility", "transmissibility_x_yaw.png"),
                          ("transmissibility", "transmissibility_x_variants.png"),
                          ("noise", "noise_z.png"), ("tune", "tune_noise_x.png"),
                          ("damp", "damp_noise_x.png"), ("damp", "damp_loop_gain.png"),
                          ("sweep", "sweep_margin.png"),
                          ("montecarlo", "montecarlo_margins.png"),
                          ("montecarlo", "montecarlo_cross_coupling.png"),
                          ("fit", "fit.png"), ("fit_set", "fit.png")]:
        assert (command, file) in names


def _titles(fig):
    texts = [ax.title for ax in fig.axes] + [fig._suptitle]
    return [t for t in texts if t is not None and t.get_text()]


def _each_figure(figures):
    for command, file, fig in figures:
        yield f"{command}/{file}", fig


def test_titles_are_at_most_two_lines_inside_the_figure(figures):
    for name, fig in _each_figure(figures):
        box = fig.bbox
        for title in _titles(fig):
            assert title.get_text().count("\n") <= 1, (name, title.get_text())
            extent = title.get_window_extent()
            assert box.x0 - 1 <= extent.x0 and extent.x1 <= box.x1 + 1, (name, extent, box)
            assert extent.y1 <= box.y1 + 1, (name, title.get_text())
        extents = [t.get_window_extent() for t in _titles(fig)]
        for i, a in enumerate(extents):  # side by side (a set's panels): none overlaps
            for b in extents[i + 1:]:
                assert not a.overlaps(b), (name, a, b)


def _inside(ax, points: np.ndarray) -> bool:
    """Whether display ``points`` (finite ones) lie within the axes box (1 px of slack)."""
    box = ax.get_window_extent()
    points = points[np.all(np.isfinite(points), axis=1)]
    return bool(np.all((points[:, 0] >= box.x0 - 1) & (points[:, 0] <= box.x1 + 1)
                       & (points[:, 1] >= box.y0 - 1) & (points[:, 1] <= box.y1 + 1)))


def test_requirement_and_limit_lines_lie_inside_their_axes(figures):
    for command, file, fig in figures:
        expected = next((labels for start, labels in LIMITS.items()
                         if file.startswith(start)), ())
        found = set()
        for ax in fig.axes:
            for line in ax.lines:
                label = next((e for e in expected if re.match(e, line.get_label())), None)
                if label is not None:
                    xy = line.get_transform().transform(line.get_xydata())
                    assert _inside(ax, xy), (file, line.get_label())
                    found.add((label, ax))
        # drawn, not only named: on each of the Monte Carlo's two panels
        panels = 2 if file.startswith("montecarlo_margins") else 1
        assert len(found) == panels * len(expected), (command, file, found)


def _data_paths(ax):
    """Display-coordinate paths of what ``ax`` plots, each with whether it is filled:
    lines (split at NaN; a marker a short stroke) and filled areas and bars (histograms,
    fill_between, violation bars); not the shaded bands, which span the axes' height by
    design."""
    for line in ax.lines:
        xy = line.get_transform().transform(line.get_xydata())
        if line.get_linestyle() in ("None", "none", "") or len(xy) == 1:
            for point in xy[np.all(np.isfinite(xy), axis=1)]:  # markers only
                yield MplPath(np.array([point, point + 0.1])), False
            continue
        finite = np.all(np.isfinite(xy), axis=1)
        for run in np.split(np.arange(len(xy)), np.flatnonzero(np.diff(finite)) + 1):
            if finite[run[0]] and len(run) > 1:
                yield MplPath(xy[run]), False
    for collection in ax.collections:
        for path in collection.get_paths():
            yield path.transformed(collection.get_transform()), True
    height = ax.get_window_extent().height
    for patch in ax.patches:
        if patch.get_window_extent().height < height - 1:  # a band spans the axes
            yield patch.get_path().transformed(patch.get_transform()), True


def test_no_legend_covers_plotted_data(figures):
    for name, fig in _each_figure(figures):
        legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
        assert legends, name
        for legend in legends:
            box = legend.get_window_extent()
            for ax in fig.axes:
                shared = Bbox.intersection(box, ax.get_window_extent())
                if shared is None:
                    continue
                for path, filled in _data_paths(ax):
                    assert not path.intersects_bbox(shared, filled=filled), (
                        name, ax.get_title())


def test_a_noise_figure_spans_the_data_that_matter(figures):
    """Ground, requirement and table ASDs in view, less than a decade to spare."""
    noise = [(name, fig) for name, fig in _each_figure(figures) if "noise" in name]
    assert len(noise) == 6 + 1 + 1  # noise_<dof>, tune, damp
    for name, fig in noise:
        ax = fig.axes[0]
        matter = [ln.get_ydata() for ln in ax.lines if ln.get_label().startswith(
            ("ground", "requirement", "table"))]
        values = np.concatenate(matter)
        values = values[np.isfinite(values) & (values > 0)]
        lo, hi = ax.get_ylim()
        assert values.min() / 10 < lo <= values.min(), (name, lo, values.min())
        assert values.max() <= hi < values.max() * 10, (name, hi, values.max())


def test_no_phase_wraps_inside_a_shaded_band(figures):
    checked = 0
    for name, fig in _each_figure(figures):
        for ax in fig.axes:
            if ax.get_ylabel() != "phase [deg]":
                continue
            bands = [p for p in ax.patches if p.get_width() > 0 and p.get_x() > 0]
            for band in bands:
                lo, hi = band.get_x(), band.get_x() + band.get_width()
                for line in ax.lines:
                    x = np.asarray(line.get_xdata(), float)
                    y = np.asarray(line.get_ydata(), float)
                    inside = (x >= lo) & (x <= hi)
                    if inside.sum() > 1:
                        assert not np.isnan(y[inside]).any(), (name, lo, hi)
                        checked += 1
    assert checked >= 4  # transmissibility per variant, tune, damp


def test_the_transmissibility_file_holds_the_curve_its_figure_draws(runs):
    """The figure is drawn on the grid plus the resonances; ``transmissibility.h5`` holds
    that curve as ``resonance_refined/`` beside the user's grid (issue 19: the file's
    grid missed the 94.6 Hz crest by 29 dB and nothing said so)."""
    figures, folders = runs
    fig = next(fig for command, file, fig in figures if file == "transmissibility_x_yaw.png")
    drawn = next(ln for ln in fig.axes[0].lines if ln.get_label() == "ground x \u2192 table x")
    with h5py.File(folders["transmissibility"] / "ip30mhz" / "transmissibility.h5", "r") as f:
        grid = f["frequency_hz"][()]
        group = f["resonance_refined"]
        refined_f = group["frequency_hz"][()]
        t_xx = group["transmissibility"][:, 0, 0]
        assert group["frequency_hz"].attrs["units"] == "Hz"
        assert group["transmissibility"].attrs["units"][0, 0] == "m/m"
        assert "resonance" in group["transmissibility"].attrs["description"]
        assert group["transmissibility"].dims[0][0] == group["frequency_hz"]
    assert set(grid) <= set(refined_f) and len(refined_f) > len(grid)
    np.testing.assert_array_equal(drawn.get_xdata(), refined_f)
    np.testing.assert_allclose(drawn.get_ydata(), 20 * np.log10(np.abs(t_xx)), rtol=1e-12)
