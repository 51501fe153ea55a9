"""Start-up of the ``hamsas`` command against the imports it cannot avoid, side by side.

Runs each command as a fresh process, interleaved (one of each per round, so a change of the
machine's load hits all of them alike), and prints the median wall time and CPU time (user +
system) of each and their ratios to ``python -c "import numpy"``. Issue 19's bounds:
``hamsas --help`` at most 2.5x, ``hamsas modes`` at most 4x. The second line is what
``hamsas modes`` cannot do without: numpy, yaml, typer and pydantic's models (``import
pydantic`` alone defers them); it needs no scipy (``tests/test_startup.py``).

    python benchmarks/bench_startup.py               # table, 15 rounds
    python benchmarks/bench_startup.py --rounds 30 --json

The interpreter is this one (the activated venv's); ``hamsas`` is the script beside it.
What a command imports: ``python -X importtime -m hamsas_cli --help``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

PYTHON = sys.executable
HAMSAS = str(Path(PYTHON).parent / "hamsas")
COMMANDS = {
    'python -c "import numpy"': [PYTHON, "-c", "import numpy"],
    'python -c "import numpy, yaml, typer; from pydantic import BaseModel"':
        [PYTHON, "-c", "import numpy, yaml, typer; from pydantic import BaseModel"],
    "hamsas --help": [HAMSAS, "--help"],
    "hamsas modes": [HAMSAS, "modes"],
}
BOUNDS = {"hamsas --help": 2.5, "hamsas modes": 4.0}


ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
"""The commands' environment: with bytecode caches, as a user's installation has them
(the warm-up run writes them; without, every start compiles hamsas from source)."""


def run_times(argv: list[str]) -> tuple[float, float]:
    """(wall, CPU) seconds of one run of ``argv`` (output discarded). CPU = user + system
    of the child: what the start-up costs, less sensitive to a busy machine than the wall."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True,
                   env=dict(ENV, MPLBACKEND="Agg"))
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--json", action="store_true", help="JSON on stdout")
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    for argv in COMMANDS.values():  # warm the file cache (and write the bytecode) once
        run_times(argv)
    wall: dict[str, list[float]] = {name: [] for name in COMMANDS}
    cpu: dict[str, list[float]] = {name: [] for name in COMMANDS}
    for _ in range(args.rounds):
        for name, argv in COMMANDS.items():
            w, c = run_times(argv)
            wall[name].append(w)
            cpu[name].append(c)
    load_after = os.getloadavg()[0]
    numpy = 'python -c "import numpy"'
    rows = [{"command": name, "median_s": statistics.median(wall[name]),
             "min_s": min(wall[name]), "cpu_s": statistics.median(cpu[name]),
             "ratio": statistics.median(wall[name]) / statistics.median(wall[numpy]),
             "cpu_ratio": statistics.median(cpu[name]) / statistics.median(cpu[numpy]),
             "bound": BOUNDS.get(name)} for name in COMMANDS]
    machine = {"machine": platform.machine(), "cpus": os.cpu_count(),
               "python": platform.python_version(), "rounds": args.rounds,
               "load_before": load_before, "load_after": load_after}
    if args.json:
        print(json.dumps({"machine": machine, "rows": rows}, indent=1))
        return
    print(f"{machine['machine']}, {machine['cpus']} CPUs, Python {machine['python']}, "
          f"{args.rounds} rounds, load average {load_before:.2f} -> {load_after:.2f}")
    width = max(map(len, COMMANDS))
    print(f"{'command':<{width}} | wall [s] | x numpy | CPU [s] | x numpy | bound")
    for r in rows:
        bound = f"{r['bound']:.1f}x" if r["bound"] else ""
        print(f"{r['command']:<{width}} | {r['median_s']:8.3f} | {r['ratio']:7.2f} | "
              f"{r['cpu_s']:7.3f} | {r['cpu_ratio']:7.2f} | {bound}")


if __name__ == "__main__":
    main()
