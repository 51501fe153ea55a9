"""Nothing the user made is ever lost or written over (issue 18, items 1-3), attacked as a
hostile user would: names that become paths, run folders that only claim to be runs, and
``-o FILE`` over a file hamsas did not write. Every attack ends in exit 0 with nothing of
the user's touched, or exit 2 with one line and nothing written (docs/runs.md).
"""

from __future__ import annotations

import ast
import contextlib
import fcntl
import json
import os
import re
import shutil
import socket
import tempfile
from pathlib import Path

import h5py
import pytest
from conftest import one_line_error, unsaved_figures
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.config.parameters import load_config
from hamsas_cli.errors import ConfigError, DataError
from hamsas_cli.io import publish as publish_module
from hamsas_cli.io.publish import (
    LOCK,
    MOVED,
    check_target,
    locked_folder,
    publish,
    read_manifest,
    refuse_inside_a_run,
)
from hamsas_cli.run_layout import FIGURE_FORMATS, RESERVED_NAMES

runner = CliRunner()
#: Figures built, saved empty (conftest.unsaved_figures): these tests are about what a run
#: writes beside them (what is refused, kept or replaced).
pytestmark = pytest.mark.usefixtures("no_figure_pixels")
PACKAGE = Path(__file__).resolve().parents[1] / "hamsas_cli"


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


# --------------------------------------------------------------------------- run folders
RUN = ["transmissibility", "--ip-freq", "0.03", "--points", "50"]


@pytest.fixture(scope="module")
def real_run(tmp_path_factory) -> Path:
    """One real run folder, copied by each test that needs one (a run costs seconds)."""
    folder = tmp_path_factory.mktemp("real") / "run"
    with unsaved_figures():
        result = runner.invoke(app, [*RUN, "--out", str(folder)])
    assert result.exit_code == 0, result.output
    return folder


@pytest.fixture
def run_copy(real_run, tmp_path) -> Path:
    folder = tmp_path / "run"
    shutil.copytree(real_run, folder, symlinks=True)
    return folder


def _again(folder: Path, *extra: str):
    return runner.invoke(app, [*RUN, "--out", str(folder), *extra])


def test_the_same_run_again_replaces_its_own_folder(run_copy):
    before = (run_copy / "manifest.json").read_bytes()
    result = _again(run_copy)
    assert result.exit_code == 0, result.output
    assert (run_copy / "manifest.json").read_bytes() != before  # a new run's times
    assert not [p for p in run_copy.parent.iterdir() if p.name.startswith(".")]


def _user_notes(folder: Path) -> None:
    (folder / "my_notes.txt").write_text("notes")


def _nested_run(folder: Path) -> None:
    shutil.copytree(folder, folder.parent / "copy")
    (folder.parent / "copy").rename(folder / "ip30mhz" / "nested")


def _empty_user_folder(folder: Path) -> None:
    (folder / "plots_for_talk").mkdir()


def _symlink_into_run(folder: Path) -> None:
    (folder / "latest").symlink_to(folder / "ip30mhz")


def _edited_file(folder: Path) -> None:
    with open(folder / "ip30mhz" / "transmissibility.h5", "r+b") as f:
        f.seek(-1, 2)
        f.write(b"\x00" if f.read(1) != b"\x00" else b"\x01")


def _one_line_manifest(folder: Path) -> None:
    (folder / "manifest.json").write_text('{"schema": "hamsas.run"}')


def _empty_file_list(folder: Path) -> None:
    m = json.loads((folder / "manifest.json").read_text())
    (folder / "manifest.json").write_text(json.dumps({**m, "files": []}))


def _symlinked_manifest(folder: Path) -> None:
    real = folder.parent / "real_manifest.json"
    (folder / "manifest.json").rename(real)
    (folder / "manifest.json").symlink_to(real)


def _listing_outside(folder: Path) -> None:
    m = json.loads((folder / "manifest.json").read_text())
    (folder.parent / "victim.txt").write_text("precious")
    m["files"].append({"path": "../victim.txt", "bytes": 8, "sha256": "0" * 64})
    (folder / "manifest.json").write_text(json.dumps(m))
    _user_notes(folder)


