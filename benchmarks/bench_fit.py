"""Benchmark of ``hamsas fit``: the whole loop on 600 points, per DOF and effect.

For each case a synthetic measurement (``hamsas synth`` defaults: 600 points,
0.01-100 Hz, 0.2 dB / 1 deg, floor -110 dB, seed fixed) is fitted by the whole ``hamsas
fit`` command in a fresh process (import, read, baseline and model forms, residual, every
candidate, up to two effects, write fit.json, fit.h5, fit.png, fitted.yaml)::

    python benchmarks/bench_fit.py            # table on stdout
    python benchmarks/bench_fit.py --json     # the same as JSON
    python benchmarks/bench_fit.py --command "python -c '...'"   # another version's CLI
    python benchmarks/bench_fit.py --in-process   # fit_measurement alone, no CLI
    python benchmarks/bench_fit.py --only set --repeats 1   # the set case alone

The set case: the six diagonal measurements of one isolator (600 points each, one truth:
the baseline with each DOF's knobs in turn perturbed as ``hamsas synth --perturb 0.1``
does, so a knob two DOFs share is drawn once per DOF in turn, no effect), fitted jointly
(``hamsas fit SET.yaml``) against the six files fitted one after another (``hamsas fit
FILE --dof D``), each a fresh process, in this run; the ratio is joint / sum of singles,
in wall time and in CPU time (user + system of the command and the workers it forks: on a
shared machine the CPU ratio is the one to compare, the wall one moves with the load).

Timings are wall-clock medians of ``--repeats`` runs on this machine (2 cores shared).
``--in-process`` times ``fit_measurement`` in this process (its two forked workers
included; the forward model's caches emptied before each fit, as in a fresh command),
without the command's imports, files and figure; another version's, with ``PYTHONPATH``
pointing at it.
``noise dB`` is the error the true model itself scores on the same data (same weights).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hamsas_cli.config.parameters import load_config
from hamsas_cli.fit import forward
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect
from hamsas_cli.io.measured import write_csv

CASES = [("z", "none"), ("z", "hysteretic_damping"), ("z", "little_pendulum_vertical"),
         ("x", "none"), ("x", "internal_resonance"), ("x", "tilt_coupling")]
POINTS = int(os.environ.get("HAMSAS_BENCH_FIT_POINTS", "600"))
"""Points of each measurement: 600 as ``hamsas synth`` makes them. ``HAMSAS_BENCH_FIT_POINTS``
sets fewer (tests/test_docs_commands.py runs this script with 100: that it runs, not how fast)."""
SET_DOFS = ("x", "y", "z", "rx", "ry", "rz")


def synthetic(params, dof: str, effect: str, seed: int, with_truth: bool = False):
    rng = np.random.default_rng(seed)
    true, f_ip, _ = perturbed(params, 0.03, dof, rng, 0.1)
    if effect != "none":
        true = with_default_effect(true, dof, effect)
    f = np.geomspace(0.01, 100, POINTS)
    data = synthesize(true, f_ip, f, dof, NoiseModel(), rng)
    return (data, true, f_ip) if with_truth else data


def set_files(params, folder: Path, seed: int) -> Path:
    """The six diagonal measurements of one perturbed isolator and their SET.yaml."""
    rng = np.random.default_rng(seed)
    true, f_ip = params, 0.03
    for dof in SET_DOFS:  # one truth: each DOF's knobs perturbed in turn
        true, f_ip, _ = perturbed(true, f_ip, dof, rng, 0.1)
    f = np.geomspace(0.01, 100, POINTS)
    lines = ["measurements:"]
    for dof in SET_DOFS:
        write_csv(folder / f"{dof}.csv", synthesize(true, f_ip, f, dof, NoiseModel(), rng),
                  [f"dof: {dof}"])
        lines += [f"  - file: {dof}.csv", f"    dof: {dof}"]
    path = folder / "set.yaml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _children_cpu_s() -> float:
    """User + system CPU time of every finished child process of this one (and theirs) [s]."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(command: list[str]) -> tuple[float, float]:
    """Wall time and CPU time (user + system, its forked workers included) of one
    ``hamsas`` command in a fresh process [s]."""
    t, cpu = time.perf_counter(), _children_cpu_s()
    subprocess.run(command, check=True, capture_output=True,
                   env={**os.environ, "MPLBACKEND": "Agg"})
    return time.perf_counter() - t, _children_cpu_s() - cpu


