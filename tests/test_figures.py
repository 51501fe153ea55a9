"""Every figure is fit for a talk or a paper: units on the axes, a legend entry for what is
drawn, stable colour-blind-safe colours, margins and bands drawn, 2-D sweeps as images,
and files in the format their suffix names.

Each figure is rendered from small real results of the baseline model, and its artists
are read back; the numbers it must show are computed here independently of the plots.
"""

from __future__ import annotations

import colorsys
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.collections import QuadMesh
from matplotlib.colors import to_rgb

from hamsas_cli import plots
from hamsas_cli.config.parameters import baseline_path, load_config
from hamsas_cli.errors import DataError
from hamsas_cli.io.figures import FIGURE_FORMATS, save_figure
from hamsas_cli.model.assembly import assemble
from hamsas_cli.noise.budget import noise_budget
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import log_grid, plotting_grid, transmissibility
from hamsas_cli.studies.inputs import config_noise_inputs
from hamsas_cli.studies.sweep import (
    batch_transmissibility,
    configure,
    features,
    grid_points,
    parse_axis,
)

UNIT = re.compile(r"\[[^\]]+\]")
NOTE_BAND = (0.8, 1.5)


# --------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def params():
    return load_config(None, ())


@pytest.fixture(scope="module")
def models(params):
    return {v.name: assemble(params, v.frequency_hz) for v in params.ip_variants}


@pytest.fixture(scope="module")
def inputs(params):
    return config_noise_inputs(params, baseline_path())


@pytest.fixture(scope="module")
def budgets(models, inputs, params):
    """The x budget of each baseline IP variant (ip30mhz, ip20mhz)."""
    f = inputs.frequency_hz
    lever = params.noise.requirement.lever_arm_m
    return {name: noise_budget(f, transmissibility(m, f).values, inputs.ground_asd,
                               inputs.requirement_asd, lever)["x"]
            for name, m in models.items()}


@pytest.fixture(scope="module")
def damp(params):
    from hamsas_cli.studies.damp import damp_study

    return damp_study(params, baseline_path())


def _sweep(params, inputs, specs):
    axes = [parse_axis(s) for s in specs]
    points = grid_points(axes)
    models = [assemble(p, f_ip) for p, f_ip in
              (configure(params, axes, point, "test") for point in points)]
    t = batch_transmissibility(models, inputs.frequency_hz)
    result = features(inputs.frequency_hz, t, inputs.ground_asd, inputs.requirement_asd,
                      params.noise.requirement.lever_arm_m)
    return points, [a.key for a in axes], result


# --------------------------------------------------------------------------- helpers
def assert_units_and_legends(fig, rows_named: bool = False):
    """Every axis label names a unit in brackets (at least one x and one y label per
    figure, or no y label where ``rows_named``: each row's tick names it), and every
    labelled artist is named in a legend: its own axes', or the one legend of a figure
    whose panels all draw the same things."""
    xlabels = [ax.get_xlabel() for ax in fig.axes if ax.get_xlabel()]
    ylabels = [ax.get_ylabel() for ax in fig.axes if ax.get_ylabel()]
    assert xlabels and (ylabels or rows_named)
    for label in xlabels + ylabels:
        assert UNIT.search(label), f"no [unit] in axis label {label!r}"
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend()] + fig.legends
    shared = len(legends) == 1
    for ax in fig.axes:
        _, labels = ax.get_legend_handles_labels()
        if labels:
            legend = legends[0] if shared else ax.get_legend()
            assert legend is not None, f"{labels} drawn without a legend"
            shown = [t.get_text() for t in legend.get_texts()]
            assert set(labels) <= set(shown), set(labels) - set(shown)


def legend_entries(ax) -> dict[str, object]:
    """Text -> handle of the legend naming what ``ax`` draws (its own, or the figure's)."""
    legend = ax.get_legend() or ax.get_figure(root=True).legends[0]
    return {t.get_text(): h for t, h in zip(legend.get_texts(), legend.legend_handles,
                                            strict=True)}


def line(ax, label):
    return next(ln for ln in ax.lines if ln.get_label() == label)


