"""A decisive input mistake stops ``hamsas fit`` before its effect search
(hamsas_cli.fit.input_checks.decisive, docs/fitting.md "Input checks"): the mistakes the
issue-17 audit made on a ``hamsas synth`` z file, alone and as one entry of a set."""

from __future__ import annotations

import contextlib
import json
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import unsaved_figures
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.io.measured import read_csv

runner = CliRunner()
CONFIG = "configs/baseline.yaml"


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    """z.csv (synth, 60 points) and x.csv, with the audit's mistake files made from z."""
    d = tmp_path_factory.mktemp("mistakes")
    for dof, seed in (("z", 1), ("x", 2)):
        r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--seed", str(seed),
                                "--points", "60", "-o", str(d / f"{dof}.csv")])
        assert r.exit_code == 0, r.output
    m = read_csv(d / "z.csv", None)
    f, h, c = m.frequency_hz, m.values, m.coherence
    db, deg = 20 * np.log10(np.abs(h)), np.degrees(np.angle(h))
    columns = {  # file: (header, columns)
        "radps.csv": ("real,imag", (2 * math.pi * f, h.real, h.imag)),
        "lindb.csv": ("magnitude_db,phase_deg", (f, np.abs(h), deg)),
        "phrad.csv": ("magnitude_db,phase_deg", (f, db, np.angle(h))),
        "conj.csv": ("real,imag", (f, h.real, -h.imag)),
        "nodof.csv": ("real,imag", (f, h.real, h.imag)),
    }
    for name, (header, (a, b, e)) in columns.items():
        stated = "" if name == "nodof.csv" else "# dof: z\n"
        rows = "".join(f"{x:.17g},{y:.17g},{z:.17g},{g:.17g}\n"
                       for x, y, z, g in zip(a, b, e, c, strict=True))
        (d / name).write_text(f"{stated}frequency_hz,{header},coherence\n{rows}")
    return d


def fit(folder: Path, out: str, *args: str, pixels: bool = False):
    """``hamsas fit`` into ``out/<out>``; its figure built and (unless ``pixels``) saved as
    an empty file (conftest.unsaved_figures: ~1 s of CPU a figure, and these tests are
    about the verdict and what is written; the mistake case's pixels are checked once)."""
    with contextlib.nullcontext() if pixels else unsaved_figures():
        r = runner.invoke(app, ["fit", CONFIG, *args, "--out", str(folder / "out" / out)])
    assert r.exit_code == 0, r.output
    return r, json.loads((folder / "out" / out / "fit.json").read_text())


@pytest.mark.parametrize("name, kind, args", [
    ("radps.csv", "frequency_in_rad_per_s", ()),
    ("lindb.csv", "linear_magnitude_in_db_column", ()),
    ("phrad.csv", "phase_in_radians", ()),
    ("conj.csv", "opposite_time_convention", ()),
    ("nodof.csv", "wrong_dof", ("--dof", "x")),
])
def test_a_decisive_mistake_names_its_cause_and_searches_no_effect(folder, name, kind, args):
    pixels = name == "radps.csv"  # one mistake's figure drawn and encoded for real
    r, report = fit(folder, name, str(folder / name), *args, pixels=pixels)
    first = r.stdout.splitlines()[0]
    assert first.startswith("verdict: unexplained residual (likely input mistake: no effect "
                            "searched)"), first
    assert f"likely input mistake: {name}: " in r.stdout
    assert report["verdict"] == "unexplained_residual" and report["candidates"] == []
    assert report["effects_searched"] is False and report["effects"] == []
    assert [m["kind"] for m in report["likely_input_mistakes"]] == [kind]
    assert f"likely input mistake ({name}: {kind}): the effect search was not run" \
        in report["reason"]
    figure = (folder / "out" / name / "fit.png").read_bytes()
    assert figure.startswith(b"\x89PNG\r\n\x1a\n") if pixels else figure == b""
    # a model refitted to misread data (rad/s: every frequency 2 pi off) is no config
    assert not (folder / "out" / name / "fitted.yaml").exists()
    assert "read wrongly is no config" in report["fitted_config_refused"]
    assert "fitted.yaml not written: a model fitted to data read wrongly" in r.stdout


def test_clean_data_search_effects(folder):
    r, report = fit(folder, "clean", str(folder / "z.csv"), "--max-effects", "1")
    assert report["effects_searched"] is True and report["likely_input_mistakes"] == []
    assert "no effect searched" not in r.stdout


def test_a_set_fits_its_good_entries_and_names_the_misread_one(folder):
    (folder / "set.yaml").write_text("measurements:\n  - {file: z.csv}\n  - {file: x.csv}\n"
                                     "  - {file: nodof.csv, dof: x}\n")
    r, report = fit(folder, "set", str(folder / "set.yaml"), "--max-effects", "1")
    first = r.stdout.splitlines()[0]
    assert "(joint fit of 2 of 3 measurements; not fitted: nodof.csv (likely input mistake))" \
        in first, first
    assert [e["file"] for e in report["measurements"]] == ["z.csv", "x.csv"]
    [left] = report["not_fitted"]
    assert (left["file"], left["dof"]) == ("nodof.csv", "x")
    assert [m["kind"] for m in left["likely_input_mistakes"]] == ["wrong_dof"]
    assert report["effects_searched"] is True
    assert "not fitted, likely input mistake (nodof.csv: wrong_dof)" in report["reason"]
    assert (folder / "out" / "set" / "fitted.yaml").is_file()  # of the two read rightly


def test_a_set_of_misread_entries_stops_before_the_effect_search(folder):
    (folder / "bad.yaml").write_text("measurements:\n  - {file: radps.csv}\n"
                                     "  - {file: conj.csv}\n")
    r, report = fit(folder, "bad", str(folder / "bad.yaml"))
    assert r.stdout.startswith("verdict: unexplained residual (joint fit of 2 measurements; "
                               "likely input mistake: no effect searched)"), r.stdout
    assert report["verdict"] == "unexplained_residual" and report["candidates"] == []
    assert report["effects_searched"] is False and report["not_fitted"] == []
    assert [e["verdict"] for e in report["measurements"]] == ["unexplained_residual"] * 2
    assert not (folder / "out" / "bad" / "fitted.yaml").exists()
    assert "read wrongly is no config" in report["fitted_config_refused"]
