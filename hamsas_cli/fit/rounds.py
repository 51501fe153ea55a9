"""Rounds of candidates: each round screens every candidate the residual asks for, gives
the best a quick fit of all knobs, refits the best of those, and claims the best
admissible one (docs/fitting.md, "Candidates").

Pure: fitted models in, fitted models out.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from functools import partial

import numpy as np

from hamsas_cli.fit.candidate import ELEMENTS, Candidate, joint_candidate
from hamsas_cli.fit.candidates import candidates, support_candidates
from hamsas_cli.fit.effects import Effect
from hamsas_cli.fit.knobs import Knob, Model
from hamsas_cli.fit.modelfit import (
    CandidateScore,
    ModelFit,
    Modes,
    Screening,
    fit_model,
    screen_fit,
)
from hamsas_cli.fit.parallel import QUICK_BATCH, parallel
from hamsas_cli.fit.problem import Problem
from hamsas_cli.fit.readout_candidates import delay_estimate_s, gain_pair_candidates
from hamsas_cli.fit.sensor import moved_dofs
from hamsas_cli.fit.verdict import (
    implausible,
    physical,
    refusal,
    signature_present,
    significant,
    vanished,
)

Effects = tuple[Effect, ...]
"""A candidate's effects (one, or a plant coupling with the sensor coupling it shows)."""
REFIT_TOP = 2
"""Candidates refitted with all knobs in each round (the best by their quick fit's BIC)."""
LOOK_TOP = 4
"""Candidates given a quick fit of all knobs in each round (the best by screening BIC)."""
RUNNER_UP_SHARE = 0.5
"""A first-round runner-up gaining at least this share of the winner's BIC gain is given
its own second round when the winner's does not reach the noise."""
FAR_FROM_DECLARED = 3.0
"""A knob fitted more than this factor from its declared value is treated as one at a
bound when candidates are refitted (they also start from the declared value). The
declared family is +-50 % (test_fit_family), so a factor 3 is outside it."""


@dataclass(frozen=True)
class Search:
    """What every round of a search shares: the problem (its measurements), its knobs and
    the model's other modes, the declared knob values, and the stage reporter."""

    problem: Problem
    knobs: tuple[Knob, ...]
    modes_of: Modes
    declared: dict[str, float]  # declared value of each knob
    max_effects: int
    progress: Callable[[str], None]

    @property
    def names(self) -> set[str]:
        return {k.name for k in self.knobs}

    def fit(self, base: Model, candidate: Candidate | None, effects: tuple[Effect, ...],
            n_extra: int, **options) -> ModelFit:
        """:func:`fit_model` of this search's problem, knobs and modes."""
        return fit_model(self.problem, base, self.knobs, candidate, effects, n_extra,
                         self.modes_of, **options)

    def screen(self, base: Model, candidate: Candidate, effects: tuple[Effect, ...],
               n_extra: int) -> tuple[ModelFit, Screening]:
        """:func:`screen_fit` of this search's problem, knobs and modes."""
        return screen_fit(self.problem, base, self.knobs, candidate, effects, n_extra,
                          self.modes_of)


@dataclass(frozen=True)
class Gain:
    """Round 1's claim as the reason states it: the effects' label, the baseline they were
    added to (``before``) and their fit (``after``); ``tested``: the baseline the round's
    tests compared with, when another (one with knobs held) has replaced it since."""

    label: str
    before: ModelFit
    after: ModelFit
    tested: ModelFit | None = None

    @property
    def text(self) -> str:
        """The claim in words, its BIC gain and errors against ``before``."""
        free = "; tested against the baseline with every knob free"
        return (f"{self.label} lowers the BIC by {self.before.bic - self.after.bic:.1f} "
                f"(error {self.before.error_db:.3g} -> {self.after.error_db:.3g} dB"
                f"{free if self.tested is not None else ''})")


