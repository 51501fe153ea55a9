"""hamsas montecarlo: tolerance files, the exact batched construction, the batched solver
against the per-model one, the reductions, and the same result on any chunking, in worker
processes and on a Dask cluster."""

from __future__ import annotations

import contextlib
import dataclasses
import warnings
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.app import app
from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import baseline_path, validate
from hamsas_cli.errors import ConfigError, HamsasError, ModelError
from hamsas_cli.io.montecarlo import read_montecarlo, write_montecarlo
from hamsas_cli.model import elements
from hamsas_cli.model.assembly import assemble_terms
from hamsas_cli.model.elements import AXES, all_elements, ip_positions, point_displacement
from hamsas_cli.model.perturbed import frozen_design_terms, perturbed_model
from hamsas_cli.montecarlo import study as montecarlo
from hamsas_cli.montecarlo.report import MonteCarloReport, montecarlo_study
from hamsas_cli.montecarlo.scaleout import run_dask, run_local
from hamsas_cli.montecarlo.study import (
    BIN_WIDTH_DB,
    UNSTABLE,
    chunk_ranges,
    percentile_db,
    plan_montecarlo,
    run_chunk,
    summarize,
)
from hamsas_cli.montecarlo.tolerances import (
    SAMPLE_BLOCK,
    load_tolerances,
    parse_tolerances,
    sample_deviations,
    shipped_tolerances_path,
)
from hamsas_cli.noise.budget import noise_budget
from hamsas_cli.noise.ground import load_noise_inputs
from hamsas_cli.solve.batch import batch_modal_form, batch_modal_response
from hamsas_cli.solve.features import cross_coupling
from hamsas_cli.solve.transmissibility import log_grid, transmissibility

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "configs" / "tolerances.yaml"
F_IP = 0.03

SMALL = """
schema_version: 1
parameters:
  optical_table.mass_kg: {distribution: normal, absolute: 0.3}
  spring_box.mass_kg: {distribution: normal, absolute: 0.3}
  ip.mass_kg: {distribution: normal, relative: 0.005}
  optical_table.inertia_kg_m2.zz: {distribution: normal, relative: 0.02}
  optical_table.centre_of_mass_offset_m.*: {distribution: normal, absolute: 2.0e-3}
  gas.stiffness_scale.vertical.*: {distribution: normal, relative: 0.01}
  gas.stiffness_scale.horizontal.1: {distribution: uniform, relative: 0.02}
  gas.position_offset_m.2.*: {distribution: uniform, absolute: 0.5e-3}
  ip.position_offset_m.*.0: {distribution: uniform, absolute: 0.5e-3}
  ip.flexure_stiffness_scale.*: {distribution: normal, relative: 1.0e-4}
"""


def tolerances(baseline, text=SMALL):
    return parse_tolerances(text, baseline, "test.yaml")


@pytest.fixture(scope="module")
def small_plan(baseline):
    tol = tolerances(baseline)
    f = log_grid(0.01, 40, 200)
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    return plan_montecarlo(baseline, tol, seed=7, frequency_hz=f,
                           ground_asd=inputs.ground_asd,
                           requirement_asd=inputs.requirement_asd,
                           lever_arm_m=baseline.noise.requirement.lever_arm_m,
                           ip_frequency_hz=F_IP), inputs


def variant_models(baseline, tol, deviations):
    """The same variants assembled one at a time (validated config, frozen design)."""
    return [assemble_terms(frozen_design_terms(
        baseline, with_values(baseline, dict(zip(tol.keys, tol.nominal + d, strict=True))), F_IP)) for d in deviations]


# --------------------------------------------------------------------------- tolerance files
def test_shipped_tolerance_file_loads_and_expands(baseline):
    tol = load_tolerances(SHIPPED, baseline)
    keys = tol.keys
    assert len(keys) == len(set(keys)) == 45  # 12 + 12 GAS/IP offsets, 3 COM, 8 + 4 scales, 6
    assert "gas.position_offset_m.3.2" in keys and "ip.flexure_stiffness_scale.0" in keys
    mass = tol.perturbations[keys.index("ip.mass_kg")]
    assert mass.width == pytest.approx(0.005 * baseline.ip.mass_kg) and mass.kind == "mass"
    assert "[assumed]" in tol.text
    assert load_tolerances(None, baseline) == tol.__class__(
        str(shipped_tolerances_path()), tol.text, tol.description, tol.perturbations)


