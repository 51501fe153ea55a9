"""The alike rule in a set's joint fit (docs/fitting.md, "Verdict", "Measurement sets"): a
claim needs the same evidence against a rival element of another kind as against no
effect, on every measurement of the set. A set whose measurements cannot tell two
elements apart is answered ``ambiguous``; a set whose other DOF tells them apart claims."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config import load_config
from hamsas_cli.config.edits import with_effects
from hamsas_cli.config.effects import SupportResonance
from hamsas_cli.fit.synth import NoiseModel, synthesize
from hamsas_cli.io.measured import write_csv

runner = CliRunner()
CONFIG = "configs/baseline.yaml"


def _synth(tmp_path: Path, dof: str, effect: str, seed: int, name: str) -> None:
    """A synth file of the declared isolator (no perturbed knob) with ``effect``."""
    r = runner.invoke(app, ["synth", CONFIG, "--dof", dof, "--effect", effect, "--seed",
                            str(seed), "--perturb", "0", "--points", "150", "-o",
                            str(tmp_path / name)])
    assert r.exit_code == 0, r.output


def _fit_set(tmp_path: Path, entries: list[tuple[str, str]]) -> tuple[str, dict]:
    body = "".join(f"  - {{file: {file}, dof: {dof}}}\n" for file, dof in entries)
    path = tmp_path / "set.yaml"
    path.write_text("measurements:\n" + body)
    r = runner.invoke(app, ["fit", CONFIG, str(path), "--out", str(tmp_path / "j")])
    assert r.exit_code == 0, r.output
    return r.stdout, json.loads((tmp_path / "j" / "fit.json").read_text())


def test_two_z_sweeps_of_a_frame_cannot_tell_it_from_the_little_pendulum(
        tmp_path, no_figure_pixels):
    """A frame under the feet in z with a structural loss (20 Hz, Q 20) measured twice in
    z: both sweeps see one factor on the z column, which the little pendulum's vertical
    mode, a spring in series under the GAS stage too, makes as well (to 0.06 dB,
    docs/fitting.md, "Verdict"). Repeating the sweep adds points, not another way of
    driving the isolator: the set names both and claims neither. (A dashpot frame falls
    one power of f slower far above its mode: 300 points of it tell it from the pendulum
    by more than the evidence a claim needs, and it is named.)"""
    frame = SupportResonance(dof="z", frequency_hz=20.0, quality_factor=20.0,
                             loss="hysteretic")
    true = with_effects(load_config(), support_resonance=[frame])
    rng = np.random.default_rng(7)
    for name in ("z1.csv", "z2.csv"):  # two draws of the noise on one grid
        write_csv(tmp_path / name, synthesize(true, 0.03, np.geomspace(0.01, 100, 150), "z",
                                              NoiseModel(), rng, name))
    stdout, report = _fit_set(tmp_path, [("z1.csv", "z"), ("z2.csv", "z")])
    assert report["verdict"] == "unexplained_residual", report["reason"]
    kinds = {a.split("(")[0] for a in report["ambiguous_effects"]}
    assert kinds == {"support_resonance", "little_pendulum_vertical"}, report["reason"]
    assert report["reason"].startswith("ambiguous: "), report["reason"]
    assert stdout.startswith("verdict: unexplained residual; ambiguous: "), stdout
    # its best model is at the noise of both sweeps: the data are explained, not named
    assert all(m["consistent_with_noise"] for m in report["measurements"]), report
    assert [m["verdict"] for m in report["measurements"]] == ["unexplained_residual"] * 2
    # nothing claimed: fit.json's effects and fitted.yaml are the refitted declared model's,
    # as a file alone's; what helped is partial
    assert report["effects"] == [] and report["partial_effects"], report
    assert load_config(tmp_path / "j" / "fitted.yaml").effects is None


def test_z_and_rx_tell_the_little_pendulum_from_a_frame(tmp_path, no_figure_pixels):
    """The little pendulum's vertical mode (synth's: 15 Hz, Q 30) in z and in rx: its wires'
    axial springs carry the table in z, roll and pitch at once, where a frame under the feet
    moves one ground DOF, so it multiplies the z column only or the rx column only. A frame
    that brings z to its noise leaves the rx measurement's resonance unexplained: no rival
    explains the set alike, and the set claims the pendulum."""
    _synth(tmp_path, "z", "little_pendulum_vertical", 7, "z.csv")
    _synth(tmp_path, "rx", "little_pendulum_vertical", 8, "rx.csv")
    stdout, report = _fit_set(tmp_path, [("z.csv", "z"), ("rx.csv", "rx")])
    assert report["verdict"] == "effect_found", report["reason"]
    assert report["effects"] == ["little_pendulum_vertical"], report["reason"]
    assert report["ambiguous_effects"] == [], report["reason"]
    assert [m["verdict"] for m in report["measurements"]] == ["effect_found"] * 2
    assert stdout.startswith("verdict: effect found (little_pendulum_vertical)"), stdout
    # a frame was tried and explains less: the set's evidence is against it
    frames = [c for c in report["candidates"] if c["identifier"] == "support_resonance"]
    assert frames, [c["label"] for c in report["candidates"]]