def is_green(color) -> bool:
    """Hue 75-165 deg, saturated and not dark: green (red/green is the pair that a
    deuteranope cannot tell apart; with no green there is no such pair)."""
    r, g, b = to_rgb(color)
    h, s, v = colorsys.rgb_to_hsv(r, g, b)
    return 75 <= 360 * h <= 165 and s > 0.25 and v > 0.2


def drawn_colors(fig):
    out = []
    for ax in fig.axes:
        out += [ln.get_color() for ln in ax.lines]
        out += [p.get_edgecolor() for p in ax.patches if p.get_hatch()]
    return out


# --------------------------------------------------------------------------- transmissibility
def test_the_little_pendulum_peak_is_drawn_at_its_height_beside_a_marked_band(models):
    """The 94.6 Hz line of each variant, with both variants and the note's band on one
    figure: its drawn height is the modal peak of |T_xx|, found on 20001 points across
    +-5 half-widths (a step of 1/2000 of a half-width: the dense maximum is within
    1e-5 dB of the true one). 1 dB: the plotting grid holds the resonance, not its exact
    crest."""
    f = log_grid(1e-3, 1e3, 2000)
    results = {name: transmissibility(m, plotting_grid(m, f)) for name, m in models.items()}
    fig = plots.plot_transmissibility(results, ["x"], "x", band_hz=NOTE_BAND,
                                      band_label="the note's 0.8-1.5 Hz")
    mag = fig.axes[0]
    for name, model in models.items():
        mode = next(m for m in modes(model)
                    if 90 < m.frequency_hz < 100 and m.dominant_dof.endswith(".x"))
        half = mode.frequency_hz / (2 * mode.quality_factor)
        dense = mode.frequency_hz + np.linspace(-5, 5, 20001) * half
        height = 20 * np.log10(np.abs(transmissibility(model, dense).element("x")).max())
        drawn = line(mag, f"ground x \u2192 table x, {name}")
        x, y = drawn.get_xdata(), drawn.get_ydata()
        near = (x > 90) & (x < 100)
        assert abs(y[near].max() - height) < 1.0, (name, y[near].max(), height)
    band = legend_entries(mag)["the note's 0.8-1.5 Hz"]
    span = next(p for p in mag.patches if p.get_label() == "the note's 0.8-1.5 Hz")
    assert band is not None
    assert span.get_x() == pytest.approx(0.8) and span.get_width() == pytest.approx(0.7)
    assert "[dB re 1 m/m]" in mag.get_ylabel()
    assert_units_and_legends(fig)


def test_two_equal_curves_stay_visible_and_keep_their_colours(models):
    """Above ~10 Hz the two IP variants' |T_xx| coincide: the later curve is thinner and
    broken, so the first shows around it; each variant has its own colour whatever the
    order of the mapping."""
    f = log_grid(1e-2, 1e2, 200)
    results = {name: transmissibility(m, f) for name, m in models.items()}
    a = plots.plot_transmissibility(results, ["x"])
    b = plots.plot_transmissibility(dict(reversed(list(results.items()))), ["x"])
    first, second = a.axes[0].lines[:2]  # drawn in this order: the second on top
    assert second.get_linewidth() < first.get_linewidth()
    assert second.get_linestyle() != first.get_linestyle()
    for name in results:
        label = f"ground x \u2192 table x, {name}"
        assert line(a.axes[0], label).get_color() == line(b.axes[0], label).get_color()
    assert first.get_color() != second.get_color()