@pytest.mark.parametrize(("body", "match"), [
    ("parameters: {gas.stiffnes_scale.vertical.0: {distribution: normal, relative: 0.01}}",
     r"test.yaml: parameters.gas.stiffnes_scale.vertical.0: no key 'gas.stiffnes_scale' in "
     r"the configuration; did you mean 'gas.stiffness_scale'\?"),
    ("parameters: {gas.stiffness_scale.vertical.4: {distribution: normal, relative: 0.01}}",
     r"vertical.4: expected an index 0-3 or '\*'"),
    ("parameters: {gas.*.vertical: {distribution: normal, relative: 0.01}}",
     r"'\*' stands for every element of a list, and gas is a mapping"),
    ("parameters: {ip.damping.type: {distribution: normal, absolute: 1}}",
     r"ip.damping.type is str 'hysteretic'; expected a numeric config value"),
    ("parameters: {gas.vertical.frequency_hz: {distribution: normal, relative: 0.01}}",
     r"gas.vertical.frequency_hz cannot vary in hamsas montecarlo: .* linear .* supported: "
     r"optical_table.mass_kg"),
    ("parameters: {gas.position_offset_m.0.0: {distribution: normal, relative: 0.01}}",
     r"is 0 nominally, so a relative width is 0; expected an absolute width"),
    ("parameters: {gas.stiffness_scale.vertical.*: {distribution: normal, relative: 0.01},\n"
     "             gas.stiffness_scale.vertical.2: {distribution: normal, relative: 0.02}}",
     r"gas.stiffness_scale.vertical.2 is given twice"),
    ("parameters: {ip.mass_kg: {distribution: normal, relative: 0.01, absolute: 0.1}}",
     r"parameters.ip.mass_kg = .*expected exactly one of 'absolute' and 'relative'"),
    ("parameters: {ip.mass_kg: {distribution: normal, relativ: 0.01}}",
     r"parameters.ip.mass_kg.relativ: unknown key; did you mean 'relative'\?"),
    ("parameters: {ip.mass_kg: {distribution: gauss, relative: 0.01}}",
     r"parameters.ip.mass_kg.distribution = 'gauss': input should be 'normal' or 'uniform'"),
    ("parameters: {ip.mass_kg: {distribution: normal, relative: -0.01}}",
     r"relative = -0.01: input should be greater than 0"),
    ("parameters: {ip.mass_kg: {distribution: normal, relative: 0.2}}",
     r"width 0.5716 for ip.mass_kg = 2.858: expected below 0.35725 \(1/8 of the value"),
    ("parameters: {}", r"test.yaml: parameters = \{\}: .*at least 1 item"),
])
def test_tolerance_errors_are_one_line(baseline, body, match):
    with pytest.raises(ConfigError, match=match) as info:
        parse_tolerances("schema_version: 1\n" + body, baseline, "test.yaml")
    assert "\n" not in str(info.value)


def test_an_effects_section_is_refused(baseline):
    data = baseline.model_dump(mode="python")
    data["effects"] = {}
    with_effects = validate(data, "test")
    with pytest.raises(ConfigError, match="effects: section; hamsas montecarlo perturbs the "
                                          "12-DOF model only"):
        parse_tolerances(SMALL, with_effects, "test.yaml")


def test_schema_version_and_missing_file(baseline, tmp_path):
    with pytest.raises(ConfigError, match=r"schema_version = 2: input should be 1"):
        parse_tolerances("schema_version: 2\nparameters: {ip.mass_kg: "
                         "{distribution: normal, absolute: 0.01}}", baseline, "t")
    with pytest.raises(ConfigError, match="file not found"):
        load_tolerances(tmp_path / "none.yaml", baseline)


