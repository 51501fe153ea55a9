"""Every command in README.md and docs/ runs as written, after the README's set-up.

The set-up (README, "Two commands") is ``make venv`` then ``source .venv/bin/activate``: the
virtual environment's ``bin`` first on PATH. These tests run each shell code block of the
Markdown files in a fresh folder holding what a clone holds at its root (``configs/``,
``data/``, ``benchmarks/``, ``tests/``, ``pyproject.toml``; symlinks copied as files), with
this interpreter's ``bin`` folder first on PATH, its commands one after the other (a block's
later commands read what its earlier ones wrote).

Which blocks run: a fence says what it holds. ``bash`` (or ``sh``): every line is a command;
``console``: the lines after ``$ `` are commands and the others their output (an output
starting ``hamsas: error:`` is an expected refusal: exit code 2 and that line's text up to
its first ``(``); ``python`` in README.md: run as a script (the API example, quick);
``text``, ``yaml`` and the other ``python`` blocks are not run. A fence with no language is refused, so every new block
says which it is.

Tiers: a block whose commands are all quick (``hamsas`` with a subcommand in :data:`QUICK`)
runs always. Any other block is marked ``docs_long`` (minutes: solves, fits, benchmarks,
fuzz campaigns) and is deselected by default (pyproject's ``addopts``); **CI runs them with
``pytest -m docs_long tests/test_docs_commands.py``** (``.ci/run``, after ``make test``), each
long count sized down as :data:`SIZED` says (the tier in a few minutes on 2 cores). Commands of the set-up itself
(``make``, ``source .venv/bin/activate``), ``pip install`` (network) and the few listed in
:data:`NOT_RUN` (with the reason) are not run.
"""

from __future__ import annotations

import ast
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")),
        ROOT / "benchmarks" / "README.md"]
COPIED = ("configs", "data", "benchmarks", "tests", "pyproject.toml", "README.md")

#: hamsas subcommands quick enough to run in every `make test` (each about as long as
#: ``hamsas modes``: no figure, no fine grid).
QUICK = {"--help", "modes", "derived", "seed-notes", "config", "coupling"}

#: Commands not run, by a pattern they match -> why.
NOT_RUN = {
    r"^make\b": "the set-up itself (or the whole suite): these tests run in its result",
    r"^source \.venv/bin/activate": "the set-up: PATH is set by the test",
    r"^pip install": "network: installs an optional extra",
    r"--scheduler tcp://host": "needs a Dask cluster at a placeholder address",
    r"HAMSAS_FUZZ_EXAMPLES=2000": "a campaign of hours; its 300-example line runs",
    r"pytest -m docs_long tests/test_docs_commands.py": "these tests themselves",
}

#: Long commands the docs give at their full size, run here at a size the CI tier affords
#: (the whole tier in a few minutes): pattern -> (replacement, why). Only the count changes:
#: the command, its options and the code it runs are as written, and the doc beside it
#: says what the test runs. The full sizes are the optional long runs the docs state.
SIZED = {
    r"HAMSAS_FAMILY_CASES=50\b": ("HAMSAS_FAMILY_CASES=2",
                                  "50 fits take minutes; 2 run the same test"),
    r"HAMSAS_FUZZ_EXAMPLES=300\b": ("HAMSAS_FUZZ_EXAMPLES=30",
                                    "the counts file is written from any number of examples"),
    r"(hamsas montecarlo .*)-n 10000\b": (r"\1-n 1000", "a tenth: the same chunks, bands"),
    r"bench_startup\.py": ("bench_startup.py --rounds 2",
                            "2 rounds (a later --rounds wins): the table, not its medians"),
    r"--rounds 5\b": ("--rounds 2", "as above"),
    r"bench_montecarlo\.py": ("bench_montecarlo.py --variants 500 --subsample 2",
                               "its own quick look, smaller (a later option wins)"),
    r"^(nice )?python benchmarks/bench_fit\.py": (
        r"HAMSAS_BENCH_FIT_POINTS=100 \g<0> --repeats 1",
        "100 points, one run per case (a later --repeats wins)"),
    r"--repeats 3\b": ("--repeats 1", "as above"),
    r"^python benchmarks/bench_solver\.py": (r"HAMSAS_BENCH_SOLVER_SIZES=500,1000 \g<0>",
                                             "two small grids, not 1e3-1e5 points"),
    r"bench_input_checks\.py --seeds 30\b": ("bench_input_checks.py --seeds 1",
                                              "one data set per DOF: the table's rows"),
}


def sized(text: str) -> str:
    """The command as this test runs it: :data:`SIZED` applied."""
    for pattern, (replacement, _) in SIZED.items():
        text = re.sub(pattern, replacement, text)
    return text


FENCE = re.compile(r"^(\s*)```(\S*)\s*$")


@dataclass(frozen=True)
class Command:
    text: str
    line: int
    expected_error: str | None = None  # the documented refusal, up to its first '('


@dataclass(frozen=True)
class Block:
    path: Path
    line: int
    language: str
    commands: tuple[Command, ...]

    @property
    def quick(self) -> bool:
        return self.language == "python" or all(
            c.text.split()[0] == "hamsas" and c.text.split()[1] in QUICK
            for c in self.commands)

    @property
    def name(self) -> str:
        return f"{self.path.relative_to(ROOT)}:{self.line}"