# --------------------------------------------------------------------------- noise
def test_noise_figure_names_ground_tilt_verdict_and_marks_violations_per_variant(budgets):
    fig = plots.plot_noise(budgets, "x", 1.0, "x: test",
                           ground="ground: LHO/LLO envelope, NLNM below", tilt_scale=0.5,
                           band_hz=NOTE_BAND)
    ax, strip = fig.axes[:2]
    legend = fig.legends[0]
    assert legend.get_title().get_text() == "ground: LHO/LLO envelope, NLNM below; tilt scale 0.5"
    first, second = ax.get_title().split("\n")
    assert first == "x: test"
    for name, budget in budgets.items():  # the smallest margin of each, and its verdict
        k = int(np.argmin(budget.requirement_asd / budget.filtered_asd))
        assert f"{name} {budget.requirement_asd[k] / budget.filtered_asd[k]:.3g} at" in second
    assert second.count("VIOLATED") == 2, "the baseline violates x in both variants"
    assert "[m/" in ax.get_ylabel() and "[Hz]" in strip.get_xlabel()
    assert_units_and_legends(fig)
    entries = legend_entries(ax)
    colors = {name: line(ax, f"table x, {name}").get_color() for name in budgets}
    for row, (name, budget) in enumerate(budgets.items()):
        handle = entries[f"requirement violated, {name}"]
        assert handle.get_color() == colors[name]
        # on the strip, a marker inside each band, on the variant's own row
        marks = next(ln for ln in strip.lines if ln.get_label() == f"requirement violated, {name}")
        for x, y, band in zip(marks.get_xdata(), marks.get_ydata(), budget.bands, strict=True):
            assert band.start_hz <= x <= band.stop_hz and y == row
    assert "0.8\u20131.5 Hz band" in entries
    assert not any(is_green(c) for c in drawn_colors(fig))


def test_equal_variants_are_drawn_once_and_named_together(budgets):
    """Two equal budgets would be two curves on one another: one curve, both names."""
    one = next(iter(budgets.values()))
    fig = plots.plot_noise({"a": one, "b": one}, "x", 1.0)
    ax = fig.axes[0]
    tables = [ln for ln in ax.lines if ln.get_label().startswith("table x")]
    assert [ln.get_label() for ln in tables] == ["table x, a = b"]
    assert "a = b" in ax.get_title()


def test_a_variant_keeps_its_colour_across_renders_and_figures(budgets):
    a = plots.plot_noise(budgets, "x", 1.0)
    b = plots.plot_noise(dict(reversed(list(budgets.items()))), "x", 1.0)
    c = plots.plot_noise({"ip20mhz": budgets["ip20mhz"]}, "x", 1.0)
    colors = [{name: line(fig.axes[0], f"table x, {name}").get_color()
               for name in budgets if f"table x, {name}" in
               [ln.get_label() for ln in fig.axes[0].lines]} for fig in (a, b, c)]
    assert colors[0] == colors[1]
    assert colors[2]["ip20mhz"] == colors[0]["ip20mhz"]
    assert colors[0]["ip30mhz"] != colors[0]["ip20mhz"]


def test_a_variant_colour_does_not_depend_on_the_process_hash_seed():
    """Python's ``hash`` of a str changes with PYTHONHASHSEED; the colour must not. Three
    seeds: this process's (random, or the environment's) and two others in subprocesses."""
    code = ("from hamsas_cli.plots import variant_color; "
            "print(variant_color('tuned'), variant_color('closed (relative)'))")
    here = Path(plots.__file__).parents[2]  # the hamsas_cli under test, not another one
    seen = {f"{plots.variant_color('tuned')} {plots.variant_color('closed (relative)')}\n"}
    own = os.environ.get("PYTHONHASHSEED")
    for seed in [s for s in ("1", "2", "3") if s != own][:2]:
        env = {**os.environ, "PYTHONHASHSEED": seed}
        seen.add(subprocess.run([sys.executable, "-c", code], env=env, cwd=here, check=True,
                                capture_output=True, text=True).stdout)
    assert len(seen) == 1, seen


FIGURE_CLASS_PROBE = """
from hamsas_cli.plots.style import figure_class
ax = figure_class()(figsize=(4, 3), layout="constrained").subplots()
(line,) = ax.plot([1, 2], [3, 4])
line.set(color="#0072B2", lw=2.5, label="x")  # a property, an alias
try:
    line.set(colour="red")
except AttributeError as exc:
    print(exc)
print(line.get_color(), line.get_linewidth(), line.get_label(), type(line).set.__doc__)
"""