# --------------------------------------------------------------------------- sampling
def test_sampling_is_deterministic_and_independent_of_chunking(baseline):
    tol = tolerances(baseline)
    whole = sample_deviations(tol, 3, 0, 150)
    parts = np.concatenate([sample_deviations(tol, 3, a, b) for a, b in chunk_ranges(150, 37)])
    np.testing.assert_array_equal(whole, parts)
    assert not np.array_equal(whole, sample_deviations(tol, 4, 0, 150))
    # block b is the b-th child of SeedSequence(seed).spawn
    child = np.random.SeedSequence(3).spawn(2)[1]
    gen = np.random.Generator(np.random.PCG64(child))
    z = gen.standard_normal((SAMPLE_BLOCK, len(tol.keys)))
    u = gen.random((SAMPLE_BLOCK, len(tol.keys)))
    expected = np.where(tol.normal, z, 2 * u - 1) * tol.widths
    np.testing.assert_array_equal(whole[SAMPLE_BLOCK:2 * SAMPLE_BLOCK], expected)


def test_sampled_widths(baseline):
    tol = tolerances(baseline)
    d = sample_deviations(tol, 0, 0, 64 * 64) / tol.widths
    normal, uniform = tol.normal, ~tol.normal
    # 4096 draws: the sample std of a unit normal is within 4 % (> 5 sigma of its spread,
    # 1/sqrt(2 n) = 1.1 %); a uniform on [-1, 1] has std 1/sqrt(3) and stays inside.
    np.testing.assert_allclose(d[:, normal].std(axis=0), 1.0, rtol=0.04)
    np.testing.assert_allclose(d[:, uniform].std(axis=0), 3**-0.5, rtol=0.04)
    assert np.abs(d[:, uniform]).max() <= 1.0


# --------------------------------------------------------------------------- model
def test_frozen_design_is_the_ordinary_assembly_without_mass_changes(baseline):
    v = with_values(baseline, {"gas.stiffness_scale.vertical.1": 1.02,
                               "ip.position_offset_m.2.0": 1e-3,
                               "ip.flexure_stiffness_scale.3": 1.0001,
                               "optical_table.inertia_kg_m2.xx": 260.0})
    frozen = assemble_terms(frozen_design_terms(baseline, v, F_IP))
    ordinary = assemble_terms(all_elements(v, F_IP))
    for name in ("mass", "stiffness", "damping", "loss"):
        np.testing.assert_array_equal(getattr(frozen, name), getattr(ordinary, name))


def test_a_heavier_table_detunes_the_designed_parts(baseline):
    """Table +dm: the mass terms gain dm, the IP gravity anti-spring grows by g dm / (4 L)
    per leg and direction, the little pendula stiffen by g dm / (4 l); the GAS springs and
    the IP flexures (made for the nominal table) do not change."""
    dm = 1.0
    v = with_values(baseline, {"optical_table.mass_kg": baseline.optical_table.mass_kg + dm})
    frozen = assemble_terms(frozen_design_terms(baseline, v, F_IP))
    nominal = assemble_terms(all_elements(baseline, F_IP))
    g, big_l = baseline.gravity_m_s2, baseline.ip.length_m
    small_l = baseline.little_pendulum.length_m
    expected_k = np.zeros_like(nominal.stiffness)
    for pos in ip_positions(baseline):
        for k in range(2):
            tilt = (point_displacement("ip", pos, AXES[k])
                    - point_displacement("ground", pos, AXES[k]))
            swing = (point_displacement("spring_box", pos, AXES[k])
                     - point_displacement("ip", pos, AXES[k]))
            expected_k += -g * dm / (4 * big_l) * np.outer(tilt, tilt)
            expected_k += g * dm / (4 * small_l) * np.outer(swing, swing)
    scale = np.abs(nominal.stiffness).max()
    np.testing.assert_allclose(frozen.stiffness - nominal.stiffness, expected_k,
                               rtol=0, atol=1e-12 * scale)  # rounding of the 1e6 N/m entries
    expected_m = sum(dm * np.outer(r, r) for r in
                     (point_displacement("table", np.zeros(3), AXES[k]) for k in range(3)))
    np.testing.assert_allclose(frozen.mass - nominal.mass, expected_m, rtol=0,
                               atol=1e-12 * np.abs(nominal.mass).max())
    # IP loss and GAS dashpots: the nominal design's (c_variant k_0 / k_variant: 2 roundings)
    np.testing.assert_allclose(frozen.loss, nominal.loss, rtol=1e-14, atol=0)
    np.testing.assert_allclose(frozen.damping, nominal.damping, rtol=1e-14, atol=0)
    # while the ordinary assembly would have retuned the GAS springs to the new payload
    retuned = assemble_terms(all_elements(v, F_IP))
    assert not np.allclose(retuned.damping, nominal.damping, rtol=1e-9, atol=0)