@dataclass(frozen=True)
class Opening:
    """Round 1 of a search as scored, before its claim: its scores (refusals in), the
    model they were scored against and the baseline after the fair comparison
    (:func:`_fair`), and the candidates it knew. What round 1 claims does not enter it, so
    a search from the same baseline that must claim another (the runner-up's way) starts
    from it instead of scoring the round again."""

    scores: tuple[CandidateScore, ...]
    current: ModelFit
    baseline: ModelFit
    known: tuple[tuple[Effects, Candidate], ...]


@dataclass
class Found:
    """Where a search got: the model reached, the baseline (a fair comparison may refit
    it), every score, round 1's claim (``first``) and the reason after it (``reason``; the
    whole: :attr:`text`), the accepted scores and the model each of them was added to."""

    current: ModelFit
    baseline: ModelFit
    tried: list[CandidateScore] = field(default_factory=list)
    reason: str = ""
    accepted: list[CandidateScore] = field(default_factory=list)
    before: list[ModelFit] = field(default_factory=list)  # the model each was added to
    known: dict[Effects, Candidate] = field(default_factory=dict)  # every one scored
    first: Gain | None = None
    opening: Opening | None = None  # round 1 as scored, before its claim

    @property
    def text(self) -> str:
        """The reason so far: round 1's claim, then what followed."""
        return (self.first.text if self.first else "") + self.reason


def _stuck(s: Search, current: ModelFit) -> dict[str, float]:
    """Knobs the current model pushed to a bound to mimic the missing effect (a wand notch
    sent to 500 Hz to copy a delay's phase), or far from their declared value without
    reaching one (a GAS notch from 14 to 136 Hz copying an anti-alias roll-off, blind case
    b2024_022): their declared values. The candidates are then also screened and refitted
    from there, since the effect and the knob have to move together."""
    far = {k.name for k in s.knobs if k.log and s.declared[k.name] > 0}
    return {p.name: s.declared[p.name] for p in current.parameters
            if p.name in s.declared and (p.at_bound or (p.name in far and abs(
                math.log(p.value / s.declared[p.name])) > math.log(FAR_FROM_DECLARED)))}


def _order(f: np.ndarray, cf: tuple[Candidate, ModelFit]) -> tuple[bool, float]:
    """Plausible own values first (a gain of 3 mimicking a misplaced mode must not take the
    place of the right element), then by BIC."""
    return any(implausible(e, cf[1], f) for e in cf[0].effects), cf[1].bic


def _screened(s: Search, current: ModelFit, pool: list[Candidate], starts: list[Model],
              extra: int) -> tuple[list[tuple[Candidate, ModelFit]], dict[Effects, Model],
                                   dict[Effects, Screening]]:
    """Every candidate's screening fit from each start, the best of each, in order; where
    each best started; each candidate's screening from the last start when there are two
    (the stuck knobs' declared values, from which :func:`_refitted` refits it too)."""
    f = s.problem.grid_hz
    done = parallel([partial(s.screen, start, c, current.effects + c.effects, extra)
                     for start in starts for c in pool])
    screenings = [fit for fit, _ in done]
    from_last = ({c.effects: screening for c, (_, screening)
                  in zip(pool, done[-len(pool):], strict=True)} if len(starts) > 1 else {})
    start_of: dict[Effects, Model] = {}
    screened = []
    for i, cand in enumerate(pool):
        fits = screenings[i::len(pool)]  # one per start
        j = min(range(len(fits)), key=lambda j: fits[j].bic)
        start_of[cand.effects] = starts[j]
        screened.append((cand, fits[j]))
    screened.sort(key=partial(_order, f))
    return screened, start_of, from_last


def _variant(candidate: Candidate) -> tuple[tuple[str, str], ...]:
    """What a candidate's variants share: each effect's kind and where it acts (not a
    filter's order, nor the loss form tried with a tilt)."""
    return tuple((e.kind, e.where) for e in candidate.effects)


def _variety(screened: list[tuple[Candidate, ModelFit]]) -> list[tuple[Candidate, ModelFit]]:
    """The screenings in order, the variants of one effect after the best of every other:
    the orders of one filter (a shelf of 1 or 2 stages, a 3-pole sensor compensated or
    not) and the loss forms tried with a tilt differ by little, and must not take every
    look of a round from another effect (a 2 mm tilt in x: two shelves took both refits,
    the tilt none, and the fit ended unexplained)."""
    seen: set[tuple[tuple[str, str], ...]] = set()
    first, later = [], []
    for item in screened:
        (later if _variant(item[0]) in seen else first).append(item)
        seen.add(_variant(item[0]))
    return first + later


