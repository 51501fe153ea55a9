"""The note's "most elegant" remedy: put the IP counterweight notch on the 1.2 Hz mode.

The IP leg with a counterweight below its pivot has a negative percussion mass ``B``
(docs/model.md, "Compound pendulum"). With the IP tuned to ``f_ip`` (net stiffness
``k = omega_ip^2 A``) the ground force on the leg tops vanishes at

    omega_n^2 = k / |B| = omega_ip^2 A / |B|,

whatever the legs carry, so the whole ground-to-table horizontal transmissibility has a
zero there (limited by the IP's loss). Both ``A`` and ``B`` depend on the counterweight
(``m delta^2`` and ``m delta (1 - delta)``, ``delta = d / L``), so the counterweight that
places the notch at ``f_n`` solves ``omega_ip^2 A(m, d) + omega_n^2 B(m, d) = 0``, for the
mass or the position — whichever the config marks free (``ip.counterweight.free``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import Model, assemble
from hamsas_cli.model.elements import ip_design
from hamsas_cli.solve.modes import modes


def with_counterweight(params: Parameters, value: float) -> Parameters:
    """The parameters with the counterweight's free parameter (mass or position) set."""
    key = "mass_kg" if params.ip.counterweight.free == "mass" else "position_m"
    return with_values(params, {f"ip.counterweight.{key}": float(value)}, "hamsas tune")


def free_value(params: Parameters) -> float:
    """Current value of the counterweight's free parameter [kg or m]."""
    cw = params.ip.counterweight
    return cw.mass_kg if cw.free == "mass" else cw.position_m


def free_bounds(params: Parameters) -> tuple[float, float]:
    """Physical range of the free parameter: ``[0, max_mass_kg]`` or ``[min_position_m, 0)``."""
    cw = params.ip.counterweight
    return (0.0, cw.max_mass_kg) if cw.free == "mass" else (cw.min_position_m, -1e-6)


def ip_notch_hz(params: Parameters, ip_frequency_hz: float) -> float | None:
    """The IP's transmissibility zero ``sqrt(omega_ip^2 A / |B|) / 2 pi`` [Hz]; None if B >= 0."""
    design = ip_design(params, ip_frequency_hz)
    b = design.percussion_mass_kg
    if b >= 0:
        return None
    return ip_frequency_hz * math.sqrt(design.rigid_payload_mass_kg / -b)


def _notch_condition(params: Parameters, ip_frequency_hz: float, notch_hz: float
                     ) -> Callable[[float], float]:
    def g(value: float) -> float:  # omega_ip^2 A + omega_n^2 B, divided by omega_n^2 [kg]
        design = ip_design(with_counterweight(params, value), ip_frequency_hz)
        return ((ip_frequency_hz / notch_hz) ** 2 * design.rigid_payload_mass_kg
                + design.percussion_mass_kg)

    return g


def counterweight_for_notch(params: Parameters, ip_frequency_hz: float, notch_hz: float
                            ) -> Parameters:
    """The parameters with the counterweight that puts the IP notch at ``notch_hz``.

    Raises
    ------
    ModelError
        If no value of the free parameter inside its bounds does it.
    """
    g = _notch_condition(params, ip_frequency_hz, notch_hz)
    lo, hi = free_bounds(params)
    cw = params.ip.counterweight
    if cw.free == "position" and cw.mass_kg <= 0:
        raise ModelError("ip.counterweight.mass_kg = 0: a position cannot tune a massless "
                         "counterweight; give it a mass or set ip.counterweight.free: mass")
    if cw.free == "mass" and cw.position_m >= 0:
        raise ModelError(f"ip.counterweight.position_m = {cw.position_m:g}: a notch needs the "
                         "counterweight below the pivot (negative position)")
    g_lo, g_hi = g(lo), g(hi)
    if g_lo * g_hi > 0:
        what = "max_mass_kg" if cw.free == "mass" else "min_position_m"
        raise ModelError(
            f"no counterweight {cw.free} in [{lo:g}, {hi:g}] puts the IP notch at "
            f"{notch_hz:g} Hz (ip.counterweight.{what} limits it): the notch frequency at the "
            f"bound is {_notch_at(params, ip_frequency_hz, lo if cw.free == 'position' else hi)}")
    value = brentq(g, lo, hi, xtol=1e-14, rtol=1e-13)
    return with_counterweight(params, value)


def _notch_at(params: Parameters, ip_frequency_hz: float, value: float) -> str:
    f = ip_notch_hz(with_counterweight(params, value), ip_frequency_hz)
    return "none (B >= 0)" if f is None else f"{f:.4g} Hz"


def coupled_mode_of(model: Model) -> float | None:
    """Undamped frequency [Hz] of the lowest mode dominated by ``spring_box.x`` (the note's
    ~1.2 Hz GAS horizontal mode with the spring box), or None if no mode is."""
    candidates = [m.frequency_hz for m in modes(model) if m.dominant_dof == "spring_box.x"]
    return min(candidates) if candidates else None


def coupled_horizontal_mode_hz(params: Parameters, ip_frequency_hz: float) -> float:
    """The ~1.2 Hz mode of a configuration [Hz] (:func:`coupled_mode_of`); ModelError if none."""
    mode = coupled_mode_of(assemble(params, ip_frequency_hz))
    if mode is None:
        raise ModelError("no mode is dominated by spring_box.x: cannot find the GAS "
                         "horizontal (coupled 1.2 Hz) mode")
    return mode


@dataclass(frozen=True)
class Tuning:
    """A counterweight tuning and how it was found."""

    params: Parameters
    notch_hz: float
    target: str
    iterations: int


def tune_to_mode(params: Parameters, ip_frequency_hz: float, rtol: float = 1e-10
                 ) -> Tuning:
    """Notch on the coupled horizontal mode of the *tuned* system (fixed-point iteration).

    The counterweight itself moves the mode slightly (it adds to the leg's mass), so the
    target is re-read from the tuned model until it no longer moves.
    """
    target = coupled_horizontal_mode_hz(params, ip_frequency_hz)
    for i in range(1, 21):
        tuned = counterweight_for_notch(params, ip_frequency_hz, target)
        new_target = coupled_horizontal_mode_hz(tuned, ip_frequency_hz)
        if abs(new_target - target) <= rtol * target:
            return Tuning(tuned, new_target, "gas-horizontal", i)
        target = new_target
    raise ModelError("the notch and the coupled mode did not converge in 20 iterations")


def optimise_counterweight(params: Parameters, objective: Callable[[Parameters], float],
                           scan: int = 21) -> tuple[Parameters, float]:
    """Minimise ``objective(params)`` over the free parameter within its bounds.

    A scan of ``scan`` points over the bounds finds the best region (the objective can
    have several minima: a notch either side of a peak), then bounded Brent refines it
    between the scan's neighbours. Returns the optimal parameters and the objective there.
    """
    lo, hi = free_bounds(params)
    values = np.linspace(lo, hi, scan)
    scores = [objective(with_counterweight(params, v)) for v in values]  # a few dozen models
    k = int(np.argmin(scores))
    bracket = (values[max(k - 1, 0)], values[min(k + 1, scan - 1)])
    result = minimize_scalar(lambda v: objective(with_counterweight(params, v)),
                             bounds=bracket, method="bounded",
                             options={"xatol": 1e-6 * max(abs(lo), abs(hi))})
    best = with_counterweight(params, float(result.x))
    return best, float(result.fun)
