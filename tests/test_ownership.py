"""Nothing the user made is ever lost or written over (issue 18, items 1-3), attacked as a
hostile user would: names that become paths, run folders that only claim to be runs, and
``-o FILE`` over a file hamsas did not write. Every attack ends in exit 0 with nothing of
the user's touched, or exit 2 with one line and nothing written (docs/runs.md).
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hamsas_cli.cli import app
from hamsas_cli.config.parameters import load_config
from hamsas_cli.errors import ConfigError
from hamsas_cli.run_layout import FIGURE_FORMATS, RESERVED_NAMES

runner = CliRunner()
PACKAGE = Path(__file__).resolve().parents[1] / "hamsas_cli"


def one_line_error(result) -> str:
    assert result.exit_code == 2, result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("hamsas: error:"), result.output
    assert "Traceback" not in result.output
    return lines[0]


def snapshot(folder: Path) -> dict[str, bytes | str]:
    """Every entry under ``folder``: a file's bytes, a link's target, a folder as 'dir'."""
    out: dict[str, bytes | str] = {}
    for p in sorted(folder.rglob("*")):
        key = p.relative_to(folder).as_posix()
        out[key] = (f"-> {p.readlink()}" if p.is_symlink() else "dir" if p.is_dir()
                    else p.read_bytes())
    return out


# --------------------------------------------------------------------------- names
def _variant_config(tmp_path: Path, name: str) -> Path:
    config = tmp_path / "c.yaml"
    config.write_text(f"extends: baseline\nname: n\nip_variants:\n"
                      f"- {{name: {name!r}, frequency_hz: 0.03}}\n")
    return config


ESCAPING = [".", "..", "...", ".hidden", "../x", "a/b", "a\\b", "/abs", "..\\..", "a/../b"]
COLLIDING = ["manifest.json", "Manifest.JSON", "noise_x.png", "noise_rz.svg",
             "transmissibility_x_variants.pdf", "sweep.h5", "montecarlo.h5", "fit.json",
             "fitted.yaml", "measured.csv", "measured.truth.json", "fit.svg"]


@pytest.mark.parametrize("name", ESCAPING + COLLIDING)
def test_a_variant_name_that_would_escape_or_collide_is_refused_at_validation(tmp_path, name):
    """Issue 18 item 3: ``..`` wrote ``<run>/../transmissibility.h5`` into the parent;
    ``manifest.json`` or ``noise_x.png`` collided only after the whole computation."""
    with pytest.raises(ConfigError, match=r"ip_variants\.0\.name") as error:
        load_config(_variant_config(tmp_path, name))
    assert "\n" not in str(error.value)


def test_the_dotdot_repro_writes_nothing_outside_or_inside(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _variant_config(tmp_path, "..")
    before = snapshot(tmp_path)
    for command in (["transmissibility", "--points", "60"], ["noise"], ["tune"], ["damp"],
                    ["statespace"]):
        result = runner.invoke(app, [command[0], "c.yaml", *command[1:], "--out", "out"])
        assert "ip_variants.0.name = '..'" in one_line_error(result)
    assert snapshot(tmp_path) == before


def test_a_colliding_variant_name_given_by_set_is_blamed_on_the_set(tmp_path):
    result = runner.invoke(app, ["noise", "--set", "ip_variants.0.name=noise_x.png",
                                 "--out", str(tmp_path / "run")])
    line = one_line_error(result)
    assert "--set ip_variants.0.name = 'noise_x.png'" in line and "docs/runs.md" in line
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["..", "../../elsewhere", "/abs", ".", "a/../../b"])
def test_a_config_name_stays_inside_out(tmp_path, monkeypatch, name):
    """The config's ``name:`` becomes ``out/<name>/``: sanitised, never a way out."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "c.yaml").write_text(f"extends: baseline\nname: {name!r}\n")
    result = runner.invoke(app, ["statespace", "c.yaml", "--ip-freq", "0.03"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c.yaml", "out"]
    (folder,) = (tmp_path / "out").iterdir()
    assert not folder.name.startswith(".")
    assert [p.name[:11] for p in folder.iterdir()] == ["statespace-"]


def _top_level_templates() -> list[str]:
    """Each file name a command writes at its run's top level (``run.path(<one name>)``
    in the CLI, the names ``write_fit`` writes), with ``{...}`` for what varies."""
    names = []
    for path in sorted((PACKAGE / "cli").glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr == "path" and isinstance(node.func.value, ast.Name)
                    and node.func.value.id == "run" and len(node.args) == 1):
                arg = node.args[0]
                if isinstance(arg, ast.Constant):
                    names.append(arg.value)
                elif isinstance(arg, ast.JoinedStr):
                    names.append("".join(v.value if isinstance(v, ast.Constant) else "{}"
                                         for v in arg.values))
    fit_io = ast.parse((PACKAGE / "io" / "fit.py").read_text())
    names += [n.value for n in ast.walk(fit_io) if isinstance(n, ast.Constant)
              and isinstance(n.value, str) and re.fullmatch(r"\w+\.(json|h5|yaml)", n.value)]
    return names


def test_every_top_level_file_a_run_writes_is_a_reserved_name():
    """The one list (hamsas_cli/run_layout.py) holds every name the commands write at a
    run's top level, so a variant can never be named like one of them."""
    templates = _top_level_templates()
    assert len(templates) >= 15, templates  # the scan found the writers
    for template in templates:
        pattern = re.escape(template).replace(r"\{\}", r"[a-z]+")
        matches = [n for n in RESERVED_NAMES if re.fullmatch(pattern, n)]
        assert matches, f"{template}: written at a run's top level, not in RUN_FILES"
        if "{}" in template and template.endswith(".{}"):
            assert {m.rsplit(".", 1)[1] for m in matches} >= set(FIGURE_FORMATS)
