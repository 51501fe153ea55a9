"""Figures (the only module that imports matplotlib). Compute first, then plot."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.noise.budget import DofBudget
from hamsas_cli.solve.transmissibility import Transmissibility
from hamsas_cli.units import DB_PER_NEPER, amplitude_db

if TYPE_CHECKING:
    from matplotlib.figure import Figure

FIGURE_FLOOR_DB = -400.0
"""Where an exact zero is drawn on a dB axis (1e-20), so that it stays on the figure."""


def _db(values: np.ndarray) -> np.ndarray:
    """|values| in dB as drawn (:func:`hamsas_cli.units.amplitude_db`, zeros at the floor)."""
    return amplitude_db(values, FIGURE_FLOOR_DB)

DOF_LABELS = {
    "x": "x", "y": "y", "z": "z",
    "rx": r"roll $\theta_x$", "ry": r"pitch $\theta_y$", "rz": r"yaw $\theta_z$",
}



def _subplots(*grid: int, figsize: tuple[float, float], **layout):
    """A new figure and its axes (``Figure`` directly, not pyplot: no global state, no
    GUI backend, nothing to close -- the figure is freed with its last reference)."""
    from matplotlib.figure import Figure  # loads late: 0.5 s of start-up otherwise

    fig = Figure(figsize=figsize)
    return fig, fig.subplots(*grid, **layout)


def wrapped_phase_deg(values: np.ndarray) -> np.ndarray:
    """Phase in (-180, 180] deg, NaN at each wrap so that a line is broken, not drawn
    across the figure."""
    phase = np.degrees(np.angle(values))
    jump = np.abs(np.diff(phase)) > 180
    out = phase.astype(float).copy()
    out[1:][jump] = np.nan
    return out


def plot_transmissibility(
    results: Mapping[str, Transmissibility],
    dof_names: Sequence[str],
    title: str = "",
) -> Figure:
    """Bode plot of diagonal transmissibilities (report Figs. 5 and 6 style).

    Parameters
    ----------
    results : mapping variant name -> Transmissibility
        One or more IP variants; each curve's legend names variant and DOF.
    dof_names : sequence of str
        Table DOFs to draw (``"x"``, ``"rz"``, ...), each ground DOF to the same table DOF.
    """
    fig, (ax_mag, ax_phase) = _subplots(
        2, 1, sharex=True, figsize=(8, 6.5), gridspec_kw={"height_ratios": [2, 1]}
    )
    styles = ["-", "--", ":", "-."]
    for v, (variant, result) in enumerate(results.items()):
        for d, dof in enumerate(dof_names):
            t = result.element(dof)
            label = f"ground {DOF_LABELS[dof]} \u2192 table {DOF_LABELS[dof]}"
            if len(results) > 1:
                label += f", {variant}"
            color = f"C{d}"
            ls = styles[v % len(styles)]
            ax_mag.semilogx(result.frequency_hz, _db(t), color=color, ls=ls, label=label)
            ax_phase.semilogx(result.frequency_hz, wrapped_phase_deg(t), color=color, ls=ls)
    ax_mag.set_ylabel(f"magnitude [dB re 1 {dofs.transmissibility_unit(dof_names[0])}]"
                      if len({dofs.transmissibility_unit(d) for d in dof_names}) == 1
                      else "magnitude [dB re 1 m/m, rad/rad]")
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_ylim(-185, 185)
    ax_phase.set_yticks([-180, -90, 0, 90, 180])
    ax_phase.set_xlabel("frequency [Hz]")
    ax_mag.grid(True, which="both", alpha=0.3)
    ax_phase.grid(True, which="both", alpha=0.3)
    ax_mag.legend(fontsize="small", loc="lower left")
    ax_mag.set_title(title or "ground-to-table transmissibility (m/m, rad/rad)")
    fig.tight_layout()
    return fig


def plot_noise(
    budgets: Mapping[str, DofBudget],
    dof: str,
    lever_arm_m: float,
    title: str = "",
) -> Figure:
    """ASD of one table DOF, the ground and the requirement (report Figs. 7-11 style).

    Parameters
    ----------
    budgets : mapping variant name -> DofBudget
        The same DOF's budget for each IP variant: one solid curve each, its cumulative
        RMS dashed in the same colour.
    dof : str
        The DOF (for the labels).
    lever_arm_m : float
        For angular DOFs, the lever arm the requirement was divided by (legend).
    """
    first = next(iter(budgets.values()))
    unit = first.unit
    fig, ax = _subplots(figsize=(8, 5.5))
    f_grid = first.frequency_hz
    ax.loglog(f_grid, first.ground_asd, color="tab:green", lw=1.5,
              label=f"ground {DOF_LABELS[dof]} (reference)")
    req_label = "requirement" if unit == "m" else \
        f"requirement / {lever_arm_m:g} m lever arm"
    ax.loglog(f_grid, first.requirement_asd, color="goldenrod", lw=2.5, label=req_label)
    for v, (variant, budget) in enumerate(budgets.items()):
        color = ["tab:red", "tab:blue", "tab:purple", "tab:brown"][v % 4]
        ax.loglog(f_grid, budget.filtered_asd, color=color, lw=1.5,
                  label=f"table {DOF_LABELS[dof]}, {variant}")
        # the RMS above the last grid point is exactly 0: not drawn on a log axis
        rms = np.where(budget.cumulative_rms > 0, budget.cumulative_rms, np.nan)
        ax.loglog(f_grid, rms, color=color, lw=1, ls="--",
                  label=f"cumulative RMS [{unit}], {variant}")
        for band in budget.bands:
            ax.axvspan(band.start_hz, band.stop_hz, color=color, alpha=0.08)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"ASD [{unit}/$\\sqrt{{\\mathrm{{Hz}}}}$], RMS [{unit}]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small", loc="lower left")
    ax.set_title(title or f"seismic noise, {DOF_LABELS[dof]}")
    fig.tight_layout()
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
    ax_mag.semilogx(f, _db(base.response), color="C0", label="baseline fit")
    ax_phase.semilogx(f, np.degrees(np.angle(result.data)), ".", ms=2.5, color="0.4")
    ax_phase.semilogx(f, np.degrees(np.angle(base.response)), color="C0")
    if final is not base:
        label = "final fit: + " + ", ".join(final.effects)
        ax_mag.semilogx(f, _db(final.response), color="C3", ls="--", label=label)
        ax_phase.semilogx(f, np.degrees(np.angle(final.response)), color="C3", ls="--")
    for ax, part, scale, unit in ((ax_rm, "real", DB_PER_NEPER, "dB"),
                                  (ax_rp, "imag", 180 / np.pi, "deg")):
        ax.fill_between(f, -scale * result.sigma, scale * result.sigma, color="0.85",
                        label="±1 σ (noise)")
        ax.semilogx(f, scale * getattr(base.log_ratio, part), color="C0", lw=0.8,
                    label=f"baseline ({base.error_db:.3g} dB, {base.phase_error_deg:.3g}°)")
        if final is not base:
            ax.semilogx(f, scale * getattr(final.log_ratio, part), color="C3", lw=0.8,
                        label=f"final ({final.error_db:.3g} dB, {final.phase_error_deg:.3g}°)")
        ax.set_ylabel(f"residual [{unit}]")
        lim = np.nanpercentile(np.abs(scale * getattr(base.log_ratio, part)), 99) * 1.2
        ax.set_ylim(-max(lim, 3 * scale * np.median(result.sigma)),
                    max(lim, 3 * scale * np.median(result.sigma)))
        ax.grid(True, which="both", alpha=0.3)
    ax_rm.legend(fontsize="x-small", loc="upper left")
    unit = dofs.transmissibility_unit(result.dof)
    ax_mag.set_ylabel(f"magnitude [dB re 1 {unit}]")
    ax_phase.set_ylabel("phase [deg]")
    ax_rp.set_xlabel("frequency [Hz]")
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)
    ax_mag.legend(fontsize="small", loc="lower left")
    ax_mag.set_title(title or f"fit of the measured {DOF_LABELS[result.dof]} transmissibility")
    fig.tight_layout()
    return fig


def plot_loop_gain(frequency_hz: np.ndarray, loop_gain: np.ndarray, title: str = "") -> Figure:
    """Bode plot of an open-loop gain ``L`` (magnitude as a ratio, phase in degrees)."""
    fig, (ax_mag, ax_phase) = _subplots(
        2, 1, sharex=True, figsize=(8, 6), gridspec_kw={"height_ratios": [2, 1]})
    ax_mag.loglog(frequency_hz, np.abs(loop_gain), color="C0", label="|L|")
    ax_mag.axhline(1.0, color="k", lw=0.8, ls=":")
    ax_phase.semilogx(frequency_hz, np.degrees(np.angle(loop_gain)), color="C0")
    ax_phase.axhline(-180, color="k", lw=0.8, ls=":")
    ax_phase.axhline(180, color="k", lw=0.8, ls=":")
    ax_mag.set_ylabel("|L| [1]")
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_xlabel("frequency [Hz]")
    for ax in (ax_mag, ax_phase):
        ax.grid(True, which="both", alpha=0.3)
    ax_mag.set_title(title or "open-loop gain")
    fig.tight_layout()
    return fig


def plot_sweep(values: np.ndarray, min_margin: np.ndarray, key: str, title: str = ""
               ) -> Figure:
    """Smallest requirement margin of each table DOF against one swept parameter."""
    fig, ax = _subplots(figsize=(8, 5))
    for i, dof in enumerate(("x", "y", "z", "rx", "ry", "rz")):
        ax.semilogy(values, min_margin[:, i], marker=".", label=DOF_LABELS[dof])
    ax.axhline(1.0, color="k", lw=1, ls="--", label="requirement")
    ax.set_xlabel(key)
    ax.set_ylabel("smallest margin: requirement / table ASD [1]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(title or f"requirement margin vs {key}")
    fig.tight_layout()
    return fig


def plot_montecarlo_bands(result, title: str = "") -> Figure:
    """5-95 % band and median of |T_ii| per table DOF over the Monte Carlo, with nominal."""
    fig, axes = _subplots(2, 3, figsize=(13, 7), sharex=True)
    f = result.frequency_hz
    low, mid, high = result.band_db
    for i, (dof, ax) in enumerate(zip(("x", "y", "z", "rx", "ry", "rz"), axes.flat,
                                      strict=True)):
        unit = dofs.transmissibility_unit(dof)
        ax.fill_between(f, low[:, i], high[:, i], color="C0", alpha=0.3,
                        label=f"{result.percentiles[0]:g}-{result.percentiles[2]:g} %")
        ax.semilogx(f, mid[:, i], color="C0", lw=1, label="median")
        ax.semilogx(f, result.nominal_db[:, i], color="k", lw=0.8, ls="--", label="nominal")
        ax.set_title(DOF_LABELS[dof])
        ax.set_ylabel(f"|T| [dB, {unit}]")
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("frequency [Hz]")
    axes[0, 0].legend(fontsize="small")
    fig.suptitle(title or f"ground-to-table |T_ii|, {result.n_variants} variants")
    fig.tight_layout()
    return fig


def _histogram(ax, values: np.ndarray, bins: int, **style) -> None:
    """``ax.hist`` that also takes (nearly) equal values: numpy cannot split a range of
    width ~0 into ``bins`` bins, so such data get a window of +-1e-3 (relative) around them."""
    lo, hi = float(values.min()), float(values.max())
    if hi - lo <= 1e-9 * max(1.0, abs(hi)):
        half = 1e-3 * max(1.0, abs(hi))
        lo, hi = lo - half, hi + half
    ax.hist(values, bins=bins, range=(lo, hi), **style)


def plot_cross_coupling_histogram(result, title: str = "") -> Figure:
    """Histogram of each variant's largest off-diagonal cross-coupling [dB]."""
    fig, ax = _subplots(figsize=(8, 5))
    worst = result.worst_cross_coupling_db
    worst = worst[np.isfinite(worst)]
    if worst.size:
        _histogram(ax, worst, 60, color="C0", alpha=0.8)
    ax.axvline(-40.0, color="k", ls="--", lw=1, label="the note's 1 % (-40 dB)")
    ax.set_xlabel("largest cross-coupling max_f |T_ij|/|T_jj| of a variant [dB]")
    ax.set_ylabel("variants")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(title or f"cross-coupling, {result.n_variants} variants")
    fig.tight_layout()
    return fig


def plot_montecarlo_margins(result, title: str = "") -> Figure:
    """Histograms of the requirement margin per DOF, over the grid and in the band."""
    fig, axes = _subplots(2, 3, figsize=(13, 7))
    lo, hi = result.band_hz
    for i, (dof, ax) in enumerate(zip(("x", "y", "z", "rx", "ry", "rz"), axes.flat,
                                      strict=True)):
        for margin, p, label, color in (
                (result.min_margin[:, i], result.probability_met[i], "whole grid", "C0"),
                (result.band_margin[:, i], result.probability_met_band[i],
                 f"{lo:g}-{hi:g} Hz", "C1")):
            good = margin[np.isfinite(margin) & (margin > 0)]
            if good.size:
                _histogram(ax, np.log10(good), 40, color=color, alpha=0.6,
                           label=f"{label}: P(met) = {p:.3g}")
        ax.axvline(0.0, color="k", ls="--", lw=1)
        ax.set_title(DOF_LABELS[dof])
        ax.set_xlabel("log10 smallest margin (requirement / table ASD) [1]")
        ax.set_ylabel("variants")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small")
    fig.suptitle(title or f"requirement margin, {result.n_variants} variants")
    fig.tight_layout()
    return fig
