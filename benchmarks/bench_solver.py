"""Solver benchmark: python-control vs the batched direct solve vs hamsas' default solver.

Full 6x6 ground-to-table response of the baseline model (12 free DOF, 24 states) on a
log grid 1 mHz - 1 kHz of N = 1e3, 1e4, 1e5 points, all in one process::

    python benchmarks/bench_solver.py            # table on stdout
    python benchmarks/bench_solver.py --json     # the same as JSON on stdout

Timings are medians of a few repeats, end to end: ``transmissibility(model, f)`` includes
the modal decomposition, ``StateSpace.frequency_response`` is timed alone (the realisation
is built once, outside). python-control needs a real state matrix, so it runs on the
baseline with a viscous IP (``ip.damping.type=viscous``, same 24 states); the default
solver is timed on that model too, and the speed-up is taken on the same model. Errors are
against the direct solve (see ``row_error``), on the baseline (hysteretic IP, little-pendulum
modes at Q ~ 2.6e4) and on a Q = 5e4 variant.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable

import control
import numpy as np

from hamsas_cli.config.parameters import load_config
from hamsas_cli.model.assembly import Model, assemble
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import (
    direct_response,
    off_resonance,
    resonance_points,
    transmissibility,
)

SIZES = tuple(int(n) for n in
              os.environ.get("HAMSAS_BENCH_SOLVER_SIZES", "1000,10000,100000").split(","))
"""Grid sizes N [points]; ``HAMSAS_BENCH_SOLVER_SIZES=500,1000`` sets others
(tests/test_docs_commands.py runs this script so: that it runs, not how fast)."""
FMIN_HZ, FMAX_HZ = 1e-3, 1e3
IP_FREQUENCY_HZ = 0.03


def repeats(n: int, solver: str) -> int:
    """Few repeats where one run takes seconds (python-control, direct at 1e5 points)."""
    if solver == "default":
        return 15 if n <= 10_000 else 7
    return 5 if n <= 10_000 else 3


def median_seconds(run: Callable[[], object], count: int) -> float:
    times = []
    for _ in range(count):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def state_space(model: Model) -> control.StateSpace:
    """A real realisation of ``T``: p = q + M^-1 M_g g removes the g'' input,
    v = p' + M^-1 (C_g - C P) g the g' input (tests/test_solver.py derives it)."""
    if model.loss.any():
        raise ValueError("python-control takes a real A: the model must have no hysteretic loss")
    f, g = model.free, model.ground
    m, c, k = model.mass[f, f], model.damping[f, f], model.stiffness[f, f]
    m_g, c_g, k_g = model.mass[f, g], model.damping[f, g], model.stiffness[f, g]
    n = model.n_free
    m_inv = np.linalg.inv(m)
    p = m_inv @ m_g
    e = m_inv @ (c_g - c @ p)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-m_inv @ k, -m_inv @ c]])
    b = np.vstack([-e, m_inv @ (c @ e - k_g + k @ p)])
    out = np.hstack([model.output[:, f], np.zeros((6, n))])
    d = model.output[:, g] - model.output[:, f] @ p
    return control.ss(a, b, out, d)


def row_error(got: np.ndarray, expected: np.ndarray) -> np.ndarray:
    """Per frequency: the worst table DOF's max |error| over its largest |response|
    (element-wise relative error of the diagonal for the symmetric baseline)."""
    scale = np.abs(expected).max(axis=2)
    return (np.abs(got - expected).max(axis=2) / scale).max(axis=1)


def accuracy(model: Model) -> dict[str, float]:
    """Default solver vs direct: off-peak on 0 Hz + 1e-4 .. 1e4 Hz, and on the peaks."""
    f = np.concatenate([[0.0], np.geomspace(1e-4, 1e4, 20_001)])
    error = row_error(transmissibility(model, f).values, direct_response(model, f))
    peaks = resonance_points(model)
    on_peak = row_error(transmissibility(model, peaks).values, direct_response(model, peaks))
    t0 = transmissibility(model, np.array([0.0])).values[0]
    return {"off_peak": float(error[off_resonance(model, f)].max()),
            "peak": float(max(on_peak.max(), error.max())),
            "dc_minus_identity": float(np.abs(t0 - np.eye(6)).max())}


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as info:
            cpu = next(line.split(":", 1)[1].strip() for line in info
                       if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    try:
        import threadpoolctl
        blas = f"threadpoolctl {threadpoolctl.__version__}"
    except ImportError:
        blas = "no threadpoolctl"
    threads = ", ".join(f"{k}={os.environ[k]}" for k in ("OPENBLAS_NUM_THREADS",
                                                          "OMP_NUM_THREADS") if k in os.environ)
    return (f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}; "
            f"Python {platform.python_version()}, numpy {np.__version__}, "
            f"python-control {control.__version__}"
            f"{' + slycot' if control.exception.slycot_check() else ' (no slycot)'}, {blas}"
            f"{'; ' + threads if threads else ''}")


def run() -> dict:
    load_before = os.getloadavg()[0]
    baseline = assemble(load_config(), IP_FREQUENCY_HZ)
    viscous = assemble(load_config(None, ["ip.damping.type=viscous"]), IP_FREQUENCY_HZ)
    high_q = assemble(load_config(None, ["ip.damping.quality_factor=6"]), IP_FREQUENCY_HZ)
    system = state_space(viscous)
    solver = transmissibility(baseline, np.array([1.0])).solver
    transmissibility(viscous, np.array([1.0]))  # warm-up (imports, BLAS threads)
    times: dict[str, dict[str, float]] = {k: {} for k in
                                          ("python_control", "direct", "default",
                                           "default_viscous_ip")}
    control_error = 0.0
    for n in SIZES:
        f = np.geomspace(FMIN_HZ, FMAX_HZ, n)
        w = 2 * np.pi * f
        key = str(n)
        times["python_control"][key] = median_seconds(
            lambda w=w: system.frequency_response(w), repeats(n, "control"))
        times["direct"][key] = median_seconds(
            lambda f=f: transmissibility(baseline, f, solver="direct"), repeats(n, "direct"))
        times["default"][key] = median_seconds(
            lambda f=f: transmissibility(baseline, f), repeats(n, "default"))
        times["default_viscous_ip"][key] = median_seconds(
            lambda f=f: transmissibility(viscous, f), repeats(n, "default"))
        if n == SIZES[-1]:
            expected = direct_response(viscous, f)
            got = np.moveaxis(system.frequency_response(w).complex, -1, 0)
            control_error = float(row_error(got, expected).max())
    base, q5e4 = accuracy(baseline), accuracy(high_q)
    return {
        "speedup_vs_python_control": {k: times["python_control"][k]
                                      / times["default_viscous_ip"][k] for k in times["direct"]},
        "speedup_vs_direct": {k: times["direct"][k] / times["default"][k]
                              for k in times["direct"]},
        "median_s": times,
        "max_rel_error_off_peak": base["off_peak"],
        "max_rel_error_peak": max(base["peak"], q5e4["peak"]),
        "max_rel_error_peak_baseline": base["peak"],
        "max_rel_error_off_peak_q5e4": q5e4["off_peak"],
        "max_rel_error_peak_q5e4": q5e4["peak"],
        "dc_minus_identity": base["dc_minus_identity"],
        "max_rel_error_python_control": control_error,
        "max_quality_factor": max(m.quality_factor for m in modes(high_q)),
        "solver": solver,
        "machine": machine(),
        "load_average_1min": [load_before, os.getloadavg()[0]],
        "grid": f"geomspace({FMIN_HZ:g} Hz, {FMAX_HZ:g} Hz, N), full 6x6",
        "error_measure": "per frequency and table DOF: max |T - T_direct| over the row's "
                         "largest |T_direct|; off-peak: > 3 half-widths from every mode",
    }


def table(result: dict) -> str:
    t = result["median_s"]
    load = result["load_average_1min"]
    lines = [f"machine: {result['machine']}",
             f"1-min load average before/after: {load[0]:.2f} / {load[1]:.2f} "
             "(other jobs on the machine make the timings noisy)",
             f"grid: {result['grid']}; default solver = {result['solver']}",
             "",
             f"{'N':>7} | {'python-control':>15} | {'direct':>15} | {'default':>15} | "
             f"{'vs control':>10} | {'vs direct':>9}",
             "-" * 87]
    for k in t["direct"]:
        n = int(k)

        def cell(seconds: float, n: int = n) -> str:
            return f"{seconds * 1e3:7.1f} ms {seconds / n * 1e6:4.1f}us"

        lines.append(f"{n:>7} | {cell(t['python_control'][k]):>15} | {cell(t['direct'][k]):>15}"
                     f" | {cell(t['default'][k]):>15} | "
                     f"{result['speedup_vs_python_control'][k]:>9.0f}x | "
                     f"{result['speedup_vs_direct'][k]:>8.0f}x")
    lines += ["",
              "python-control runs on the baseline with a viscous IP (a real A, same 24 states);"
              " 'vs control' divides by the default solver on that same model.",
              f"max rel. error vs direct, default solver: off peak "
              f"{result['max_rel_error_off_peak']:.1e}, on peaks {result['max_rel_error_peak']:.1e}"
              f" (Q up to {result['max_quality_factor']:.2g}); |T(0) - I| "
              f"{result['dc_minus_identity']:.1e}; python-control vs direct "
              f"{result['max_rel_error_python_control']:.1e}",
              f"error measure: {result['error_measure']}"]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = parser.parse_args(argv)
    result = run()
    print(json.dumps(result, indent=2) if args.json else table(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
