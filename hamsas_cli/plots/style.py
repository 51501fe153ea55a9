"""Figure style: the palette (colour-blind safe, stable per variant), labels, titles,
legends, log limits and phase windows every figure shares.

Every figure is drawn for a talk or a paper: axis labels carry their unit in brackets,
everything drawn that needs one has a legend entry (or a colour bar) in a legend outside
the axes, titles are at most two lines, and colours come from the colour-blind-safe
Okabe-Ito palette (no red/green pair). A variant keeps its colour from run to run and
figure to figure (:func:`variant_color`).
"""

from __future__ import annotations

import textwrap
import zlib
from collections.abc import Iterable, Mapping

import numpy as np

from hamsas_cli import interrupt
from hamsas_cli.plots import drawing
from hamsas_cli.units import amplitude_db, key_unit

FIGURE_FLOOR_DB = -400.0
"""Where an exact zero is drawn on a dB axis (1e-20), so that it stays on the figure."""

DOF_LABELS = {
    "x": "x", "y": "y", "z": "z",
    "rx": r"roll $\theta_x$", "ry": r"pitch $\theta_y$", "rz": r"yaw $\theta_z$",
}

# Okabe & Ito, "Color universal design" (2008): distinct under every common colour-vision
# deficiency. Bluish green and yellow are left out (no red/green pair; yellow is unreadable
# on white).
BLUE, ORANGE, SKY_BLUE, VERMILLION, PURPLE = (
    "#0072B2", "#E69F00", "#56B4E9", "#D55E00", "#CC79A7")

VARIANT_PALETTE: tuple[str, ...] = (BLUE, ORANGE, PURPLE, SKY_BLUE, VERMILLION)
"""Colours of variants (and of extra curves), in the order collisions step through."""

KNOWN_VARIANT_COLORS = {"ip30mhz": BLUE, "ip20mhz": ORANGE, "before": BLUE,
                        "tuned": VERMILLION, "open loop": BLUE, "closed loop": VERMILLION}
"""The baseline's IP variants and the before/after pairs of ``tune`` and ``damp`` (blue
against vermillion); any other name gets a colour from a stable hash of it."""

TITLE_WIDTH = 105
"""Characters per title line: a longer line is shortened, ending in an ellipsis."""


def _title(first: str, second: str = "") -> str:
    """A title of at most two lines (never wrapped further: a figure keeps its axes)."""
    return "\n".join(textwrap.shorten(line, TITLE_WIDTH, placeholder=" \u2026")
                     for line in (first, second) if line)


def _legend(fig, axes, *, loc: str = "outside lower center", ncols: int = 2,
            title: str | None = None):
    """One legend for the figure, outside every axes so that it never covers data: the
    labelled artists of ``axes`` in drawing order, each label once."""
    entries: dict[str, object] = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            entries.setdefault(label, handle)
    return fig.legend(list(entries.values()), list(entries), loc=loc, ncols=ncols,
                      fontsize="small", title=title, title_fontsize="small")


DOF_COLORS = {"x": BLUE, "y": ORANGE, "z": PURPLE, "rx": SKY_BLUE, "ry": VERMILLION,
              "rz": "#000000"}
"""One colour per table DOF (figures of several DOFs of one variant)."""

GROUND_COLOR, REQUIREMENT_COLOR, BAND_COLOR = "0.55", "#000000", "0.88"

_VARIANT_STYLES = (("-", 2.8), ((0, (6, 2)), 1.7), ((0, (1.5, 1.5)), 1.7),
                   ((0, (6, 2, 1.5, 2)), 1.3))
"""(line style, width [pt]) of the 1st, 2nd, ... variant: each later curve is thinner,
broken and drawn on top, so that two equal curves both stay visible."""

_MATHTEXT_UNITS = {"m/Hz^(1/2)": r"m/$\sqrt{\mathrm{Hz}}$", "kg m^2": r"kg m$^2$",
                   "m/s^2": r"m/s$^2$"}
"""A unit string of :func:`hamsas_cli.units.key_unit` as an axis label draws it."""


def variant_color(name: str) -> str:
    """The colour of a variant (or curve) name: the same in every figure and every run.

    ``ip30mhz`` and ``ip20mhz`` have fixed colours; any other name takes the entry of
    :data:`VARIANT_PALETTE` picked by its CRC-32 (not Python's ``hash``, which is salted per
    process).
    """
    known = KNOWN_VARIANT_COLORS.get(name)
    if known is not None:
        return known
    return VARIANT_PALETTE[zlib.crc32(name.encode()) % len(VARIANT_PALETTE)]