def test_artists_take_their_keywords_without_the_generated_help():
    """``figure_class`` imports matplotlib without the ``set()`` help text it generates per
    Artist class (45 % of the import's CPU): in a fresh process (here matplotlib is
    imported already), ``set()`` takes a property and an alias and refuses an unknown
    keyword as matplotlib does; only its docstring is gone."""
    here = Path(plots.__file__).parents[2]
    out = subprocess.run([sys.executable, "-c", FIGURE_CLASS_PROBE], cwd=here, check=True,
                         capture_output=True, text=True).stdout
    assert out.splitlines() == [
        "Line2D.set() got an unexpected keyword argument 'colour'", "#0072B2 2.5 x None"]


def test_a_log_axis_makes_only_the_ticks_it_draws_and_math_text_is_parsed_once():
    """:mod:`hamsas_cli.plots.drawing`: data over 1e-3..1e2 on log axes (matplotlib's 5 %
    margins in log10: limits 10^-3.25 .. 10^2.25 = 5.6e-4 .. 178) locate the 6 decades in
    view and the 4 + 5 x 8 minor ticks between the limits (6e-4..9e-4, then 2..9 of each
    decade up to 90), none outside, every one drawn; a label parsed by one renderer is
    the same parse for the next."""
    from matplotlib import mathtext
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = plots.style.figure_class()(figsize=(4, 3), layout="constrained")
    ax = fig.subplots()
    ax.loglog([1e-3, 1e2], [1, 10])
    FigureCanvasAgg(fig)
    fig.draw_without_rendering()
    np.testing.assert_allclose(ax.xaxis.get_majorticklocs(), 10.0 ** np.arange(-3, 3))
    minor = [k * 1e-4 for k in range(6, 10)] + [k * 10.0 ** e for e in range(-3, 2)
                                                for k in range(2, 10)]
    np.testing.assert_allclose(ax.xaxis.get_minorticklocs(), minor)
    assert len(ax.xaxis.majorTicks) == 6 and len(ax.xaxis.minorTicks) == len(minor)
    text, font = r"roll $\theta_x$", fig.axes[0].title.get_fontproperties()
    first, second = (mathtext.MathTextParser("path").parse(text, 150, font) for _ in "ab")
    assert first is second


def test_names_of_one_figure_never_share_a_colour():
    names = ["before", "tuned", "open loop", "closed (relative, g = 3000 N s/m)", "ip30mhz"]
    colors = plots.style._colors(names)
    assert len(set(colors.values())) == len(names)
    assert plots.style._colors(reversed(names)) == colors  # the set decides, not the order
    assert colors["ip30mhz"] == plots.variant_color("ip30mhz")
    assert not any(is_green(c) for c in plots.VARIANT_PALETTE + tuple(
        plots.DOF_COLORS.values()))


def test_extra_curves_are_drawn_with_a_legend_entry(budgets):
    f = next(iter(budgets.values())).frequency_hz
    sensor = 1e-11 * f ** -2.0  # a made-up sensor noise [m/sqrt(Hz)]
    fig = plots.plot_noise(budgets, "x", 1.0, extra={"sensor noise": sensor})
    ax = fig.axes[0]
    drawn = next(ln for ln in ax.lines if ln.get_label().startswith("sensor noise"))
    np.testing.assert_array_equal(drawn.get_ydata(), sensor)
    assert "[m/\u221aHz]" in drawn.get_label()
    assert_units_and_legends(fig)
    with pytest.raises(ValueError, match="sensor noise"):
        plots.plot_noise(budgets, "x", 1.0, extra={"sensor noise": sensor[:-1]})


