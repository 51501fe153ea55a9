"""Figures of the studies: sweep margins and the Monte Carlo (bands, couplings, margins)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.plots.style import (
    BLUE,
    DOF_COLORS,
    DOF_LABELS,
    ORANGE,
    VERMILLION,
    _legend,
    _log_limits,
    _merge_equal,
    _positive,
    _subplots,
    _title,
    key_label,
)
from hamsas_cli.solve.features import NOTE_BAND_HZ

if TYPE_CHECKING:
    from matplotlib.figure import Figure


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
        # a marker of its own per DOF: two curves that meet stay told apart
        styles = [{"color": DOF_COLORS[d], "ls": "-", "marker": m, "ms": 4, "lw": 1.5}
                  for d, m in zip(dofs.TABLE_DOFS, "o^vDPX", strict=True)] + [
                  {"color": DOF_COLORS["x"], "ls": "--", "marker": "s", "ms": 6, "lw": 2.2}]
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
    fig.suptitle(_title(title or f"requirement margin vs {names}"))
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
    fig.suptitle(_title(title or f"ground-to-table |T_ii|, {result.n_variants} variants"))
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
    ax.set_title(_title(title or f"cross-coupling, {result.n_variants} variants"))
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