def test_linear_construction_equals_assembly(baseline):
    tol = load_tolerances(SHIPPED, baseline)
    model = perturbed_model(baseline, tol.keys, tol.widths, F_IP)
    deviations = 3 * sample_deviations(tol, 11, 0, 4)  # well outside 1 sigma
    built = model.matrices(deviations)
    for k, m in enumerate(variant_models(baseline, tol, deviations)):
        for name in ("mass", "stiffness", "damping", "loss"):
            a = getattr(m, name)
            # exact construction: only rounding (sums of ~100 terms of 1e6 N/m)
            np.testing.assert_allclose(built[name][k], a, rtol=0,
                                       atol=1e-12 * np.abs(a).max())


def test_non_linear_keys_are_rejected_by_the_construction(baseline):
    with pytest.raises(ModelError, match="not linear in the tolerance keys"):
        perturbed_model(baseline, ["gas.vertical.damping.quality_factor"], [0.3], F_IP)


# --------------------------------------------------------------------------- solver
def test_batched_solver_matches_the_per_model_solver(baseline):
    """Asymmetric variants (every DOF coupled), the symmetric nominal (degenerate x/y
    pairs), hysteretic IP; up to 1 kHz, above the highest pole (moment form)."""
    tol = load_tolerances(SHIPPED, baseline)
    model = perturbed_model(baseline, tol.keys, tol.widths, F_IP)
    deviations = np.vstack([np.zeros(len(tol.keys)), sample_deviations(tol, 5, 0, 5)])
    form = batch_modal_form(model.matrices(deviations), model.output, model.n_free)
    f = np.concatenate([[0.0], log_grid(1e-3, 1e3, 600)])
    got = batch_modal_response(form, f)
    for k, m in enumerate(variant_models(baseline, tol, deviations)):
        for solver in ("auto", "direct"):
            ref = transmissibility(m, f, solver=solver).values
            scale = np.abs(ref).max(axis=2, keepdims=True)
            # the two single-model solvers agree to ~1e-11 (solve.py); 1e-9 leaves room
            assert (np.abs(got[k] - ref) / scale).max() < 1e-9, (k, solver)
        np.testing.assert_allclose(got[k, 0], np.eye(6), rtol=0, atol=1e-9)  # T(0) = I


def test_direct_fallback_agrees(small_plan, monkeypatch):
    plan, _ = small_plan
    modal = run_chunk(plan, 0, 6)
    monkeypatch.setattr(montecarlo, "MODAL_CONDITION_LIMIT", 0.0)  # every basis "bad"
    direct = run_chunk(plan, 0, 6)
    (a,), (b,) = modal.segments, direct.segments
    assert (a.status == montecarlo.MODAL).all() and (b.status == montecarlo.DIRECT).all()
    np.testing.assert_allclose(b.min_margin, a.min_margin, rtol=1e-9)
    np.testing.assert_allclose(b.cross_coupling, a.cross_coupling, rtol=1e-6)


