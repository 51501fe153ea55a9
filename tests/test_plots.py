"""Figures carry what a slide needs: labelled axes with units, legends, peaks at height."""

from __future__ import annotations

import numpy as np

from hamsas_cli import plots
from hamsas_cli.config import load_config
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import log_grid, plotting_grid, transmissibility


def test_a_high_q_peak_is_drawn_at_its_height_on_any_grid():
    """Issue 11: the 94.6 Hz little-pendulum line (Q ~ 2e4) was drawn at -48 dB on 3000
    points and -56 dB on 4000; its height is |T_xx| at the mode, -18.8 dB. With the
    resonances in the plotting grid the drawn peak is within 1 dB of it on both."""
    model = assemble(load_config(), 0.03)
    line = next(m for m in modes(model)
                if 90 < m.frequency_hz < 100 and m.dominant_dof.endswith(".x"))
    # The true height: |T_xx| on a dense grid of +-5 half-widths around the mode (20001
    # points, a step of 1/2000 of a half-width), independent of the plotting grid.
    half = line.frequency_hz / (2 * line.quality_factor)
    dense = line.frequency_hz + np.linspace(-5, 5, 20001) * half
    height = 20 * np.log10(np.abs(transmissibility(model, dense).element("x")).max())
    for points in (3000, 4000):
        f = log_grid(1e-3, 1e3, points)
        fig = plots.plot_transmissibility({"v": transmissibility(model, plotting_grid(model, f))},
                                          ["x"])
        mag = fig.axes[0].lines[0]
        x, y = mag.get_xdata(), mag.get_ydata()
        near = (x > 90) & (x < 100)
        assert abs(y[near].max() - height) < 1.0, (points, y[near].max(), height)


def test_transmissibility_figure_has_units_a_legend_and_a_bounded_phase():
    model = assemble(load_config(), 0.03)
    f = log_grid(1e-2, 1e2, 300)
    fig = plots.plot_transmissibility({"ip30mhz": transmissibility(model, f)}, ["x", "rz"],
                                      "x and yaw: baseline")
    mag, phase = fig.axes[:2]
    assert "[dB" in mag.get_ylabel() and "[deg]" in phase.get_ylabel()
    assert "[Hz]" in phase.get_xlabel()
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert labels == ["ground x \u2192 table x", "ground yaw $\\theta_z$ \u2192 table yaw $\\theta_z$"]
    lo, hi = phase.get_ylim()
    assert hi - lo <= 370  # one 360 deg window (+-5 deg of room)
    for line in phase.lines:
        y = line.get_ydata()
        assert lo <= np.nanmin(y) and np.nanmax(y) <= hi  # wrapped, never drifting


def test_the_cumulative_rms_never_drops_to_zero_on_the_log_axis():
    """Issue 11: the RMS above the last point is 0 and was drawn as a cliff to the axis."""
    from hamsas_cli.noise.budget import noise_budget

    model = assemble(load_config(), 0.03)
    f = log_grid(1e-2, 40, 200)
    t = transmissibility(model, f).values
    ground = np.full((len(f), 6), 1e-8)
    budgets = noise_budget(f, t, ground, np.full(len(f), 1e-9), 1.0)
    fig = plots.plot_noise({"ip30mhz": budgets["x"]}, "x", 1.0)
    rms = [line for line in fig.axes[0].lines if "cumulative" in line.get_label()][0]
    y = np.asarray(rms.get_ydata(), float)
    assert np.all(np.isnan(y) | (y > 0)) and np.isnan(y[-1])


def test_a_phase_lingering_at_180_deg_is_drawn_in_a_window_where_it_does_not_wrap():
    """A response whose phase wobbles around 180 deg (+-2 deg, 6.4 periods over 200
    samples) wraps twice a period in (-180, 180]; the fit figure's window is centred
    where it wraps least (any of -90, -180, 90 deg puts 180 inside), with no break."""
    wobble = np.radians(180 + 2 * np.sin(np.linspace(0, 40, 200)))
    values = np.exp(1j * wobble)
    assert np.isnan(plots.wrapped_phase_deg(values)).sum() >= 12
    center = plots.phase_window_center_deg(values)
    assert center in (-90.0, -180.0, 90.0)
    drawn = plots.wrapped_phase_deg(values, center)
    assert not np.isnan(drawn).any()
    np.testing.assert_allclose(np.cos(np.radians(drawn)), np.cos(wobble), atol=1e-12)
