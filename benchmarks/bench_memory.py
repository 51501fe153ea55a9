"""Peak memory of each writing command against its ``--max-memory`` estimate.

The convention (docs/reliability.md, "Memory limits"): a command's peak is the growth of
the process's maximum resident size beyond its start-up, that is its high-water mark
(``VmHWM`` of ``/proc/self/status``, Linux) at the end of the command minus the same once
the CLI is imported and before the command runs. Not ``ru_maxrss``: Linux carries the
parent's over ``exec``, so a child of a large process (pytest) would show no growth.
The estimate is what the command prints when it refuses (``need ~X``), taken from the same
arguments with ``--max-memory 1``. Each case runs in a fresh process, one at a time.

    python benchmarks/bench_memory.py                # the table, every command
    python benchmarks/bench_memory.py --only noise   # one command's sizes
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

PROBE = r"""
import json, os, sys
def hwm():  # this process's own high-water mark [kB]; ru_maxrss keeps the parent's over exec
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmHWM:"))
from hamsas_cli.cli import root
start = hwm()
code = root.app(sys.argv[1:], standalone_mode=False)
print(json.dumps({"growth": 1024 * (hwm() - start), "code": code}), flush=True)
os._exit(0)  # as the hamsas script ends (hamsas_cli.cli._leave): no interpreter shutdown
"""
"""The measured run: ``hamsas``'s start-up, its command, the growth as JSON. It ends as the
script does, without the interpreter's shutdown (its garbage collections over every
module's objects took 0.15-0.3 s of CPU a run, after the measurement)."""

UNITS = {"B": 1, "kB": 1e3, "MB": 1e6, "GB": 1e9, "TB": 1e12}

CASES = {
    "transmissibility": [["transmissibility", "--points", str(n)] for n in (20_000, 80_000)],
    "noise": [["noise", "--set", f"noise.frequency_grid.points={n}"]
              for n in (20_000, 80_000)],
    "tune": [["tune", "--set", f"noise.frequency_grid.points={n}"] for n in (5000, 20_000)],
    "damp": [["damp", "--set", f"noise.frequency_grid.points={n}"] for n in (2000, 8000)],
    "sweep": [["sweep", "--set", f"ip.frequency_hz=0.02:0.04:{k}"] for k in (20, 80)],
    # one process: RUSAGE_SELF does not see a pool's workers (WORKER_PROCESS_BYTES each)
    "montecarlo": [["montecarlo", "--workers", "1", *n] for n in (
        ["-n", "2000"], ["-n", "8000"], ["-n", "200", "--points", "20000"],
        ["-n", "200", "--points", "100000"])],
    "statespace": [["statespace"]],
    "synth": [["synth", "--dof", "x", "--points", str(n)] for n in (4000, 20_000)],
    "fit": [["fit", f"m{n}.csv", "--dof", "x"] for n in (4000, 20_000)],
}


def _prepare(args: list[str], folder: str) -> None:
    """A fit's measured file, made by synth in ``folder`` (``m<points>.csv``)."""
    if args[0] == "fit":
        points = args[1][1:-4]
        subprocess.run([sys.executable, "-m", "hamsas_cli", "synth", "--dof", "x", "--points",
                        points, "-o", args[1]], check=True, capture_output=True, env=_env(),
                       cwd=folder)


def _env() -> dict[str, str]:
    return {**os.environ, "HAMSAS_NO_PROGRESS": "1", "MPLBACKEND": "Agg"}


def stated_bytes(output: str) -> float:
    """The estimate [bytes] in a refusal's ``need ~X``."""
    found = re.search(r"need ~([0-9.e+]+) (B|kB|MB|GB|TB)", output)
    if not found:
        raise RuntimeError(f"no estimate in {output!r}")
    return float(found.group(1)) * UNITS[found.group(2)]


def estimate_bytes(args: list[str], folder: str) -> float:
    """The estimate [bytes] the command states when ``--max-memory 1`` refuses it."""
    run = subprocess.run([sys.executable, "-m", "hamsas_cli", *args, "--max-memory", "1",
                          "--out", os.path.join(folder, "refused")],
                         capture_output=True, text=True, env=_env(), cwd=folder)
    if run.returncode != 2:
        raise RuntimeError(f"{args}: exit {run.returncode}, expected 2 (refused)")
    return stated_bytes(run.stdout + run.stderr)


def growth_bytes(args: list[str], folder: str) -> int:
    """The growth [bytes] of the maximum resident size beyond start-up while ``args`` run."""
    run = subprocess.run([sys.executable, "-c", PROBE, *args, "--max-memory", "1TB",
                          "--out", os.path.join(folder, "run")],
                         capture_output=True, text=True, env=_env(), cwd=folder)
    last = run.stdout.strip().splitlines()[-1] if run.stdout.strip() else ""
    if run.returncode != 0 or not last.startswith("{") or json.loads(last)["code"]:
        raise RuntimeError(f"{args}: exit {run.returncode}: {run.stdout[-300:]}"
                           f"{run.stderr[-300:]}")
    return json.loads(last)["growth"]


def measure(args: list[str], estimate=estimate_bytes, prepare=_prepare) -> tuple[float, int]:
    """(estimate, measured growth) [bytes] of one command line, each in a fresh folder;
    ``estimate(args, folder)`` may refuse the command some other way (in-process), and
    ``prepare(args, folder)`` make its input files another way. The input is made once
    and copied to the second folder (a fit's measured file: one synth, not two)."""
    with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
        prepare(args, a)
        for name in os.listdir(a):
            shutil.copy(os.path.join(a, name), b)
        return estimate(args, a), growth_bytes(args, b)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", choices=sorted(CASES))
    parser.add_argument("--json", action="store_true")
    options = parser.parse_args()
    rows = []
    for name, cases in CASES.items():
        if options.only and name != options.only:
            continue
        for args in cases:
            estimate, growth = measure(args)
            rows.append({"args": " ".join(args), "estimate": estimate, "growth": growth,
                         "growth_over_estimate": growth / estimate})
            if not options.json:
                print(f"{' '.join(args):<60} estimate {estimate / 1e6:9.1f} MB  "
                      f"growth {growth / 1e6:9.1f} MB  ratio {growth / estimate:5.2f}",
                      flush=True)
    if options.json:
        print(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