def _colors(names: Iterable[str]) -> dict[str, str]:
    """:func:`variant_color` of each name; where two names of one figure share a colour,
    the later in (known names first, then alphabetical) order steps to the next free one.
    Depends on the set of names only, never on their order."""
    names = list(names)
    out: dict[str, str] = {}
    def priority(name: str) -> tuple[int, str]:  # the IP variants keep theirs first
        return (0 if name in ("ip30mhz", "ip20mhz") else
                1 if name in KNOWN_VARIANT_COLORS else 2, name)

    for name in sorted(names, key=priority):
        color = variant_color(name)
        free = [c for c in VARIANT_PALETTE if c not in out.values()]
        if color in out.values() and free:
            k = VARIANT_PALETTE.index(color)
            color = next(c for c in VARIANT_PALETTE[k:] + VARIANT_PALETTE[:k] if c in free)
        out[name] = color
    return {name: out[name] for name in names}


def _variant_style(v: int) -> dict:
    ls, lw = _VARIANT_STYLES[v % len(_VARIANT_STYLES)]
    return {"ls": ls, "lw": lw}


def key_label(key: str, unit: str | None = None) -> str:
    """Axis label of a config key with its unit: ``"ip.frequency_hz [Hz]"``.

    The unit is ``unit`` if given, else read from the key's suffix (``_hz`` -> Hz, ``_m``
    -> m, ``_kg`` -> kg, ...); a key without a known suffix is dimensionless, ``[1]``.
    """
    if unit is None:
        unit = key_unit(key)
        unit = _MATHTEXT_UNITS.get(unit, unit)
    return f"{key} [{unit or 1}]"


def _db(values: np.ndarray) -> np.ndarray:
    """|values| in dB as drawn (:func:`hamsas_cli.units.amplitude_db`, zeros at the floor)."""
    return amplitude_db(values, FIGURE_FLOOR_DB)


def _positive(values: np.ndarray) -> np.ndarray:
    """``values`` with zeros, negatives and infinities as NaN: not drawn on a log axis."""
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values > 0), values, np.nan)


def _no_set_help(cls) -> None:
    """Stands for ``Artist._update_set_signature_and_docstring`` (see :func:`figure_class`):
    marks ``cls.set`` as generated (what matplotlib checks), without its text."""
    cls.set._autogenerated_signature = True


def figure_class():
    """matplotlib's ``Figure``, imported on first use (0.5 s of CPU: a command that draws
    nothing does not pay it), without the help text matplotlib writes for each Artist
    class's ``set()`` as it defines the class: a signature and a docstring listing every
    property, built by inspecting every setter's docstring, 45 % of the import's CPU
    (``python -X importtime``, cProfile: ``Artist._update_set_signature_and_docstring``,
    106 classes), for ``help()`` alone: nothing that draws reads it, and ``set()`` takes
    the same keywords. Patched only before matplotlib defines its artists (else left as
    it is), and only if matplotlib still has that hook. SIGINT and SIGTERM wait until the
    import is done (:func:`hamsas_cli.interrupt.held`: matplotlib's own ``except`` would
    turn one into a warning line). Drawing is made quicker with the same pixels
    (:mod:`hamsas_cli.plots.drawing`)."""
    import sys

    with interrupt.held():
        if "matplotlib.lines" not in sys.modules:
            from matplotlib import artist

            if hasattr(artist.Artist, "_update_set_signature_and_docstring"):
                artist.Artist._update_set_signature_and_docstring = classmethod(_no_set_help)
        from matplotlib import mathtext, ticker
        from matplotlib.figure import Figure

        drawing.share_math_text(mathtext)
        drawing.ticks_in_view(ticker)
    return Figure


def _subplots(*grid: int, figsize: tuple[float, float], **layout):
    """A new figure and its axes (``Figure`` directly, not pyplot: no global state, no
    GUI backend, nothing to close -- the figure is freed with its last reference). The
    constrained layout places titles, legends and colour bars when the figure is drawn."""
    fig = figure_class()(figsize=figsize, layout="constrained")
    return fig, fig.subplots(*grid, **layout)


