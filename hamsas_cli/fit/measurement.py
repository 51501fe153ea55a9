"""A measured ground-to-table transmissibility of one DOF, validated.

Two limits bound what a measurement may be (:data:`MAX_POINTS`, :data:`MIN_USABLE_POINTS`):
the readers hold every source to them, and the messages state them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import DataError

MAX_POINTS = 20000
"""Most frequencies a measurement may have. The fit's cost grows with every point: each
residual evaluation solves the model at every frequency, a fit takes hundreds of them, and
the Jacobian holds points x parameters numbers (a 10^6-point CSV ran past 600 s and 3.6 GB).
20000 is 30 times a dense swept sine (600 points); decimate or cut the band beyond it."""

MIN_USABLE_POINTS = 10
"""Fewest points with information (coherence > 0, or every point without a coherence) a
measurement must have to be fitted: more than the 8 physical knobs of the largest DOF (x, y)
plus one effect's parameter. A coherence of 0 weighs a point out of the fit."""


@dataclass(frozen=True)
class Measurement:
    """A measured ground-to-table transmissibility of one DOF.

    Attributes
    ----------
    frequency_hz : (n,) float ndarray
        Frequency [Hz], strictly increasing, > 0.
    values : (n,) complex ndarray
        Table DOF per ground DOF [m/m or rad/rad], e^{+i omega t} convention.
    coherence : (n,) float ndarray or None
        Magnitude-squared coherence of the estimate, 0..1 (None: not given).
    dof : str
        The DOF measured (``x y z rx ry rz``).
    source : str
        Where it was read from (file name), used in messages.
    averages : int or None
        Number of averages of the estimate, when the file says so (DTT XML).
    locations : tuple of str
        Where each point sits in the source (``"line 7"``, ``"point 3"``), for messages.
    """

    frequency_hz: np.ndarray
    values: np.ndarray
    coherence: np.ndarray | None
    dof: str
    source: str
    averages: int | None = None
    locations: tuple[str, ...] = field(default=(), repr=False)

    def __len__(self) -> int:
        return len(self.frequency_hz)


def validate_measurement(
    frequency_hz: np.ndarray,
    values: np.ndarray,
    coherence: np.ndarray | None,
    dof: str,
    source: str,
    *,
    averages: int | None = None,
    locations: Sequence[str] | None = None,
) -> Measurement:
    """Check measured arrays and return them as a :class:`Measurement`.

    Raises
    ------
    DataError
        One line naming the first offending point: non-finite values, frequencies not
        > 0 or not strictly increasing, a zero transmissibility, coherence outside
        [0, 1], an unknown DOF, no points.
    """
    if dof not in dofs.TABLE_DOFS:
        raise DataError(f"{source}: dof: {dof!r}: expected one of {', '.join(dofs.TABLE_DOFS)}")
    f = np.asarray(frequency_hz, dtype=float).reshape(-1)
    h = np.asarray(values, dtype=complex).reshape(-1)
    where = (tuple(locations) if locations is not None
             else tuple(f"point {i + 1}" for i in range(len(f))))
    if len(f) == 0:
        raise DataError(f"{source}: no data points: expected at least one frequency")
    if len(f) > MAX_POINTS:
        raise DataError(f"{source}: {len(f)} points: {too_many_points()}")
    if len(h) != len(f):
        raise DataError(f"{source}: {len(h)} values for {len(f)} frequencies: expected one each")

    def first(bad: np.ndarray) -> int:
        return int(np.flatnonzero(bad)[0])

    if not np.all(np.isfinite(f)):
        i = first(~np.isfinite(f))
        raise DataError(f"{source}: {where[i]}: frequency_hz: {f[i]:g}: expected a finite number")
    if not np.all(np.isfinite(h)):
        i = first(~np.isfinite(h))
        raise DataError(f"{source}: {where[i]}: transmissibility: {complex(h[i])}: expected a "
                        "finite number")
    if np.any(f <= 0):
        i = first(f <= 0)
        raise DataError(f"{source}: {where[i]}: frequency_hz: {f[i]:g}: expected > 0")
    step = np.diff(f)
    if np.any(step == 0):
        i = first(step == 0) + 1
        raise DataError(f"{source}: {where[i]}: frequency_hz: {f[i]:g}: duplicate frequency "
                        f"(also at {where[i - 1]}); expected each frequency once")
    if np.any(step < 0):
        i = first(step < 0) + 1
        raise DataError(f"{source}: {where[i]}: frequency_hz: {f[i]:g}: expected frequencies "
                        f"increasing (previous {f[i - 1]:g})")
    if np.any(h == 0):
        i = first(h == 0)
        raise DataError(f"{source}: {where[i]}: transmissibility: 0: expected a non-zero value "
                        "(its logarithm is fitted)")
    coh = None
    if coherence is not None:
        coh = np.asarray(coherence, dtype=float).reshape(-1)
        if len(coh) != len(f):
            raise DataError(f"{source}: {len(coh)} coherence values for {len(f)} frequencies: "
                            "expected one each")
        bad = ~np.isfinite(coh) | (coh < 0) | (coh > 1)
        if np.any(bad):
            i = first(bad)
            raise DataError(f"{source}: {where[i]}: coherence: {coh[i]:g}: expected a number "
                            "in [0, 1]")
    if averages is not None and averages < 1:
        raise DataError(f"{source}: averages: {averages}: expected >= 1")
    return Measurement(f, h, coh, dof, source, averages, where)


def too_many_points() -> str:
    """The end of the message refusing more than :data:`MAX_POINTS` points (one wording for
    every reader)."""
    return (f"expected at most {MAX_POINTS} points (the fit solves the model at every point "
            "for each of its hundreds of evaluations); decimate or cut the band")


def require_usable_points(m: Measurement) -> Measurement:
    """``m`` if it has at least :data:`MIN_USABLE_POINTS` points carrying information
    (coherence > 0; every point when no coherence is given), else a one-line DataError."""
    usable = len(m) if m.coherence is None else int(np.count_nonzero(m.coherence > 0))
    if usable < MIN_USABLE_POINTS and m.coherence is None:
        raise DataError(f"{m.source}: {len(m)} points: expected at least {MIN_USABLE_POINTS} "
                        "to fit")
    if usable < MIN_USABLE_POINTS:
        raise DataError(f"{m.source}: coherence > 0 at {usable} of {len(m)} points: expected "
                        f"at least {MIN_USABLE_POINTS} points with information to fit (a "
                        "coherence of 0 carries none)")
    return m