# --------------------------------------------------------------------------- damp
def test_damp_figures_draw_the_sensor_noise_and_the_loop_margins(damp):
    v = damp.variants[0]
    loop = v.loop
    fig = plots.plot_noise({"open loop": v.budget_open_x, "closed": v.budget_closed_x},
                           "x", damp.lever_arm_m,
                           extra={"sensor noise": v.sensor_noise_x_asd_m_per_rthz})
    assert any(t.startswith("sensor noise") for t in legend_entries(fig.axes[0]))
    assert_units_and_legends(fig)

    fig = plots.plot_loop_gain(damp.frequency_hz, loop.loop_gain, "loop",
                               gain_margin=loop.gain_margin,
                               phase_margin_deg=loop.phase_margin_deg,
                               crossover_hz=loop.crossover_hz,
                               crossings_hz=loop.crossings_hz)
    assert_units_and_legends(fig)
    mag, phase = fig.axes[:2]
    assert any(t.startswith("gain margin") for t in legend_entries(mag))
    crossings = next(t for t in legend_entries(mag) if t.startswith("unity-gain crossings"))
    assert f"{loop.crossover_hz:.3g}" in crossings
    # each crossing where |L| = 1: 2 %, |L| interpolated in log-log between 2000 points
    log_mag = np.interp(np.log(loop.crossings_hz), np.log(damp.frequency_hz),
                        np.log(np.abs(loop.loop_gain)))
    np.testing.assert_allclose(np.exp(log_mag), 1.0, rtol=0.02)
    assert all(f"{c:.3g}" in crossings for c in loop.crossings_hz)
    bar = next(ln for ln in phase.lines if ln.get_label().startswith("phase margin"))
    # The bar ends on the drawn phase curve at the crossover. 2 deg: python-control and
    # the figure interpolate between the 2000 grid points differently (the phase moves
    # ~1 deg per grid step there).
    curve = phase.lines[0]
    x, y = np.asarray(curve.get_xdata()), np.asarray(curve.get_ydata())
    at = np.interp(np.log(loop.crossover_hz), np.log(x), y)
    assert np.isclose(bar.get_xdata()[1], loop.crossover_hz)
    assert abs(bar.get_ydata()[1] - at) < 2.0, (bar.get_ydata(), at)
    assert abs(abs(bar.get_ydata()[1] - bar.get_ydata()[0]) - loop.phase_margin_deg) < 1e-9


def test_loop_margins_are_drawn_where_the_closed_form_puts_them():
    """L = K / (s (s + 1)(s + 2)), s = i w [rad/s], K = 2: the phase is -180 deg at
    w = sqrt(2) where |L| = K/6 (gain margin 3), and |L| = 1 at u = w^2 solving
    u^3 + 5 u^2 + 4 u - K^2 = 0."""
    k = 2.0
    f = np.geomspace(1e-3, 10, 2000)
    s = 2j * np.pi * f
    loop = k / (s * (s + 1) * (s + 2))
    u = max(r.real for r in np.roots([1, 5, 4, -k**2]) if abs(r.imag) < 1e-12 and r.real > 0)
    w_c = np.sqrt(u)
    pm = 180 - 90 - np.degrees(np.arctan(w_c) + np.arctan(w_c / 2))
    fig = plots.plot_loop_gain(f, loop, gain_margin=6 / k, phase_margin_deg=pm,
                               crossover_hz=w_c / (2 * np.pi))
    mag, phase = fig.axes[:2]
    gm_bar = next(ln for ln in mag.lines if ln.get_label().startswith("gain margin"))
    # 0.1 %: Im L interpolated linearly in log f between points 0.46 % apart
    assert gm_bar.get_xdata()[0] == pytest.approx(np.sqrt(2) / (2 * np.pi), rel=1e-3)
    assert sorted(gm_bar.get_ydata()) == pytest.approx([k / 6, 1.0])
    pm_bar = next(ln for ln in phase.lines if ln.get_label().startswith("phase margin"))
    assert pm_bar.get_xdata()[0] == pytest.approx(w_c / (2 * np.pi))
    assert list(pm_bar.get_ydata()) == pytest.approx([-180, -180 + pm])
    assert f"{pm:.3g} deg" in pm_bar.get_label()


# --------------------------------------------------------------------------- sweep
@pytest.mark.parametrize(("key", "label"), [
    ("ip.frequency_hz", "ip.frequency_hz [Hz]"),
    ("optical_table.mass_kg", "optical_table.mass_kg [kg]"),
    ("ip.length_m", "ip.length_m [m]"),
    ("ip.flexure_stiffness_scale", "ip.flexure_stiffness_scale [1]"),
    ("feedback.gain_n_s_m", "feedback.gain_n_s_m [N s/m]"),
])
def test_a_swept_key_is_labelled_with_its_unit(key, label):
    assert plots.key_label(key) == label


