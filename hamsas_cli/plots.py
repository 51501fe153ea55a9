"""Figures (the only module that imports matplotlib). Compute first, then plot.

Every figure is drawn for a talk or a paper: axis labels carry their unit in brackets,
everything drawn that needs one has a legend entry (or a colour bar), and colours come
from the colour-blind-safe Okabe-Ito palette (no red/green pair). A variant keeps its
colour from run to run and figure to figure (:func:`variant_color`).
"""

from __future__ import annotations

import textwrap
import zlib
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.noise.budget import DofBudget
from hamsas_cli.solve.features import NOTE_BAND_HZ
from hamsas_cli.solve.transmissibility import Transmissibility
from hamsas_cli.units import DB_PER_NEPER, amplitude_db

if TYPE_CHECKING:
    from matplotlib.figure import Figure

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

_KEY_UNITS = (
    ("_m_per_rthz", r"m/$\sqrt{\mathrm{Hz}}$"), ("_kg_m2", r"kg m$^2$"),
    ("_m_s2", r"m/s$^2$"), ("_n_s_m", "N s/m"), ("_m_s", "m/s"), ("_hz", "Hz"),
    ("_kg", "kg"), ("_m", "m"), ("_s", "s"), ("_rad", "rad"), ("_db", "dB"),
)
"""Unit of a config key from its name's suffix, longest suffix first (the same suffixes as
:func:`hamsas_cli.io.hdf5.key_unit`, which this floor may not import)."""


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
        name = key.split(".")[-1]
        unit = next((u for suffix, u in _KEY_UNITS if name.endswith(suffix)), "")
    return f"{key} [{unit or 1}]"


def _db(values: np.ndarray) -> np.ndarray:
    """|values| in dB as drawn (:func:`hamsas_cli.units.amplitude_db`, zeros at the floor)."""
    return amplitude_db(values, FIGURE_FLOOR_DB)


def _positive(values: np.ndarray) -> np.ndarray:
    """``values`` with zeros, negatives and infinities as NaN: not drawn on a log axis."""
    values = np.asarray(values, dtype=float)
    return np.where(np.isfinite(values) & (values > 0), values, np.nan)


def _subplots(*grid: int, figsize: tuple[float, float], **layout):
    """A new figure and its axes (``Figure`` directly, not pyplot: no global state, no
    GUI backend, nothing to close -- the figure is freed with its last reference). The
    constrained layout places titles, legends and colour bars when the figure is drawn."""
    from matplotlib.figure import Figure  # loads late: 0.5 s of start-up otherwise

    fig = Figure(figsize=figsize, layout="constrained")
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


def plot_transmissibility(
    results: Mapping[str, Transmissibility],
    dof_names: Sequence[str],
    title: str = "",
    *,
    band_hz: tuple[float, float] | None = None,
    band_label: str = "",
) -> Figure:
    """Bode plot of diagonal transmissibilities (report Figs. 5 and 6 style).

    Parameters
    ----------
    results : mapping variant name -> Transmissibility
        One or more IP variants; each curve's legend names variant and DOF. With one DOF,
        each variant has its :func:`variant_color`; with several DOFs, each DOF its
        :data:`DOF_COLORS` colour and each variant its line style.
    dof_names : sequence of str
        Table DOFs to draw (``"x"``, ``"rz"``, ...), each ground DOF to the same table DOF.
    title : str
        The title (default: what is drawn).
    band_hz : (float, float), optional
        A band to shade [Hz], e.g. the note's 0.8-1.5 Hz.
    band_label : str
        Its legend entry (default ``"<lo>-<hi> Hz band"``).
    """
    fig, (ax_mag, ax_phase) = _subplots(
        2, 1, sharex=True, figsize=(8, 7.5), gridspec_kw={"height_ratios": [2, 1]}
    )
    _mark_band((ax_mag, ax_phase), band_hz, band_label)
    colors = _colors(results)
    curves = [(variant, dof, result.frequency_hz, result.element(dof))
              for variant, result in results.items() for dof in dof_names]
    center = phase_window_center_deg([t for *_, t in curves], [f for _, _, f, _ in curves],
                                     band_hz)
    for variant, dof, f, t in curves:
        v = list(results).index(variant)
        label = f"ground {DOF_LABELS[dof]} \u2192 table {DOF_LABELS[dof]}"
        if len(results) > 1:
            label += f", {variant}"
        if len(dof_names) == 1:
            style = {"color": colors[variant], **_variant_style(v)}
        else:
            style = {"color": DOF_COLORS[dof], "ls": _VARIANT_STYLES[v % 4][0], "lw": 1.5}
        ax_mag.semilogx(f, _db(t), label=label, **style)
        ax_phase.semilogx(f, wrapped_phase_deg(t, center), **style)
    units = {dofs.transmissibility_unit(d) for d in dof_names}
    ax_mag.set_ylabel(f"magnitude [dB re 1 {units.pop()}]" if len(units) == 1
                      else "magnitude [dB re 1 m/m, rad/rad]")
    _phase_axis(ax_phase, center)
    ax_phase.set_xlabel("frequency [Hz]")
    ax_mag.grid(True, which="both", alpha=0.3)
    ax_phase.grid(True, which="both", alpha=0.3)
    _legend(fig, (ax_mag,))
    ax_mag.set_title(_title(title or "ground-to-table transmissibility (m/m, rad/rad)"))
    return fig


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


