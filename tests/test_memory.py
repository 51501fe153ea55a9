"""Memory limits (issue 12, item 3; issue 18, item 5): sizes, the one-line refusal, and
honest estimates.

Every writing command is held to its ``need ~X``: the growth of its maximum resident size
beyond start-up at most 1.25x the estimate, the estimate at most 4x the growth
(:data:`OVER`, :data:`UNDER`; the last test). Each estimator is held to a factor 2 of the peak tracemalloc measures on a modest run
(numpy registers its buffers with tracemalloc, so the peak is the arrays' real high-water
mark). Why 2: the default limit is half of the available memory
(:data:`hamsas_cli.resources.DEFAULT_FRACTION`), so a run whose estimate passes it needs at
most all of the available memory even if the estimate is low by 2; and an estimate high
by less than 2 refuses only runs that would have taken more than half of the limit. A
tighter bound would chase allocator details (numpy's temporary elision, BLAS workspaces)
that change between versions; a looser one would make the limit meaningless.
"""

from __future__ import annotations

import contextlib
import gc
import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest
from conftest import variant
from typer.testing import CliRunner

from hamsas_cli import resources
from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import baseline_path
from hamsas_cli.errors import ConfigError
from hamsas_cli.model.assembly import assemble
from hamsas_cli.montecarlo.report import montecarlo_study
from hamsas_cli.montecarlo.study import (
    HISTOGRAM_COPIES,
    HISTOGRAM_WINDOW_BINS,
    montecarlo_memory_bytes,
)
from hamsas_cli.montecarlo.tolerances import load_tolerances
from hamsas_cli.noise.budget import noise_budget, noise_budget_memory_bytes
from hamsas_cli.noise.ground import load_noise_inputs
from hamsas_cli.resources import (
    available_memory_bytes,
    default_memory_limit_bytes,
    format_bytes,
    parse_memory,
    require_memory,
)
from hamsas_cli.solve.transmissibility import (
    log_grid,
    transmissibility,
    transmissibility_memory_bytes,
)
from hamsas_cli.studies import sweep
from hamsas_cli.studies.damp import damp_memory_bytes, damp_study
from hamsas_cli.studies.sweep import (
    batch_transmissibility,
    configure,
    features,
    grid_points,
    parse_axis,
    sweep_features,
    sweep_memory_bytes,
)
from hamsas_cli.studies.tune import tune_study


def peak_bytes(fn, warm_up=None) -> tuple[int, object]:
    """tracemalloc's peak [bytes] while ``fn()`` runs (after a warm-up call), and its value.

    The warm-up (``warm_up()``, else ``fn()``) imports and caches what the run touches once,
    so that the peak is the run's own arrays; a smaller run of the same code does that."""
    (warm_up or fn)()
    gc.collect()
    tracemalloc.start()
    try:
        value = fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return peak, value


def within_2(estimate: int, measured: int) -> None:
    assert measured / 2 <= estimate <= 2 * measured, (
        f"estimate {format_bytes(estimate)} vs measured {format_bytes(measured)}")


# --------------------------------------------------------------------------- sizes
@pytest.mark.parametrize("text, expected", [
    ("2GB", 2 * 10**9), ("500MiB", 500 * 2**20), ("1e9", 10**9), ("1.5 gb", 15 * 10**8),
    ("4096", 4096), ("2 KiB", 2048), ("3TB", 3 * 10**12), (" 7 b ", 7), ("0.5GiB", 2**29),
    ("1E3kB", 10**6),
])
def test_parse_memory(text, expected):
    assert parse_memory(text) == expected


@pytest.mark.parametrize("text", ["", "abc", "2XB", "-1GB", "0", "0.1", "nan", "inf",
                                  "1e400", "2G", "GB", "1,5GB", "2 GB free"])
def test_parse_memory_refuses_in_one_line(text):
    with pytest.raises(ConfigError) as error:
        parse_memory(text)
    message = str(error.value)
    assert "\n" not in message and message.startswith("--max-memory = ")
    assert "expected a size such as 2GB, 500MiB or 1e9" in message