def test_a_1d_sweep_is_sorted_and_shows_the_note_band_margin(params, inputs):
    points, keys, result = _sweep(params, inputs, ["ip.frequency_hz=0.04,0.02,0.03"])
    fig = plots.plot_sweep(points, result["min_margin"], keys,
                           band_margin=result["min_margin_x_0.8_1.5hz"])
    ax = fig.axes[0]
    assert ax.get_xlabel() == "ip.frequency_hz [Hz]"
    assert_units_and_legends(fig)
    x_line = line(ax, "x = y")  # equal margins: one line, both names
    assert list(x_line.get_xdata()) == [0.02, 0.03, 0.04]  # no zig-zag
    for x, y in zip(x_line.get_xdata(), x_line.get_ydata(), strict=True):
        assert y == result["min_margin"][points[:, 0] == x, 0][0]
    band = line(ax, "x in 0.8\u20131.5 Hz")
    for x, y in zip(band.get_xdata(), band.get_ydata(), strict=True):
        assert y == result["min_margin_x_0.8_1.5hz"][points[:, 0] == x][0]
    assert not any(is_green(c) for c in drawn_colors(fig))


def test_a_2d_sweep_is_an_image_per_dof_with_a_colour_bar(params, inputs):
    points, keys, result = _sweep(params, inputs, ["ip.frequency_hz=0.02:0.04:3",
                                                    "optical_table.mass_kg=850:950:2"])
    fig = plots.plot_sweep(points, result["min_margin"], keys,
                           band_margin=result["min_margin_x_0.8_1.5hz"])
    meshes = [c for ax in fig.axes for c in ax.collections if isinstance(c, QuadMesh)]
    with_bar = [m for m in meshes if m.colorbar is not None]
    assert len(with_bar) == 1  # one colour bar ...
    bar = with_bar[0].colorbar
    assert "[1]" in bar.ax.get_ylabel()
    panels = [m.axes for m in meshes if m.axes is not bar.ax]
    assert [ax.get_title() for ax in panels] == [
        "x", "y", "z", r"roll $\theta_x$", r"pitch $\theta_y$", r"yaw $\theta_z$",
        "x in 0.8\u20131.5 Hz"]
    assert_units_and_legends(fig)
    assert {ax.get_xlabel() for ax in panels if ax.get_xlabel()} == {"ip.frequency_hz [Hz]"}
    assert {ax.get_ylabel() for ax in panels if ax.get_ylabel()} == {
        "optical_table.mass_kg [kg]"}
    values = list(result["min_margin"].T) + [result["min_margin_x_0.8_1.5hz"]]
    for ax, margin in zip(panels, values, strict=True):
        mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
        assert mesh.norm is bar.norm and mesh.cmap.name == bar.cmap.name  # ... for all
        corners = mesh.get_coordinates()  # (ny + 1, nx + 1, 2) cell corners
        grid = np.asarray(mesh.get_array()).reshape(corners.shape[0] - 1, -1)
        for (fx, mass), m in zip(points, margin, strict=True):
            # the cell that holds the point (fx, mass) shows its margin
            i = np.searchsorted(corners[0, :, 0], fx) - 1
            j = np.searchsorted(corners[:, 0, 1], mass) - 1
            assert grid[j, i] == pytest.approx(m, rel=1e-12)


def test_a_sweep_of_three_keys_draws_unconnected_points():
    points = np.array([[a, b, c] for a in (1.0, 2.0) for b in (3.0, 4.0) for c in (5.0, 6.0)])
    margin = np.ones((8, 6))
    fig = plots.plot_sweep(points, margin, ["a_hz", "b_m", "c_kg"])
    assert all(ln.get_linestyle() == "None" for ln in fig.axes[0].lines
               if not ln.get_label().startswith("requirement"))


# --------------------------------------------------------------------------- montecarlo
@pytest.fixture(scope="module")
def montecarlo(params):
    from hamsas_cli.montecarlo.report import montecarlo_study

    return montecarlo_study(params, None, baseline_path(), n_variants=200, seed=0,
                            ip_frequency_hz=0.03, fmin_hz=0.01, fmax_hz=40, points=200,
                            workers=1).result