def _ground_label(dof: str) -> str:
    if dofs.unit(dof) == "m":
        return "ground translation (reference; horizontal = vertical)"
    return f"ground {DOF_LABELS[dof]} (from the reference translation)"


def _noise_summary(budgets: Mapping[str, DofBudget]) -> str:
    """Met or violated and the smallest margin of each (merged) variant, one line."""
    parts = []
    for name, budget in budgets.items():
        k = int(np.argmin(budget.margin))
        parts.append(f"{name} {budget.margin[k]:.3g} at {budget.frequency_hz[k]:.3g} Hz "
                     f"({'met' if budget.met else 'VIOLATED'})")
    return "smallest margin: " + "; ".join(parts)


def plot_noise(
    budgets: Mapping[str, DofBudget],
    dof: str,
    lever_arm_m: float,
    title: str = "",
    *,
    summary: str = "",
    ground: str = "",
    tilt_scale: float | None = None,
    extra: Mapping[str, np.ndarray] | None = None,
    band_hz: tuple[float, float] | None = None,
    band_label: str = "",
) -> Figure:
    """ASD of one table DOF, the ground and the requirement (report Figs. 7-11 style).

    Each variant has its :func:`variant_color` and its own line style and width (a later
    one thinner, on top): its ASD and its cumulative RMS (thin, pale). Variants with equal
    ASDs are drawn once, named together. Where each violates the requirement is a bar in
    a strip under the ASD, with a marker at each band's centre (a band narrower than a
    line stays visible). The y range spans the ground, the requirement and the table
    ASDs; a curve far below them (the cumulative RMS, an ``extra``) is cut at the axis.

    Parameters
    ----------
    budgets : mapping variant name -> DofBudget
        The same DOF's budget for each variant, on one frequency grid.
    dof : str
        The DOF (for the labels).
    lever_arm_m : float
        For angular DOFs, the lever arm the requirement was divided by [m] (legend).
    title : str
        The first title line (default ``"seismic noise, <dof>"``).
    summary : str
        The second title line (default: each variant met or violated, with its smallest
        margin and where).
    ground : str
        The ground model in words (e.g. ``"ground: envelope of LHO, LLO above 0.1 Hz,
        NLNM below"``), the legend's title.
    tilt_scale : float, optional
        The scale of the Rayleigh-wave ground tilt [1], in that title.
    extra : mapping name -> (nfreq,) ndarray, optional
        Further ASDs on the budgets' grid, in the DOF's unit per sqrt(Hz) [m/sqrt(Hz) or
        rad/sqrt(Hz)], e.g. ``{"sensor noise": asd}``; drawn dash-dotted, one legend entry
        each.
    band_hz : (float, float), optional
        A band to shade [Hz], e.g. the note's 0.8-1.5 Hz.
    band_label : str
        Its legend entry (default ``"<lo>-<hi> Hz band"``).
    """
    first = next(iter(budgets.values()))
    unit = first.unit
    f_grid = first.frequency_hz
    extra = dict(extra or {})
    for name, asd in extra.items():
        if np.shape(asd) != f_grid.shape:
            raise ValueError(f"extra[{name!r}]: shape {np.shape(asd)}, expected "
                             f"{f_grid.shape} (the budgets' frequency grid)")
    drawn = _merge_equal(budgets, lambda b: b.filtered_asd)
    fig, (ax, ax_bands) = _subplots(
        2, 1, sharex=True, figsize=(9, 7.5),
        gridspec_kw={"height_ratios": [12, 0.6 + 0.6 * len(drawn)]})
    _mark_band((ax, ax_bands), band_hz, band_label)
    ax.loglog(f_grid, first.ground_asd, color=GROUND_COLOR, lw=1.5, label=_ground_label(dof))
    req_label = "requirement" if unit == "m" else \
        f"requirement / {lever_arm_m:g} m lever arm"
    ax.loglog(f_grid, first.requirement_asd, color=REQUIREMENT_COLOR, lw=2.5, label=req_label)
    colors = _colors([*budgets, *extra])
    for v, (name, (key, budget)) in enumerate(drawn.items()):
        color, style = colors[key], _variant_style(v)
        ax.loglog(f_grid, budget.filtered_asd, color=color, **style,
                  label=f"table {DOF_LABELS[dof]}, {name}")
        # the RMS above the last grid point is exactly 0: not drawn on a log axis
        ax.loglog(f_grid, _positive(budget.cumulative_rms), color=color, ls=style["ls"],
                  lw=1, alpha=0.6, label=f"cumulative RMS [{unit}], {name}")
        _mark_violations((ax, ax_bands), v, budget, color, name)
    for name, asd in extra.items():
        ax.loglog(f_grid, _positive(asd), color=colors[name], lw=1.5, ls="-.",
                  label=f"{name} [{unit}/\u221aHz]")
    ax.set_ylim(*_log_limits([first.ground_asd, first.requirement_asd,
                              *(b.filtered_asd for _, b in drawn.values())]))
    ax.set_ylabel(f"ASD [{unit}/$\\sqrt{{\\mathrm{{Hz}}}}$], RMS [{unit}]")
    ax.grid(True, which="both", alpha=0.3)
    ax_bands.set_ylim(len(drawn) - 0.5, -0.5)
    ax_bands.set_yticks(range(len(drawn)), [
        name if b.bands else f"{name}: met" for name, (_, b) in drawn.items()],
        fontsize="x-small")
    ax_bands.set_xlabel("frequency [Hz]")
    ax_bands.grid(True, axis="x", which="both", alpha=0.3)
    context = "; ".join(part for part in (
        ground, f"tilt scale {tilt_scale:g}" if tilt_scale is not None else "") if part)
    _legend(fig, (ax, ax_bands), title=textwrap.fill(context, TITLE_WIDTH) or None)
    ax.set_title(_title(title or f"seismic noise, {DOF_LABELS[dof]}",
                        summary or _noise_summary({n: b for n, (_, b) in drawn.items()})),
                 fontsize="medium")
    return fig