def _mark_band(axes, band_hz: tuple[float, float] | None, label: str) -> None:
    """Shade a frequency band [Hz] on each of ``axes`` (the legend entry on the first)."""
    if band_hz is None:
        return
    lo, hi = band_hz
    for k, ax in enumerate(axes):
        ax.axvspan(lo, hi, color=BAND_COLOR, zorder=0,
                   label=(label or f"{lo:g}\u2013{hi:g} Hz band") if k == 0 else None)


def phase_in_window_deg(values: np.ndarray, center_deg: float = 0.0) -> np.ndarray:
    """Phase of ``values`` in [center - 180, center + 180) deg."""
    return (np.degrees(np.angle(values)) - center_deg + 180) % 360 - 180 + center_deg


def wrapped_phase_deg(values: np.ndarray, center_deg: float = 0.0) -> np.ndarray:
    """Phase in [center - 180, center + 180) deg, NaN at each wrap so that a line is
    broken, not drawn across the figure."""
    phase = phase_in_window_deg(values, center_deg)
    jump = np.abs(np.diff(phase)) > 180
    out = phase.astype(float).copy()
    out[1:][jump] = np.nan
    return out


PHASE_CENTERS_DEG = (0.0, -90.0, -180.0, 90.0, -270.0)
"""Centres of the 360 deg phase windows a figure may take, in order of preference."""


def phase_window_center_deg(values: np.ndarray, frequency_hz: np.ndarray | None = None,
                            band_hz: tuple[float, float] | None = None) -> float:
    """The centre, among :data:`PHASE_CENTERS_DEG`, of the 360 deg window in which the
    phase of ``values`` wraps least often: first inside ``band_hz`` [Hz] (on
    ``frequency_hz`` [Hz]), then anywhere (a response lingering near 180 deg would otherwise
    be broken at every sample). ``values`` may be a sequence of curves, each on its own
    grid (``frequency_hz`` then a sequence of grids): they share the window."""
    curves = [np.asarray(values)] if np.ndim(values[0]) == 0 else [np.asarray(v)
                                                                  for v in values]
    grids = ([None] * len(curves) if frequency_hz is None else
             [np.asarray(frequency_hz)] if len(curves) == 1 and np.ndim(frequency_hz[0]) == 0
             else [np.asarray(f) for f in frequency_hz])

    def wraps(center: float) -> tuple[int, int]:
        in_band = total = 0
        for v, f in zip(curves, grids, strict=True):
            jumps = np.abs(np.diff(phase_in_window_deg(v, center))) > 180
            total += int(jumps.sum())
            if band_hz is not None and f is not None:
                in_band += int(jumps[(f[1:] >= band_hz[0]) & (f[:-1] <= band_hz[1])].sum())
        return in_band, total

    return min(PHASE_CENTERS_DEG, key=wraps)


def _phase_axis(ax, center_deg: float) -> None:
    """Label a phase panel drawn in the window centred on ``center_deg``."""
    ax.set_ylim(center_deg - 185, center_deg + 185)
    ax.set_yticks(np.arange(center_deg - 180, center_deg + 181, 90))
    ax.set_ylabel("phase [deg]")


def _merge_equal(items: Mapping[str, object], curve) -> dict[str, tuple[str, object]]:
    """Items whose ``curve(item)`` arrays are equal (to 1e-9, relative) drawn once:
    ``{"a = b": ("a", item_a), ...}``, the first name keeping its colour. Two equal curves
    drawn apart would cover each other; named together, both are read."""
    groups: list[list[str]] = []
    for name, item in items.items():
        same = next((g for g in groups if np.allclose(
            curve(items[g[0]]), curve(item), rtol=1e-9, atol=0, equal_nan=True)), None)
        if same is None:
            groups.append([name])
        else:
            same.append(name)
    return {" = ".join(g): (g[0], items[g[0]]) for g in groups}


def _log_limits(curves: Iterable[np.ndarray], pad: float = 2.0) -> tuple[float, float]:
    """Limits of a log axis over the finite positive values of ``curves``, padded by the
    factor ``pad`` on each side: the data that matter decide the range."""
    values = np.concatenate([np.ravel(_positive(c)) for c in curves])
    values = values[np.isfinite(values)]
    return float(values.min()) / pad, float(values.max()) * pad
