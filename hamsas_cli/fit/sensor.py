"""The table sensor of a measurement: what it reads per unit ground motion.

A horizontal inertial sensor reads translation plus ``g/omega^2`` times tilt; a
``sensor_calibration`` effect multiplies by the true/nominal response ratio, the readout
chain (delays, low-passes, sensor high-passes, calibration shelves) by its own factors.
"""

from __future__ import annotations

import math

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.edits import (
    CROSS_COUPLINGS,
    MASS_COUPLINGS,
    cross_coupled,
    mass_offset,
    with_effects,
)
from hamsas_cli.config.effects import SensorCalibration, TiltCoupling, reads
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.kernel import angular_frequency
from hamsas_cli.solve.transmissibility import ground_response


def sensor_ratio(frequency_hz: np.ndarray, cal: SensorCalibration) -> np.ndarray:
    """``H_true / H_nominal`` of an inertial sensor, ``H = w^2 / (w_s^2 - w^2 + i w w_s / Q)``
    (relative motion of the proof mass per displacement, e^{+i omega t})."""
    w = angular_frequency(frequency_hz)
    wt, wn = 2 * math.pi * cal.frequency_hz, 2 * math.pi * cal.nominal_frequency_hz
    nominal = wn**2 - w**2 + 1j * w * wn / cal.nominal_quality_factor
    true = wt**2 - w**2 + 1j * w * wt / cal.quality_factor
    return nominal / true


def butterworth(frequency_hz: np.ndarray, order: int, corner_hz: float,
                kind: str = "low") -> np.ndarray:
    """Analog Butterworth response of ``order`` poles at ``corner_hz`` (e^{+i omega t}).

    ``H(s) = prod_k p_k / (s - p_k)`` (low-pass, unit gain at DC) or
    ``prod_k s / (s - p_k)`` (high-pass), poles ``p_k = w_c exp(i pi (2k + n - 1) / 2n)``,
    ``k = 1..n`` (the left half-plane): ``|H|^2 = 1 / (1 + (w/w_c)^(+-2n))``.
    """
    s = 1j * angular_frequency(frequency_hz)[:, None]
    k = np.arange(1, order + 1)
    poles = 2 * math.pi * corner_hz * np.exp(1j * math.pi * (2 * k + order - 1) / (2 * order))
    numerator = -poles if kind == "low" else s
    return np.prod(numerator / (s - poles), axis=1)


def shelf(frequency_hz: np.ndarray, order: int, low_gain: float, corner_hz: float
          ) -> np.ndarray:
    """A calibration shelf of ``order`` identical first-order stages (e^{+i omega t}).

    ``H = ((g^(1/n) + i f/f_c) / (1 + i f/f_c))^n`` with ``g = low_gain`` (measured/true
    as f -> 0) and ``f_c = corner_hz`` [Hz]: ``H -> g`` as f -> 0 and -> 1 for
    ``f >> f_c``; each stage has its zero at ``f_c g^(1/n)`` and its pole at ``f_c``, so a
    deficit (g < 1) is a phase lead, an excess a lag (docs/fitting.md, "Shelf").
    """
    x = 1j * np.asarray(frequency_hz, dtype=float) / corner_hz
    return ((low_gain ** (1 / order) + x) / (1 + x)) ** order


def readout_chain(params: Parameters, frequency_hz: np.ndarray, dof: str,
                  sensor: str | None = None) -> np.ndarray:
    """The readout chain of a measurement of ``dof`` read by ``sensor`` (None: the DOF's
    default sensor), ``(nfreq,)`` complex: the product of the time delays, anti-alias
    low-passes, uncompensated parts of sensor high-passes and calibration shelves
    (:func:`shelf`) that act on it (:func:`~hamsas_cli.config.effects.reads`; 1 with
    none)."""
    out = np.ones(len(frequency_hz), dtype=complex)
    effects = params.effects
    if effects is None:
        return out
    w = angular_frequency(frequency_hz)
    for d in effects.time_delay:
        if reads(d, dof, sensor):
            out = out * np.exp(-1j * w * d.delay_s)
    for a in effects.anti_alias:
        if reads(a, dof, sensor):
            out = out * butterworth(frequency_hz, a.order, a.corner_hz, "low")
    for r in effects.sensor_response:
        if reads(r, dof, sensor):
            out = out * butterworth(frequency_hz, r.order, r.corner_hz, "high")
            if r.compensated_order:
                out = out / butterworth(frequency_hz, r.compensated_order,
                                        r.compensated_corner_hz or r.corner_hz, "high")
    for sh in effects.sensor_shelf:
        if reads(sh, dof, sensor):
            out = out * shelf(frequency_hz, sh.order, sh.low_gain, sh.corner_hz)
    return out