# --------------------------------------------------------------------------- reductions
def test_reductions_equal_the_gathered_responses(baseline, small_plan):
    plan, inputs = small_plan
    n = 30
    result = summarize(plan, run_local(plan, chunk_ranges(n, 11)), n)
    f = plan.frequency_hz
    tol = plan.tolerances
    responses = np.array([transmissibility(m, f).values for m in
                          variant_models(baseline, tol, result.deviations)])
    lever = baseline.noise.requirement.lever_arm_m
    for k in range(n):
        budget = noise_budget(f, responses[k], inputs.ground_asd, inputs.requirement_asd,
                              lever)
        margins = np.array([b.margin.min() for b in budget.values()])
        np.testing.assert_allclose(result.min_margin[k], margins, rtol=1e-8)
        np.testing.assert_allclose(result.cross_coupling[k],
                                   cross_coupling(responses[k], lever), rtol=1e-6)
    # percentile bands: within one bin of the sample percentiles of the gathered responses
    diagonal_db = 20 * np.log10(np.abs(np.diagonal(responses, axis1=2, axis2=3)))
    exact = np.percentile(diagonal_db, [5, 50, 95], axis=0, method="inverted_cdf")
    assert np.abs(result.band_db - exact).max() <= BIN_WIDTH_DB + 1e-9
    assert (result.status == montecarlo.MODAL).all()
    np.testing.assert_array_equal(result.probability_met, (result.min_margin >= 1).mean(0))


def test_percentiles_from_counts():
    # 100 values 0.01 .. 1.00 dB: one per bin pair, percentile q near q/100 dB
    values = np.arange(1, 101) * 0.01
    bins = np.floor((values + montecarlo.RANGE_DB) / BIN_WIDTH_DB).astype(int) + 1
    counts = np.bincount(bins, minlength=montecarlo.N_BINS)
    got = percentile_db(counts)
    exact = np.percentile(values, [5, 50, 95])
    assert np.abs(got - exact).max() <= BIN_WIDTH_DB
    counts = np.zeros(montecarlo.N_BINS, int)
    counts[0], counts[-1] = 3, 3
    lo, mid, hi = percentile_db(counts)
    assert lo == -np.inf and hi == np.inf
    assert np.isnan(percentile_db(np.zeros(montecarlo.N_BINS, int))).all()
    # a stored window of the bins gives the same percentiles
    lo = int(bins.min())
    window = np.bincount(bins - lo)
    np.testing.assert_array_equal(percentile_db(window, offset=lo), got)


def test_result_does_not_depend_on_chunking_or_processes(small_plan):
    plan, _ = small_plan
    n = 40
    one = summarize(plan, run_local(plan, chunk_ranges(n, n)), n)
    many = summarize(plan, run_local(plan, chunk_ranges(n, 9)), n)
    pool = summarize(plan, run_local(plan, chunk_ranges(n, 13), workers=2), n)
    for other in (many, pool):
        np.testing.assert_array_equal(other.histogram.full(), one.histogram.full())
        np.testing.assert_array_equal(other.status, one.status)
        np.testing.assert_allclose(other.min_margin, one.min_margin, rtol=1e-12)
        np.testing.assert_allclose(other.cross_coupling, one.cross_coupling, rtol=1e-12)
        np.testing.assert_array_equal(other.band_db, one.band_db)


def test_dask_cluster_gives_the_in_process_result(small_plan):
    distributed = pytest.importorskip("distributed")
    plan, _ = small_plan
    n = 40
    ranges = chunk_ranges(n, 8)
    here = summarize(plan, run_local(plan, ranges), n)
    done = []
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster:
        there = summarize(plan, run_dask(plan, ranges, cluster.scheduler_address,
                                         progress=done.append), n)
    assert sum(done) == len(ranges)
    np.testing.assert_array_equal(there.histogram.full(), here.histogram.full())
    np.testing.assert_array_equal(there.status, here.status)
    np.testing.assert_allclose(there.min_margin, here.min_margin, rtol=1e-12)
    np.testing.assert_allclose(there.cross_coupling, here.cross_coupling, rtol=1e-12)
    np.testing.assert_array_equal(there.band_db, here.band_db)


def test_unreachable_scheduler_is_a_user_error(small_plan):
    pytest.importorskip("distributed")
    plan, _ = small_plan
    with pytest.raises(HamsasError, match=r"--scheduler tcp://127.0.0.1:9: cannot connect"):
        run_dask(plan, chunk_ranges(4, 4), "tcp://127.0.0.1:9", connect_timeout_s=0.5)


