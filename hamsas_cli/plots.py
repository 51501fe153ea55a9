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

TITLE_WIDTH = 95
"""Characters per title line: longer lines (a ground model, a verdict) are wrapped."""


def _title(*lines: str) -> str:
    """Title lines joined, each wrapped at :data:`TITLE_WIDTH`, empty ones left out."""
    return "\n".join(textwrap.fill(line, TITLE_WIDTH) for line in lines if line)

DOF_COLORS = {"x": BLUE, "y": ORANGE, "z": PURPLE, "rx": SKY_BLUE, "ry": VERMILLION,
              "rz": "#000000"}
"""One colour per table DOF (figures of several DOFs of one variant)."""

GROUND_COLOR, REQUIREMENT_COLOR, BAND_COLOR = "0.55", "#000000", "0.88"

_VARIANT_STYLES = (("-", 2.8), ((0, (6, 2)), 1.7), ((0, (1.5, 1.5)), 1.7),
                   ((0, (6, 2, 1.5, 2)), 1.3))
"""(line style, width [pt]) of the 1st, 2nd, ... variant: each later curve is thinner,
broken and drawn on top, so that two equal curves both stay visible."""

_HATCHES = ("////", "\\\\\\\\", "||||", "----")
"""Violation shading of the 1st, 2nd, ... variant: overlapping bands cross-hatch."""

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


def phase_window_center_deg(values: np.ndarray) -> float:
    """The centre, among 0, -90, -180 and 90 deg, of the 360 deg window in which the
    phase of ``values`` wraps least often (a response lingering near 180 deg would
    otherwise be broken at every sample)."""
    return min((0.0, -90.0, -180.0, 90.0), key=lambda c: int(np.sum(np.abs(np.diff(
        phase_in_window_deg(values, c))) > 180)))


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
        2, 1, sharex=True, figsize=(8, 6.5), gridspec_kw={"height_ratios": [2, 1]}
    )
    _mark_band((ax_mag, ax_phase), band_hz, band_label)
    colors = _colors(results)
    for v, (variant, result) in enumerate(results.items()):
        for dof in dof_names:
            t = result.element(dof)
            label = f"ground {DOF_LABELS[dof]} \u2192 table {DOF_LABELS[dof]}"
            if len(results) > 1:
                label += f", {variant}"
            if len(dof_names) == 1:
                style = {"color": colors[variant], **_variant_style(v)}
            else:
                style = {"color": DOF_COLORS[dof], "ls": _VARIANT_STYLES[v % 4][0],
                         "lw": 1.5}
            ax_mag.semilogx(result.frequency_hz, _db(t), label=label, **style)
            ax_phase.semilogx(result.frequency_hz, wrapped_phase_deg(t), **style)
    units = {dofs.transmissibility_unit(d) for d in dof_names}
    ax_mag.set_ylabel(f"magnitude [dB re 1 {units.pop()}]" if len(units) == 1
                      else "magnitude [dB re 1 m/m, rad/rad]")
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_ylim(-185, 185)
    ax_phase.set_yticks([-180, -90, 0, 90, 180])
    ax_phase.set_xlabel("frequency [Hz]")
    ax_mag.grid(True, which="both", alpha=0.3)
    ax_phase.grid(True, which="both", alpha=0.3)
    ax_mag.legend(fontsize="small", loc="lower left")
    ax_mag.set_title(_title(title or "ground-to-table transmissibility (m/m, rad/rad)"))
    return fig