def _mark_violations(axes, row: int, budget: DofBudget, color: str, name: str) -> None:
    """The requirement violations of one variant: on the strip ``axes[1]``, a bar per band
    on ``row`` and a marker at the band's (geometric) centre; on the ASD ``axes[0]``, the
    same marker at each band's worst point (a band narrower than a line stays visible)."""
    if not budget.bands:
        return
    ax_asd, ax_strip = axes
    bands = budget.bands
    ax_strip.broken_barh([(b.start_hz, b.stop_hz - b.start_hz) for b in bands],
                         (row - 0.3, 0.6), color=color, alpha=0.8)
    style = {"ls": "none", "marker": "v", "ms": 8, "color": color, "markeredgecolor": "k",
             "markeredgewidth": 0.6, "label": f"requirement violated, {name}"}
    ax_strip.plot([np.sqrt(b.start_hz * b.stop_hz) for b in bands], [row] * len(bands),
                  **style)
    worst = [b.worst_frequency_hz for b in bands]
    ax_asd.plot(worst, np.interp(worst, budget.frequency_hz, budget.filtered_asd), **style)


def plot_fit(result, title: str = "") -> Figure:
    """Measured data, baseline fit and final fit (Bode), and the residual before and after.

    ``result`` is a :class:`hamsas_cli.fit.fitter.FitResult`; the shaded band in the residual
    panels is +-1 standard error (``sigma``) of the data.
    """
    f = result.frequency_hz
    fig, axes = _subplots(4, 1, sharex=True, figsize=(8, 10),
                          gridspec_kw={"height_ratios": [2, 1, 1, 1]})
    ax_mag, ax_phase, ax_rm, ax_rp = axes
    ax_mag.semilogx(f, _db(result.data), ".", ms=2.5, color="0.4", label="measured")
    base, final = result.baseline, result.final
    ax_mag.semilogx(f, _db(base.response), color=BLUE, label="baseline fit")
    center = phase_window_center_deg(final.response)
    ax_phase.semilogx(f, phase_in_window_deg(result.data, center), ".", ms=2.5,
                      color="0.4")  # dots: no line to break
    ax_phase.set_yticks(np.arange(center - 180, center + 181, 90))
    ax_phase.semilogx(f, wrapped_phase_deg(base.response, center), color=BLUE)
    if final is not base:
        label = "final fit: + " + ", ".join(final.effects)
        ax_mag.semilogx(f, _db(final.response), color=VERMILLION, ls="--", label=label)
        ax_phase.semilogx(f, wrapped_phase_deg(final.response, center), color=VERMILLION,
                          ls="--")
    for ax, part, scale, unit in ((ax_rm, "real", DB_PER_NEPER, "dB"),
                                  (ax_rp, "imag", 180 / np.pi, "deg")):
        ax.fill_between(f, -scale * result.sigma, scale * result.sigma, color="0.85",
                        label="±1 σ (noise)")
        ax.semilogx(f, scale * getattr(base.log_ratio, part), color=BLUE, lw=0.8,
                    label=f"baseline ({base.error_db:.3g} dB, {base.phase_error_deg:.3g}°)")
        if final is not base:
            ax.semilogx(f, scale * getattr(final.log_ratio, part), color=VERMILLION, lw=0.8,
                        label=f"final ({final.error_db:.3g} dB, {final.phase_error_deg:.3g}°)")
        ax.set_ylabel(f"{'magnitude' if unit == 'dB' else 'phase'} residual [{unit}]")
        lim = np.nanpercentile(np.abs(scale * getattr(base.log_ratio, part)), 99) * 1.2
        ax.set_ylim(-max(lim, 3 * scale * np.median(result.sigma)),
                    max(lim, 3 * scale * np.median(result.sigma)))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="x-small", loc="upper left")
    unit = dofs.transmissibility_unit(result.dof)
    ax_mag.set_ylabel(f"magnitude [dB re 1 {unit}]")
    ax_phase.set_ylabel("phase [deg]")
    ax_rp.set_xlabel("frequency [Hz]")
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)
    ax_mag.legend(fontsize="small", loc="lower left")
    ax_mag.set_title(_title(title or
                            f"fit of the measured {DOF_LABELS[result.dof]} transmissibility"))
    return fig


