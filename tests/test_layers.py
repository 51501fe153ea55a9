"""The house keeps its floors: imports go down only, no cycles, edges stay at the edges.

Parses every module of ``hamsas_cli`` (no import executed) and checks each
``hamsas_cli`` import against :data:`FLOORS` (README, "Layout"). A module may import
from a lower floor and from its own room; a room's modules must not import each other in
a cycle; and the third-party edges are confined to their rooms (:data:`ONLY_IN`).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "hamsas_cli"

#: Room (first dotted part under hamsas_cli) -> floor. Higher floors import lower ones only.
FLOORS: dict[str, int] = {
    "errors": 0, "version": 0, "interrupt": 0, "dofs": 0,
    "tables": 1, "units": 1, "resources": 1, "run_layout": 1,
    "config": 2,
    "model": 3, "noise": 3,
    "solve": 4,
    "studies": 5, "fit": 5, "montecarlo": 5,
    "io": 6, "plots": 6,
    "cli": 7,
    "__main__": 8,  # the script's entry: signals handled, then the CLI imported
}

#: Third-party packages confined to rooms (the rest of the code stays pure).
ONLY_IN: dict[str, set[str]] = {
    "yaml": {"config"},
    "h5py": {"io"},
    "matplotlib": {"plots"},
    "typer": {"cli"},
    "click": {"cli"},
    "dttxml": {"io"},
}


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = path
    return out


MODULES = _modules()


def _imports(path: Path) -> list[tuple[str, int, bool]]:
    """(imported hamsas_cli module or third-party top name, line, inside a function)."""
    tree = ast.parse(path.read_text())
    inside: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            inside.update(id(sub) for sub in ast.walk(node) if sub is not node)
    out = []
    for node in ast.walk(tree):
        nested = id(node) in inside
        if isinstance(node, ast.Import):
            out += [(a.name, node.lineno, nested) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"{path}:{node.lineno}: relative import"
            base = node.module or ""
            if base.startswith("hamsas_cli"):
                for a in node.names:  # `from hamsas_cli import dofs` imports the module dofs
                    sub = f"{base}.{a.name}"
                    out.append((sub if sub in MODULES else base, node.lineno, nested))
            else:
                out.append((base, node.lineno, nested))
    return out


def _room(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def test_every_room_has_a_floor():
    rooms = {_room(m) for m in MODULES} - {None}
    assert rooms <= set(FLOORS), rooms - set(FLOORS)


@pytest.mark.parametrize("module", sorted(m for m in MODULES if _room(m)))
def test_imports_go_down_only(module):
    room = _room(module)
    for target, line, nested in _imports(MODULES[module]):
        if target.startswith("hamsas_cli"):
            other = _room(target)
            assert other is not None, f"{module}:{line} imports the package root (public API)"
            assert not nested, f"{module}:{line}: import of {target} inside a function"
            assert other == room or FLOORS[other] < FLOORS[room], (
                f"{module}:{line} (floor {FLOORS[room]}) imports {target} "
                f"(floor {FLOORS[other]})")
        else:
            top = target.split(".")[0]
            if top in ONLY_IN:
                assert room in ONLY_IN[top], f"{module}:{line} imports {top}"


#: The fit room's modules in the loop's order (docs/fitting.md): each imports only earlier ones.
FIT_STEPS = (
    "measurement", "knobs", "sensor", "forward", "synth", "input_checks", "noise", "residuals",
    "problem", "effects", "lsq", "parallel", "candidate", "readout_candidates", "candidates",
    "modelfit", "plausibility", "verdict",
    "forms", "rounds", "report", "loop", "joint", "set_verdict",
)


def test_the_fit_room_has_its_steps_in_order():
    package = "hamsas_cli.fit"
    rooms = {m.rsplit(".", 1)[1] for m in MODULES if m.startswith(package + ".")}
    assert rooms == set(FIT_STEPS), rooms ^ set(FIT_STEPS)
    for i, step in enumerate(FIT_STEPS):
        for target, line, _ in _imports(MODULES[f"{package}.{step}"]):
            if target.startswith(package + "."):
                assert FIT_STEPS.index(target.rsplit(".", 1)[1]) < i, (
                    f"fit.{step}:{line} imports {target}, a later step")


def test_no_import_cycle():
    graph = {m: {t for t, _, _ in _imports(p) if t in MODULES and t != m}
             for m, p in MODULES.items()}
    # the package __init__ files re-export their modules; a cycle through them is still one
    state: dict[str, int] = {}
    path: list[str] = []

    def visit(node: str) -> None:
        state[node] = 1
        path.append(node)
        for nxt in graph[node]:
            if state.get(nxt) == 1:
                cycle = path[path.index(nxt):] + [nxt]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt)
        path.pop()
        state[node] = 2

    for m in graph:
        if m not in state:
            visit(m)


def test_print_only_in_the_cli():
    for module, path in MODULES.items():
        if _room(module) in ("cli", "__main__"):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "print":
                raise AssertionError(f"{module}:{node.lineno} prints")


def test_the_checker_sees_a_violation(tmp_path):
    """The test can fail: an upward import written into a module is found."""
    bad = tmp_path / "bad.py"
    bad.write_text("from hamsas_cli.cli.app import app\n")
    (target, line, nested), = _imports(bad)
    assert target == "hamsas_cli.cli.app" and FLOORS[_room(target)] > FLOORS["model"]
