"""A measured ground-to-table transmissibility of one DOF, validated; a set of them.

A :class:`MeasurementSet` is what ``hamsas fit`` fits: the entries of a set file
(docs/fitting.md, "Measurement sets"), or one measured file as a set of one.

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
    input_dof : str or None
        The ground DOF driven, when the file states it (a CSV's ``# input: <d>`` line, off
        the diagonal); None: the file does not say (the reader of the set or command
        decides: a set entry's ``input``, else ``dof``).
    """

    frequency_hz: np.ndarray
    values: np.ndarray
    coherence: np.ndarray | None
    dof: str
    source: str
    averages: int | None = None
    locations: tuple[str, ...] = field(default=(), repr=False)
    input_dof: str | None = None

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


@dataclass(frozen=True)
class SetEntry:
    """One measurement of a :class:`MeasurementSet`.

    Attributes
    ----------
    measurement : Measurement
        The validated data (``measurement.dof`` is :attr:`dof`).
    dof : str
        The table DOF the sensor reads (the output).
    input_dof : str
        The ground DOF driven (the input); :attr:`dof` for a diagonal transmissibility.
    channel : str
        The name of the table sensor that read it: the set entry's ``sensor``, else the
        DTT output channel when given, else ``"table.<dof>"``
        (:func:`~hamsas_cli.config.effects.default_sensor`). Readout effects belong to a
        sensor (:func:`~hamsas_cli.config.effects.reads`).
    path : str
        The measured file, as found (relative paths of a set file resolved).
    averages : int or None
        Averages behind the coherence stated for this entry (None: the command's default;
        a DTT file's own number wins over both).
    file : str
        The file as the set names it, for messages (default: :attr:`path`).
    """

    measurement: Measurement
    dof: str
    input_dof: str
    channel: str
    path: str
    averages: int | None = None
    file: str = ""

    def __post_init__(self) -> None:
        if not self.file:
            object.__setattr__(self, "file", self.path)

    @property
    def label(self) -> str:
        """``"ry"`` for a diagonal entry, ``"ry<-z"`` for ground z read by the ry sensor."""
        return self.dof if self.input_dof == self.dof else f"{self.dof}<-{self.input_dof}"


@dataclass(frozen=True)
class MeasurementSet:
    """The measurements of one isolator that one fit explains.

    Attributes
    ----------
    entries : tuple of SetEntry
        At least one, no two of the same file, DOFs and channels (:func:`check_entries`).
    name : str
        The set file's stem, or the one measured file's (names the fitted config).
    source : str
        The set file, or the one measured file.
    """

    entries: tuple[SetEntry, ...]
    name: str
    source: str

    def __len__(self) -> int:
        return len(self.entries)

    @property
    def points(self) -> int:
        """Measured points over every entry."""
        return sum(len(e.measurement) for e in self.entries)


def check_entries(entries: Sequence[SetEntry], source: str) -> None:
    """One line for an empty set, two entries measuring the same thing (the same file and
    channel pair, DOF and input), or a sensor named after a DOF or reading two (a readout
    effect names where it acts by a DOF or one sensor):
    ``<source>: measurements[i] (<file>): ...``."""
    if not entries:
        raise DataError(f"{source}: measurements: an empty list: expected at least one entry "
                        "(file, dof)")
    seen: dict[tuple[str, str, str], int] = {}
    dof_of: dict[str, tuple[str, int]] = {}
    for i, e in enumerate(entries):
        where = f"{source}: measurements[{i}] ({e.file}): sensor: {e.channel!r}"
        if e.channel in dofs.TABLE_DOFS:
            raise DataError(f"{where}: a DOF's name: expected the sensor's own (a readout "
                            f"effect at {e.channel} acts on every sensor of DOF {e.channel}; "
                            f"unnamed, a sensor of {e.dof} is table.{e.dof})")
        dof, first = dof_of.setdefault(e.channel, (e.dof, i))
        if dof != e.dof:
            raise DataError(f"{where}: reads {dof} in measurements[{first}] and {e.dof} "
                            "here: expected one DOF per sensor")
        key = (e.measurement.source, e.dof, e.input_dof)  # a DTT source names its channels
        if key in seen:
            raise DataError(f"{source}: measurements[{i}] ({e.file}): the same data, dof "
                            f"{e.dof} and input {e.input_dof} as measurements[{seen[key]}]: "
                            "expected each measurement once")
        seen[key] = i


def check_pairs(measurements: MeasurementSet, producible: frozenset[tuple[str, str]]) -> None:
    """One line for the first entry whose (DOF read, ground DOF driven) pair is not among
    ``producible`` (:func:`hamsas_cli.fit.sensor.producible_pairs`)."""
    for i, e in enumerate(measurements.entries):
        if (e.dof, e.input_dof) not in producible:
            inputs = [d for d in dofs.TABLE_DOFS if (e.dof, d) in producible]
            raise DataError(f"{measurements.source}: measurements[{i}] ({e.file}): input: "
                            f"{e.input_dof}: the model gives no {e.dof} reading of ground "
                            f"{e.input_dof}, nor does a coupling the fit can add; expected "
                            f"input one of {', '.join(inputs)}")