def set_case(params, command: list[str], repeats: int, folder: Path) -> dict:
    """The joint fit of the six diagonals against the six single fits one after another."""
    path = set_files(params, folder, len(CASES))
    joint, singles = [], []
    for k in range(repeats):
        out = folder / f"joint_{k}"
        joint.append(timed([*command, "fit", "configs/baseline.yaml", str(path),
                            "--out", str(out)]))
        each = [timed([*command, "fit", "configs/baseline.yaml", str(folder / f"{dof}.csv"),
                       "--dof", dof, "--out", str(folder / f"single_{dof}_{k}")])
                for dof in SET_DOFS]
        singles.append(tuple(map(sum, zip(*each, strict=True))))
    report = json.loads((out / "fit.json").read_text())
    (joint_s, joint_cpu), (singles_s, singles_cpu) = (
        tuple(statistics.median(t[i] for t in times) for i in (0, 1))
        for times in (joint, singles))
    return {"measurements": len(SET_DOFS), "points_each": POINTS,
            "verdict": report["verdict"], "effects_found": report["effect_labels"],
            "joint_s": round(joint_s, 2), "six_singles_s": round(singles_s, 2),
            "ratio": round(joint_s / singles_s, 3),
            "joint_cpu_s": round(joint_cpu, 2), "six_singles_cpu_s": round(singles_cpu, 2),
            "cpu_ratio": round(joint_cpu / singles_cpu, 3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--in-process", action="store_true",
                        help="time fit_measurement here instead of the whole command")
    parser.add_argument("--command", default=str(Path(sys.executable).with_name("hamsas")),
                        help="the hamsas command to time (e.g. an older checkout's: "
                        "'python -c \"import sys; sys.path.insert(0, DIR); from "
                        "hamsas_cli.cli import main; main()\"')")
    parser.add_argument("--only", choices=("single", "set"), default=None,
                        help="the single cases or the set case alone (default: both)")
    args = parser.parse_args()
    params = load_config()
    command = shlex.split(args.command)
    rows, joint = [], None
    with tempfile.TemporaryDirectory() as tmp:
        if args.only != "single" and not args.in_process:
            joint = set_case(params, command, args.repeats, Path(tmp))
        for seed, (dof, effect) in enumerate(CASES if args.only != "set" else ()):
            m = synthetic(params, dof, effect, seed)
            csv = Path(tmp) / f"{dof}_{effect}.csv"
            write_csv(csv, m)
            times = []
            for k in range(args.repeats):
                out = Path(tmp) / f"out_{seed}_{k}"
                t = time.perf_counter()
                if args.in_process:  # from empty caches, as a fresh command starts
                    for name in dir(forward):
                        if name.endswith("_CACHE"):
                            getattr(forward, name).clear()
                    result = fit_measurement(Model(params, 0.03), m)
                else:
                    subprocess.run([*command, "fit", "configs/baseline.yaml", str(csv),
                                    "--dof", dof, "--out", str(out)], check=True,
                                   capture_output=True, env={**os.environ, "MPLBACKEND": "Agg"})
                times.append(time.perf_counter() - t)
            report = ({"verdict": result.verdict, "baseline_error_db": result.baseline.error_db,
                       "final_error_db": result.final.error_db,
                       "effects": [e.kind for e in result.final.effects]}
                      if args.in_process else json.loads((out / "fit.json").read_text()))
            rows.append({"dof": dof, "effect_in_data": effect,
                         "verdict": report.get("verdict", "(none)"),
                         "effects_found": report["effects"],
                         "baseline_error_db": round(report["baseline_error_db"], 3),
                         "final_error_db": round(report["final_error_db"], 3),
                         "fit_s": round(statistics.median(times), 2)})
    median = statistics.median(r["fit_s"] for r in rows) if rows else None
    report = {"points": POINTS, "machine": f"{platform.processor() or platform.machine()}, "
              f"{os.cpu_count()} cores", "python": platform.python_version(),
              "command": "in process" if args.in_process else args.command, "cases": rows,
              "median_fit_s": median, "set": joint,
              "load_average": os.getloadavg()[0]}
    if args.json:
        print(json.dumps(report, indent=2))
        return
    what = "fit_measurement in process" if args.in_process else "hamsas fit end to end"
    print(f"{what} on {POINTS} points ({report['machine']}, Python "
          f"{report['python']}); median of {args.repeats} runs per case")
    if joint is not None:
        print(f"set of {joint['measurements']} diagonals x {POINTS} points: joint "
              f"{joint['joint_s']:.2f} s ({joint['verdict']}), six single fits one after "
              f"another {joint['six_singles_s']:.2f} s, joint / sum of singles "
              f"{joint['ratio']:.2f}; CPU (user + system) {joint['joint_cpu_s']:.2f} s against "
              f"{joint['six_singles_cpu_s']:.2f} s, ratio {joint['cpu_ratio']:.2f}")
    if not rows:
        return
    print(f"{'dof':<4} {'effect in data':<26} {'verdict':<20} {'found':<30} {'error dB':>16} "
          f"{'fit s':>6}")
    for r in rows:
        found = ", ".join(r["effects_found"]) or "none"
        err = f"{r['baseline_error_db']:.3g} -> {r['final_error_db']:.3g}"
        print(f"{r['dof']:<4} {r['effect_in_data']:<26} {r['verdict']:<20} {found:<30} "
              f"{err:>16} {r['fit_s']:>6.2f}")
    print(f"median over the cases: {median:.2f} s")


if __name__ == "__main__":
    main()
