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

:func:`tune_study` is ``hamsas tune``: per IP variant the tuned counterweight and the x
numbers before, after and mistuned by 1 % (:class:`TuneReport`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import HamsasError, ModelError
from hamsas_cli.model.assembly import Model, assemble
from hamsas_cli.model.elements import ip_design
from hamsas_cli.noise.budget import DofBudget, noise_budget
from hamsas_cli.solve.features import NOTE_BAND_HZ, band_mask
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import Transmissibility, transmissibility
from hamsas_cli.studies.inputs import config_noise_inputs
from hamsas_cli.units import amplitude_db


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
    from scipy.optimize import brentq  # loads late (start-up: benchmarks/bench_startup.py)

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
    from scipy.optimize import minimize_scalar  # loads late (start-up: benchmarks/bench_startup.py)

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


# --------------------------------------------------------------------------- the study
MISTUNING_PCT = (-1, 1)
"""The counterweight mistunings of the sensitivity cases [% of the tuned value]."""


@dataclass(frozen=True)
class TuneCase:
    """One counterweight setting of an IP variant and its x numbers.

    Attributes
    ----------
    params : Parameters
        The configuration of this case.
    counterweight_value : float
        The counterweight's free parameter [kg or m, as ``ip.counterweight.free``].
    transmissibility : Transmissibility
        Ground-to-table transmissibility on the noise grid.
    budget_x : DofBudget
        The x noise budget of that transmissibility.
    t_x_at_mode_db : float
        ``20 log10 |T_xx|`` at the *untuned* coupled horizontal mode [dB].
    peak_t_x_db_note_band : float
        Largest ``20 log10 |T_xx|`` in the note's 0.8-1.5 Hz band [dB].
    min_margin_x_note_band : float
        Smallest x requirement margin (requirement / table ASD) in that band [1].
    min_margin_x : float
        Smallest x margin over the whole grid [1].
    rms_x_m : float
        RMS table x motion over the grid [m].
    """

    params: Parameters
    counterweight_value: float
    transmissibility: Transmissibility
    budget_x: DofBudget
    t_x_at_mode_db: float
    peak_t_x_db_note_band: float
    min_margin_x_note_band: float
    min_margin_x: float
    rms_x_m: float


@dataclass(frozen=True)
class TuneVariant:
    """The tuning of one IP variant: before, after, and the mistuned cases.

    Attributes
    ----------
    variant : str
        The IP variant's name.
    ip_frequency_hz : float
        Its IP tuning [Hz].
    method : str
        ``"gas-horizontal"`` (notch on the coupled mode, :func:`tune_to_mode`),
        ``"notch"`` (at a given frequency) or ``"optimise"``.
    iterations : int or None
        Fixed-point iterations of ``"gas-horizontal"`` (None for the other methods).
    how : str
        One line saying how the counterweight was found (written with the results).
    free : str
        The counterweight's free parameter, ``"mass"`` or ``"position"``.
    unit : str
        Its unit, ``"kg"`` or ``"m"``.
    value : float
        Its tuned value [``unit``] (per leg).
    notch_hz : float or None
        The tuned IP's transmissibility zero [Hz] (None: no notch, B >= 0).
    coupled_mode_hz_before, coupled_mode_hz_after : float
        The coupled GAS horizontal mode of the untuned and tuned configurations [Hz].
    before, after : TuneCase
        The untuned and the tuned configuration.
    mistuned : tuple of TuneCase
        The tuned value changed by each of ``mistuning_pct``.
    mistuning_pct : tuple of int
        Those changes [%].
    """

    variant: str
    ip_frequency_hz: float
    method: str
    iterations: int | None
    how: str
    free: str
    unit: str
    value: float
    notch_hz: float | None
    coupled_mode_hz_before: float
    coupled_mode_hz_after: float
    before: TuneCase
    after: TuneCase
    mistuned: tuple[TuneCase, ...]
    mistuning_pct: tuple[int, ...] = MISTUNING_PCT


@dataclass(frozen=True)
class TuneReport:
    """``hamsas tune``: the counterweight tuning of every IP variant.

    Attributes
    ----------
    frequency_hz : (nfreq,) float ndarray
        The noise grid of the cases [Hz].
    lever_arm_m : float
        The requirement's lever arm for the angular DOFs [m].
    note_band_hz : (float, float)
        The band of the ``*_note_band`` numbers [Hz] (the note's 0.8-1.5 Hz).
    variants : tuple of TuneVariant
        One per IP variant of the config, in its order.
    """

    frequency_hz: np.ndarray
    lever_arm_m: float
    note_band_hz: tuple[float, float]
    variants: tuple[TuneVariant, ...]


def tune_study(params: Parameters, source: str | Path, *, notch_hz: float | None = None,
               optimise: str | None = None, band_hz: tuple[float, float] = (0.5, 40.0)
               ) -> TuneReport:
    """Tune the IP counterweight of every IP variant and compare before and after.

    Parameters
    ----------
    params : Parameters
        The untuned configuration.
    source : str or Path
        Its config file (the noise inputs' data files resolve against it).
    notch_hz : float or None
        Put the notch at this frequency [Hz]; None (and no ``optimise``): on the coupled
        GAS horizontal mode of the tuned system.
    optimise : str or None
        Instead of a notch: minimise the worst requirement violation (max of
        filtered / requirement in ``band_hz``) of this table DOF within the bounds.
    band_hz : (float, float)
        The band of ``optimise`` [Hz].

    Raises
    ------
    HamsasError
        If ``band_hz`` holds no grid frequency (with ``optimise``), or the tuning fails
        (:class:`ModelError`).
    """
    if optimise is not None and optimise not in dofs.TABLE_DOFS:
        raise ModelError(f"optimise = {optimise!r}: expected one of "
                         f"{', '.join(dofs.TABLE_DOFS)}")
    inputs = config_noise_inputs(params, source)
    f = inputs.frequency_hz
    lever = params.noise.requirement.lever_arm_m
    cw = params.ip.counterweight
    unit = "kg" if cw.free == "mass" else "m"
    note_band = band_mask(f)  # the note's violated band
    in_band = (f >= band_hz[0]) & (f <= band_hz[1])  # the optimiser's
    if optimise is not None and not in_band.any():
        raise HamsasError(f"--band {band_hz[0]:g} {band_hz[1]:g}: no grid frequency in it")

    def budget(t: Transmissibility, dof: str = "x") -> DofBudget:
        return noise_budget(f, t.values, inputs.ground_asd, inputs.requirement_asd,
                            lever)[dof]

    def case(p: Parameters, t: Transmissibility, t_mode: complex) -> TuneCase:
        b = budget(t)
        return TuneCase(
            params=p, counterweight_value=free_value(p), transmissibility=t, budget_x=b,
            t_x_at_mode_db=float(amplitude_db(t_mode)),
            peak_t_x_db_note_band=float(amplitude_db(np.abs(t.values[note_band, 0, 0]).max())),
            min_margin_x_note_band=float(b.margin[note_band].min()),
            min_margin_x=float(b.margin.min()), rms_x_m=float(b.cumulative_rms[0]))

    variants = []
    for variant in params.ip_variants:
        f_ip = variant.frequency_hz
        iterations = None
        if optimise is not None:
            def worst(p: Parameters, f_ip: float = f_ip, dof: str = optimise) -> float:
                t = transmissibility(assemble(p, f_ip), f)
                return float((1 / budget(t, dof).margin[in_band]).max())

            tuned, _ = optimise_counterweight(params, worst)
            method = "optimise"
            how = (f"optimised: min over {cw.free} of the worst {optimise} violation in "
                   f"{band_hz[0]:g}-{band_hz[1]:g} Hz")
        elif notch_hz is None:
            tuning = tune_to_mode(params, f_ip)
            tuned, iterations = tuning.params, tuning.iterations
            method = "gas-horizontal"
            how = f"notch on the coupled GAS horizontal mode ({tuning.iterations} iterations)"
        else:
            tuned = counterweight_for_notch(params, f_ip, notch_hz)
            method = "notch"
            how = f"notch at {notch_hz:g} Hz"
        value = free_value(tuned)
        mode_before = coupled_horizontal_mode_hz(params, f_ip)
        mode_after = coupled_horizontal_mode_hz(tuned, f_ip)
        grid_and_mode = np.append(f, mode_before)  # |T| at the untuned mode, same solve
        configurations = [params, tuned] + [
            with_counterweight(tuned, value * (1 + s / 100)) for s in MISTUNING_PCT]
        cases = []
        for p in configurations:  # four models, each one batched solve
            t = transmissibility(assemble(p, f_ip), grid_and_mode)
            grid = Transmissibility(f, t.values[:-1], solver=t.solver)
            cases.append(case(p, grid, t.values[-1, 0, 0]))
        variants.append(TuneVariant(
            variant=variant.name, ip_frequency_hz=f_ip, method=method,
            iterations=iterations, how=how,
            free=cw.free, unit=unit, value=value, notch_hz=ip_notch_hz(tuned, f_ip),
            coupled_mode_hz_before=mode_before, coupled_mode_hz_after=mode_after,
            before=cases[0], after=cases[1], mistuned=tuple(cases[2:])))
    return TuneReport(frequency_hz=f, lever_arm_m=lever, note_band_hz=NOTE_BAND_HZ,
                      variants=tuple(variants))
