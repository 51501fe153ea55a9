"""Memory limits: how much a command may allocate, and the one-line refusal above it.

A command estimates its peak memory before it allocates (the estimators live next to the
computations they estimate: :func:`hamsas_cli.solve.transmissibility.transmissibility_memory_bytes`,
:func:`hamsas_cli.noise.budget.noise_budget_memory_bytes`,
:func:`hamsas_cli.studies.sweep.sweep_memory_bytes`,
:func:`hamsas_cli.studies.damp.damp_memory_bytes`,
:func:`hamsas_cli.montecarlo.study.montecarlo_memory_bytes`) and calls
:func:`require_memory` with the limit: ``--max-memory`` (:func:`parse_memory`), by default
half of the memory the machine has available (:func:`default_memory_limit_bytes`).
docs/reliability.md, "Memory limits".
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path

from hamsas_cli.errors import ConfigError

MEMINFO = Path("/proc/meminfo")
CGROUP = Path("/sys/fs/cgroup")

#: Multiplier of each unit ``parse_memory`` accepts (lower case): SI decimal and IEC binary.
UNITS: dict[str, int] = {
    "": 1, "b": 1,
    "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12,
    "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40,
}

_MEMORY = re.compile(r"\s*([0-9]*\.?[0-9]+(?:[eE][+-]?[0-9]+)?)\s*([A-Za-z]*)\s*")

RUN_BYTES = 200 * 10**6
"""What every command grows by beyond its start-up whatever its size [bytes], added to each
estimate by :func:`require_memory`: the late imports (scipy, matplotlib, h5py, control) and
drawing the figures. The growth of the maximum resident size beyond start-up of the
smallest runs measured 114 MB (sweep) to 197 MB (transmissibility), the intercept of two
sizes of each command; re-measure: ``python benchmarks/bench_memory.py``
(docs/reliability.md, "Memory limits")."""

DEFAULT_FRACTION = 0.5
"""The default limit as a fraction of the available memory: what is left covers the
interpreter, the other programs, and an estimate that is low by up to a factor 2
(tests/test_memory.py holds the estimators to that)."""


def _cgroup_available_bytes() -> int | None:
    """What the cgroup v2 limit of this process still allows [bytes], None if unlimited."""
    try:
        limit = (CGROUP / "memory.max").read_text().strip()
        used = (CGROUP / "memory.current").read_text().strip()
    except OSError:
        return None
    if limit == "max" or not limit.isdigit() or not used.isdigit():
        return None
    return max(int(limit) - int(used), 0)


def available_memory_bytes() -> int:
    """Memory this process can still take without swapping [bytes].

    ``MemAvailable`` of ``/proc/meminfo`` (the kernel's estimate, page cache included),
    else ``os.sysconf`` free pages; the smaller one if a cgroup (container) limit is lower.
    """
    available = None
    try:
        for line in MEMINFO.read_text().splitlines():
            if line.startswith("MemAvailable:"):
                available = int(line.split()[1]) * 1024  # the file says kB: KiB
                break
    except (OSError, ValueError, IndexError):
        available = None
    if available is None:
        available = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    cgroup = _cgroup_available_bytes()
    return available if cgroup is None else min(available, cgroup)


def default_memory_limit_bytes() -> int:
    """The default ``--max-memory`` [bytes]: :data:`DEFAULT_FRACTION` of the available
    memory (:func:`available_memory_bytes`)."""
    return int(DEFAULT_FRACTION * available_memory_bytes())


def format_count(n: float) -> str:
    """A count or size of any magnitude, three significant digits: ``2e+04``, ``9.22e+18``,
    also for an integer past the float range (a product of sweep axes), which ``:g`` and
    ``str`` cannot show."""
    if n < 1e15:
        return f"{n:.3g}"
    exponent = math.floor(math.log10(n))  # exact enough for any int (math.log10 takes them)
    return f"{n / 10**exponent:.3g}e+{exponent}"


def format_bytes(n: float) -> str:
    """``19.2 GB``: three significant digits in SI units (1 GB = 1e9 bytes)."""
    if n >= 1e15:
        return f"{format_count(n)} B"
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n:.0f} B"


def parse_memory(text: str) -> int:
    """A memory size [bytes] from ``"2GB"``, ``"500MiB"``, ``"1.5 gb"``, ``"1e9"`` (bytes).

    Units (case-insensitive): B, kB, MB, GB, TB (powers of 1000) and KiB, MiB, GiB, TiB
    (powers of 1024); a bare number is bytes.

    Raises
    ------
    ConfigError
        One line, for anything else: no number, an unknown unit, zero, a value that is
        not finite or below one byte.
    """
    match = _MEMORY.fullmatch(str(text))
    unit = match.group(2).lower() if match else None
    expected = ("expected a size such as 2GB, 500MiB or 1e9 (bytes); units B, kB, MB, GB, "
                "TB, KiB, MiB, GiB, TiB")
    if match is None or unit not in UNITS:
        raise ConfigError(f"--max-memory = {str(text)[:40]!r}: {expected}")
    value = float(match.group(1)) * UNITS[unit]
    if not math.isfinite(value) or value < 1:
        raise ConfigError(f"--max-memory = {str(text)[:40]!r}: {expected}, at least 1 byte")
    return int(value)


def require_memory(what: str, needed_bytes: int, limit_bytes: int,
                   remedy: str = "a smaller problem") -> None:
    """Refuse, in one line, a computation whose estimated peak exceeds the limit.

    Parameters
    ----------
    what : str
        What needs it, with its sizes: ``"transmissibility: 1e+08 points x 2 variants"``.
    needed_bytes : int
        The estimate [bytes] of the computation (its estimator); :data:`RUN_BYTES` is
        added, so the total compares with the growth beyond the process's start-up.
    limit_bytes : int
        The limit [bytes]: ``--max-memory``, or :func:`default_memory_limit_bytes`.
    remedy : str
        What makes it smaller (``"fewer --points"``).

    Raises
    ------
    ConfigError
        ``transmissibility: 1e+08 points x 2 variants need ~19.2 GB; the limit is 3.9 GB
        (--max-memory): fewer --points, or raise --max-memory``.
    """
    needed_bytes = int(needed_bytes) + RUN_BYTES
    if needed_bytes > limit_bytes:
        raise ConfigError(f"{what} need ~{format_bytes(needed_bytes)}; the limit is "
                          f"{format_bytes(limit_bytes)} (--max-memory): {remedy}, or raise "
                          "--max-memory")