def sensor_signal(params: Parameters, frequency_hz: np.ndarray, column: np.ndarray,
                  dof: str, sensor: str | None = None) -> np.ndarray:
    """What ``sensor``, a table sensor of ``dof`` (None: the DOF's default one), reads per
    unit ground motion.

    A horizontal inertial sensor reads its translation plus ``g / omega^2`` times the
    table tilt about the perpendicular axis (x: ``+ g ry / w^2``, y: ``- g rx / w^2``);
    zero tilt in the decoupled model. A ``sensor_coupling`` of that DOF adds its
    coefficient times the table's motion in its ``from_dof`` (``column[d] + c column[q]``,
    docs/fitting.md, "Sensor coupling"). Then any ``sensor_calibration`` of that DOF and
    its readout chain (:func:`readout_chain`), which act on the whole reading. A readout
    element acts when it names no sensor or this one
    (:func:`~hamsas_cli.config.effects.reads`).

    ``column``: the table's motion ``(nfreq, 6)`` (x, y, z, rx, ry, rz), or several of
    them ``(nfreq, ..., 6)`` (the fitter's Jacobian reads one per parameter in one call);
    the reading is ``column``'s shape without its last axis.
    """
    i = dofs.TABLE_DOFS.index
    per_f = (slice(None),) + (None,) * (column.ndim - 2)  # a (nfreq,) factor, broadcast
    reading = column[..., i(dof)]
    if dof in ("x", "y"):
        g_w2 = (params.gravity_m_s2 / angular_frequency(frequency_hz) ** 2)[per_f]
        reading = reading + (g_w2 * column[..., i("ry")] if dof == "x"
                             else -g_w2 * column[..., i("rx")])
    if params.effects is not None:
        for c in params.effects.sensor_coupling:
            if reads(c, dof, sensor):
                reading = reading + c.coefficient * column[..., i(c.from_dof)]
        for cal in params.effects.sensor_calibration:
            if reads(cal, dof, sensor):
                reading = reading * sensor_ratio(frequency_hz, cal)[per_f]
        reading = reading * readout_chain(params, frequency_hz, dof, sensor)[per_f]
    return reading


def reads_alike(a: Parameters, b: Parameters) -> bool:
    """Whether :func:`sensor_signal` (and the support frame's factor) of ``a`` and ``b``
    are the same function of the table's motion: they read the parameters only through
    ``gravity_m_s2`` and the ``effects`` section, so equal ones make equal readings (the
    fitter's Jacobian skips the sensor's difference of a knob that moves neither)."""
    return a.gravity_m_s2 == b.gravity_m_s2 and (a.effects is b.effects
                                                 or a.effects == b.effects)


def measured_response(params: Parameters, ip_frequency_hz: float, frequency_hz: np.ndarray,
                      dof: str, input: str | None = None, sensor: str | None = None
                      ) -> np.ndarray:
    """The transmissibility a measurement of ``dof`` sees: model plus sensor, ``(nfreq,)``.

    Ground moves in ``input`` only (default: ``dof``); ``sensor``, a table sensor of
    ``dof`` (default: the DOF's own), reads the table (:func:`sensor_signal`).
    """
    model = assemble(params, ip_frequency_hz)
    column = ground_response(model, frequency_hz, input or dof)
    return sensor_signal(params, frequency_hz, column, dof, sensor)


PAIR_GRID_HZ = np.geomspace(0.01, 100.0, 9)
"""Frequencies [Hz] at which :func:`producible_pairs` asks the model for a response."""