ATTACKS = {
    "user's notes": (_user_notes, "holds my_notes.txt, which its manifest.json does not list"),
    "nested run": (_nested_run, "holds ip30mhz/nested,"),
    "empty user folder": (_empty_user_folder, "holds plots_for_talk,"),
    "symlink": (_symlink_into_run, "holds latest,"),
    "edited file": (_edited_file, "ip30mhz/transmissibility.h5 has changed since"),
    "one-line manifest": (_one_line_manifest, "and no manifest.json that hamsas wrote"),
    "empty file list": (_empty_file_list, "and no manifest.json that hamsas wrote"),
    "symlinked manifest": (_symlinked_manifest, "and no manifest.json that hamsas wrote"),
    "listing outside": (_listing_outside, "holds my_notes.txt,"),
}


@pytest.mark.parametrize("attack", ATTACKS, ids=list(ATTACKS))
def test_a_run_folder_that_does_not_verify_is_never_replaced(run_copy, attack):
    """Issue 18 item 1: the user's files in a run folder were deleted by the same run
    again; a claimed manifest made any folder a run (with --force)."""
    make, words = ATTACKS[attack]
    make(run_copy)
    before = snapshot(run_copy.parent)
    for extra in ([], ["--force"]):
        line = one_line_error(_again(run_copy, *extra))
        assert words in line and str(run_copy) in line, line
        assert snapshot(run_copy.parent) == before


def test_a_manifest_copied_from_a_real_run_proves_nothing(real_run, tmp_path):
    """The manifest of a run of the very same identity, copied into the user's folder."""
    folder = tmp_path / "thesis"
    folder.mkdir()
    (folder / "chapter1.tex").write_text("irreplaceable")
    shutil.copy(real_run / "manifest.json", folder)
    before = snapshot(tmp_path)
    for extra in ([], ["--force"]):
        assert "holds chapter1.tex," in one_line_error(_again(folder, *extra))
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("out", [".", "", "..", "sub/..", "/"])
def test_an_out_that_is_no_folder_name_is_refused_before_anything_runs(tmp_path,
                                                                       monkeypatch, out):
    """``--out .`` staged inside the folder it would replace, and was refused only after
    the whole computation; the root is a mount point."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sub").mkdir()
    line = one_line_error(runner.invoke(app, [*RUN, "--out", out]))
    assert "expected the name of a folder to write" in line
    assert [p.name for p in tmp_path.iterdir()] == ["sub"]


def test_a_lone_claimed_manifest_is_not_a_run(tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "manifest.json").write_text('{"schema": "hamsas.run"}')
    line = one_line_error(_again(folder, "--force"))
    assert "holds only a manifest.json that hamsas did not write" in line
    assert (folder / "manifest.json").read_text() == '{"schema": "hamsas.run"}'


def test_a_run_inside_another_runs_folder_is_refused(run_copy):
    """``--out runA/ip30mhz/nested``: the outer run again would have deleted it."""
    before = snapshot(run_copy.parent)
    for inner in (run_copy / "ip30mhz" / "nested", run_copy / "a" / "b"):
        line = one_line_error(_again(inner, "--force"))
        assert f"is inside the run folder {run_copy}" in line
    assert snapshot(run_copy.parent) == before


def _staging_with(tmp_path: Path, real_run: Path):
    """A finished staging folder (a copy of a real run, its lock held) and the run's key."""
    stack = contextlib.ExitStack()
    staging = stack.enter_context(locked_folder(tmp_path / "run", ".tmp"))
    for p in real_run.iterdir():
        (shutil.copytree if p.is_dir() else shutil.copy)(p, staging / p.name)
    return stack, staging, json.loads((real_run / "manifest.json").read_text())["identity"]


@pytest.mark.parametrize("late", ["user's file", "another run", "user's folder"])
def test_what_lands_between_the_last_check_and_the_rename_is_put_back(real_run, run_copy,
                                                                      monkeypatch, late):
    """Issue 18 item 1: between its last check and its renames, publishing could delete a
    run of another identity that finished in that window, or a user's folder made there.
    The folder is moved aside first, then verified, and put back."""
    stack, staging, key = _staging_with(run_copy.parent, real_run)
    folder = run_copy

    def meanwhile() -> None:  # runs after the last check, before anything is moved
        if late == "user's file":
            (folder / "late.txt").write_text("mine")
        elif late == "another run":
            m = json.loads((folder / "manifest.json").read_text())
            (folder / "manifest.json").write_text(json.dumps({**m, "identity": "other"}))
        else:
            shutil.rmtree(folder)
            folder.mkdir()
            (folder / "late.txt").write_text("mine")

    monkeypatch.setattr(publish_module.interrupt, "check", meanwhile)
    with stack, pytest.raises(DataError) as error:
        publish(staging, folder, key, "this run", force=False)
    assert str(folder) in str(error.value) and "\n" not in str(error.value)
    assert ("holds another run" if late == "another run" else "late.txt") in str(error.value)
    assert (folder / "manifest.json").exists() or late == "user's folder"
    if late != "another run":
        assert (folder / "late.txt").read_text() == "mine"
    hidden = [p.name for p in folder.parent.iterdir() if p.name.startswith(".")]
    assert hidden == []  # no holder left, and the failed run's staging folder removed


