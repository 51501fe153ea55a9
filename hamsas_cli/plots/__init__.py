"""Figures (the only room that imports matplotlib). Compute first, then plot.

Each ``plot_*`` function takes results computed elsewhere and returns a matplotlib
``Figure`` (written by :func:`hamsas_cli.io.figures.save_figure`): Bode plots in
:mod:`~hamsas_cli.plots.bode`, noise budgets in :mod:`~hamsas_cli.plots.noise`, sweeps and
the Monte Carlo in :mod:`~hamsas_cli.plots.studies`, the style they share (palette, titles,
legends outside the axes, phase windows) in :mod:`~hamsas_cli.plots.style`.
"""

from hamsas_cli.plots.bode import (
    plot_fit,
    plot_loop_gain,
    plot_set_fit,
    plot_transmissibility,
)
from hamsas_cli.plots.noise import plot_noise
from hamsas_cli.plots.studies import (
    plot_cross_coupling_histogram,
    plot_montecarlo_bands,
    plot_montecarlo_margins,
    plot_sweep,
)
from hamsas_cli.plots.style import (
    DOF_COLORS,
    DOF_LABELS,
    VARIANT_PALETTE,
    key_label,
    phase_in_window_deg,
    phase_window_center_deg,
    variant_color,
    wrapped_phase_deg,
)

__all__ = [
    "DOF_COLORS", "DOF_LABELS", "VARIANT_PALETTE", "key_label", "phase_in_window_deg",
    "phase_window_center_deg", "plot_cross_coupling_histogram", "plot_fit", "plot_loop_gain",
    "plot_montecarlo_bands", "plot_montecarlo_margins", "plot_noise", "plot_set_fit",
    "plot_sweep",
    "plot_transmissibility", "variant_color", "wrapped_phase_deg",
]