COUPLING_FLOOR = 1e-12
"""A pair's response below this [SI: m/m, rad/m, m/rad, rad/rad] is assembly rounding (a
symmetric model's yaw reading of ground x is ~1e-19 rad/m; the smallest coupling the
variants of :func:`producible_pairs` make is many orders above), not a coupling."""


def produced_inputs(params: Parameters, ip_frequency_hz: float, dof: str) -> tuple[str, ...]:
    """The ground DOFs whose drive the model ``params`` itself shows in a reading of
    ``dof`` (its response above :data:`COUPLING_FLOOR` somewhere on
    :data:`PAIR_GRID_HZ`), in :data:`~hamsas_cli.dofs.TABLE_DOFS` order: what ``hamsas
    synth --input`` can write (no coupling added, unlike :func:`producible_pairs`)."""
    return tuple(j for j in dofs.TABLE_DOFS
                 if np.max(np.abs(measured_response(params, ip_frequency_hz, PAIR_GRID_HZ,
                                                    dof, j))) > COUPLING_FLOOR)


def can_read(dof: str, from_dof: str) -> bool:
    """Whether the sensor of ``dof`` can read the table's motion in ``from_dof`` by a
    coupling (docs/fitting.md, "Sensor coupling"): any other DOF of its kind (an axis
    turned towards it), a rotation about another axis than its own if a translation (a
    lever arm: a point's motion is ``u + theta x r``, which has no component along the
    axis ``theta`` turns about), a translation across its axis if a rotation (a
    differential pair of sensors across it, their gains mismatched). Never its own DOF."""
    if from_dof == dof:
        return False
    rotation, from_rotation = dof in dofs.ANGULAR_DOFS, from_dof in dofs.ANGULAR_DOFS
    return rotation == from_rotation or dof[-1] != from_dof[-1]


def moved_dofs(params: Parameters, ip_frequency_hz: float, input: str) -> tuple[str, ...]:
    """The table DOFs that ground motion in ``input`` moves in this model (its response
    above :data:`COUPLING_FLOOR` somewhere on :data:`PAIR_GRID_HZ`): what a sensor
    coupling into a measurement driven there can read."""
    column = ground_response(assemble(params, ip_frequency_hz), PAIR_GRID_HZ, input)
    return tuple(d for k, d in enumerate(dofs.TABLE_DOFS)
                 if np.max(np.abs(column[:, k])) > COUPLING_FLOOR)


def producible_pairs(params: Parameters, ip_frequency_hz: float) -> frozenset[tuple[str, str]]:
    """The (DOF read, ground DOF driven) pairs a measurement can show: the declared model's
    response, or the one a coupling the fit can add makes (a filter-stiffness asymmetry,
    :data:`~hamsas_cli.config.edits.CROSS_COUPLINGS`; the table's centre of mass off the
    yaw axis, :data:`~hamsas_cli.config.edits.MASS_COUPLINGS`; GAS springs off the table's
    centre of mass, ``tilt_coupling``), or the declared model's motion in another DOF that
    the sensor reads by a ``sensor_coupling`` (:func:`can_read`: a z sensor reading x, not
    a yaw one reading z). Every diagonal pair is among them."""
    variants = [params, with_effects(params, tilt_coupling=TiltCoupling(height_m=0.01))]
    variants += [cross_coupled(params, d, q, 0.1)
                 for d, couplings in CROSS_COUPLINGS.items() for q, _, _ in couplings]
    variants += [mass_offset(params, axis, 0.01) for axis in MASS_COUPLINGS]
    out = {(d, d) for d in dofs.TABLE_DOFS}
    for p in variants:
        model = assemble(p, ip_frequency_hz)
        for j in dofs.TABLE_DOFS:
            column = ground_response(model, PAIR_GRID_HZ, j)
            reading = np.stack([sensor_signal(p, PAIR_GRID_HZ, column, d)
                                for d in dofs.TABLE_DOFS], axis=1)
            out |= {(d, j) for k, d in enumerate(dofs.TABLE_DOFS)
                    if np.max(np.abs(reading[:, k])) > COUPLING_FLOOR}
    for j in dofs.TABLE_DOFS:
        moved = moved_dofs(params, ip_frequency_hz, j)
        out |= {(d, j) for d in dofs.TABLE_DOFS if any(can_read(d, q) for q in moved)}
    return frozenset(out)
