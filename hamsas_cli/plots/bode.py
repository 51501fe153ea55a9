"""Bode plots: transmissibilities, the fit and the loop gain (magnitude and phase)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.plots.style import (
    _VARIANT_STYLES,
    BLUE,
    DOF_COLORS,
    DOF_LABELS,
    ORANGE,
    VERMILLION,
    _colors,
    _db,
    _legend,
    _mark_band,
    _phase_axis,
    _subplots,
    _title,
    _variant_style,
    phase_in_window_deg,
    phase_window_center_deg,
    wrapped_phase_deg,
)
from hamsas_cli.solve.transmissibility import Transmissibility
from hamsas_cli.units import DB_PER_NEPER

if TYPE_CHECKING:
    from matplotlib.figure import Figure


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


def plot_fit(result, title: str = "") -> Figure:
    """Measured data, the declared model as given, the refitted one and the final fit
    (Bode), and the residual of each.

    ``result`` is a :class:`hamsas_cli.fit.report.FitResult`; the shaded band in the residual
    panels is +-1 standard error (``sigma``) of the data. The residual axes are scaled to
    the refitted model's residual (the declared one's may run off them: its error is in
    its legend entry). One legend, below the axes: each model's line style and its error
    (dB, deg) once for all four panels.
    """
    f = result.frequency_hz
    fig, axes = _subplots(4, 1, sharex=True, figsize=(8, 10.5),
                          gridspec_kw={"height_ratios": [2, 1, 1, 1]})
    ax_mag, ax_phase, ax_rm, ax_rp = axes
    base, final, declared = result.baseline, result.final, result.declared
    _fit_bode(ax_mag, ax_phase, f, result.data, declared, base,
              final if final is not base else None, errors=True)
    curves = [(declared, ORANGE, ":"), (base, BLUE, "-")] + (
        [(final, VERMILLION, "--")] if final is not base else [])
    for ax, part, scale, unit in ((ax_rm, "real", DB_PER_NEPER, "dB"),
                                  (ax_rp, "imag", 180 / np.pi, "deg")):
        ax.fill_between(f, -scale * result.sigma, scale * result.sigma, color="0.85",
                        label="±1 σ of the data (noise)")
        for fit, color, ls in curves:  # labelled once, in the magnitude panel's entries
            if fit is not None:
                ax.semilogx(f, scale * getattr(fit.log_ratio, part), color=color, lw=0.8,
                            ls=ls)
        ax.set_ylabel(f"{'magnitude' if unit == 'dB' else 'phase'} residual [{unit}]")
        lim = np.nanpercentile(np.abs(scale * getattr(base.log_ratio, part)), 99) * 1.2
        ax.set_ylim(-max(lim, 3 * scale * np.median(result.sigma)),
                    max(lim, 3 * scale * np.median(result.sigma)))
        ax.grid(True, which="both", alpha=0.3)
    unit = dofs.transmissibility_unit(result.dof)
    ax_mag.set_ylabel(f"magnitude [dB re 1 {unit}]")
    ax_rp.set_xlabel("frequency [Hz]")
    _legend(fig, (ax_mag, ax_rm))
    ax_mag.set_title(_title(title or
                            f"fit of the measured {DOF_LABELS[result.dof]} transmissibility"))
    return fig


def _fit_bode(ax_mag, ax_phase, f, data, declared, refitted, final, *, errors: bool = False
              ) -> None:
    """Measured dots, the declared model as given (dotted, when not None), the refitted
    one and the final one (dashed, when not None) on a magnitude and a phase axis; with
    ``errors``, each model's error (dB, deg) in its legend entry."""

    def label(name: str, fit) -> str:
        return name + (f" ({fit.error_db:.3g} dB, {fit.phase_error_deg:.3g}°)" if errors
                       else "")

    center = phase_window_center_deg((final or refitted).response)
    ax_mag.semilogx(f, _db(data), ".", ms=2.5, color="0.4", label="measured")
    ax_phase.semilogx(f, phase_in_window_deg(data, center), ".", ms=2.5,
                      color="0.4")  # dots: no line to break
    curves = [(declared, ORANGE, ":", "declared, as given (no refit)"),
              (refitted, BLUE, "-", "refitted (forms chosen)"),
              (final, VERMILLION, "--", "final fit: + " + ", ".join(
                  final.effect_labels) if final is not None else "")]
    for fit, color, ls, name in curves:
        if fit is not None:
            ax_mag.semilogx(f, _db(fit.response), color=color, ls=ls, label=label(name, fit))
            ax_phase.semilogx(f, wrapped_phase_deg(fit.response, center), color=color, ls=ls)
    ax_phase.set_yticks(np.arange(center - 180, center + 181, 90))
    ax_phase.set_ylabel("phase [deg]")
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)


def plot_set_fit(panels: Sequence[tuple[str, str, np.ndarray, np.ndarray]], declared,
                 refitted, final, title: str = "", columns: int = 3) -> Figure:
    """A measurement set fitted jointly: one magnitude-over-phase pair per measurement, in
    a grid of ``columns``, each with its data, the declared model as given, the refitted
    one and the final one (when effects were claimed), their errors (magnitude dB, phase
    deg) in the panel's title; one legend for the figure, below the axes.

    Parameters
    ----------
    panels : sequence of (label, unit, frequency_hz, data)
        Each measurement's title (``"x.csv (x)"``), transmissibility unit (``"m/m"``),
        frequency [Hz] and measured transmissibility (complex, ``(npoints,)``).
    declared, refitted, final : sequence of ModelFit
        The three models scored on each measurement, in set order
        (:func:`~hamsas_cli.fit.set_verdict.entry_fits`); ``final`` None when no effect was
        claimed.
    """
    n = len(panels)
    columns = min(columns, n)
    rows = -(-n // columns)
    fig, axes = _subplots(2 * rows, columns, sharex=True, squeeze=False,
                          figsize=(4.2 * columns + 0.6, 4.6 * rows + 0.8),
                          gridspec_kw={"height_ratios": [2, 1] * rows})
    for k, (label, unit, f, data) in enumerate(panels):
        ax_mag, ax_phase = axes[2 * (k // columns), k % columns], axes[
            2 * (k // columns) + 1, k % columns]
        last = None if final is None else final[k]
        _fit_bode(ax_mag, ax_phase, f, data, declared[k], refitted[k], last)
        ax_mag.set_title(label + "\nerror dB/°: " + " · ".join(
            f"{name} {fit.error_db:.3g}/{fit.phase_error_deg:.3g}"
            for name, fit in (("given", declared[k]), ("refit", refitted[k]),
                              ("final", last)) if fit is not None), fontsize="small")
        ax_mag.set_ylabel(f"magnitude [dB re 1 {unit}]")
        if k // columns == rows - 1:
            ax_phase.set_xlabel("frequency [Hz]")
    for k in range(n, rows * columns):  # the grid's empty places
        axes[2 * (k // columns), k % columns].set_visible(False)
        axes[2 * (k // columns) + 1, k % columns].set_visible(False)
    _legend(fig, (axes[0, 0],), ncols=4)
    fig.suptitle(_title(title or f"joint fit of {n} measurements"))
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
    crossings_hz: Sequence[float] = (),
) -> Figure:
    """Bode plot of an open-loop gain ``L`` (magnitude as a ratio, phase in degrees), with
    its unity-gain crossings marked and its stability margins drawn where given.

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
    crossings_hz : sequence of float
        Every unity-gain crossing [Hz]: a vertical line on both panels and a dot on
        ``|L| = 1`` each, listed in the legend.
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
    crossings = np.asarray(crossings_hz, dtype=float)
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
