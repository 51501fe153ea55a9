"""How often the input checks of ``hamsas fit`` (hamsas_cli.fit.input_checks) name a mistake.

On ``hamsas synth`` data (knobs 10 % off the declared ones, default noise, 300 points over
0.01-100 Hz) of every DOF, one seed per data set from ``--seed``:

- clean: data sets with any mistake named (a false alarm);
- each units or convention mistake made on them: named alone;
- each DOF given for another's data (the same-response twins x/y and rx/ry left out): the
  true DOF among those named, none named, or only others named (a wrong claim);
- how many of each were decisive (:func:`~hamsas_cli.fit.input_checks.decisive`: the fit
  stops before its effect search), and the smallest and largest improvement named.

    python benchmarks/bench_input_checks.py --seeds 30 --first 100    # ~2 min
"""

from __future__ import annotations

import argparse
import math
import re
from collections import Counter

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import load_config
from hamsas_cli.fit.forms import form_variants
from hamsas_cli.fit.input_checks import decisive, likely_input_mistakes
from hamsas_cli.fit.measurement import validate_measurement
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize

MISTAKES = {
    "frequency_in_rad_per_s": lambda f, h: (2 * math.pi * f, h),
    "linear_magnitude_in_db_column": lambda f, h: (f, 10 ** (abs(h) / 20)
                                                   * np.exp(1j * np.angle(h))),
    "phase_in_radians": lambda f, h: (f, abs(h) * np.exp(1j * np.radians(np.angle(h)))),
    "opposite_time_convention": lambda f, h: (f, np.conj(h)),
}
TWIN = {"x": "y", "y": "x", "rx": "ry", "ry": "rx"}
NAMED = re.compile(r"the data match the declared model of (\w+)(?: \(or ([\w, ]+)\))? ")


def named_dofs(cause: str) -> list[str]:
    m = NAMED.match(cause)
    return [m.group(1)] + (m.group(2).split(", ") if m.group(2) else []) if m else []


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=30, help="data sets per DOF")
    parser.add_argument("--first", type=int, default=100, help="first seed")
    args = parser.parse_args()
    params = load_config("configs/baseline.yaml")
    f_ip = params.ip_variants[0].frequency_hz
    f = np.geomspace(0.01, 100.0, 300)
    variants = {d: form_variants(params, d) for d in dofs.TABLE_DOFS}  # as hamsas fit
    counts: Counter[str] = Counter()
    ratios: dict[str, list[float]] = {}

    def tally(kind: str, found: list) -> None:
        counts[kind, "decisive"] += decisive(found) is not None
        ratios.setdefault(kind, []).extend(x.misfit / x.corrected_misfit for x in found
                                           if x.kind == kind)
    for true in dofs.TABLE_DOFS:
        for seed in range(args.first, args.first + args.seeds):
            rng = np.random.default_rng(seed)
            model, f_true, _ = perturbed(params, f_ip, true, rng, 0.1)
            m = synthesize(model, f_true, f, true, NoiseModel(), rng)
            clean = likely_input_mistakes(params, f_ip, m, None, variants)
            counts["clean", bool(clean)] += 1
            counts["clean", "decisive"] += decisive(clean) is not None
            for kind, make in MISTAKES.items():
                found = likely_input_mistakes(params, f_ip, validate_measurement(
                    *make(m.frequency_hz, m.values), None, true, "mistake"), None, variants)
                counts[kind, [x.kind for x in found] == [kind]] += 1
                tally(kind, found)
            for given in dofs.TABLE_DOFS:
                if given in (true, TWIN.get(true)):
                    continue
                found = likely_input_mistakes(params, f_ip, validate_measurement(
                    f, m.values, None, given, "other dof"), None, variants)
                tally("wrong_dof", found)
                stop = decisive(found)
                counts["wrong_dof", "decisive other"] += (
                    stop is not None and not {true, TWIN.get(true)} & set(named_dofs(stop.cause)))
                names = [d for x in found if x.kind == "wrong_dof" for d in named_dofs(x.cause)]
                counts["wrong_dof", "named" if {true, TWIN.get(true)} & set(names)
                       else "none" if not found else "other"] += 1
    n = len(dofs.TABLE_DOFS) * args.seeds
    print(f"seeds {args.first}..{args.first + args.seeds - 1}, {n} data sets")
    print(f"clean data with a mistake named: {counts['clean', True]} of {n}, decisive "
          f"{counts['clean', 'decisive']}")
    for kind in MISTAKES:
        print(f"{kind}: named alone in {counts[kind, True]} of {n}, decisive "
              f"{counts[kind, 'decisive']}; improvement {_span(ratios.get(kind, []))}")
    total = sum(counts["wrong_dof", k] for k in ("named", "none", "other"))
    print(f"wrong_dof: the true DOF named in {counts['wrong_dof', 'named']} of {total}, "
          f"none named in {counts['wrong_dof', 'none']}, only others in "
          f"{counts['wrong_dof', 'other']}; decisive {counts['wrong_dof', 'decisive']} "
          f"(naming only others: {counts['wrong_dof', 'decisive other']}); improvement "
          f"{_span(ratios.get('wrong_dof', []))}")


def _span(values: list[float]) -> str:
    """``min-max x`` of the improvements named, or "none"."""
    return f"{min(values):.3g}x-{max(values):.3g}x" if values else "none"


if __name__ == "__main__":
    main()
