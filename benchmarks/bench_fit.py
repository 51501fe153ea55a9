"""Benchmark of ``hamsas fit``: the whole loop on 600 points, per DOF and effect.

For each case a synthetic measurement (``hamsas synth`` defaults: 600 points,
0.01-100 Hz, 0.2 dB / 1 deg, floor -110 dB, seed fixed) is fitted by the library call
``fit_measurement`` (baseline fit, residual, every candidate, up to two effects) and, once,
by the ``hamsas fit`` command in a fresh process (import, read, fit, write fit.json, fit.h5,
fit.png, fitted.yaml)::

    python benchmarks/bench_fit.py            # table on stdout
    python benchmarks/bench_fit.py --json     # the same as JSON

Timings are wall-clock medians of ``--repeats`` runs on this machine (2 cores shared).
``noise dB`` is the error the true model itself scores on the same data (same weights).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hamsas_cli.config.parameters import load_config
from hamsas_cli.fit.fitter import DB_PER_NEPER, fit_measurement
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect
from hamsas_cli.io.measured import write_csv

CASES = [("z", "none"), ("z", "hysteretic_damping"), ("z", "little_pendulum_vertical"),
         ("x", "none"), ("x", "internal_resonance"), ("x", "tilt_coupling")]
POINTS = 600


def synthetic(params, dof: str, effect: str, seed: int, with_truth: bool = False):
    rng = np.random.default_rng(seed)
    true, f_ip, _ = perturbed(params, 0.03, dof, rng, 0.1)
    if effect != "none":
        true = with_default_effect(true, dof, effect)
    f = np.geomspace(0.01, 100, POINTS)
    data = synthesize(true, f_ip, f, dof, NoiseModel(), rng)
    return (data, true, f_ip) if with_truth else data


def noise_level_db(result, data, true, f_ip) -> float:
    """The true model's error on the same data with the fitter's weights: the noise level."""
    r = np.log(data.values / measured_response(true, f_ip, data.frequency_hz, data.dof))
    w = 1 / result.sigma**2
    return float(np.sqrt(np.sum(w * (DB_PER_NEPER * r.real) ** 2) / np.sum(w)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    params = load_config()
    rows = []
    for seed, (dof, effect) in enumerate(CASES):
        m, true, f_ip = synthetic(params, dof, effect, seed, with_truth=True)
        times = []
        for _ in range(args.repeats):
            t = time.perf_counter()
            result = fit_measurement(params, 0.03, m)
            times.append(time.perf_counter() - t)
        rows.append({"dof": dof, "effect_in_data": effect,
                     "effects_found": list(result.effects),
                     "baseline_error_db": round(result.baseline.error_db, 3),
                     "final_error_db": round(result.final.error_db, 3),
                     "noise_level_db": round(noise_level_db(result, m, true, f_ip), 3),
                     "fit_s": round(statistics.median(times), 2)})
    with tempfile.TemporaryDirectory() as tmp:
        csv = Path(tmp) / "x.csv"
        write_csv(csv, synthetic(params, "x", "tilt_coupling", 99))
        hamsas = Path(sys.executable).with_name("hamsas")
        t = time.perf_counter()
        subprocess.run([str(hamsas), "fit", "configs/baseline.yaml", str(csv), "--dof", "x",
                        "--out", str(Path(tmp) / "out")], check=True, capture_output=True,
                       env={**os.environ, "MPLBACKEND": "Agg"})
        cli_s = time.perf_counter() - t
    report = {"points": POINTS, "machine": f"{platform.processor() or platform.machine()}, "
              f"{os.cpu_count()} cores", "python": platform.python_version(),
              "cases": rows, "cli_end_to_end_s": round(cli_s, 2)}
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"hamsas fit on {POINTS} points ({report['machine']}, Python {report['python']})")
    print(f"{'dof':<4} {'effect in data':<26} {'found':<36} {'error dB':>16} {'noise dB':>8} "
          f"{'fit s':>6}")
    for r in rows:
        found = ", ".join(r["effects_found"]) or "none"
        err = f"{r['baseline_error_db']:.3g} -> {r['final_error_db']:.3g}"
        print(f"{r['dof']:<4} {r['effect_in_data']:<26} {found:<36} {err:>16} "
              f"{r['noise_level_db']:>8.3g} {r['fit_s']:>6.2f}")
    print(f"hamsas fit command end to end (x, tilt_coupling, files and PNG): {cli_s:.2f} s")


if __name__ == "__main__":
    main()