def test_require_memory_names_what_and_the_numbers():
    """The estimate given plus what every run costs (RUN_BYTES) meets the limit."""
    require_memory("fits", 10**9 - resources.RUN_BYTES, 10**9)  # at the limit: allowed
    with pytest.raises(ConfigError, match="need ~1 GB"):
        require_memory("fits", 10**9 - resources.RUN_BYTES + 1, 10**9)
    with pytest.raises(ConfigError) as error:
        require_memory("transmissibility: 1e+08 points x 2 variants",
                       19_200_000_000 - resources.RUN_BYTES, 3_900_000_000, "fewer --points")
    assert str(error.value) == (
        "transmissibility: 1e+08 points x 2 variants need ~19.2 GB; the limit is 3.9 GB "
        "(--max-memory): fewer --points, or raise --max-memory")


def test_format_bytes():
    assert [format_bytes(n) for n in (512, 1536, 2.5e6, 19.2e9, 3e12)] == [
        "512 B", "1.54 kB", "2.5 MB", "19.2 GB", "3 TB"]


def test_available_memory_reads_meminfo_and_a_cgroup_limit(tmp_path, monkeypatch):
    (tmp_path / "meminfo").write_text("MemTotal:  8000 kB\nMemFree: 100 kB\n"
                                      "MemAvailable:    4000 kB\n")
    monkeypatch.setattr(resources, "MEMINFO", tmp_path / "meminfo")
    monkeypatch.setattr(resources, "CGROUP", tmp_path / "no-cgroup")
    assert available_memory_bytes() == 4000 * 1024
    assert default_memory_limit_bytes() == 2000 * 1024
    cgroup = tmp_path / "cgroup"
    cgroup.mkdir()
    (cgroup / "memory.max").write_text("3000000\n")
    (cgroup / "memory.current").write_text("1000000\n")
    monkeypatch.setattr(resources, "CGROUP", cgroup)
    assert available_memory_bytes() == 2_000_000          # the container's is smaller
    (cgroup / "memory.max").write_text("max\n")
    assert available_memory_bytes() == 4000 * 1024
    monkeypatch.setattr(resources, "MEMINFO", tmp_path / "missing")  # os.sysconf fallback
    assert available_memory_bytes() > 0


def test_this_machine_has_some_memory():
    assert 0 < default_memory_limit_bytes() <= available_memory_bytes()


# --------------------------------------------------------------------------- estimates
@pytest.mark.parametrize("solver, n", [("modal", 50_000), ("direct", 20_000)])
def test_transmissibility_estimate_within_2_of_the_measured_peak(baseline, solver, n):
    model = assemble(baseline, 0.03)
    f = log_grid(1e-3, 1e3, n)
    measured, result = peak_bytes(lambda: transmissibility(model, f, solver))
    assert result.solver == solver
    within_2(transmissibility_memory_bytes(model, n, solver), measured)


def test_auto_is_estimated_for_the_solver_it_picks(baseline):
    model = assemble(baseline, 0.03)
    auto = transmissibility_memory_bytes(model, 10**6)
    assert auto == transmissibility_memory_bytes(model, 10**6, "modal")  # baseline: modal
    assert transmissibility_memory_bytes(model, 10**6, "direct") > 5 * auto
    # kept results add one (nfreq, 6, 6) complex array each
    assert (transmissibility_memory_bytes(model, 10**6, results=3) - auto
            == 2 * 10**6 * 36 * 16)


def test_a_huge_transmissibility_is_refused_with_its_numbers(baseline):
    model = assemble(baseline, 0.03)
    needed = transmissibility_memory_bytes(model, 10**8, results=2)
    assert needed > 2 * 10**8 * 36 * 16  # two results of 576 B per point at least
    with pytest.raises(ConfigError, match=rf"^transmissibility: 1e\+08 points x 2 variants "
                       rf"need ~{format_bytes(needed + resources.RUN_BYTES)}; the limit is "
                       r"3\.9 GB"):
        require_memory("transmissibility: 1e+08 points x 2 variants", needed, 3_900_000_000,
                       "fewer --points")