def fences(path: Path) -> list[tuple[int, str, list[str]]]:
    """(line of the opening fence, language, body lines) of each fenced block."""
    out, lines, i = [], path.read_text().splitlines(), 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, start, body = m.group(1), i + 1, []
        i += 1
        while i < len(lines) and not FENCE.match(lines[i]):
            body.append(lines[i][len(indent):] if lines[i].startswith(indent) else lines[i])
            i += 1
        out.append((start, m.group(2), body))
        i += 1
    return out


def _join(body: list[str], first: int, start: int, prompt: str) -> tuple[str, int]:
    """The command starting at body[start] (its prompt removed), with its continuation
    lines and any here-document; returns (text, index of the next line)."""
    text, i = body[start][len(prompt):], start + 1
    while text.endswith("\\") and i < len(body):
        text, i = text + "\n" + body[i], i + 1
    here = re.search(r"<<-?'?(\w+)'?", text)
    if here:
        while i < len(body) and body[i].strip() != here.group(1):
            text, i = text + "\n" + body[i], i + 1
        text, i = text + "\n" + body[i], i + 1
    return text, i


def _commands(body: list[str], first: int, language: str) -> list[Command]:
    out, i = [], 0
    prompt = "$ " if language == "console" else ""
    while i < len(body):
        line = body[i]
        if not line.startswith(prompt) or not line.strip() or line.lstrip().startswith("#"):
            if (language == "console" and out and line.startswith("hamsas: error:")
                    and out[-1].expected_error is None):
                out[-1] = Command(out[-1].text, out[-1].line, line.split("(")[0].rstrip())
            i += 1
            continue
        text, nxt = _join(body, first, i, prompt)
        if not any(re.search(p, text) for p in NOT_RUN):
            out.append(Command(text, first + i + 1))
        i = nxt
    return out


def blocks() -> list[Block]:
    out = []
    for path in DOCS:
        for line, language, body in fences(path):
            if language in ("bash", "sh", "console"):
                commands = _commands(body, line, language)
            elif language == "python" and path.name == "README.md" and path.parent == ROOT:
                commands = [Command("\n".join(body), line + 1)]
            else:
                continue
            if commands:
                out.append(Block(path, line, language, tuple(commands)))
    return out


BLOCKS = blocks()


def _params():
    for b in BLOCKS:
        marks = () if b.quick else (pytest.mark.docs_long,)
        yield pytest.param(b, id=b.name, marks=marks)


@pytest.fixture
def clone(tmp_path: Path) -> Path:
    """A folder holding a clone's root (symlinks followed, as the files they point to)."""
    for name in COPIED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, tmp_path / name, ignore=shutil.ignore_patterns(
                "__pycache__", ".hypothesis", "out"))
        else:
            shutil.copy(src, tmp_path / name)
    return tmp_path


def _run(command: Command, block: Block, where: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, MPLBACKEND="Agg",
               PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    if block.language == "python":
        argv = [sys.executable, "-c", command.text]
    else:
        argv = ["bash", "-o", "pipefail", "-c", sized(command.text)]
    return subprocess.run(argv, cwd=where, env=env, capture_output=True, text=True,
                          stdin=subprocess.DEVNULL, timeout=3600)


@pytest.mark.parametrize("block", list(_params()))
def test_block_runs_as_written(block: Block, clone: Path):
    if any("| jq" in c.text for c in block.commands) and shutil.which("jq") is None:
        pytest.skip("jq is not installed")
    for command in block.commands:
        done = _run(command, block, clone)
        where = f"{block.path.name}:{command.line}: {command.text!r}"
        if command.expected_error is None:
            assert done.returncode == 0, f"{where} exit {done.returncode}\n{done.stderr[-2000:]}"
        else:
            assert done.returncode == 2, f"{where} exit {done.returncode}, expected 2"
            assert done.stderr.startswith(command.expected_error), (where, done.stderr)


def test_every_fence_names_its_language():
    """A block without a language would be silently skipped: each says what it holds."""
    bare = [f"{p.relative_to(ROOT)}:{line}" for p in DOCS for line, lang, _ in fences(p)
            if not lang]
    assert not bare, f"fences without a language (bash, console, text, ...): {bare}"


def test_the_docs_show_commands():
    """The extraction finds the README's commands (the test cannot pass by finding none)."""
    texts = [c.text for b in BLOCKS if b.path.name == "README.md" for c in b.commands]
    assert any(t.startswith("hamsas modes") for t in texts), texts
    assert any(b.quick for b in BLOCKS) and any(not b.quick for b in BLOCKS)


def test_the_public_api_is_listed_and_lazy():
    """``dir(hamsas_cli)`` lists every name README's API example imports, and ``import
    hamsas_cli`` alone loads none of the model (PEP 562: on first use)."""
    example = next(b for b in BLOCKS if b.path.name == "README.md" and b.language == "python")
    names = re.search(r"from hamsas_cli import ([\w, ]+)", example.commands[0].text).group(1)
    code = ("import sys, hamsas_cli; print(sorted(dir(hamsas_cli))); "
            "print('numpy' in sys.modules)")
    listed, numpy_loaded = subprocess.run([sys.executable, "-c", code], capture_output=True,
                                          text=True, check=True).stdout.splitlines()
    assert {n.strip() for n in names.split(",")} <= set(ast.literal_eval(listed)), listed
    assert numpy_loaded == "False"