def test_montecarlo_margins_show_requirement_nominal_and_variants_on_one_log_axis(montecarlo):
    """Per panel (whole grid, band), one row per DOF on a log axis of the margin itself:
    the requirement (1), each nominal margin and every variant's margin inside the axis
    (the baseline's yaw nominal, ~500, lies far above its variants), each row's 5-95 %
    bar at the variants' percentiles, P(met) in the row's label."""
    fig = plots.plot_montecarlo_margins(montecarlo)
    panels = fig.axes[:2]
    rows = ((montecarlo.min_margin, montecarlo.nominal_min_margin, montecarlo.probability_met),
            (montecarlo.band_margin, montecarlo.nominal_band_margin,
             montecarlo.probability_met_band))
    for ax, (margins, nominal, p_met) in zip(panels, rows, strict=True):
        assert ax.get_xscale() == "log" and "[1]" in ax.get_xlabel()
        x0, x1 = ax.get_xlim()
        finite = margins[np.isfinite(margins)]
        assert x0 < min(1.0, finite.min(), nominal.min())
        assert x1 > max(1.0, finite.max(), nominal.max())
        bars = [ln for ln in ax.lines if ln.get_label().startswith("5\u201395 %")]
        for i, bar in enumerate(bars):
            assert sorted(bar.get_xdata()) == pytest.approx(
                np.percentile(margins[:, i], [5, 95]), rel=1e-12)
            assert list(bar.get_ydata()) == [i, i]
        labels = [t.get_text() for t in ax.get_yticklabels()]
        assert [label.split("\n")[1] for label in labels] == [f"P(met) = {p:.2f}"
                                                                for p in p_met]
    assert "requirement (margin 1)" in legend_entries(panels[0])
    assert_units_and_legends(fig, rows_named=True)


def test_montecarlo_bands_and_couplings_have_units(montecarlo):
    for fig in (plots.plot_montecarlo_bands(montecarlo),
                plots.plot_cross_coupling_histogram(montecarlo)):
        assert_units_and_legends(fig)


# --------------------------------------------------------------------------- fit
def test_fit_figure_has_units_and_legends(params):
    from hamsas_cli.fit.knobs import Model
    from hamsas_cli.fit.loop import fit_measurement
    from hamsas_cli.fit.synth import NoiseModel, synthesize

    data = synthesize(params, 0.03, np.geomspace(0.05, 50, 300), "z", NoiseModel(),
                      np.random.default_rng(0))
    fig = plots.plot_fit(fit_measurement(Model(params, 0.03), data, max_effects=0))
    assert_units_and_legends(fig)
    assert "[dB re 1 m/m]" in fig.axes[0].get_ylabel()


# --------------------------------------------------------------------------- files
MAGIC = {"png": b"\x89PNG\r\n\x1a\n", "pdf": b"%PDF-"}


@pytest.mark.parametrize("fmt", FIGURE_FORMATS)
def test_save_figure_writes_the_format_its_suffix_names(tmp_path, budgets, fmt):
    path = tmp_path / "figures" / f"noise_x.{fmt}"
    save_figure(plots.plot_noise(budgets, "x", 1.0), path)
    head = path.read_bytes()[:200]
    if fmt == "svg":
        assert head.startswith(b"<?xml") and b"<svg" in path.read_bytes()
    else:
        assert head.startswith(MAGIC[fmt])
    assert [p.name for p in path.parent.iterdir()] == [path.name]  # no temporary left


@pytest.mark.parametrize("name", ["noise_x.jpg", "noise_x"])
def test_save_figure_refuses_other_formats_in_one_line(tmp_path, budgets, name):
    path = tmp_path / name
    with pytest.raises(DataError) as info:
        save_figure(plots.plot_noise(budgets, "x", 1.0), path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    assert (".jpg" in message) == name.endswith(".jpg")
    assert all(f".{fmt}" in message for fmt in FIGURE_FORMATS)
    assert FIGURE_FORMATS == ("png", "pdf", "svg")
    assert not path.exists()