def _phase_crossover_hz(frequency_hz: np.ndarray, loop_gain: np.ndarray, gain_margin: float
                        ) -> float:
    """Where ``L`` crosses the negative real axis with ``|L|`` nearest ``1/gain_margin``
    (linear interpolation of Im L in log f); NaN if it never crosses."""
    im = loop_gain.imag
    k = np.flatnonzero((np.sign(im[:-1]) != np.sign(im[1:])) & (loop_gain.real[:-1] < 0))
    if not k.size:
        return np.nan
    t = im[k] / (im[k] - im[k + 1])
    log_f = np.log(frequency_hz[k]) + t * np.log(frequency_hz[k + 1] / frequency_hz[k])
    log_mag = (1 - t) * np.log(np.abs(loop_gain[k])) + t * np.log(np.abs(loop_gain[k + 1]))
    return float(np.exp(log_f[np.argmin(np.abs(log_mag + np.log(gain_margin)))]))


def _unity_crossings_hz(frequency_hz: np.ndarray, loop_gain: np.ndarray) -> np.ndarray:
    """Every frequency where ``|L|`` crosses 1 (linear in log f and log |L|) [Hz]."""
    log_mag = np.log(np.abs(loop_gain))
    k = np.flatnonzero(np.sign(log_mag[:-1]) * np.sign(log_mag[1:]) < 0)
    t = log_mag[k] / (log_mag[k] - log_mag[k + 1])
    return np.exp(np.log(frequency_hz[k]) + t * np.log(frequency_hz[k + 1] / frequency_hz[k]))


