"""Monte Carlo benchmark: hamsas montecarlo vs a per-variant loop vs python-control.

10^4 variants of the baseline (configs/tolerances.yaml, 45 keys) x 10^3 log-spaced
frequencies 0.01-40 Hz, full 6x6 ground-to-table response, reduced to bands, margins and
couplings, all in one process::

    python benchmarks/bench_montecarlo.py            # table on stdout
    python benchmarks/bench_montecarlo.py --json     # the same as JSON on stdout

- ``batched``: :func:`plan_montecarlo` + the chunks + :func:`summarize`, end to end, in this
  process (``workers=1``) and in 2 local worker processes (``workers=2``, pool start-up
  included), timed once each on the full 10^4 x 10^3.
- ``loop, direct`` / ``loop, modal``: per variant, the validated config, its assembly
  (:func:`frozen_design_terms`), ``transmissibility(solver=direct|auto)`` and the same
  reductions (noise budget margins, cross-coupling); timed on a subsample, extrapolated.
- ``python-control``: per variant, ``control.ss`` from the variant's matrices and
  ``frequency_response`` on the grid (assembly not counted, in its favour); on a subsample,
  extrapolated. python-control needs a real state matrix, so this leg runs on the baseline
  with a viscous IP (``ip.damping.type=viscous``, same 24 states; realisation from
  bench_solver.py), and the batched run is timed on that model too for its ratio.

The accuracy line compares the batched solver with the per-variant ``transmissibility`` on
the subsample (per frequency and table DOF: max |error| over the row's largest |T|).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_solver import machine, row_error, state_space  # noqa: E402

from hamsas_cli import dofs  # noqa: E402
from hamsas_cli.config.edits import with_values  # noqa: E402
from hamsas_cli.config.parameters import baseline_path, load_config  # noqa: E402
from hamsas_cli.model.assembly import Model, assemble_terms  # noqa: E402
from hamsas_cli.model.perturbed import frozen_design_terms  # noqa: E402
from hamsas_cli.montecarlo.scaleout import run_local  # noqa: E402
from hamsas_cli.montecarlo.study import chunk_ranges, plan_montecarlo, summarize  # noqa: E402
from hamsas_cli.montecarlo.tolerances import load_tolerances, sample_deviations  # noqa: E402
from hamsas_cli.noise.budget import noise_budget  # noqa: E402
from hamsas_cli.noise.ground import load_noise_inputs  # noqa: E402
from hamsas_cli.solve.batch import batch_modal_form, batch_modal_response  # noqa: E402
from hamsas_cli.solve.features import cross_coupling  # noqa: E402
from hamsas_cli.solve.transmissibility import log_grid, transmissibility  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
TOLERANCES = ROOT / "configs" / "tolerances.yaml"
IP_FREQUENCY_HZ = 0.03
SEED = 1


def setup(overrides: list[str], points: int):
    params = load_config(None, overrides)
    tol = load_tolerances(TOLERANCES, params)
    f = log_grid(params.noise.frequency_grid.fmin_hz, params.noise.frequency_grid.fmax_hz,
                 points)
    inputs = load_noise_inputs(params.noise, baseline_path(), f)
    return params, tol, f, inputs


def plan_of(params, tol, f, inputs):
    return plan_montecarlo(params, tol, seed=SEED, frequency_hz=f, ground_asd=inputs.ground_asd,
                           requirement_asd=inputs.requirement_asd,
                           lever_arm_m=params.noise.requirement.lever_arm_m,
                           ip_frequency_hz=IP_FREQUENCY_HZ)


def batched_seconds(params, tol, f, inputs, n: int, workers: int) -> float:
    start = time.perf_counter()
    plan = plan_of(params, tol, f, inputs)
    summarize(plan, run_local(plan, chunk_ranges(n, 250), workers=workers), n)
    return time.perf_counter() - start


def loop_seconds(params, tol, f, inputs, count: int, solver: str) -> float:
    """Per-variant seconds of config -> assembly -> transmissibility -> reductions."""
    deviations = sample_deviations(tol, SEED, 0, count)
    lever = params.noise.requirement.lever_arm_m
    start = time.perf_counter()
    for d in deviations:  # the loop the batched construction replaces
        variant = with_values(params, dict(zip(tol.keys, tol.nominal + d, strict=True)))
        model = assemble_terms(frozen_design_terms(params, variant, IP_FREQUENCY_HZ))
        t = transmissibility(model, f, solver=solver).values
        budget = noise_budget(f, t, inputs.ground_asd, inputs.requirement_asd, lever)
        [b.margin.min() for b in budget.values()]
        cross_coupling(t, lever)
    return (time.perf_counter() - start) / count


def variant_matrices(plan, tol, count: int) -> list[Model]:
    mats = plan.model.matrices(sample_deviations(tol, SEED, 0, count))
    return [Model(dofs.ALL_COORDINATES, dofs.N_FREE, mats["mass"][k], mats["stiffness"][k],
                  mats["damping"][k], mats["loss"][k], plan.model.output) for k in range(count)]


def control_seconds(models: list[Model], f: np.ndarray) -> float:
    w = 2 * np.pi * f
    start = time.perf_counter()
    for model in models:  # python-control: one realisation and one evaluation per variant
        state_space(model).frequency_response(w)
    return (time.perf_counter() - start) / len(models)


def accuracy(params, tol, f, count: int) -> float:
    plan_model = plan_of(params, tol, f, load_noise_inputs(params.noise, baseline_path(), f))
    deviations = sample_deviations(tol, SEED, 0, count)
    form = batch_modal_form(plan_model.model.matrices(deviations), plan_model.model.output,
                            plan_model.model.n_free)
    got = batch_modal_response(form, f)
    worst = 0.0
    for k, d in enumerate(deviations):
        variant = with_values(params, dict(zip(tol.keys, tol.nominal + d, strict=True)))
        model = assemble_terms(frozen_design_terms(params, variant, IP_FREQUENCY_HZ))
        worst = max(worst, float(row_error(got[k], transmissibility(model, f).values).max()))
    return worst


def run(n: int, points: int, subsample: int, control_subsample: int) -> dict:
    load_before = os.getloadavg()[0]
    params, tol, f, inputs = setup([], points)
    viscous = setup(["ip.damping.type=viscous"], points)
    batched_seconds(params, tol, f, inputs, 250, 1)  # warm-up (imports, BLAS)
    seconds = {
        "batched_in_process": batched_seconds(params, tol, f, inputs, n, 1),
        "batched_2_processes": batched_seconds(params, tol, f, inputs, n, 2),
        "batched_in_process_viscous_ip": batched_seconds(*viscous, n, 1),
    }
    per_variant = {
        "loop_direct": loop_seconds(params, tol, f, inputs, subsample, "direct"),
        "loop_modal": loop_seconds(params, tol, f, inputs, subsample, "auto"),
        "python_control": control_seconds(
            variant_matrices(plan_of(*viscous), viscous[1], control_subsample), f),
    }
    for key, value in per_variant.items():
        seconds[key + "_extrapolated"] = value * n
    reference = seconds["batched_in_process"]
    ratios = {k: v / reference for k, v in seconds.items()}
    ratios["python_control_vs_batched_viscous_ip"] = (
        seconds["python_control_extrapolated"] / seconds["batched_in_process_viscous_ip"])
    return {
        "variants": n, "points": points, "keys": len(tol.keys),
        "grid": f"geomspace({f[0]:g} Hz, {f[-1]:g} Hz, {points}), full 6x6",
        "seconds": seconds,
        "seconds_per_variant_measured": per_variant,
        "subsample": {"loop": subsample, "python_control": control_subsample},
        "ratio_to_batched_in_process": ratios,
        "microseconds_per_point_batched": reference / (n * points) * 1e6,
        "max_rel_error_vs_per_variant": accuracy(params, tol, f, min(subsample, 8)),
        "machine": machine(),
        "load_average_1min": [load_before, os.getloadavg()[0]],
    }


def table(result: dict) -> str:
    s, r = result["seconds"], result["ratio_to_batched_in_process"]
    sub = result["subsample"]
    load = result["load_average_1min"]
    rows = [
        ("hamsas montecarlo, in process", "batched_in_process", "measured"),
        ("hamsas montecarlo, 2 processes", "batched_2_processes", "measured"),
        ("hamsas montecarlo, viscous IP", "batched_in_process_viscous_ip", "measured"),
        ("per-variant loop, direct solve", "loop_direct_extrapolated",
         f"{sub['loop']} variants, x{result['variants'] // sub['loop']}"),
        ("per-variant loop, modal solve", "loop_modal_extrapolated",
         f"{sub['loop']} variants, x{result['variants'] // sub['loop']}"),
        ("python-control (viscous IP)", "python_control_extrapolated",
         f"{sub['python_control']} variants, x{result['variants'] // sub['python_control']}"),
    ]
    lines = [f"machine: {result['machine']}",
             f"1-min load average before/after: {load[0]:.2f} / {load[1]:.2f} (2 cores shared "
             "with other jobs: timings are noisy)",
             f"{result['variants']} variants x {result['grid']}, {result['keys']} tolerance keys",
             "",
             f"{'method':<34} | {'time [s]':>9} | {'x batched':>9} | how",
             "-" * 80]
    for label, key, how in rows:
        lines.append(f"{label:<34} | {s[key]:>9.2f} | {r[key]:>9.1f} | {how}")
    lines += ["",
              f"batched: {result['microseconds_per_point_batched']:.2f} us per variant and "
              "frequency, everything included (sampling, construction, eig, response, "
              "reductions)",
              f"python-control vs the batched run on the same viscous-IP model: "
              f"x{r['python_control_vs_batched_viscous_ip']:.0f}",
              f"max rel. error, batched vs per-variant transmissibility: "
              f"{result['max_rel_error_vs_per_variant']:.1e} (per frequency and DOF, over the "
              "row's largest |T|)"]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    parser.add_argument("--variants", type=int, default=10_000)
    parser.add_argument("--points", type=int, default=1_000)
    parser.add_argument("--subsample", type=int, default=20,
                        help="variants timed in the per-variant loops")
    parser.add_argument("--control-subsample", type=int, default=5,
                        help="variants timed with python-control")
    args = parser.parse_args(argv)
    result = run(args.variants, args.points, args.subsample, args.control_subsample)
    print(json.dumps(result, indent=2) if args.json else table(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