def test_sweep_estimate_within_2_of_the_measured_peak(baseline):
    axes = [parse_axis("ip.frequency_hz=0.02:0.04:20")]
    f = log_grid(0.01, 40, 2000)
    ground, requirement = np.full((len(f), 6), 1e-8), np.full(len(f), 1e-9)

    def run():
        models = [assemble(p, f_ip) for p, f_ip in
                  (configure(baseline, axes, point, "test") for point in grid_points(axes))]
        return sweep_features(models, f, ground, requirement, 1.0)

    measured, _ = peak_bytes(run)
    within_2(sweep_memory_bytes(20, len(f)), measured)


def test_sweep_blocks_give_the_same_features_as_one_batch(baseline, monkeypatch):
    axes = [parse_axis("ip.frequency_hz=0.02:0.04:7")]
    models = [assemble(p, f_ip) for p, f_ip in
              (configure(baseline, axes, point, "test") for point in grid_points(axes))]
    f = log_grid(0.01, 40, 300)
    inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
    args = (inputs.ground_asd, inputs.requirement_asd, 1.0)
    whole = features(f, batch_transmissibility(models, f), *args)
    monkeypatch.setattr(sweep, "BLOCK_BYTES", 3 * sweep.RESPONSE_COPIES * len(f) * 576)
    assert sweep.block_size(len(f)) == 3       # 7 points: blocks of 3, 3, 1
    blocks = sweep_features(models, f, *args)
    assert blocks.keys() == whole.keys()
    for name in whole:
        np.testing.assert_allclose(blocks[name], whole[name], rtol=1e-12, err_msg=name)


def test_a_huge_sweep_grid_is_estimated_by_its_points():
    one = sweep_memory_bytes(1, 2000)
    million = sweep_memory_bytes(10**6, 2000)
    # the responses are solved in blocks: a million points cost their configs and models
    assert million - one < 10**6 * sweep.POINT_BYTES + sweep.BLOCK_BYTES
    assert million > 10**6 * sweep.POINT_BYTES


def test_noise_budget_estimate_within_2_of_the_measured_peak(baseline):
    n = 100_000
    f = log_grid(0.01, 40, n)
    t = transmissibility(assemble(baseline, 0.03), f).values  # not counted: estimated apart

    def run():
        inputs = load_noise_inputs(baseline.noise, baseline_path(), f)
        return noise_budget(f, t, inputs.ground_asd, inputs.requirement_asd, 1.0)

    measured, _ = peak_bytes(run)
    within_2(noise_budget_memory_bytes(n), measured)


def test_damp_estimate_within_2_of_the_measured_peak(baseline):
    """2000 points: the estimate is linear in them and nothing else is counted (the ratio
    was 1.13 at 1000, 2000 and 5000 points)."""
    n = 2000
    params = variant(baseline, f"noise.frequency_grid.points={n}")
    measured, report = peak_bytes(lambda: damp_study(params, baseline_path()))
    within_2(damp_memory_bytes(n, len(report.variants)), measured)


def test_tune_is_estimated_by_its_kept_results(baseline):
    """tune keeps four cases (before, tuned, +-1 %) per variant, each a transmissibility and
    an x budget: what the CLI passes as ``results`` and ``budgets``. 10000 points: the
    estimate (~100 MB) is linear in them, and its ratio to the peak was 1.15 at 20000, 1.20
    at 10000 and 1.27 at 5000 points (half the CPU of 20000)."""
    n = 10_000
    params = variant(baseline, f"noise.frequency_grid.points={n}")
    measured, report = peak_bytes(lambda: tune_study(params, baseline_path()))
    kept = 4 * len(report.variants)
    model = assemble(params, params.ip_variants[0].frequency_hz)
    within_2(transmissibility_memory_bytes(model, n, results=kept + 1)
             + noise_budget_memory_bytes(n, budgets=kept), measured)