def plot_loop_gain(
    frequency_hz: np.ndarray,
    loop_gain: np.ndarray,
    title: str = "",
    *,
    gain_margin: float | None = None,
    phase_margin_deg: float | None = None,
    crossover_hz: float | None = None,
) -> Figure:
    """Bode plot of an open-loop gain ``L`` (magnitude as a ratio, phase in degrees), with
    every unity-gain crossing marked and its stability margins drawn where given.

    Parameters
    ----------
    frequency_hz : (nfreq,) ndarray
        Frequency [Hz].
    loop_gain : (nfreq,) complex ndarray
        ``L(i 2 pi f)`` [1].
    title : str
        The title (default ``"open-loop gain"``).
    gain_margin : float, optional
        Factor by which the gain can grow before a phase crossing reaches -1 [1]: drawn as
        a bar from ``|L| = 1/gain_margin`` to 1 at that phase crossover (not drawn if
        infinite).
    phase_margin_deg : float, optional
        Distance of the phase from -180 deg (mod 360) at the unity-gain crossover [deg]:
        drawn as a bar from the nearest -180 deg line at ``crossover_hz``.
    crossover_hz : float, optional
        The unity-gain crossover the phase margin is taken at [Hz].
    """
    f = np.asarray(frequency_hz, dtype=float)
    loop_gain = np.asarray(loop_gain)
    fig, (ax_mag, ax_phase) = _subplots(
        2, 1, sharex=True, figsize=(8, 7), gridspec_kw={"height_ratios": [2, 1]})
    center = phase_window_center_deg(loop_gain)
    ax_mag.loglog(f, np.abs(loop_gain), color=BLUE, lw=1.8, label="|L|")
    ax_mag.axhline(1.0, color="k", lw=0.8, ls=":", label="|L| = 1")
    ax_phase.semilogx(f, wrapped_phase_deg(loop_gain, center), color=BLUE, lw=1.8,
                      label="phase of L")
    critical = [p for p in (-540.0, -180.0, 180.0) if abs(p - center) <= 180]
    for k, p in enumerate(critical):
        ax_phase.axhline(p, color="k", lw=0.8, ls=":",
                         label="-180 deg (mod 360)" if k == 0 else None)
    crossings = _unity_crossings_hz(f, loop_gain)
    for k, at in enumerate(crossings):
        for ax in (ax_mag, ax_phase):
            ax.axvline(at, color="0.4", lw=1.0, ls="--", label=(
                "unity-gain crossings " + ", ".join(f"{c:.3g}" for c in crossings) + " Hz")
                if k == 0 and ax is ax_mag else None)
    ax_mag.plot(crossings, np.ones_like(crossings), ls="none", marker="o", ms=6,
                color="0.4")
    if (crossover_hz is not None and np.isfinite(crossover_hz)
            and phase_margin_deg is not None and np.isfinite(phase_margin_deg)):
        log_f = np.log(f)
        at = np.interp(np.log(crossover_hz), log_f, loop_gain.real) + 1j * np.interp(
            np.log(crossover_hz), log_f, loop_gain.imag)
        phase = float(phase_in_window_deg(np.asarray(at), center))
        edge = min(critical, key=lambda p: abs(p - phase))
        ax_phase.plot([crossover_hz] * 2,
                      [edge, edge + np.sign(phase - edge) * phase_margin_deg],
                      color=VERMILLION, lw=3, solid_capstyle="butt",
                      label=f"phase margin {phase_margin_deg:.3g} deg at "
                      f"{crossover_hz:.3g} Hz")
    if gain_margin is not None and np.isfinite(gain_margin):
        f_pc = _phase_crossover_hz(f, loop_gain, gain_margin)
        if np.isfinite(f_pc):
            ax_mag.plot([f_pc] * 2, [1 / gain_margin, 1.0], color=ORANGE, lw=3,
                        solid_capstyle="butt",
                        label=f"gain margin \u00d7{gain_margin:.3g} at {f_pc:.3g} Hz")
    ax_mag.set_ylabel("|L| [1]")
    _phase_axis(ax_phase, center)
    ax_phase.set_xlabel("frequency [Hz]")
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)
    _legend(fig, (ax_mag, ax_phase))
    ax_mag.set_title(_title(title or "open-loop gain"))
    return fig