def plot_noise(
    budgets: Mapping[str, DofBudget],
    dof: str,
    lever_arm_m: float,
    title: str = "",
    *,
    ground: str = "",
    tilt_scale: float | None = None,
    verdicts: Mapping[str, str] | None = None,
    extra: Mapping[str, np.ndarray] | None = None,
    band_hz: tuple[float, float] | None = None,
    band_label: str = "",
) -> Figure:
    """ASD of one table DOF, the ground and the requirement (report Figs. 7-11 style).

    Each variant has its :func:`variant_color` and its own line style and width (a later
    one thinner, on top): its ASD, its cumulative RMS (thin, pale) and its requirement
    violations (hatched, one hatch direction per variant, in the legend).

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
    ground : str
        The ground model in words (e.g. ``"envelope of LHO, LLO above 0.1 Hz, NLNM
        below"``), a line under the title.
    tilt_scale : float, optional
        The scale of the Rayleigh-wave ground tilt [1], on that line.
    verdicts : mapping variant name -> str, optional
        A verdict per variant (``"met (smallest margin x2 at 1 Hz)"``), a title line each.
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
    fig, ax = _subplots(figsize=(8, 6))
    _mark_band((ax,), band_hz, band_label)
    ax.loglog(f_grid, first.ground_asd, color=GROUND_COLOR, lw=1.5,
              label=f"ground {DOF_LABELS[dof]} (reference)")
    req_label = "requirement" if unit == "m" else \
        f"requirement / {lever_arm_m:g} m lever arm"
    ax.loglog(f_grid, first.requirement_asd, color=REQUIREMENT_COLOR, lw=2.5, label=req_label)
    colors = _colors([*budgets, *extra])
    for v, (variant, budget) in enumerate(budgets.items()):
        color, style = colors[variant], _variant_style(v)
        ax.loglog(f_grid, budget.filtered_asd, color=color, **style,
                  label=f"table {DOF_LABELS[dof]}, {variant}")
        # the RMS above the last grid point is exactly 0: not drawn on a log axis
        ax.loglog(f_grid, _positive(budget.cumulative_rms), color=color, ls=style["ls"],
                  lw=1, alpha=0.6, label=f"cumulative RMS [{unit}], {variant}")
        for k, band in enumerate(budget.bands):
            ax.axvspan(band.start_hz, band.stop_hz, facecolor="none", edgecolor=color,
                       hatch=_HATCHES[v % len(_HATCHES)], lw=0, alpha=0.7,
                       label=f"requirement violated, {variant}" if k == 0 else None)
    for name, asd in extra.items():
        ax.loglog(f_grid, _positive(asd), color=colors[name], lw=1.5, ls="-.",
                  label=f"{name} [{unit}/\u221aHz]")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"ASD [{unit}/$\\sqrt{{\\mathrm{{Hz}}}}$], RMS [{unit}]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small", loc="lower left", ncols=2)
    context = "; ".join(part for part in (
        f"ground: {ground}" if ground else "",
        f"tilt scale {tilt_scale:g}" if tilt_scale is not None else "") if part)
    lines = [title or f"seismic noise, {DOF_LABELS[dof]}", context,
             *(f"{name}: {text}" for name, text in (verdicts or {}).items())]
    ax.set_title(_title(*lines), fontsize="medium")
    return fig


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
    its stability margins drawn where given.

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
        Distance of the phase from -180 deg at the unity-gain crossover [deg]: drawn as a
        bar from -180 deg (or +180 deg, whichever the phase there is nearer) at
        ``crossover_hz``.
    crossover_hz : float, optional
        The unity-gain crossover [Hz]: a vertical line on both panels.
    """
    f = np.asarray(frequency_hz, dtype=float)
    fig, (ax_mag, ax_phase) = _subplots(
        2, 1, sharex=True, figsize=(8, 6), gridspec_kw={"height_ratios": [2, 1]})
    ax_mag.loglog(f, np.abs(loop_gain), color=BLUE, lw=1.8, label="|L|")
    ax_mag.axhline(1.0, color="k", lw=0.8, ls=":", label="|L| = 1")
    ax_phase.semilogx(f, wrapped_phase_deg(loop_gain), color=BLUE, lw=1.8, label="phase of L")
    ax_phase.axhline(-180, color="k", lw=0.8, ls=":", label="\u00b1180 deg")
    ax_phase.axhline(180, color="k", lw=0.8, ls=":")
    if crossover_hz is not None and np.isfinite(crossover_hz):
        for ax in (ax_mag, ax_phase):
            ax.axvline(crossover_hz, color="0.5", lw=0.8, ls="--",
                       label=f"unity-gain crossover {crossover_hz:.3g} Hz"
                       if ax is ax_mag else None)
        if phase_margin_deg is not None and np.isfinite(phase_margin_deg):
            log_f = np.log(f)
            at = np.interp(np.log(crossover_hz), log_f, loop_gain.real) + 1j * np.interp(
                np.log(crossover_hz), log_f, loop_gain.imag)
            edge = 180.0 if np.angle(at) > 0 else -180.0
            ax_phase.plot([crossover_hz] * 2, [edge, edge - np.sign(edge) * phase_margin_deg],
                          color=VERMILLION, lw=3, solid_capstyle="butt",
                          label=f"phase margin {phase_margin_deg:.3g} deg")
    if gain_margin is not None and np.isfinite(gain_margin):
        f_pc = _phase_crossover_hz(f, np.asarray(loop_gain), gain_margin)
        if np.isfinite(f_pc):
            ax_mag.plot([f_pc] * 2, [1 / gain_margin, 1.0], color=ORANGE, lw=3,
                        solid_capstyle="butt",
                        label=f"gain margin \u00d7{gain_margin:.3g} at {f_pc:.3g} Hz")
    ax_mag.set_ylabel("|L| [1]")
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_ylim(-185, 185)
    ax_phase.set_yticks([-180, -90, 0, 90, 180])
    ax_phase.set_xlabel("frequency [Hz]")
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small", loc="lower left")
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
        fig, ax = _subplots(figsize=(8, 5))
        x = points[:, swept[0]]
        order = np.argsort(x, kind="stable")
        joined = len(swept) == 1  # else the other keys' points would zig-zag
        for i, (label, margin) in enumerate(series):
            style = ({"color": DOF_COLORS[dofs.TABLE_DOFS[i]], "ls": "-", "marker": ".",
                      "lw": 1.5} if i < 6 else
                     {"color": DOF_COLORS["x"], "ls": "--", "marker": "s", "lw": 2.2})
            if not joined:
                style["ls"] = "none"
            ax.semilogy(x[order], _positive(margin)[order], label=label, **style)
        ax.axhline(1.0, color="0.5", lw=1.5, ls="--", label="requirement (margin 1)")
        ax.set_xlabel(labels[0])
        ax.set_ylabel(margin_label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="small", ncols=2)
        ax.set_title(title or f"requirement margin vs {names}")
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
    axes[0, 0].legend(fontsize="small")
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
    ax.legend(fontsize="small")
    ax.set_title(title or f"cross-coupling, {result.n_variants} variants")
    return fig