def test_a_user_folder_named_like_a_staging_folder_is_never_removed(tmp_path):
    """Stale staging is judged by a lock its live run holds, never by a name or a pid."""
    out = tmp_path / "run"
    host = re.sub(r"[^A-Za-z0-9-]", "_", socket.gethostname())
    lookalikes = [tmp_path / f".run.{host}.999999999.abc.tmp", tmp_path / ".run.x.1.y.old"]
    for folder in lookalikes:
        folder.mkdir()
        (folder / "mine.txt").write_text("mine")
    result = runner.invoke(app, [*RUN, "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert all((f / "mine.txt").read_text() == "mine" for f in lookalikes)


def test_a_staging_folder_is_removed_only_when_its_lock_is_free(tmp_path):
    """A live run's staging folder (its lock held, here by this process through another
    open file, as a run in another container would) is kept; a dead run's is removed."""
    live = tmp_path / ".run.otherhost.1.live.tmp"
    dead = tmp_path / ".run.otherhost.2.dead.tmp"
    for folder in (live, dead):
        folder.mkdir()
        (folder / LOCK).write_text("")
        (folder / "partial.h5").write_text("partial")
    fd = os.open(live / LOCK, os.O_RDWR)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        result = runner.invoke(app, [*RUN, "--out", str(tmp_path / "run")])
        assert result.exit_code == 0, result.output
        assert (live / "partial.h5").exists() and not dead.exists()
    finally:
        os.close(fd)


def test_a_dead_runs_holder_gives_back_what_it_moved_aside(tmp_path, run_copy):
    """A run killed after moving the old folder aside: the next run puts that folder back
    when it is not proven hamsas's (here the user wrote into it), then refuses it."""
    holder = tmp_path / ".run.h.3.x.old"
    holder.mkdir()
    (holder / LOCK).write_text("")
    _user_notes(run_copy)
    run_copy.rename(holder / MOVED)
    line = one_line_error(_again(run_copy))
    assert "my_notes.txt" in line
    assert (run_copy / "my_notes.txt").read_text() == "notes" and not holder.exists()


# --------------------------------------------------------------------------- -o FILE
SYNTH = ["synth", "--dof", "x", "--points", "20"]
STATESPACE = ["statespace", "--ip-freq", "0.03"]


def _foreign_h5(path: Path) -> None:
    with h5py.File(path, "w") as f:
        f["x"] = [1.0, 2.0]
        f.attrs["schema"] = "not_hamsas.thing"


FOREIGN = {
    "my.csv": lambda p: p.write_text("frequency_hz,real,imag\n1,1,0\n2,1,0\n"),
    "mine.h5": _foreign_h5,
    "mine.hdf5": lambda p: p.write_bytes(b"\x89HDF\r\n\x1a\n" + b"\x00" * 100),
    "mine.mat": lambda p: p.write_bytes(b"MATLAB 5.0 MAT-file, written by a colleague"),
    "notes.mat": lambda p: p.write_text("notes"),
    "folder.h5": lambda p: p.mkdir(),
    "link.csv": lambda p: p.symlink_to(p.parent / "elsewhere.csv"),
}


@pytest.mark.parametrize("name", FOREIGN)
def test_dash_o_never_replaces_a_file_hamsas_did_not_write(tmp_path, name):
    """Issue 18 item 2: ``synth -o my.csv`` replaced the user's my.csv; ``statespace -o
    mine.h5`` any HDF5 file. Refused with --force too, before anything is computed."""
    target = tmp_path / name
    FOREIGN[name](target)
    before = snapshot(tmp_path)
    command = SYNTH if name.endswith(".csv") else STATESPACE
    for extra in ([], ["--force"]):
        line = one_line_error(runner.invoke(app, [*command, "-o", str(target), *extra]))
        assert f"{target}: exists and is" in line and "did not write" in line, line
    assert snapshot(tmp_path) == before


def test_synth_checks_its_truth_file_too_before_writing_either(tmp_path):
    (tmp_path / "x.truth.json").write_text('{"my": "truth"}')
    before = snapshot(tmp_path)
    for extra in ([], ["--force"]):
        line = one_line_error(runner.invoke(app, [*SYNTH, "-o", str(tmp_path / "x.csv"),
                                                  *extra]))
        assert "x.truth.json: exists and is a file hamsas did not write" in line
    assert snapshot(tmp_path) == before  # no x.csv either


@pytest.mark.parametrize("command, name", [(SYNTH, "d.csv"), (STATESPACE, "ss.mat"),
                                           (STATESPACE, "ss.h5")])
def test_dash_o_replaces_a_file_hamsas_wrote_only_with_force(tmp_path, command, name):
    target = tmp_path / name
    first = runner.invoke(app, [*command, "-o", str(target)])
    assert first.exit_code == 0, first.output
    before = snapshot(tmp_path)
    line = one_line_error(runner.invoke(app, [*command, "-o", str(target)]))
    assert "hamsas wrote); expected --force to replace it" in line
    assert snapshot(tmp_path) == before
    forced = runner.invoke(app, [*command, "-o", str(target), "--force"])
    assert forced.exit_code == 0, forced.output
    assert sorted(snapshot(tmp_path)) == sorted(before)  # the same files, written again


# --------------------------------------------------------------------------- fuzzed
EXAMPLES = int(os.environ.get("HAMSAS_FUZZ_EXAMPLES", 30))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])
NAMES = st.one_of(st.text(alphabet="./\\_-aAxz09:~ \n", min_size=1, max_size=12),
                  st.sampled_from(sorted(RESERVED_NAMES)).map(str.upper),
                  st.sampled_from([".", "..", "../..", "./x", "x/..", "..."]))