def plot_sweep(
    values: np.ndarray,
    min_margin: np.ndarray,
    key: str | Sequence[str],
    title: str = "",
    *,
    band_margin: np.ndarray | None = None,
    band_hz: tuple[float, float] = NOTE_BAND_HZ,
    units: Mapping[str, str] | None = None,
) -> Figure:
    """Smallest requirement margin of each table DOF over a sweep of one or two keys.

    One swept key: a line per DOF against it (sorted by value). Two: an image per DOF over
    the two keys, on one logarithmic colour scale centred on margin 1 (the requirement),
    with its colour bar. With more, the points are drawn against the first swept key,
    unconnected. A key with a single value is fixed, not swept.

    Parameters
    ----------
    values : (n,) or (n, n_keys) ndarray
        The swept values of each point (``grid_points``) [the keys' units].
    min_margin : (n, 6) ndarray
        Smallest requirement / table ASD per point and table DOF [1].
    key : str or sequence of str
        The swept config keys, one per column of ``values``.
    title : str
        The title (default ``"requirement margin vs <keys>"``).
    band_margin : (n,) ndarray, optional
        The smallest x margin in ``band_hz`` per point [1] (the sweep's
        ``min_margin_x_0.8_1.5hz``): one more line, or one more image.
    band_hz : (float, float)
        That band [Hz] (for the labels).
    units : mapping key -> unit string, optional
        A key's unit, instead of the one read from its suffix (:func:`key_label`).
    """
    points = np.asarray(values, dtype=float).reshape(len(min_margin), -1)
    keys = [key] if isinstance(key, str) else list(key)
    units = dict(units or {})
    swept = [k for k in range(points.shape[1]) if len(np.unique(points[:, k])) > 1] or [0]
    series = [(DOF_LABELS[d], min_margin[:, i]) for i, d in enumerate(dofs.TABLE_DOFS)]
    band_name = f"x in {band_hz[0]:g}\u2013{band_hz[1]:g} Hz"
    if band_margin is not None:
        series.append((band_name, np.asarray(band_margin)))
    labels = [key_label(keys[k], units.get(keys[k])) for k in swept]
    names = ", ".join(keys[k] for k in swept)
    margin_label = "smallest margin: requirement / table ASD [1]"
    if len(swept) != 2:
        fig, ax = _subplots(figsize=(9, 5))
        x = points[:, swept[0]]
        order = np.argsort(x, kind="stable")
        joined = len(swept) == 1  # else the other keys' points would zig-zag
        styles = [{"color": DOF_COLORS[d], "ls": "-", "marker": ".", "lw": 1.5}
                  for d in dofs.TABLE_DOFS] + [
                  {"color": DOF_COLORS["x"], "ls": "--", "marker": "s", "lw": 2.2}]
        for label, (_, (i, margin)) in _merge_equal(
                {label: (i, m) for i, (label, m) in enumerate(series)},
                lambda item: item[1]).items():
            style = dict(styles[i], ls=styles[i]["ls"] if joined else "none")
            ax.semilogy(x[order], _positive(margin)[order], label=label, **style)
        ax.axhline(1.0, color="0.5", lw=1.5, ls="--", label="requirement (margin 1)")
        ax.set_xlabel(labels[0])
        ax.set_ylabel(margin_label)
        ax.grid(True, which="both", alpha=0.3)
        _legend(fig, (ax,), loc="outside right upper", ncols=1)
        ax.set_title(_title(title or f"requirement margin vs {names}"))
        return fig

    from matplotlib.colors import LogNorm

    (kx, ky), n_cols = swept, 4 if len(series) > 6 else 3
    fig, axes = _subplots(2, n_cols, figsize=(3.4 * n_cols + 1.5, 6.5), sharex=True,
                          sharey=True)
    ux, ix = np.unique(points[:, kx], return_inverse=True)
    uy, iy = np.unique(points[:, ky], return_inverse=True)
    grids = []
    for _, margin in series:  # (len(uy), len(ux)); a cell the sweep skipped stays NaN
        grid = np.full((len(uy), len(ux)), np.nan)
        grid[iy, ix] = _positive(margin)
        grids.append(grid)
    finite = np.abs(np.log10(np.concatenate([g[np.isfinite(g)] for g in grids] + [[1.0]])))
    decades = max(float(finite.max()), 0.1)  # symmetric about 1: violated red, met blue
    norm = LogNorm(10 ** -decades, 10 ** decades)
    for ax, (label, _), grid in zip(axes.flat, series, grids, strict=False):
        mesh = ax.pcolormesh(ux, uy, np.ma.masked_invalid(grid), shading="nearest",
                             cmap="RdBu", norm=norm)
        ax.set_title(label)
    for ax in axes.flat[len(series):]:
        ax.remove()
    for column in range(n_cols):  # the lowest panel of each column carries the x axis
        ax = axes[1, column] if n_cols + column < len(series) else axes[0, column]
        ax.xaxis.set_tick_params(labelbottom=True)
        ax.set_xlabel(labels[0])
    for ax in axes[:, 0]:
        ax.set_ylabel(labels[1])
    fig.colorbar(mesh, ax=list(axes.flat[:len(series)]), label=margin_label)
    fig.suptitle(title or f"requirement margin vs {names}")
    return fig


