"""Start-up of the ``hamsas`` command against the imports it cannot avoid, side by side.

Runs each command as a fresh process, interleaved (one of each per round, so a change of the
machine's load hits all of them alike), and prints the median wall time of each and its
ratio to ``python -c "import numpy"``. Issue 19's bounds: ``hamsas --help`` at most 2.5x,
``hamsas modes`` at most 4x (numpy, scipy.linalg, pydantic and yaml alone are about 3x).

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
import statistics
import subprocess
import sys
import time
from pathlib import Path

PYTHON = sys.executable
HAMSAS = str(Path(PYTHON).parent / "hamsas")
COMMANDS = {
    'python -c "import numpy"': [PYTHON, "-c", "import numpy"],
    'python -c "import numpy, scipy.linalg, pydantic, yaml"':
        [PYTHON, "-c", "import numpy, scipy.linalg, pydantic, yaml"],
    "hamsas --help": [HAMSAS, "--help"],
    "hamsas modes": [HAMSAS, "modes"],
}
BOUNDS = {"hamsas --help": 2.5, "hamsas modes": 4.0}


ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
"""The commands' environment: with bytecode caches, as a user's installation has them
(the warm-up run writes them; without, every start compiles hamsas from source)."""


def wall_time(argv: list[str]) -> float:
    """Seconds from start to exit of one run of ``argv`` (its output discarded)."""
    start = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True,
                   env=dict(ENV, MPLBACKEND="Agg"))
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--json", action="store_true", help="JSON on stdout")
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    for argv in COMMANDS.values():  # warm the file cache once
        wall_time(argv)
    times: dict[str, list[float]] = {name: [] for name in COMMANDS}
    for _ in range(args.rounds):
        for name, argv in COMMANDS.items():
            times[name].append(wall_time(argv))
    load_after = os.getloadavg()[0]
    median = {name: statistics.median(t) for name, t in times.items()}
    unit = median['python -c "import numpy"']
    rows = [{"command": name, "median_s": median[name], "min_s": min(times[name]),
             "ratio": median[name] / unit, "bound": BOUNDS.get(name)} for name in COMMANDS]
    machine = {"machine": platform.machine(), "cpus": os.cpu_count(),
               "python": platform.python_version(), "rounds": args.rounds,
               "load_before": load_before, "load_after": load_after}
    if args.json:
        print(json.dumps({"machine": machine, "rows": rows}, indent=1))
        return
    print(f"{machine['machine']}, {machine['cpus']} CPUs, Python {machine['python']}, "
          f"{args.rounds} rounds, load average {load_before:.2f} -> {load_after:.2f}")
    print(f"{'command':<56} | median [s] |  min [s] | x numpy | bound")
    for r in rows:
        bound = f"{r['bound']:.1f}x" if r["bound"] else ""
        print(f"{r['command']:<56} | {r['median_s']:10.3f} | {r['min_s']:8.3f} | "
              f"{r['ratio']:7.2f} | {bound}")


if __name__ == "__main__":
    main()