def test_montecarlo_estimate_within_2_of_the_measured_peak(baseline):
    """A run where the per-variant terms make the estimate (the shipped tolerances: the
    histogram's window is below :data:`HISTOGRAM_WINDOW_BINS`). 4000 variants in chunks of
    125 (18 MB estimated): the running chunk 77 % of it and the rows 17 %, as at 8000 in
    chunks of 250 (35 MB: 79 % and 17 %), at half the CPU; the estimate over the peak was
    1.08 there and 0.84 here, where the fixed caches weigh more (0.80 at 2000 variants)."""
    n, points, chunk = 4000, 20, 125

    def run(n_variants=n):
        return montecarlo_study(baseline, None, baseline_path(), n_variants=n_variants,
                                seed=3, ip_frequency_hz=0.03, fmin_hz=0.01, fmax_hz=40,
                                points=points, chunk=chunk, workers=1)

    # warm-up: one chunk of the same run (every import and cache)
    measured, report = peak_bytes(run, warm_up=lambda: run(chunk))
    within_2(montecarlo_memory_bytes(n, points, len(report.tolerances.keys), chunk, 1),
             measured)


WIDE_TOLERANCES = """schema_version: 1
description: "wide: 10x the shipped positions, 6-12x the shipped stiffnesses"
parameters:
  gas.position_offset_m.*.*: {distribution: uniform, absolute: 5.0e-3}
  ip.position_offset_m.*.*: {distribution: uniform, absolute: 5.0e-3}
  gas.stiffness_scale.vertical.*: {distribution: normal, relative: 0.12}
  gas.stiffness_scale.horizontal.*: {distribution: normal, relative: 0.12}
  optical_table.mass_kg: {distribution: normal, relative: 0.1}
"""


def test_a_wide_tolerance_window_is_estimated_by_its_width(baseline, tmp_path):
    """Issue 18: the estimate took a 400-bin histogram window (the shipped tolerances'
    317-381); wide tolerances spread the deviations over more bins, and the peak grew past
    the estimate (3x at 1542 bins). The window really is wider here, and the estimate at
    the window measured holds the peak within 2."""
    wide = tmp_path / "wide.yaml"
    wide.write_text(WIDE_TOLERANCES)
    n, points, chunk = 100, 500, 50

    def run():
        return montecarlo_study(baseline, wide, baseline_path(), n_variants=n, seed=3,
                                ip_frequency_hz=0.03, fmin_hz=0.01, fmax_hz=40,
                                points=points, chunk=chunk, workers=1)

    measured, report = peak_bytes(run)
    window = report.result.histogram.counts.shape[2]
    assert window > 2 * HISTOGRAM_WINDOW_BINS, window
    within_2(montecarlo_memory_bytes(n, points, len(report.tolerances.keys), chunk, 1,
                                     window_bins=window), measured)


def test_a_window_wider_than_the_limit_allows_is_refused_before_it_is_allocated(baseline,
                                                                               tmp_path):
    """The study passes the up-front check (its estimate at 400 bins is below the limit),
    then its deviations span more bins than the limit allows: one line, exit 2, nothing
    written, and no histogram of that width was allocated (the check precedes it)."""
    (tmp_path / "wide.yaml").write_text(WIDE_TOLERANCES)
    args = ["montecarlo", "--tolerances", "wide.yaml", "-n", "250", "--points", "1000",
            "--chunk", "125", "--workers", "1", "--out", "run"]
    nf, keys = 1000, len(load_tolerances(tmp_path / "wide.yaml", baseline).keys)
    fits = montecarlo_memory_bytes(250, nf, keys, 125, 1) + resources.RUN_BYTES
    limit = fits + 6 * nf * 8 * HISTOGRAM_COPIES * 100  # room for 100 bins more than 400
    with contextlib.chdir(tmp_path):
        result = CliRunner().invoke(app, [*args, "--max-memory", str(limit)])
    assert result.exit_code == 2, result.output
    line = result.output.strip()
    assert "\n" not in line and "(--max-memory) allows" in line, line
    allowed = int(line.split("more than the ")[1].split()[0])
    assert HISTOGRAM_WINDOW_BINS + 99 <= allowed <= HISTOGRAM_WINDOW_BINS + 101, line
    assert list(tmp_path.iterdir()) == [tmp_path / "wide.yaml"]