def _refitted(s: Search, current: ModelFit, screened: list[tuple[Candidate, ModelFit]],
              start_of: dict[Effects, Model], reset: Model | None, extra: int,
              from_reset: dict[Effects, Screening]) -> dict[Effects, ModelFit]:
    """The best screenings given a quick fit of all knobs (coarse grid), which ranks them
    better than the screening's held knobs did; the best of those refitted (from the stuck
    knobs' declared values too, the better of the two kept, a physical one first), and the
    best one's variants (:func:`_variant`) from their screening. ``from_reset``: each
    candidate's screening from ``reset``, made (:func:`_screened`), where that refit
    starts."""
    f = s.problem.grid_hz
    top = _variety(screened)[:LOOK_TOP]
    looks = sorted(zip([c for c, _ in top], parallel([
        partial(s.fit, start_of[cand.effects], cand, current.effects + cand.effects, extra,
                screening=fit, quick=True)
        for cand, fit in top], QUICK_BATCH), strict=True),
        key=partial(_order, f))
    # every refitted element's own variants refitted too: only a full refit tells a shelf
    # of one stage from one of two (docs/fitting.md, "Shelf"), and a rival element judged
    # in a variant its screening ranked first may lose to the claim by more than the
    # evidence the alike rule asks, where another of its variants, refitted, would not (a
    # frame in rx: its dashpot refitted with the GAS notch at its bound, its structural
    # loss screened at 0.94 dB and never refitted, which reaches 0.319 dB)
    chosen = looks[:REFIT_TOP]
    elements = {_variant(c) for c, _ in chosen}
    chosen += [(c, fit) for c, fit in screened if _variant(c) in elements
               and all(c is not other for other, _ in chosen)]
    refits = []
    for cand, look in chosen:
        effects = current.effects + cand.effects
        start = current.model.with_knobs({p.name: p.value for p in look.parameters
                                          if p.name in s.names})
        refits.append(partial(s.fit, start, cand, effects, extra, scan="coarse",
                              screening=look))
        if reset is not None:
            refits.append(partial(s.fit, reset, cand, effects, extra, scan="coarse",
                                  screened=from_reset[cand.effects]))
    done = iter(parallel(refits))
    out = {}
    for cand, _ in chosen:
        fit = next(done)
        if reset is not None:  # the better of the two, a physical one first
            fit = min((fit, next(done)), key=lambda m: (not physical(m), m.bic))
        out[cand.effects] = fit
    return out


def _pool(s: Search, current: ModelFit) -> list[Candidate]:
    """The candidates of every DOF the problem's measurements read, each effect once (a
    plant effect shared by every measurement it touches; a readout effect of a DOF acting
    on the measurements that DOF's sensor read, or, when the set reads the DOF with two
    or more sensors, of each sensor on its own measurements, and the flat gains of every
    two of them as one candidate), a sensor's delay estimated on its first measurement;
    a support frame resonance of every ground DOF driven (it multiplies every measurement
    driven in that DOF, diagonal or ``input:``); a sensor coupling into a DOF from each
    table DOF the current model moves under the drives of that DOF's measurements, and
    from each other DOF the set reads with the plant coupling that makes it visible."""
    pool: dict[Effects, Candidate] = {}
    f_min, f_max = float(s.problem.grid_hz[0]), float(s.problem.grid_hz[-1])
    model = current.model
    moved = {j: moved_dofs(model.params, model.ip_frequency_hz, j)
             for j in dict.fromkeys(part.input for part in s.problem.parts)}
    read = tuple(dict.fromkeys(part.dof for part in s.problem.parts))
    for dof in read:
        parts = [p for p in s.problem.parts if p.dof == dof]
        seen = tuple(dict.fromkeys(q for p in parts for q in moved[p.input]))
        others = tuple(d for d in read if d != dof)
        sensors = s.problem.sensors(dof)
        for sensor in sensors if len(sensors) > 1 else (None,):
            first = next(p for p in parts if sensor in (None, p.sensor))
            delay = delay_estimate_s(s.problem.frequency_hz[first.points],
                                     current.log_ratio[first.points])
            for c in candidates(model.params, dof, current.bands, f_max, delay, first.input,
                                seen, others, f_min_hz=f_min, sensor=sensor):
                pool.setdefault(c.effects, c)
        for c in gain_pair_candidates(dof, sensors) if len(sensors) > 1 else ():
            pool.setdefault(c.effects, c)  # two sensors' gains at once
    for ground in dict.fromkeys(part.input for part in s.problem.parts):
        for c in support_candidates(model.params, ground, current.bands):
            pool.setdefault(c.effects, c)  # every ground DOF driven, off-diagonal ones too
    return list(pool.values())