def test_unstable_variants_fail_and_are_left_out(baseline):
    """A 30 kg payload spread leaves many IP legs with negative net stiffness."""
    tol = tolerances(baseline, "schema_version: 1\nparameters:\n  optical_table.mass_kg: "
                               "{distribution: normal, absolute: 30}\n")
    f = log_grid(0.05, 10, 60)
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    plan = plan_montecarlo(baseline, tol, seed=1, frequency_hz=f, ground_asd=inputs.ground_asd,
                           requirement_asd=inputs.requirement_asd, lever_arm_m=1.0,
                           ip_frequency_hz=F_IP)
    n = 24
    result = summarize(plan, run_local(plan, chunk_ranges(n, n)), n)
    unstable = result.status == UNSTABLE
    # heavier by more than ~3 kg: k_net = k_flex - k_grav(M) < 0 (docs/montecarlo.md)
    heavier = result.deviations[:, 0] > 3.5
    lighter = result.deviations[:, 0] < 2.5
    assert unstable[heavier].all() and not unstable[lighter].any() and unstable.any()
    assert (result.min_margin[unstable] == 0).all()
    assert np.isnan(result.cross_coupling[unstable]).all()
    assert (result.histogram.counts.sum(axis=-1) == (~unstable).sum()).all()


# --------------------------------------------------------------------------- files and CLI
def test_hdf5_round_trip(baseline, small_plan, tmp_path):
    plan, _ = small_plan
    n = 12
    result = summarize(plan, run_local(plan, chunk_ranges(n, 5)), n)
    path = tmp_path / "mc.h5"
    write_montecarlo(path, result, plan.tolerances, baseline, seed=plan.seed,
                     ip_frequency_hz=F_IP, source="test")
    back = read_montecarlo(path)
    assert back["attrs"]["schema"] == "hamsas.montecarlo"
    assert back["attrs"]["seed"] == 7 and back["attrs"]["tolerances_yaml"] == SMALL
    np.testing.assert_array_equal(back["bands/transmissibility_db"], result.band_db)
    np.testing.assert_array_equal(back["bands/histogram"], result.histogram.counts)
    np.testing.assert_array_equal(back["variants/deviations"], result.deviations)
    np.testing.assert_array_equal(back["variants/cross_coupling_db"], result.cross_coupling_db)
    assert list(back["tolerances/keys"]) == list(result.keys)
    import h5py

    with h5py.File(path) as f:
        missing = []
        f.visititems(lambda name, obj: missing.append(name) if isinstance(obj, h5py.Dataset)
                     and "units" not in obj.attrs else None)
    assert not missing


