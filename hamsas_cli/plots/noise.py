"""Noise budget figures: ASD of a table DOF, the ground, the requirement, violations."""

from __future__ import annotations

import textwrap
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.noise.budget import DofBudget
from hamsas_cli.plots.style import (
    DOF_LABELS,
    GROUND_COLOR,
    REQUIREMENT_COLOR,
    TITLE_WIDTH,
    _colors,
    _legend,
    _log_limits,
    _mark_band,
    _merge_equal,
    _positive,
    _subplots,
    _title,
    _variant_style,
)

if TYPE_CHECKING:
    from matplotlib.figure import Figure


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