def _claim(effect: Effect) -> tuple[str, str]:
    """What a claimed effect rules out of later rounds: a readout effect of its kind on its
    own sensor (another sensor's may have one too: two mis-calibrated sensors of a set), a
    plant effect of its kind anywhere (one element of the model's), a sensor coupling of
    any pair (as before sensors had their own: a second coupling into one sensor from
    another DOF is untested on the blind families)."""
    apart = effect.readout and effect.kind != "sensor_coupling"
    return effect.kind, effect.where if apart else ""


def _scores(s: Search, round_: int, current: ModelFit, known: dict[Effects, Candidate]
            ) -> list[CandidateScore]:
    """One round's candidates screened, looked at, refitted and scored against
    ``current``."""
    f = s.problem.grid_hz
    done = {_claim(e) for e in current.effects}
    extra = current.n_parameters - len(s.knobs) + 1  # earlier effects' + this choice
    pool = [c for c in _pool(s, current) if not any(_claim(e) in done for e in c.effects)
            and all(signature_present(e, current, f) for e in c.effects)]
    known.update({c.effects: c for c in pool})
    # Coarse scans find a stuck knob too (the extra attenuation of an axial spring).
    stuck = _stuck(s, current)
    reset = current.model.with_knobs(stuck) if stuck else None
    starts = [current.model] + ([reset] if stuck else [])
    screened, start_of, from_reset = _screened(s, current, pool, starts, extra)
    refitted = _refitted(s, current, screened, start_of, reset, extra, from_reset)
    return [CandidateScore(round_, cand.effect, refitted.get(cand.effects, fit),
                           current.bic - refitted.get(cand.effects, fit).bic,
                           cand.effects in refitted, also=cand.effects[1:])
            for cand, fit in screened]


def _fair(s: Search, found: Found, scores: list[CandidateScore]) -> list[CandidateScore]:
    """Fair comparison: the model without the best candidate, refitted from the knob values
    the candidate's fit found. If that alone closes the gap, the gain came from a better
    start, not from the effect: the current model (and the baseline, if it is that) is
    replaced and the scores measured against it."""
    current = found.current
    best = max(scores, key=lambda c: c.delta_bic)
    if not significant(best.delta_bic, current):
        return scores
    restart = current.model.with_knobs({p.name: p.value for p in best.fit.parameters
                                        if p.name in s.names})
    again = s.fit(restart, None, current.effects, current.n_parameters - len(s.knobs))
    again = _carried(replace(again, label=current.label), current)
    if again.bic >= current.bic:
        return scores
    if current is found.baseline:
        found.baseline = again
    found.current = again
    return [replace(c, delta_bic=again.bic - c.fit.bic) for c in scores]