def test_montecarlo_refuses_above_the_limit_before_any_grid(baseline):
    with pytest.raises(ConfigError, match=r"^montecarlo: 10000000 variants x 1000 points, "
                       r"chunks of 250 on 1 worker\(s\) need ~1\d\.\d GB; the limit is 1 GB"):
        montecarlo_study(baseline, None, baseline_path(), n_variants=10**7, seed=1,
                         ip_frequency_hz=0.03, fmin_hz=0.01, fmax_hz=40, points=1000,
                         chunk=250, workers=1, memory_limit_bytes=10**9)


@pytest.mark.parametrize("args", [
    ["transmissibility", "--points", "3000"],
    ["noise"],
    ["tune"],
    ["damp"],
    ["sweep", "--set", "ip.frequency_hz=0.01:0.05:5"],
    ["montecarlo", "-n", "100"],
])
def test_each_command_refuses_above_max_memory_before_writing(tmp_path, args):
    """``--max-memory 1MB`` is below what any of these runs needs: one line naming the
    estimate and the limit, exit 2, no run folder (the check comes before the work)."""
    out = tmp_path / "run"
    result = CliRunner().invoke(app, [*args, "--max-memory", "1MB", "--out", str(out)])
    assert result.exit_code == 2, result.output
    line = result.output.strip()
    assert "\n" not in line and "the limit is 1 MB (--max-memory)" in line and "need ~" in line
    assert not out.exists() and not list(tmp_path.iterdir())


# --------------------------------------------------------------------------- whole commands
BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
sys.path.insert(0, str(BENCH))

import bench_memory  # noqa: E402

OVER = 1.25
"""The growth may exceed the estimate by at most this factor (issue 18 item 5): with the
default limit at half the available memory, a run that passes uses at most 5/8 of it."""

UNDER = 4.0
"""The estimate may exceed the growth by at most this factor: one :data:`hamsas_cli.resources.RUN_BYTES` stands
for every command's late imports and figures, 60 MB (synth) to 200 MB (transmissibility),
so the lightest runs are over by ~3; the 10x of the old Monte Carlo histogram fails."""


@pytest.mark.parametrize("args", [
    ["transmissibility", "--points", "4000"],
    ["noise", "--set", "noise.frequency_grid.points=4000"],
    ["tune", "--set", "noise.frequency_grid.points=2000"],
    ["damp", "--set", "noise.frequency_grid.points=500"],
    ["sweep", "--set", "ip.frequency_hz=0.02:0.04:10"],
    ["montecarlo", "--workers", "1", "-n", "100", "--points", "200"],
    # its histograms 61 % of the estimate: the old 2402-bin window's is 8.2x the growth
    # (8.7x at 10000 points, at 1.3x the CPU)
    ["montecarlo", "--workers", "1", "-n", "40", "--points", "5000"],
    ["statespace"],
    ["synth", "--dof", "x", "--points", "2000"],
    ["fit", "m600.csv", "--dof", "x"],
], ids=lambda args: " ".join(args[:3]))
def test_the_estimate_holds_the_growth_beyond_start_up(args):
    """Each command, in a fresh process: the growth of its maximum resident size beyond
    start-up (VmHWM, docs/reliability.md) against the ``need ~X`` it refuses with.
    Sizes are small (a few s of CPU each); benchmarks/bench_memory.py runs larger ones."""
    def refused(args, folder):  # in this process: no second start-up to pay for
        with contextlib.chdir(folder):
            result = CliRunner().invoke(app, [*args, "--max-memory", "1", "--out", "r"])
        assert result.exit_code == 2, result.output
        return bench_memory.stated_bytes(result.output)

    def measured_file(args, folder):  # fit's input, made in this process (not measured)
        if args[0] == "fit":
            made = CliRunner().invoke(app, ["synth", "--dof", "x", "--points",
                                            args[1][1:-4], "-o", str(Path(folder) / args[1])])
            assert made.exit_code == 0, made.output

    estimate, growth = bench_memory.measure(args, refused, measured_file)
    assert growth <= OVER * estimate, (
        f"grew {format_bytes(growth)} beyond start-up, estimate {format_bytes(estimate)}")
    assert estimate <= UNDER * growth, (
        f"estimate {format_bytes(estimate)}, grew only {format_bytes(growth)}")