def plot_montecarlo_margins(result, title: str = "") -> Figure:
    """Histograms of the requirement margin per DOF, over the grid and in the band.

    One panel per DOF and range, each binned over its own values: a narrow distribution
    is never squeezed into a spike by a wide one's bins or axis. The nominal design's
    margin and the requirement (margin 1) are lines where they fall inside the histogram;
    elsewhere the legend's title names them and points to them.
    """
    fig, axes = _subplots(2, 6, figsize=(20, 7))
    band_lo, band_hi = result.band_hz
    rows = ((result.min_margin, result.probability_met, result.nominal_min_margin,
             "whole grid", BLUE),
            (result.band_margin, result.probability_met_band, result.nominal_band_margin,
             f"{band_lo:g}\u2013{band_hi:g} Hz", ORANGE))
    for row, (margins, p_met, nominal, where, color) in zip(axes, rows, strict=True):
        for i, (dof, ax) in enumerate(zip(dofs.TABLE_DOFS, row, strict=True)):
            margin = margins[:, i]
            good = margin[np.isfinite(margin) & (margin > 0)]
            ax.set_title(f"{DOF_LABELS[dof]}, {where}")
            ax.set_xlabel("log10 smallest margin [1]")
            ax.set_ylabel("variants [1]")
            ax.grid(True, alpha=0.3)
            if not good.size:
                continue
            lo, hi = _histogram(ax, np.log10(good), 40, color=color, alpha=0.7,
                                label=f"variants: P(met) = {p_met[i]:.3g}")
            marks = [("requirement (margin 1)", 0.0, "--")]
            if np.isfinite(nominal[i]) and nominal[i] > 0:
                marks.insert(0, ("nominal design", float(np.log10(nominal[i])), "-"))
            off_axis = []  # a line far from the histogram would squeeze it: named only
            for label, at, ls in marks:
                if lo <= at <= hi:
                    ax.axvline(at, color="k", ls=ls, lw=1.2, label=label)
                else:
                    off_axis.append(f"{label}: {at:.3g} " + ("\u2192" if at > hi else "\u2190"))
            ax.legend(fontsize="x-small", title="\n".join(off_axis) or None,
                      title_fontsize="x-small")
    fig.suptitle(title or "requirement margin (requirement / table ASD), "
                 f"{result.n_variants} variants")
    return fig