def _claimed(found: Found, scores: list[CandidateScore], round_: int,
             first: Effects | None) -> bool:
    """Claim the round's best admissible candidate (``first``: the one round 1 must take)
    and say why in the reason; False when none is admissible."""
    admissible = sorted((c for c in scores if not c.refusal), key=lambda c: -c.delta_bic)
    if first is not None and round_ == 1:
        admissible = [c for c in admissible if c.effects == first]
    if not admissible:
        best = max(scores, key=lambda c: c.delta_bic)
        found.reason += (f"{'; ' if found.text else ''}no {'further ' if round_ > 1 else ''}"
                         f"effect claimed: the best candidate, {best.label}, is refused "
                         f"({best.refusal})")
        return False
    best = admissible[0]
    if round_ == 1:  # (its delta_bic: found.current.bic - best.fit.bic)
        found.first = Gain(best.label, found.current, best.fit)
    else:
        found.reason += (f"; then {best.label} lowers the BIC by {best.delta_bic:.1f} "
                         f"(error {found.current.error_db:.3g} -> {best.fit.error_db:.3g} dB)")
    found.accepted.append(best)
    found.before.append(found.current)
    found.current = _carried(best.fit, found.current)
    return True


def _carried(fit: ModelFit, before: ModelFit) -> ModelFit:
    """``fit`` with the own parameters of the effects claimed before it that it held (a
    round fits its candidate's own and the knobs): reported as their round fitted them."""
    names = {p.name for p in fit.parameters}
    held = tuple(p for p in before.parameters if p.effect is not None
                 and p.effect in fit.effects and p.name not in names)
    return replace(fit, parameters=fit.parameters + held) if held else fit


def search(s: Search, baseline: ModelFit, first: Effects | None = None,
           opening: Opening | None = None) -> Found:
    """Rounds of candidates from ``baseline`` (``first``: the one round 1 must take).
    ``opening``: round 1 as a search of ``s`` from ``baseline`` scored it
    (:attr:`Found.opening`), not scored again: the same fits from the same starts."""
    found = Found(baseline, baseline)
    known = found.known
    for round_ in range(1, s.max_effects + 1):
        if found.current.consistent_with_noise:
            break
        if round_ == 1 and opening is not None:
            found.current, found.baseline = opening.current, opening.baseline
            known.update(opening.known)
            scores = list(opening.scores)
        else:
            scores = _round(s, found, round_)
        if not scores:
            break
        if round_ == 1:
            found.opening = Opening(tuple(scores), found.current, found.baseline,
                                    tuple(known.items()))
        s.progress(f"round {round_}: {len(scores)} candidates scored"
                   + (" (the runner-up's way)" if first else ""))
        found.tried += scores
        if not _claimed(found, scores, round_, first):
            break
    if len(found.accepted) == 2 and all(len(a.effects) == 1 for a in found.accepted):
        _refit_both(s, found, known)
    return found


def _round(s: Search, found: Found, round_: int) -> list[CandidateScore]:
    """One round's candidates scored against ``found.current`` (which the fair comparison
    may replace, :func:`_fair`), each with its refusal ("" admissible); [] when there is
    none."""
    scores = _scores(s, round_, found.current, found.known)
    if not scores:
        return []
    scores = _fair(s, found, scores)
    f = s.problem.grid_hz
    return [replace(c, refusal=refusal(c, found.current, f)) for c in scores]


def _refit_both(s: Search, found: Found, known: dict[Effects, Candidate]) -> None:
    """Round 2 held the first effect's own parameters where round 1 left them (a
    calibration corner that also took part of a tilt): both are refitted together, with
    every knob, and reported together when that is no worse. Then each must earn its own
    BIC gain against the other alone (:func:`_one_left`), the first tested first: round 1
    claimed it before the second was there."""
    current = found.current
    first, second = (known[a.effects] for a in found.accepted)
    joint = joint_candidate(first, second)
    plant = found.baseline.model.params
    start = Model(plant, current.model.ip_frequency_hz).with_knobs(
        {p.name: p.value for p in current.parameters if p.name in s.names})
    values = {p.name: p.value for a in found.accepted for p in a.fit.parameters}
    joint = replace(joint, starts=({k.name: values.get(k.name, k.lower)
                                    for k in joint.knobs},))
    n_extra = current.n_parameters - len(s.knobs) - len(joint.knobs) - joint.flat_gains
    both = s.fit(start, joint, current.effects, n_extra, scan="coarse")
    gone = [c for c in (first, second) if vanished(c.effect, both)]
    tested = gone if len(gone) == 1 else []
    if tested and _one_left(s, found, next(c for c in (first, second) if c is not gone[0]),
                            gone[0], both):
        return
    own = {k.name for k in joint.knobs}
    if (both.bic <= current.bic and physical(both)
            and not any(p.at_bound for p in both.parameters if p.name in own)):
        found.reason += (f"; both refitted together (error {both.error_db:.3g} dB, "
                         f"BIC lower by a further {current.bic - both.bic:.1f})")
        found.current = replace(both, label=current.label)
        found.accepted[-1] = replace(found.accepted[-1], fit=found.current)
    for dropped, keep in ((first, second), (second, first)):
        if all(dropped is not t for t in tested) and _one_left(
                s, found, keep, dropped, found.current, "does not earn its own BIC gain"):
            return


