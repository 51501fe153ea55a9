"""The blind generator's own physics, files and scorer (benchmarks/blind/), without hamsas.

These check the pieces issue 17 added against hand-derived forms: a calibration shelf, a
support frame under a one-mass plant, a stiffness coupling between two filters, an x
sensor off the yaw axis, a user's input mistakes as written, the SET.yaml text, and the
scorer's outcomes.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

BLIND = Path(__file__).resolve().parents[1] / "benchmarks" / "blind"
sys.path.insert(0, str(BLIND))

import blind_effects as be  # noqa: E402
import blind_measure as bm  # noqa: E402
import blind_model as bp  # noqa: E402
import blind_score as bs  # noqa: E402
import blind_sets  # noqa: E402
import blind_shapes  # noqa: E402
import blind_write as bw  # noqa: E402
from blind_classes import answers  # noqa: E402

F = np.geomspace(0.01, 100.0, 200)


def test_the_generator_shares_no_code_with_hamsas():
    """Issue 17: the blind data come from an independent model; hamsas only through its CLI."""
    for path in sorted(BLIND.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import) else
                     [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            assert not any(n.split(".")[0] == "hamsas_cli" for n in names), path.name


def _oscillator(names, mass, springs):
    """A hand-built plant: free ``names`` + the six ground coordinates, table = first free.

    ``springs``: list of (coordinate a, coordinate b, stiffness) joining two coordinates.
    """
    coords = list(names) + [f"ground.{d}" for d in bp.DOFS]
    n = len(coords)
    m = np.zeros((n, n))
    for name, value in mass.items():
        m[coords.index(name), coords.index(name)] = value
    k = np.zeros((n, n))
    for a, b, stiffness in springs:
        row = np.zeros(n)
        row[coords.index(a)], row[coords.index(b)] = 1.0, -1.0
        k += stiffness * np.outer(row, row)
    out = np.zeros((6, n))
    for j, name in enumerate(names):
        if name.startswith("table."):
            out[bp.DOFS.index(name.split(".")[1]), j] = 1.0
    return bp.Plant(coords, len(names), m, k, np.zeros((n, n)), np.zeros((n, n)), out)


@pytest.mark.parametrize("seed", range(6))
def test_each_shelf_drawn_gains_its_deficit_far_below_and_one_far_above(seed):
    ends = np.array([1e-7, 1e7])   # 5 decades beyond every corner: residue ~ f/f_c < 1e-5
    for form in ("ladder", "biquad"):
        rng = np.random.default_rng(seed)
        while True:   # the draw picks its form; take the first of the wanted one
            spec = {"name": "shelf_calibration", **blind_shapes.draw_shelf(rng)}
            if spec["shelf_form"] == form:
                break
        assert 0.7 <= spec["low_gain"] <= 0.95
        s = be.response_factor(spec, ends)
        assert abs(s[0] - spec["low_gain"]) < 1e-5 and abs(s[1] - 1.0) < 1e-5


def test_the_ladder_is_its_sections_in_series_and_no_one_corner_shelf():
    f = np.array([0.3])
    # two sections by hand: (0.9 + i f/0.1)/(1 + i f/0.1) * (0.8 + i f/1)/(1 + i f/1)
    by_hand = (0.9 + 3j) / (1 + 3j) * (0.8 + 0.3j) / (1 + 0.3j)
    assert bm.ladder_shelf(f, [0.9, 0.8], [0.1, 1.0])[0] == pytest.approx(by_hand, rel=1e-12)
    for seed in range(20):
        spec = blind_shapes.draw_shelf(np.random.default_rng(seed))
        if spec["shelf_form"] == "ladder":   # neighbours a factor 2-5 apart, none ~ all of g
            assert np.all(np.diff(np.log10(spec["corners_hz"])) >= np.log10(2.0) - 1e-12)
            assert np.prod(spec["section_gains"]) == pytest.approx(spec["low_gain"], rel=1e-12)


def test_the_biquad_shelf_has_its_complex_poles_at_the_corner():
    g, fc, zeta = 0.8, 0.5, 0.4
    # at f = f_c (s = i): (g - 1 + 2 i sqrt(g)) / (2 i zeta)
    at_corner = (g - 1 + 2j * np.sqrt(g)) / (2j * zeta)
    assert bm.biquad_shelf(np.array([fc]), g, fc, zeta)[0] == pytest.approx(at_corner, rel=1e-12)
    for seed in range(20):   # the zeros stay a factor 1.6 from the nominal sensor's 0.2 Hz
        spec = blind_shapes.draw_shelf(np.random.default_rng(seed))
        if spec["shelf_form"] == "biquad":
            zero_hz = np.sqrt(spec["low_gain"]) * spec["corner_hz"]
            assert abs(np.log(zero_hz / 0.2)) >= np.log(1.6) - 1e-9
            assert 0.3 <= spec["damping_ratio"] <= 0.6


def test_a_rocking_coupling_is_c0_below_its_mount_c0_q_at_it_and_falls_above():
    c0, fm, q = 0.01, 10.0, 5.0
    c = bm.rocking_coupling(np.array([1e-6, fm, 1e4]), c0, fm, q)
    assert c[0] == pytest.approx(c0, rel=1e-6)            # f/(f_m Q) = 2e-8 off
    assert c[1] == pytest.approx(-1j * c0 * q, rel=1e-12)  # 1 / (i / Q) at f_m
    # -c0 (f_m/f)^2, the next term f_m / (f Q) = 2e-4 of it
    assert c[2] == pytest.approx(-c0 * (fm / 1e4) ** 2, rel=1e-3)
    # an x sensor on a rocking mount reads x + c(f) rz: the pure-yaw reading is c(f)
    spec = {"name": "sensor_coupling", "channel": "x", "from": "rz", "to": "x",
            "epsilon": c0, "form": "rocking", "mount_hz": fm, "mount_quality_factor": q}
    response = np.zeros((F.size, 6, 6), dtype=complex)
    response[:, bp.DOFS.index("rz"), bp.DOFS.index("rz")] = 1.0
    reading = bm.sensor_reading(response, be.sensor_of([spec], F, "x", "x"), "rz")
    assert np.allclose(reading, bm.rocking_coupling(F, c0, fm, q), rtol=1e-12, atol=0)


def test_a_frame_spring_off_centre_splits_two_frame_modes():
    # a frame alone (a vanishing table spring): mass-normalised K of the pair (x, ry) is
    # [[w_x^2, eps w_x w_ry], [eps w_x w_ry, w_ry^2]], eigenvalues by hand
    plant = _oscillator(["table.x"], {"table.x": 900.0}, [("table.x", "ground.x", 1e-9)])
    fx, fry, eps = 20.0, 21.0, 0.2
    freqs = [fx, 30.0, 35.0, 40.0, fry, 45.0]
    framed = bp.couple_frame(bp.add_support_frame(plant, 500.0, 50.0, freqs, np.inf),
                             "x", "ry", eps)
    nf = framed.n_free
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(framed.mass[:nf, :nf],
                                                   framed.stiffness[:nf, :nf])).real)
    a, b = (2 * np.pi * fx) ** 2, (2 * np.pi * fry) ** 2
    split = np.sqrt(((a - b) / 2) ** 2 + eps ** 2 * a * b)
    expected = sorted([(a + b) / 2 - split, (a + b) / 2 + split])
    near = [w for w in w2 if a / 2 < w < 2 * b]
    assert len(near) == 2 and np.allclose(near, expected, rtol=1e-9)


def test_support_frame_gives_the_two_mass_chain():
    m, k = 900.0, 3.0e4                    # table on a spring to the ground (x)
    plant = _oscillator(["table.x"], {"table.x": m}, [("table.x", "ground.x", k)])
    mf, ff = 500.0, 20.0
    framed = bp.add_support_frame(plant, mf, 50.0, [ff] * 6, np.inf)
    kf = (2 * np.pi * ff) ** 2 * mf
    w2 = (2 * np.pi * F) ** 2
    # hand-derived: x_t = k x_f / (k - w^2 m), x_f (k_f + k - w^2 m_f) - k x_t = k_f x_g
    chain = k * kf / ((kf + k - w2 * mf) * (k - w2 * m) - k ** 2)
    got = bp.solve(framed, F)[:, 0, 0]
    assert np.max(np.abs(got / chain - 1)) < 1e-9   # one batched solve, round-off only


def test_gas_coupling_shows_in_the_other_dof_first_order_and_in_its_own_second_order():
    names = ["table.x", "table.z", "spring_box.x"]
    plant = _oscillator(names, {"table.x": 900.0, "table.z": 900.0, "spring_box.x": 250.0},
                        [("table.x", "spring_box.x", 1.0e4), ("spring_box.x", "ground.x", 4e5),
                         ("table.z", "ground.z", 30.0)])
    x, z = bp.DOFS.index("x"), bp.DOFS.index("z")
    t0 = bp.solve(plant, F)
    t1 = bp.solve(bp.add_gas_coupling(plant, "z", "x", 0.005), F)
    t2 = bp.solve(bp.add_gas_coupling(plant, "z", "x", 0.010), F)
    assert np.all(t0[:, x, z] == 0) and np.all(np.abs(t1[:, x, z]) > 0)
    # doubling a small coupling doubles the off-diagonal response (to O(eps^2))
    assert np.max(np.abs(t2[:, x, z] / t1[:, x, z] / 2 - 1)) < 0.02
    # ... and changes the diagonal four times as much (second order)
    d1, d2 = (np.abs(t[:, z, z] / t0[:, z, z] - 1) for t in (t1, t2))
    big = d1 > 1e-9
    assert np.allclose(d2[big] / d1[big], 4.0, rtol=0.05)


def test_an_x_sensor_off_the_yaw_axis_reads_minus_lever_arm_times_yaw():
    response = np.zeros((F.size, 6, 6), dtype=complex)
    response[:, bp.DOFS.index("rz"), bp.DOFS.index("rz")] = 1.0   # pure table yaw
    row = bm.sensor_row(F, "x", lever_arm_m=0.7)
    assert np.allclose(bm.sensor_reading(response, row, "rz"), -0.7, rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match="lever arm needs an x or y sensor"):
        bm.sensor_row(F, "z", lever_arm_m=0.1)


@pytest.mark.parametrize("mistake", ["rad_per_s", "linear_db", "phase_rad", "conjugate"])
def test_mistakes_are_written_as_a_user_makes_them(tmp_path, mistake):
    h = 0.3 * np.exp(-1j * np.linspace(0.1, 3.0, F.size))
    coh = np.full(F.size, 0.97)
    path = tmp_path / "m.csv"
    bw.write_csv(path, F, h, coh, ["case"], mistake)
    lines = path.read_text().splitlines()
    header = lines[1].split(",")
    cols = np.loadtxt(path, delimiter=",", comments="#", skiprows=2)
    f, a, b = cols[:, 0], cols[:, 1], cols[:, 2]
    rel = 1e-9   # 10 significant digits written
    if mistake == "rad_per_s":
        assert np.allclose(f, 2 * np.pi * F, rtol=rel) and header[1] == "real"
    if mistake == "conjugate":
        assert np.allclose(a + 1j * b, np.conj(h), rtol=rel)
    if mistake == "linear_db":
        assert header[1:3] == ["magnitude_db", "phase_deg"]
        assert np.allclose(a, 0.3, rtol=rel) and np.allclose(b, np.degrees(np.angle(h)))
    if mistake == "phase_rad":
        assert np.allclose(a, 20 * np.log10(0.3)) and np.allclose(b, np.angle(h), rtol=rel)


def test_set_yaml_is_issue_17s_format():
    text = bw.set_yaml_text([{"file": "x.csv", "dof": "x", "input": "x"},
                             {"file": "ry_from_z.csv", "dof": "ry", "input": "z"}], ["c"])
    assert yaml.safe_load(text) == {"measurements": [
        {"file": "x.csv", "dof": "x"}, {"file": "ry_from_z.csv", "dof": "ry", "input": "z"}]}
    named = bw.set_yaml_text([{"file": "x_s1.csv", "dof": "x", "channel": "x_s1"},
                              {"file": "x.csv", "dof": "x", "channel": "x"}])
    assert yaml.safe_load(named)["measurements"] == [
        {"file": "x_s1.csv", "dof": "x", "sensor": "x_s1"}, {"file": "x.csv", "dof": "x"}]


def _truth(cls, where=None, is_set=True):
    return {**answers(cls, where), "is_set": is_set}


@pytest.mark.parametrize("labels, outcome", [
    (["sensor_calibration(z_s2)"], "correct"),
    (["sensor_calibration(z_s1)"], "false_claim"),     # the right kind, the wrong sensor
    (["sensor_calibration"], "honest"),                # a set must name the sensor
])
def test_a_set_effect_is_correct_only_in_its_place(labels, outcome):
    truth = _truth("set:sensor_among_three", {"sensor_calibration": ["z_s2"]})
    fit = {"verdict": "effect_found", "effects": ["sensor_calibration"], "effect_labels": labels}
    verdict, _, key, _ = bs.answer_of(fit)
    rec = {"status": "ok", "verdict": verdict, "answer": key}
    assert bs.score(rec, truth, fit)["outcome"] == outcome


def test_refusals_crashes_and_likely_causes():
    set_truth = _truth("set:control")
    assert bs.score({"status": "refused"}, set_truth, refusal="file type '.yaml'")[
        "outcome"] == "unsupported"
    assert bs.score({"status": "timeout"}, set_truth)["outcome"] == "crash"
    cause = _truth("mistake:rad_per_s", is_set=False)
    fit = {"verdict": "no_missing_effect", "likely_cause": "frequencies look like rad/s"}
    rec = {"status": "ok", "verdict": "no_missing_effect", "answer": "no_missing_effect"}
    assert bs.score(rec, cause, fit)["outcome"] == "correct"
    as_kind = {"verdict": "no_missing_effect", "likely_input_mistakes": [{"kind": "rad_per_s"}]}
    assert bs.score(rec, cause, as_kind)["outcome"] == "correct"
    assert bs.score(rec, cause, {"verdict": "no_missing_effect"})["outcome"] == "missed"
    # another mistake's words are not this one's cause
    other = {"verdict": "no_missing_effect", "warnings": ["the phase looks conjugated"]}
    assert bs.score(rec, cause, other)["outcome"] == "missed"


def test_a_path_the_declared_model_lacks_counts_only_where_it_rises_above_the_floor():
    signal = np.where(F < 1.0, 1e-2, 1e-8)            # -40 dB below 1 Hz, -160 dB above
    noise = {"band_coherence": 0.98, "floor_db": -100.0, "averages": 10}
    size = be.effect_size(signal, np.zeros(F.size), None, None, noise)
    sigma = np.sqrt(0.02 / (2 * 10 * 0.98))           # Bendat & Piersol, gamma^2 ~ 0.98 in band
    assert size["new_path"] and size["max_abs_db"] is None
    # the points below 1 Hz, each 1/sigma^2 in magnitude and in phase (coherence 0.98 to 1e-4)
    assert size["chi2"] == pytest.approx(np.sum(F < 1.0) * 2 / sigma ** 2, rel=1e-3)


@pytest.mark.parametrize("name", ["control", "sensor_among_three", "cross_coupling_sensor",
                                  "cross_coupling_plant", "yaw_in_x", "support_resonance",
                                  "shelf_calibration"])
def test_a_set_is_files_of_one_isolator_read_by_their_sensors(name):
    for seed in range(5):
        p = blind_sets.plan(f"set:{name}", np.random.default_rng(seed))
        entries = p["entries"]
        assert p["is_set"] and len(entries) >= 2
        assert len({e["file"] for e in entries}) == len(entries)       # no file twice
        for e in entries:   # an off-diagonal file is read by the sensor of its table DOF
            assert e["channel"].split("_s")[0] == e["dof"]
        readout = [s for s in p["effects"] if s.get("channel")]
        assert all(any(e["channel"] == s["channel"] for e in entries) for s in readout)
    if name == "sensor_among_three":
        assert len({e["channel"] for e in entries if e["dof"] == entries[0]["dof"]}) == 3
    if name.startswith(("cross_coupling", "yaw")):
        assert any(e["input"] != e["dof"] for e in entries)
    if name == "control":
        assert len({e["dof"] for e in entries}) < len(entries)          # a repeated sweep


def _scored(truth_class, seed, labels, effects=None):
    """The outcome of a made-up fit.json claiming ``labels`` on a case as planned."""
    p = blind_sets.plan(truth_class, np.random.default_rng(seed))
    truth = {**answers(truth_class, p["where"]), "is_set": p["is_set"]}
    dof = p["entries"][0]["dof"]
    labels = [lab.format(dof=dof, other="rz" if dof != "rz" else "x") for lab in labels]
    fit = {"verdict": "effect_found", "effect_labels": labels,
           "effects": effects or [lab.split("(")[0] for lab in labels]}
    verdict, _, key, _ = bs.answer_of(fit)
    return bs.score({"status": "ok", "verdict": verdict, "answer": key}, truth, fit)["outcome"]


@pytest.mark.parametrize("truth_class, labels, outcome", [
    ("shape:shelf_calibration", ["sensor_shelf({dof}, 2 poles)"], "correct"),
    ("shape:shelf_calibration", ["sensor_calibration({dof})"], "correct"),
    ("shape:shelf_calibration", ["sensor_shelf({other}, 1 pole)"], "false_claim"),  # wrong DOF
    ("shape:shelf_calibration", ["calibration_drift({dof})"], "false_claim"),       # loose word
    ("shape:support_resonance", ["support_resonance({dof})"], "correct"),
    ("shape:support_resonance", ["support_resonance({other})"], "false_claim"),
    ("shape:support_resonance", ["frame_resonance({dof})"], "false_claim"),
    ("shape:support_resonance", ["little_pendulum_vertical"], "false_claim"),
    ("shape:yaw_in_x", ["sensor_coupling(rz->x)"], "correct"),
    ("shape:yaw_in_x", ["cross_coupling(x<->rz)"], "correct"),
    ("shape:yaw_in_x", ["lever_arm(rz->x)"], "false_claim"),
    ("shape:yaw_in_x", ["sensor_coupling(ry->x)"], "false_claim"),
    # yaw in x has two couplings in truth (centre of mass, sensor off the axis): both named
    ("shape:yaw_in_x", ["sensor_coupling(rz->x)",
                        "cross_coupling(rz<->x, rx<->z, centre of mass)"], "correct"),
    ("shape:yaw_in_x", ["sensor_coupling(rz->x)", "tilt_coupling"], "false_claim"),
])
def test_a_claim_counts_only_with_the_documented_label_in_the_right_place(
        truth_class, labels, outcome):
    assert _scored(truth_class, 3, labels) == outcome


def test_a_sensor_coupling_set_wants_its_direction():
    for seed in range(40):   # the first set drawn with x and rz, any direction
        p = blind_sets.plan("set:cross_coupling_sensor", np.random.default_rng(seed))
        (spec,) = p["effects"]
        if set(spec["pair"]) in ({"x", "rz"}, {"y", "rz"}):
            break
    else:
        pytest.fail("no x/y-rz sensor coupling set in 40 seeds (drawn 1/3 of the time)")
    a, b = spec["pair"]
    assert _scored("set:cross_coupling_sensor", seed, [f"sensor_coupling({a}->{b})"]) == "correct"
    assert _scored("set:cross_coupling_sensor", seed,
                   [f"sensor_coupling({b}->{a})"]) == "false_claim"
    # the diagonals see a 1 % coupling second order only: the off-diagonal file shows it
    assert {e["file"] for e in p["entries"]} == {f"{a}.csv", f"{b}.csv", f"{b}_from_{a}.csv"}


def test_each_documented_input_check_names_its_own_mistake_and_no_other():
    # docs/fitting.md, "Input checks": the kinds fit.json's likely_input_mistakes carry
    kinds = {"rad_per_s": "frequency_in_rad_per_s", "linear_db": "linear_magnitude_in_db_column",
             "phase_rad": "phase_in_radians", "conjugate": "opposite_time_convention",
             "wrong_dof": "wrong_dof"}
    for mistake, kind in kinds.items():
        fit = {"verdict": "no_missing_effect", "likely_input_mistakes": [{"kind": kind}]}
        named = [m for m, p in bs.CAUSE_RE.items() if bs.cause_named(p, fit)]
        assert named == [mistake], kind
    # a generic word is no cause: a warning about the DOF or 2 pi names none
    vague = {"verdict": "no_missing_effect",
             "warnings": ["check --dof and the degree of freedom; 2 pi f"]}
    assert not [m for m, p in bs.CAUSE_RE.items() if bs.cause_named(p, vague)]
