"""The fitting problem: measurements, their standard errors, the knobs, the log residual.

A :class:`Problem` holds one or more measurements of one isolator, stacked: their
frequencies, the logarithms of their data and the standard errors of those, one after the
other; each :class:`Part` says where one measurement sits in the stack, the table DOF it
measured, the ground DOF that drove it and the sensor channel that read it. The residual
of a model is the complex log ratio ``r = ln(H_measured / H_model)``: real part = the
log-magnitude error [neper], imaginary part = the phase error [rad], wrapped (no unwrapping
needed). Weighted by ``1 / sigma`` it is what the least squares minimise. The knobs of a
problem are the union of its measurements' (shared where the physics is the same).

Pure: arrays and parameters in, arrays out.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.fit.knobs import LEG_TRANSVERSE_INERTIA, Knob, Model, active_knobs
from hamsas_cli.fit.sensor import measured_response

COARSE_POINTS = 100
"""About this many points of each measured grid (every k-th, and the last) make the coarse
grid of a quick fit: ~25 per decade over 0.01-100 Hz."""


@dataclass(frozen=True)
class Part:
    """One measurement of a problem: what it measured and where it sits in the stack.

    Attributes
    ----------
    dof : str
        The table DOF measured (its sensor read).
    input : str
        The ground DOF driven (``dof`` for a diagonal transmissibility).
    sensor : str
        The name of the table sensor of ``dof`` that read it (a set entry's ``sensor:``,
        its DTT output channel, else ``table.<dof>``): the readout effects of ``dof`` that
        name no sensor or this one act on it (:func:`~hamsas_cli.config.effects.reads`).
    source : str
        Where the measurement was read from, for messages.
    start, stop : int
        Its points in the problem's stacked arrays, ``[start, stop)``.
    coherent : bool
        Whether its standard errors come from a coherence (else from its scatter).
    """

    dof: str
    input: str
    sensor: str
    source: str
    start: int
    stop: int
    coherent: bool

    @property
    def points(self) -> slice:
        return slice(self.start, self.stop)


@dataclass(frozen=True)
class Problem:
    """Measurements stacked, with the standard errors of their logarithms.

    Attributes
    ----------
    parts : tuple of Part
        The measurements, in stack order.
    frequency_hz : (N,) float ndarray
        Every measurement's frequencies [Hz], one after the other.
    data_log : (N,) complex ndarray
        ``ln H_measured``.
    sigma : (N,) float ndarray
        Standard error of ``ln|H|`` [neper].
    sigma_phase : (N,) float ndarray or None
        Standard error of the phase [rad], when it differs from ``sigma`` (no coherence).
    """

    parts: tuple[Part, ...]
    frequency_hz: np.ndarray
    data_log: np.ndarray
    sigma: np.ndarray
    sigma_phase: np.ndarray | None = None

    @property
    def phase_sigma(self) -> np.ndarray:
        return self.sigma if self.sigma_phase is None else self.sigma_phase

    @property
    def grid_hz(self) -> np.ndarray:
        """Every measured frequency once, increasing [Hz]: the band the data cover."""
        if len(self.parts) == 1:
            return self.frequency_hz
        return np.unique(self.frequency_hz)

    def sensors(self, dof: str) -> tuple[str, ...]:
        """The distinct sensors that read ``dof`` in this problem, in stack order."""
        return tuple(dict.fromkeys(p.sensor for p in self.parts if p.dof == dof))

    def read_by(self, where: str) -> np.ndarray:
        """``(N,)`` bool: the points a readout effect acting at ``where`` acts on: those
        read by the sensor named ``where``, or, when no measurement names it, by every
        sensor of DOF ``where`` (a readout effect's ``Effect.where`` is a sensor when its
        DOF has several in the set, else the DOF; no sensor is named after a DOF,
        :func:`~hamsas_cli.fit.measurement.check_entries`)."""
        named = any(p.sensor == where for p in self.parts)
        mask = np.zeros(len(self.frequency_hz), dtype=bool)
        for part in self.parts:
            mask[part.points] = (part.sensor if named else part.dof) == where
        return mask

    def knobs(self, params: Parameters) -> tuple[Knob, ...]:
        """The union of the measurements' knobs, each once, in the first one's order.

        With x and y both measured, the legs' pitch and roll inertia are knobs of their
        own, and rz's knob of the two scaled together (their geometric mean) would be a
        third one for two quantities: it is left out (its value follows from them)."""
        out: dict[str, Knob] = {}
        for part in self.parts:
            out.update({k.name: k for k in active_knobs(params, part.dof) if k.name not in out})
        if {"ip.inertia_kg_m2.xx", "ip.inertia_kg_m2.yy"} <= out.keys():
            out.pop(LEG_TRANSVERSE_INERTIA, None)
        return tuple(out.values())

    def response(self, model: Model) -> np.ndarray:
        """The model's measured responses, stacked ``(N,)`` (NaN where one cannot be
        solved: a model the knobs make singular scores as a bad fit, not a crash)."""
        out = []
        for part in self.parts:
            f = self.frequency_hz[part.points]
            try:
                out.append(measured_response(model.params, model.ip_frequency_hz, f, part.dof,
                                             part.input, part.sensor))
            except (ModelError, np.linalg.LinAlgError):
                out.append(np.full(len(f), np.nan + 0j))
        return out[0] if len(out) == 1 else np.concatenate(out)

    def log_ratio(self, response: np.ndarray) -> np.ndarray:
        """``ln(data / model)``, phase wrapped to (-pi, pi]; a non-finite point counts as a
        residual of 1000 in magnitude and pi in phase (a model that cannot be solved there,
        or reads nothing there -- a pair only a coupling can produce -- is a bad fit in
        both: a zero phase error there would make any model that reads it score worse in
        phase)."""
        with np.errstate(all="ignore"):
            r = self.data_log - np.log(response)
        r = r.real + 1j * np.angle(np.exp(1j * r.imag))  # phase error wrapped to (-pi, pi]
        bad = ~np.isfinite(r)
        if np.any(bad):
            r = np.where(bad, 1e3 + 1j * np.pi, r)
        return r

    def weighted(self, r: np.ndarray) -> np.ndarray:
        """The normalised residual ``(2N,)``: magnitude parts, then phase parts."""
        return np.concatenate([r.real / self.sigma, r.imag / self.phase_sigma])

    def with_sigma(self, sigma: np.ndarray, sigma_phase: np.ndarray | None = None) -> Problem:
        return replace(self, sigma=sigma, sigma_phase=sigma_phase)

    def subset(self, indices: Sequence[int]) -> Problem:
        """The measurements ``indices`` alone, as a problem of their own (in that order)."""
        return stacked([Problem((replace(p, start=0, stop=p.stop - p.start),),
                                self.frequency_hz[p.points], self.data_log[p.points],
                                self.sigma[p.points], None if self.sigma_phase is None
                                else self.sigma_phase[p.points])
                        for p in (self.parts[k] for k in indices)])

    def coarse(self) -> Problem:
        """Each measurement on every k-th frequency point (and its last), about
        :data:`COARSE_POINTS` of them (its whole grid when it has fewer than twice that)."""
        keep, parts, start = [], [], 0
        for part in self.parts:
            n = part.stop - part.start
            step = n // COARSE_POINTS
            own = (np.arange(n) if step < 2 else np.unique(np.r_[np.arange(0, n, step), n - 1]))
            keep.append(part.start + own)
            parts.append(replace(part, start=start, stop=start + len(own)))
            start += len(own)
        if start == len(self.frequency_hz):
            return self
        index = np.concatenate(keep)
        return Problem(tuple(parts), self.frequency_hz[index], self.data_log[index],
                       self.sigma[index], None if self.sigma_phase is None
                       else self.sigma_phase[index])


def stacked(problems: Sequence[Problem]) -> Problem:
    """Problems one after the other, as one (each part's points moved to its place)."""
    if len(problems) == 1:
        return problems[0]
    parts, start = [], 0
    for p in problems:
        for part in p.parts:
            parts.append(replace(part, start=start + part.start, stop=start + part.stop))
        start += len(p.frequency_hz)
    phase = (None if all(p.sigma_phase is None for p in problems)
             else np.concatenate([p.phase_sigma for p in problems]))
    return Problem(tuple(parts), *(np.concatenate([getattr(p, name) for p in problems])
                                   for name in ("frequency_hz", "data_log", "sigma")), phase)