def test_cli_montecarlo(tmp_path):
    tol = tmp_path / "tol.yaml"
    tol.write_text(SMALL)
    out = tmp_path / "mc"
    result = CliRunner().invoke(app, ["montecarlo", "--tolerances", str(tol), "-n", "10",
                                      "--seed", "2", "--points", "80", "--workers", "1",
                                      "--chunk", "4", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "largest cross-coupling per variant" in result.output
    assert "# solved: 10 modal" in result.output
    for name in ("montecarlo.h5", "montecarlo_bands.png", "montecarlo_cross_coupling.png",
                 "montecarlo_margins.png"):
        assert (out / name).stat().st_size > 0
    tol.write_text("schema_version: 1\nparameters: {gas.vertical.frequency_hz: "
                   "{distribution: normal, relative: 0.01}}\n")
    result = CliRunner().invoke(app, ["montecarlo", "--tolerances", str(tol), "-n", "10",
                                      "--out", str(tmp_path / "bad")])
    assert result.exit_code == 2
    assert result.output.count("\n") == 1 and "cannot vary in hamsas montecarlo" in result.output
    assert not (tmp_path / "bad").exists()


def test_elements_module_names_the_terms_frozen_design_relies_on(baseline):
    names = {t.element for t in elements.all_elements(baseline, F_IP)}
    for expected in ("gas[0].z.spring", "gas[0].z.dashpot", "gas[0].x.wand_counterweight",
                     "ip_leg[0].x.flexure", "ip_leg[0].x.loss",
                     "ip_leg[0].x.gravity_antispring", "little_pendulum[0].x.spring"):
        assert expected in names


def test_cli_montecarlo_on_a_dask_scheduler(tmp_path, no_figure_pixels):
    # the same numbers on a scheduler: the figures drawn from them are built, saved empty
    distributed = pytest.importorskip("distributed")
    tol = tmp_path / "tol.yaml"
    tol.write_text(SMALL)
    args = ["montecarlo", "--tolerances", str(tol), "-n", "8", "--seed", "2", "--points",
            "60", "--chunk", "3"]
    here = CliRunner().invoke(app, [*args, "--workers", "1", "--out", str(tmp_path / "a")])
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        there = CliRunner().invoke(app, [*args, "--scheduler", cluster.scheduler_address,
                                         "--out", str(tmp_path / "b")])
    assert here.exit_code == 0 and there.exit_code == 0, there.output
    a, b = (read_montecarlo(tmp_path / d / "montecarlo.h5") for d in "ab")
    np.testing.assert_array_equal(a["variants/min_margin"], b["variants/min_margin"])
    np.testing.assert_array_equal(a["bands/histogram"], b["bands/histogram"])


def test_histograms_take_identical_values():
    # a tolerance file that moves nothing a margin sees gives identical margins; numpy
    # cannot bin a zero-width range, the plot must still be drawn
    import matplotlib.pyplot as plt

    from hamsas_cli.plots.studies import _histogram

    fig, ax = plt.subplots()
    _histogram(ax, np.full(50, 0.2933), 40)
    _histogram(ax, np.array([-210.4]), 60)
    counts = [p.get_height() for p in ax.patches]
    assert sum(counts) == 51
    plt.close(fig)


def test_montecarlo_study_report_is_frozen_and_its_percentiles_are_the_variants(
        baseline, tmp_path):
    # The median margins of the report are those of the same variants assembled and
    # solved one at a time (test_reductions_equal_the_gathered_responses' route).
    file = tmp_path / "tol.yaml"
    file.write_text(SMALL)
    opened, ticks = [], []

    @contextlib.contextmanager
    def progress(n_chunks):
        opened.append(n_chunks)
        yield ticks.append

    n = 12
    report = montecarlo_study(baseline, file, baseline_path(), n_variants=n, seed=7,
                              ip_frequency_hz=F_IP, fmin_hz=0.01, fmax_hz=40, points=200,
                              chunk=5, workers=1, progress=progress)
    assert isinstance(report, MonteCarloReport)
    with pytest.raises(dataclasses.FrozenInstanceError):
        report.seed = 0
    assert opened == [3] and ticks == [1, 1, 1] and report.n_chunks == 3
    assert report.status_counts.sum() == n
    f = log_grid(0.01, 40, 200)
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    tol = report.tolerances
    lever = baseline.noise.requirement.lever_arm_m
    margins = np.array([[b.margin.min() for b in noise_budget(
        f, transmissibility(m, f).values, inputs.ground_asd, inputs.requirement_asd,
        lever).values()] for m in variant_models(baseline, tol, report.result.deviations)])
    np.testing.assert_allclose(report.min_margin_percentiles,
                               np.percentile(margins, [5, 50, 95], axis=0).T, rtol=1e-8)


def test_a_study_where_no_variant_is_stable_names_no_pair(tmp_path):
    """IP flexures detuned by 1 % each (the shipped 1e-4 x 100: 1 % of a flexure is ~4x a
    leg's net stiffness) leave no stable variant: no cross coupling has a median, so no
    pair is named (it printed 'x <- ground y nan dB', and numpy warned of an all-NaN
    slice, found by the hostile-inputs suite)."""
    text = SHIPPED.read_text().replace("relative: 1.0e-4", "relative: 0.01")
    assert text != SHIPPED.read_text()
    tol = tmp_path / "tol.yaml"
    tol.write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        result = CliRunner().invoke(app, ["montecarlo", "--tolerances", str(tol), "-n", "2",
                                          "--points", "8", "--workers", "1",
                                          "--out", str(tmp_path / "out")])
    assert result.exit_code == 0 and result.exception is None, result.output
    assert "largest median pair: n/a (no variant is stable)" in result.output