def plot_montecarlo_bands(result, title: str = "") -> Figure:
    """5-95 % band and median of |T_ii| per table DOF over the Monte Carlo, with nominal."""
    fig, axes = _subplots(2, 3, figsize=(13, 7), sharex=True)
    f = result.frequency_hz
    low, mid, high = result.band_db
    for i, (dof, ax) in enumerate(zip(dofs.TABLE_DOFS, axes.flat, strict=True)):
        unit = dofs.transmissibility_unit(dof)
        ax.fill_between(f, low[:, i], high[:, i], color=BLUE, alpha=0.3,
                        label=f"{result.percentiles[0]:g}-{result.percentiles[2]:g} %")
        ax.semilogx(f, mid[:, i], color=BLUE, lw=1, label="median")
        ax.semilogx(f, result.nominal_db[:, i], color="k", lw=0.8, ls="--", label="nominal")
        ax.set_title(DOF_LABELS[dof])
        ax.set_ylabel(f"|T| [dB re 1 {unit}]")
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("frequency [Hz]")
    _legend(fig, (axes[0, 0],), ncols=3)
    fig.suptitle(title or f"ground-to-table |T_ii|, {result.n_variants} variants")
    return fig


def _histogram(ax, values: np.ndarray, bins: int, **style) -> tuple[float, float]:
    """``ax.hist`` over the range of ``values`` (returned), which also takes (nearly) equal
    values: numpy cannot split a range of width ~0 into ``bins`` bins, so such data get a
    window of +-1e-3 (relative) around them."""
    lo, hi = float(values.min()), float(values.max())
    if hi - lo <= 1e-9 * max(1.0, abs(hi)):
        half = 1e-3 * max(1.0, abs(hi))
        lo, hi = lo - half, hi + half
    ax.hist(values, bins=bins, range=(lo, hi), **style)
    return lo, hi


def plot_cross_coupling_histogram(result, title: str = "") -> Figure:
    """Histogram of each variant's largest off-diagonal cross-coupling [dB]."""
    fig, ax = _subplots(figsize=(8, 5))
    worst = result.worst_cross_coupling_db
    worst = worst[np.isfinite(worst)]
    if worst.size:
        _histogram(ax, worst, 60, color=BLUE, alpha=0.8, label="variants")
    ax.axvline(-40.0, color="k", ls="--", lw=1, label="the note's 1 % (-40 dB)")
    ax.set_xlabel("largest cross-coupling max_f |T_ij|/|T_jj| of a variant [dB]")
    ax.set_ylabel("variants [1]")
    ax.grid(True, alpha=0.3)
    _legend(fig, (ax,), loc="outside right upper", ncols=1)
    ax.set_title(title or f"cross-coupling, {result.n_variants} variants")
    return fig