def _one_left(s: Search, found: Found, keep: Candidate, gone: Candidate, both: ModelFit,
              why: str = "") -> bool:
    """Two effects claimed together (``both``: their fit) where one, ``gone``, may not be
    needed: its size vanished (:func:`vanished`; ``why`` "" says so) or it is merely
    tested (``why`` the words). The other alone, refitted with every knob from where the
    pair left them, is claimed alone when ``gone`` does not earn its own BIC gain against
    it (the second effect of a pair needs the evidence the first did, and the first,
    claimed before the second was there, the evidence the second leaves it). False
    (nothing changed) when it does, or the one left is no valid model or ends at a
    bound."""
    base = found.baseline
    own = {p.own: p.value for p in both.parameters if p.effect == keep.effect}
    start = Model(base.model.params, both.model.ip_frequency_hz).with_knobs(
        {p.name: p.value for p in both.parameters if p.name in s.names})
    alone = s.fit(start, replace(keep, starts=({**keep.starts[0], **own},)),
                  base.effects + keep.effects, base.n_parameters - len(s.knobs) + 1,
                  scan="coarse")
    if (significant(alone.bic - both.bic, alone) or not physical(alone)
            or any(p.at_bound for p in alone.parameters if p.effect == keep.effect)):
        return False
    why = f" {why}" if why else f"'s {vanished(gone.effect, both)}"
    found.reason += (f"; refitted together, {gone.label}{why}: {keep.label} alone "
                     f"(error {alone.error_db:.3g} dB, BIC {alone.bic - both.bic:+.1f} "
                     f"against both) is claimed, {gone.label} not")
    score = next(a for a in found.accepted if a.effects == keep.effects)
    found.accepted[:] = [replace(score, round=1, fit=alone,
                                 delta_bic=base.bic - alone.bic)]
    found.before[:] = [base]
    found.current = alone
    return True


REBUILT = frozenset(ELEMENTS) - {"tilt_coupling"} | {"sensor_gain"}
"""Kinds whose effect a candidate adds to a model by an element of ``effects:`` alone (or a
profiled gain: none), so the model without it is that of the declared ``effects:``; a
tilt's candidate also sets a loss form, a cross coupling edits the plant's parameters."""


def claimed_candidate(found: Found) -> Candidate | None:
    """The claimed effects as one candidate (one, or two joined), to refit their own
    parameters in another model: None when none was claimed, more than two were, or one
    is not added by an element alone (:data:`REBUILT`)."""
    claimed = [found.known.get(a.effects) for a in found.accepted]
    if not claimed or len(claimed) > 2 or any(
            c is None or any(e.kind not in REBUILT for e in c.effects) for c in claimed):
        return None
    return claimed[0] if len(claimed) == 1 else joint_candidate(*claimed)


def runner_up(found: Found) -> Sequence[CandidateScore]:
    """Round 1's admissible runners-up that gained at least :data:`RUNNER_UP_SHARE` of the
    winner's BIC, best first."""
    accepted = found.accepted
    return sorted((c for c in found.tried if c.round == 1 and not c.refusal
                   and accepted and c.effects != accepted[0].effects
                   and c.delta_bic >= RUNNER_UP_SHARE * accepted[0].delta_bic),
                  key=lambda c: -c.delta_bic)