@FUZZ
@given(name=NAMES)
def test_any_variant_name_is_refused_or_stays_a_folder_of_its_own(tmp_path, name):
    config = tmp_path / "c.yaml"
    config.write_text("extends: baseline\nname: n\nip_variants:\n"
                      f"- {{name: {json.dumps(name)}, frequency_hz: 0.03}}\n")
    try:
        params = load_config(config)
    except ConfigError as error:
        assert "\n" not in str(error)
        return
    (variant,) = params.ip_variants
    run = tmp_path / "run"
    assert (run / variant.name).resolve().parent == run.resolve()
    assert variant.name.lower() not in RESERVED_NAMES and not variant.name.startswith(".")


JSON = st.recursive(st.none() | st.booleans() | st.integers() | st.text(max_size=8),
                    lambda inner: st.lists(inner, max_size=3)
                    | st.dictionaries(st.text(max_size=6), inner, max_size=3), max_leaves=8)


@FUZZ
@given(edits=st.dictionaries(st.sampled_from(["schema", "identity", "files", "config",
                                              "command", "finished_utc", "extra"]),
                             JSON, max_size=4),
       keep_files=st.booleans())
def test_no_manifest_makes_a_users_file_replaceable(real_run, tmp_path, edits, keep_files):
    """Whatever manifest.json says, a file it does not list is never replaced."""
    folder = Path(tempfile.mkdtemp(dir=tmp_path)) / "run"
    shutil.copytree(real_run, folder)
    m = json.loads((folder / "manifest.json").read_text())
    if not keep_files:
        m["files"] = []
    (folder / "manifest.json").write_text(json.dumps({**m, **edits}))
    _user_notes(folder)
    with pytest.raises(DataError, match="my_notes.txt|manifest.json that hamsas wrote"):
        check_target(folder, m["identity"], "this run", force=True)
    assert (folder / "my_notes.txt").read_text() == "notes"


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
def test_a_fifo_named_manifest_in_an_ancestor_does_not_block(tmp_path):
    """The ancestor check reads every ancestor's manifest.json: a FIFO there is no run
    (opened without blocking), and the run below it goes ahead."""
    os.mkfifo(tmp_path / "manifest.json")
    assert read_manifest(tmp_path) is None
    refuse_inside_a_run(tmp_path / "out" / "run")  # no run above: no error
