"""A candidate effect as the fit tries it: its effects, its own parameters, how it enters the
model and where its screening fits start; kept inside what its config element accepts.

Pure: parameters in, candidates out.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from hamsas_cli.config.effects import (
    AntiAlias,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    SensorCoupling,
    SensorResponse,
    SensorShelf,
    SupportResonance,
    TiltCoupling,
    TimeDelay,
)
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.config.types import accepted_range
from hamsas_cli.fit.effects import Effect, prefix
from hamsas_cli.fit.knobs import Knob

Builder = Callable[[Parameters, dict[str, float]], Parameters]
"""Parameters and the candidate's own values -> the parameters with the effect in."""


@dataclass(frozen=True)
class Candidate:
    """One candidate model extension with its own parameters and starting points.

    ``effects`` is one effect, or two refitted together (:func:`joint_candidate`).
    """

    effects: tuple[Effect, ...]
    knobs: tuple[Knob, ...]
    build: Builder
    starts: tuple[dict[str, float], ...] = field(default=({},))
    related: tuple[str, ...] = ()  # knobs of the baseline freed in its screening fit
    held: tuple[str, ...] = ()  # own knobs held at their start in its screening fit
    owners: tuple[tuple[Effect, str], ...] = ()  # per own knob: its effect, its own name

    def owner(self, k: int) -> tuple[Effect, str]:
        """The effect whose parameter own knob ``k`` is, and the parameter's name there
        (() ``owners``: the first effect's, by the knob's name)."""
        return self.owners[k] if self.owners else (self.effect, self.knobs[k].name)

    @property
    def effect(self) -> Effect:
        """The effect (the first, for a joint candidate)."""
        return self.effects[0]

    @property
    def label(self) -> str:
        return " + ".join(e.label for e in self.effects)

    def prefix(self, effects: tuple[Effect, ...]) -> str:
        """What the own parameters' names start with in the fit's report of a model of
        ``effects`` (:func:`~hamsas_cli.fit.effects.prefix`: ``sensor_calibration.``);
        a joint candidate's knobs carry it already."""
        if len(self.effects) > 1:
            return ""
        at = effects.index(self.effect) if self.effect in effects else len(effects)
        return prefix(self.effect, effects[:at])

    @property
    def flat_gains(self) -> int:
        """How many flat gains it adds (parameters the solver profiles out)."""
        return sum(e.kind == "sensor_gain" for e in self.effects)


ELEMENTS = {"little_pendulum_vertical": LittlePendulumVertical,
            "internal_resonance": InternalResonance, "sensor_calibration": SensorCalibration,
            "tilt_coupling": TiltCoupling, "time_delay": TimeDelay, "anti_alias": AntiAlias,
            "sensor_response": SensorResponse, "support_resonance": SupportResonance,
            "sensor_coupling": SensorCoupling, "sensor_shelf": SensorShelf}
"""The config element each effect kind becomes (the others, a flat gain and a stiffness
asymmetry, are no element of their own)."""


SCHEMA_MARGIN = 1e-6
"""Relative margin kept inside an element's accepted range when a candidate's bound is
moved to it (a log coordinate's round trip must not step over the limit)."""


def within_schema(candidate: Candidate) -> Candidate | None:
    """``candidate`` with its own knobs' bounds and starts inside what its element accepts
    (:func:`~hamsas_cli.config.types.accepted_range`): a bound beyond the element's range
    is moved just inside it, a start clipped to the bounds (issue 18 item 0: an anti-alias
    corner of 30 times a 1100 Hz band, 33 kHz, is no valid ``AntiAlias``). None when no
    value is left (an anti-alias corner of at least 0.3 times a band above 33 kHz)."""
    element = ELEMENTS.get(candidate.effect.kind) if len(candidate.effects) == 1 else None
    if element is None:
        return candidate
    knobs = []
    for k in candidate.knobs:
        low, high = (accepted_range(element, k.name) if k.name in element.model_fields
                     else (-math.inf, math.inf))
        lower = k.lower if k.lower >= low else low + SCHEMA_MARGIN * max(abs(low), 1e-300)
        upper = k.upper if k.upper <= high else high - SCHEMA_MARGIN * abs(high)
        knobs.append(replace(k, lower=lower, upper=upper))
    if all(a == b for a, b in zip(knobs, candidate.knobs, strict=True)):
        return candidate
    if any(k.lower >= k.upper for k in knobs):
        return None
    bounds = {k.name: (k.lower, k.upper) for k in knobs}
    starts = tuple({n: (min(max(v, bounds[n][0]), bounds[n][1]) if n in bounds else v)
                    for n, v in start.items()} for start in candidate.starts)
    return replace(candidate, knobs=tuple(knobs), starts=starts)


def joint_candidate(first: Candidate, second: Candidate) -> Candidate:
    """Two effects as one candidate, each one's own parameters named
    ``<effect>.<parameter>`` (as the fit reports them one at a time;
    ``<effect>(<where>).<parameter>`` for the second of two of one kind,
    :func:`~hamsas_cli.fit.effects.prefix`); its starting points every pair of the two
    candidates' own, under those names."""
    pre = ((first, prefix(first.effect, ())), (second, prefix(second.effect, first.effects)))
    starts = tuple({pre[0][1] + k: v for k, v in a.items()}
                   | {pre[1][1] + k: v for k, v in b.items()}
                   for a in first.starts for b in second.starts)

    def own(k: int, v: dict[str, float]) -> dict[str, float]:
        c, p = pre[k]
        return {knob.name: v[p + knob.name] for knob in c.knobs}

    def build(p: Parameters, v: dict[str, float]) -> Parameters:
        return second.build(first.build(p, own(0, v)), own(1, v))

    pairs = [(replace(knob, name=p + knob.name), c.owner(i))
             for c, p in pre for i, knob in enumerate(c.knobs)]
    return Candidate(first.effects + second.effects, tuple(k for k, _ in pairs), build,
                     starts=starts, owners=tuple(o for _, o in pairs))


def distinct(frequencies: Sequence[float], ratio: float = 1.3) -> list[float]:
    """Starting frequencies without near repeats: a later one within ``ratio`` of one kept
    (the residual's peaks come first, then the typical values) starts the same basin."""
    kept: list[float] = []
    for f in frequencies:
        if all(max(f, k) / min(f, k) >= ratio for k in kept):
            kept.append(f)
    return kept