def _plain_log_ticks(axis) -> None:
    """Tick labels of a log axis as plain numbers (0.3, 1, 20), the 2 and 5 between
    decades labelled too when the axis spans under four decades."""
    from matplotlib.ticker import FuncFormatter

    lo, hi = axis.get_view_interval()
    few = np.log10(hi / lo) < 4

    def minor(value: float, _pos: int) -> str:
        lead = value / 10 ** np.floor(np.log10(value) + 1e-9)
        return f"{value:g}" if few and round(lead) in (2, 5) else ""

    axis.set_major_formatter(FuncFormatter(lambda value, _pos: f"{value:g}"))
    axis.set_minor_formatter(FuncFormatter(minor))


def plot_montecarlo_margins(result, title: str = "") -> Figure:
    """The requirement margin of each DOF over the variants, over the grid and in the band.

    One row per DOF on a log axis of the margin that takes in the variants, the nominal
    design and the requirement (margin 1, violated to its left): the variants' histogram
    (log bins over their own range, drawn as a mirrored outline), their 5-95 % range and
    median, and the nominal design's margin. The P(met) of each DOF is in its row's label.
    """
    fig, axes = _subplots(1, 2, figsize=(13, 6))
    band_lo, band_hi = result.band_hz
    panels = ((result.min_margin, result.probability_met, result.nominal_min_margin,
               "smallest margin over the whole grid", BLUE),
              (result.band_margin, result.probability_met_band, result.nominal_band_margin,
               f"smallest margin in {band_lo:g}\u2013{band_hi:g} Hz", ORANGE))
    for ax, (margins, p_met, nominal, where, color) in zip(axes, panels, strict=True):
        ax.set_xscale("log")
        shown = [np.array([1.0]), nominal[np.isfinite(nominal) & (nominal > 0)]]
        for i in range(len(dofs.TABLE_DOFS)):
            good = margins[:, i][np.isfinite(margins[:, i]) & (margins[:, i] > 0)]
            if good.size:
                shown.append(good)
                _margin_row(ax, i, good, color)
        ax.plot(nominal, range(len(nominal)), ls="none", marker="D", ms=8, mfc="none",
                mec="k", mew=1.5, label="nominal design")
        lo, hi = _log_limits(shown, pad=1.3)
        ax.axvspan(lo, 1.0, color=VERMILLION, alpha=0.08, lw=0,
                   label="violated (margin < 1)")
        ax.axvline(1.0, color="k", ls="--", lw=1.2, label="requirement (margin 1)")
        ax.set_xlim(lo, hi)
        _plain_log_ticks(ax.xaxis)
        ax.set_ylim(len(dofs.TABLE_DOFS) - 0.5, -0.5)
        ax.set_yticks(range(len(dofs.TABLE_DOFS)), [
            f"{DOF_LABELS[d]}\nP(met) = {p:.2f}" for d, p in zip(dofs.TABLE_DOFS, p_met,
                                                                  strict=True)])
        ax.set_title(where)
        ax.set_xlabel("requirement / table ASD [1]")
        ax.grid(True, axis="x", which="both", alpha=0.3)
    _legend(fig, axes, ncols=6)
    fig.suptitle(_title(title or "requirement margin (requirement / table ASD), "
                        f"{result.n_variants} variants"))
    return fig


def _margin_row(ax, row: int, margins: np.ndarray, color: str) -> None:
    """One DOF's variants on ``row``: histogram over 25 log bins of their own range,
    mirrored about the row (height: count / largest count), 5-95 % bar and median."""
    lo, hi = float(margins.min()), float(margins.max())
    if hi <= lo * (1 + 1e-9):  # equal margins: one bin of +-0.1 %
        lo, hi = lo / 1.001, hi * 1.001
    counts, edges = np.histogram(margins, bins=np.geomspace(lo, hi, 26))
    half = 0.4 * np.repeat(counts / counts.max(), 2)
    x = np.repeat(edges, 2)[1:-1]
    ax.fill_between(x, row - half, row + half, color=color, alpha=0.6, lw=0,
                    label="variants (histogram)")
    p5, p50, p95 = np.percentile(margins, [5, 50, 95])
    ax.plot([p5, p95], [row, row], color="k", lw=2, solid_capstyle="butt",
            label="5\u201395 % of variants")
    ax.plot([p50], [row], ls="none", marker="|", ms=14, mew=2, color="k", label="median")
