"""The ``hamsas`` command line: parse, call the library, write files. Nothing physical here."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import typer

from hamsas_cli import dofs, plots
from hamsas_cli.cli.app import (
    ConfigArg,
    FigureFormatOpt,
    ForceOpt,
    IPFreqOpt,
    MaxMemoryOpt,
    OutOpt,
    SetOpt,
    _params,
    app,
    check_band,
    check_memory,
    coupling_text,
    echo_legend,
    run_output,
    shown_source,
    user_errors,
)
from hamsas_cli.cli.json_out import JsonOpt, echo_json, json_plain  # noqa: F401  (re-exported)
from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import (
    MAX_POINTS,
    Parameters,
    config_hash,
    to_yaml,
)
from hamsas_cli.errors import HamsasError
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.hdf5 import (
    write_noise,
    write_statespace,
    write_transmissibility,
)
from hamsas_cli.io.provenance import check_replaceable
from hamsas_cli.model.assembly import assemble
from hamsas_cli.model.derived import derived_quantities
from hamsas_cli.noise.budget import noise_budget, noise_budget_memory_bytes
from hamsas_cli.solve.features import NOTE_BAND_HZ, cross_coupling
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.statespace import state_space
from hamsas_cli.solve.transmissibility import (
    Solver,
    log_grid,
    plotting_grid,
    transmissibility,
    transmissibility_memory_bytes,
)
from hamsas_cli.studies.inputs import config_noise_inputs
from hamsas_cli.studies.readings import format_markdown, format_text, seed_readings
from hamsas_cli.units import COUPLING_FLOOR_DB, ROUND_OFF_COUPLING_DB, amplitude_db


@app.command("transmissibility")
@user_errors
def transmissibility_command(
    ctx: typer.Context,
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    fmin: Annotated[float | None, typer.Option(help="Lowest frequency [Hz] (default: config).")]
    = None,
    fmax: Annotated[float | None, typer.Option(help="Highest frequency [Hz] (default: config).")]
    = None,
    points: Annotated[int | None, typer.Option(help="Number of log-spaced frequencies "
                                                    "(default: config).")] = None,
    solver: Annotated[Solver, typer.Option(
        help="auto (modal, or direct where the modal basis is ill-conditioned), modal or "
        "direct (batched numpy.linalg.solve); the one used is stored in the HDF5.")]
    = "auto",
    set_: SetOpt = None,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
) -> None:
    """Ground-to-table 6x6 transmissibility for every IP variant: HDF5 + PNG per variant.

    Writes <run>/<variant>/transmissibility.h5 and two figures per variant, and
    <run>/transmissibility_x_variants.png (or .pdf, .svg) with several variants.
    """

    params, source = _params(config, ip_freq, set_)
    grid = {f"frequency_grid.{key}": value for key, value in
            (("fmin_hz", fmin), ("fmax_hz", fmax), ("points", points)) if value is not None}
    params = with_values(params, grid, "command line (--fmin/--fmax/--points)")
    g = params.frequency_grid
    f = log_grid(g.fmin_hz, g.fmax_hz, g.points)
    chash = config_hash(params)
    yaml_text = to_yaml(params)

    name = _run_title(source, set_)
    n_variants = len(params.ip_variants)
    check_memory(max_memory, f"transmissibility: {len(f):g} points x {n_variants} variants",
                 solve_bytes(params, len(f), 2 * n_variants + 2, solver), "fewer --points")

    with run_output(ctx, "transmissibility", params, config, out, force) as run:
        computed = [(v, m, r, modes(m)) for v, m, r in solve_variants(params, f, solver)]
        # Drawn on the grid plus the resonances, so a high-Q peak shows at its height; the
        # file holds that curve too (resonance_refined/).
        refined = {v.name: transmissibility(m, plotting_grid(m, f), solver)
                   for v, m, _, _ in computed}
        for variant, model, result, mode_list in computed:
            write_transmissibility(
                run.path(variant.name, "transmissibility.h5"), result, model, mode_list,
                variant=variant.name, ip_frequency_hz=variant.frequency_hz,
                config_yaml=yaml_text, config_hash=chash, source=source,
                refined=refined[variant.name],
            )
            label = {variant.name: refined[variant.name]}
            save_figure(plots.plot_transmissibility(
                label, ["x", "rz"],
                f"x and yaw: {name}, {variant.name} (IP {variant.frequency_hz:g} Hz)",
                band_hz=NOTE_BAND_HZ), run.path(variant.name,
                                                f"transmissibility_x_yaw.{figure_format}"))
            save_figure(plots.plot_transmissibility(
                label, ["z", "rx", "ry"],
                f"z, roll and pitch: {name}, {variant.name} (IP {variant.frequency_hz:g} Hz)"),
                run.path(variant.name, f"transmissibility_z_roll_pitch.{figure_format}"))
            typer.echo(f"{variant.name}: transmissibility solved ({result.solver} solver, "
                       f"{len(f)} points)")
        if len(computed) > 1:
            save_figure(plots.plot_transmissibility(refined, ["x"], f"x: {name}, all IP variants",
                                                    band_hz=NOTE_BAND_HZ),
                        run.path(f"transmissibility_x_variants.{figure_format}"))


def _run_title(source: str, set_: list[str] | None) -> str:
    """The run as a figure title names it: the config file's stem and any ``--set``."""
    return Path(source).stem + (" + --set " + ", ".join(set_) if set_ else "")


def solve_bytes(params: Parameters, n_points: int, results: int,
                 solver: str = "auto") -> int:
    """Peak memory [bytes] of solving ``params`` on ``n_points`` frequencies with
    ``results`` transmissibilities kept (the first variant's model stands for all)."""
    model = assemble(params, params.ip_variants[0].frequency_hz)
    return transmissibility_memory_bytes(model, n_points, solver, results=results)


def solve_variants(params: Parameters, frequency_hz: Any, solver: str = "auto"
                    ) -> list[tuple[Any, Any, Any]]:
    """(variant, model, transmissibility) for every IP variant: one batched solve each."""
    out = []
    for variant in params.ip_variants:  # a handful of variants, each one batched solve
        model = assemble(params, variant.frequency_hz)
        out.append((variant, model, transmissibility(model, frequency_hz, solver)))
    return out


def _budget_json(budget: Any) -> dict[str, Any]:
    """One DOF's noise budget summary for ``hamsas noise --json``."""
    k = int(budget.margin.argmin())
    return {"rms": budget.cumulative_rms[0], "unit": budget.unit, "met": budget.met,
            "min_margin": budget.margin[k], "min_margin_frequency_hz": budget.frequency_hz[k],
            "bands": [{"start_hz": b.start_hz, "stop_hz": b.stop_hz,
                       "worst_factor": b.worst_factor,
                       "worst_frequency_hz": b.worst_frequency_hz} for b in budget.bands],
            "verdict": noise_verdict(budget)}


def noise_verdict(budget: Any) -> str:
    """One DOF's verdict in words: met or violated, where, and the smallest margin
    (requirement / table ASD, as ``tune`` and ``damp`` print it; below 1 is a violation)."""
    k = int(budget.margin.argmin())
    smallest = (f"smallest margin {budget.margin[k]:.3g} at {budget.frequency_hz[k]:.3g} Hz")
    if budget.met:
        return f"met ({smallest})"
    bands = ", ".join(f"{b.start_hz:.3g}-{b.stop_hz:.3g} Hz" for b in budget.bands)
    return f"VIOLATED in {bands}; {smallest} ({1 / budget.margin[k]:.3g}x the requirement)"


@app.command("noise")
@user_errors
def noise_command(
    ctx: typer.Context,
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    ground: Annotated[list[Path] | None, typer.Option(
        "--ground", metavar="FILE[:COLUMN]", help="Site ground spectrum CSV (frequency_hz, "
        "*_m_per_rthz columns) replacing the config's site spectra: the envelope of its "
        "columns, or FILE:COLUMN one (z for z_asd_m_per_rthz); repeat for an envelope of "
        "several.")] = None,
    requirement: Annotated[Path | None, typer.Option(
        help="Requirement CSV (frequency_hz and the config's requirement column, or one "
        "other column) replacing the config's.")] = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    set_: SetOpt = None,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Seismic noise budget per DOF and IP variant: ground through T, against the requirement.

    Ground translation: envelope of the site spectra above the join frequency, Peterson's
    NLNM shape below it (horizontal = vertical); tilt from Rayleigh waves; the six ground
    inputs incoherent. Writes <run>/<variant>/noise.h5 and <run>/noise_<dof>.png.
    """

    params, source = _params(config, ip_freq, set_)
    settings = params.noise
    chash = config_hash(params)
    yaml_text = to_yaml(params)
    settings_text = to_yaml(settings)
    n, n_variants = settings.frequency_grid.points, len(params.ip_variants)
    check_memory(max_memory, f"noise: {n:g} points x {n_variants} variants",
                 solve_bytes(params, n, n_variants)
                 + noise_budget_memory_bytes(n, budgets=n_variants),
                 "fewer noise.frequency_grid.points")
    with run_output(ctx, "noise", params, config, out, force, quiet=json_) as run:
        inputs = config_noise_inputs(params, source, ground or (), requirement)
        f = inputs.frequency_hz
        computed = solve_variants(params, f)
        budgets = {
            variant.name: noise_budget(f, result.values, inputs.ground_asd,
                                       inputs.requirement_asd,
                                       settings.requirement.lever_arm_m)
            for variant, _, result in computed
        }
        for variant, _, _ in computed:
            write_noise(run.path(variant.name, "noise.h5"), budgets[variant.name], inputs,
                        variant=variant.name, ip_frequency_hz=variant.frequency_hz,
                        settings_text=settings_text, config_yaml=yaml_text,
                        config_hash=chash, source=source)
        name = _run_title(source, set_)
        ground_text = (f"ground: envelope of {_stems(inputs.sources['site_spectra'])} above "
                       f"{settings.ground.join_frequency_hz:g} Hz, "
                       f"{_stems(inputs.sources['low_noise_model'])} shape below")
        for dof in dofs.TABLE_DOFS:
            per_variant = {variant: b[dof] for variant, b in budgets.items()}
            save_figure(plots.plot_noise(
                per_variant, dof, settings.requirement.lever_arm_m, f"{dof}: {name}",
                ground=ground_text, tilt_scale=settings.tilt.scale),
                run.path(f"noise_{dof}.{figure_format}"))
        if not json_:
            _echo_noise_table(settings, inputs, budgets)
    if json_:
        echo_json({
            "command": "noise",
            "run_folder": run.folder,
            "units": {"rms": "the DOF's 'unit' (m or rad)", "min_margin": "",
                      "bands": {"start_hz": "Hz", "stop_hz": "Hz", "worst_factor": "",
                                "worst_frequency_hz": "Hz"}},
            "sources": inputs.sources,
            "lever_arm_m": settings.requirement.lever_arm_m,
            "figures": [run.shown(f"noise_{dof}.{figure_format}") for dof in dofs.TABLE_DOFS],
            "variants": {v.name: {
                "ip_frequency_hz": v.frequency_hz,
                "file": run.shown(v.name, "noise.h5"),
                "dofs": {dof: _budget_json(b) for dof, b in budgets[v.name].items()},
            } for v, _, _ in computed},
        })


def _stems(sources: str) -> str:
    """File names without folders or suffixes, for a figure title (``"; "`` lists)."""
    return ", ".join(Path(p.partition(" [")[0]).stem for p in sources.split("; "))


def _echo_noise_table(settings: Any, inputs: Any, budgets: dict[str, Any]) -> None:
    """The console table of ``hamsas noise``: the inputs, then rms and verdict per DOF."""
    tilt = settings.tilt
    typer.echo(f"# ground: envelope of {shown_source(inputs.sources['site_spectra'])} above "
               f"{settings.ground.join_frequency_hz:g} Hz, "
               f"{shown_source(inputs.sources['low_noise_model'])} "
               "shape below (continuous at the join); horizontal = vertical")
    typer.echo(f"# tilt: Rayleigh waves, |theta| = 2 pi f |z| / c_R, c_R from "
               f"{shown_source(inputs.sources['phase_velocity'])}, band {tilt.band_hz[0]:g}-"
               f"{tilt.band_hz[1]:g} Hz, scale {tilt.scale:g}; yaw: "
               + ("Love waves, pi f |x| / c" if tilt.yaw == "love" else "zero"))
    typer.echo(f"# requirement: {shown_source(inputs.sources['requirement'])}; angular DOFs: "
               f"divided by a {settings.requirement.lever_arm_m:g} m lever arm")
    typer.echo(f"{'dof':<4} {'variant':<10} {'rms':>10} {'unit':<4}  verdict")
    for dof in dofs.TABLE_DOFS:
        for name, b in budgets.items():
            budget = b[dof]
            typer.echo(f"{dof:<4} {name:<10} {budget.cumulative_rms[0]:>10.3g} "
                       f"{budget.unit:<4}  {noise_verdict(budget)}")
    grid = settings.frequency_grid
    echo_legend(f"rms: the table's RMS motion over the noise grid, {grid.fmin_hz:g}-"
                f"{grid.fmax_hz:g} Hz [unit]; margin: requirement ASD / table ASD at a "
                "frequency, below 1 a violation (VIOLATED in: the bands where it is); Nx the "
                "requirement: the ASD there is N times the requirement")


@app.command("coupling")
@user_errors
def coupling_command(
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    fmin: Annotated[float, typer.Option(help="Band start [Hz].")] = 0.01,
    fmax: Annotated[float, typer.Option(help="Band end [Hz].")] = 40.0,
    points: Annotated[int, typer.Option(help="Log-spaced frequencies in the band.")] = 2000,
    set_: SetOpt = None,
    max_memory: MaxMemoryOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Cross-couplings of the 6x6 transmissibility in dB: max over the band of |T_ij|/|T_jj|.

    Asymmetries come from the config (--set): gas.stiffness_scale, gas.position_offset_m,
    ip.position_offset_m, ip.flexure_stiffness_scale, optical_table.centre_of_mass_offset_m.
    Translation/rotation pairs use the noise.requirement.lever_arm_m arm. Tables show
    <-180 where a coupling is round-off (zero in a symmetric model); --json gives the
    numbers, -300 dB meaning exactly zero.
    """

    check_band("--fmin --fmax", fmin, fmax)
    if not 2 <= points <= MAX_POINTS:
        raise HamsasError(f"--points {points}: expected 2 to {MAX_POINTS} (the grids' limit)")
    params, _ = _params(config, ip_freq, set_)
    n_variants = len(params.ip_variants)
    check_memory(max_memory, f"coupling: {points:g} points x {n_variants} variants",
                 solve_bytes(params, points, n_variants + 2), "fewer --points")
    f = log_grid(fmin, fmax, points)
    lever_arm_m = params.noise.requirement.lever_arm_m
    solved = [(variant, amplitude_db(cross_coupling(result.values, lever_arm_m),
                                     COUPLING_FLOOR_DB))
              for variant, _, result in solve_variants(params, f)]
    if json_:
        off_diagonal = ~np.eye(6, dtype=bool)
        echo_json({
            "command": "coupling", "fmin_hz": fmin, "fmax_hz": fmax, "points": points,
            "lever_arm_m": lever_arm_m, "floor_db": COUPLING_FLOOR_DB,
            "rows": "table DOF i", "columns": "ground DOF j", "dofs": dofs.TABLE_DOFS,
            "units": {"coupling_db": "dB", "largest_cross_coupling_db": "dB"},
            "variants": {v.name: {
                "ip_frequency_hz": v.frequency_hz, "coupling_db": c,
                "largest_cross_coupling_db": c[off_diagonal].max(),
                "meets_1_percent": bool(c[off_diagonal].max() <= -40)} for v, c in solved},
        })
        return
    for variant, c in solved:
        typer.echo(f"# {variant.name}: max over {fmin:g}-{fmax:g} Hz of |T_ij|/|T_jj| [dB] "
                   "(row: table DOF i, column: ground DOF j)")
        typer.echo("     " + "".join(f"{d:>8}" for d in dofs.TABLE_DOFS))
        for i, d in enumerate(dofs.TABLE_DOFS):
            typer.echo(f"{d:<5}" + "".join(coupling_text(c[i, j], 8) for j in range(6)))
        off = c[~np.eye(6, dtype=bool)]
        typer.echo(f"largest cross-coupling {coupling_text(off.max())} dB "
                   f"({'meets' if off.max() <= -40 else 'exceeds'} the note's 1 % = -40 dB)"
                   + ("; <-180: round-off, the model is symmetric"
                      if off.max() < ROUND_OFF_COUPLING_DB else ""))


MAX_BRANCHES = 30
"""Most Maxwell branches per loss direction (``--branches``): 3 meet the baseline's best."""

STATESPACE_SUFFIXES = {".h5": "h5", ".hdf5": "h5", ".mat": "mat"}
"""File suffix -> state-space export format (``-o FILE`` decides the format by its name)."""


@app.command("statespace")
@user_errors
def statespace_command(
    ctx: typer.Context,
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    output: Annotated[Path | None, typer.Option(
        "-o", "--output", help="Write exactly this file (.h5, .hdf5 or .mat; one IP variant: "
        "--ip-freq F with a two-variant config). Default: a run folder (--out).")] = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    file_format: Annotated[Literal["h5", "mat"] | None, typer.Option(
        "--format", help="h5 (HDF5) or mat (Matlab, scipy.io); default: from the -o file's "
        "suffix, else h5.")] = None,
    fmin: Annotated[float, typer.Option(help="Lowest frequency [Hz] of the hysteretic fit "
                                        "and of the error measured.")] = 0.01,
    fmax: Annotated[float, typer.Option(help="Highest frequency [Hz] of the hysteretic fit "
                                        "and of the error measured.")] = 100.0,
    branches: Annotated[int | None, typer.Option(
        help="Maxwell branches per loss direction (default: the fewest that meet 0.5 dB/3 deg,"
             " or else come within 2 % of the best passive fit; 3 on the baseline).")] = None,
    set_: SetOpt = None,
    max_memory: MaxMemoryOpt = None,
) -> None:
    """State-space model (A, B, C, D; named states, inputs, outputs) for time-domain work.

    Inputs: ground_x .. ground_rz [m, rad], then force_<coordinate> on every free
    coordinate [N, N m]. Outputs: table_x .. table_rz, then q_<coordinate>. Exact for
    viscous damping; hysteretic loss (not causal) becomes a fitted Maxwell series over
    --fmin..--fmax; the line printed, and the file, give its error measured against the
    direct solve. Writes -o FILE exactly, or <run>/<variant>/statespace.h5 (or .mat).
    """

    if output is not None:
        if out is not None:
            raise HamsasError(f"-o {output} --out {out}: expected one of them (-o: one "
                              "file; --out: a run folder)")
        suffix_format = STATESPACE_SUFFIXES.get(output.suffix.lower())
        if suffix_format is None:
            raise HamsasError(f"-o {output}: expected a file name ending in "
                              f"{', '.join(STATESPACE_SUFFIXES)}")
        if file_format is not None and file_format != suffix_format:
            raise HamsasError(f"-o {output} --format {file_format}: the name says "
                              f"{suffix_format}; expected a matching name or format")
        file_format = suffix_format
        check_replaceable([output], force)
    file_format = file_format or "h5"
    check_band("--fmin --fmax", fmin, fmax)
    if branches is not None and not 1 <= branches <= MAX_BRANCHES:
        raise HamsasError(f"--branches {branches}: expected 1 to {MAX_BRANCHES} (each adds "
                          "three states per lossy direction)")
    params, source = _params(config, ip_freq, set_)
    variants = params.ip_variants
    if output is not None and len(variants) > 1:
        raise HamsasError(f"-o {output}: the config has {len(variants)} IP variants ("
                          f"{', '.join(v.name for v in variants)}); expected one (--ip-freq "
                          "F), or a run folder (--out) for one file per variant")
    # one variant at a time on a fixed fit grid: RUN_BYTES covers it (166 MB measured,
    # python benchmarks/bench_memory.py --only statespace)
    check_memory(max_memory, f"statespace: {len(variants)} variants", 0)
    chash, yaml_text = config_hash(params), to_yaml(params)

    def export(variant: Any, path: Path, shown: Path) -> None:
        ss = state_space(assemble(params, variant.frequency_hz), (fmin, fmax), branches)
        write_statespace(path, ss, file_format=file_format, variant=variant.name,
                         ip_frequency_hz=variant.frequency_hz, config_yaml=yaml_text,
                         config_hash=chash, source=source)
        typer.echo(f"{variant.name}: {shown}: {len(ss.states)} states, "
                   f"{len(ss.inputs)} inputs, {len(ss.outputs)} outputs; damping "
                   f"{ss.damping_note}")

    if output is not None:
        export(variants[0], output, output)
        return
    with run_output(ctx, "statespace", params, config, out, force) as run:
        for variant in variants:  # a handful of variants, one state space each
            name = f"statespace.{file_format}"
            export(variant, run.path(variant.name, name), run.shown(variant.name, name))


@app.command("derived")
@user_errors
def derived_command(
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    set_: SetOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Quantities the model derives from the table: wand arms, stiffnesses, saturations."""
    params, _ = _params(config, ip_freq, set_)
    if json_:
        echo_json({
            "command": "derived",
            "units": "each quantity's 'unit'",
            "variants": {v.name: {
                "ip_frequency_hz": v.frequency_hz,
                "quantities": {name: {"value": value, "unit": unit, "note": note}
                               for name, value, unit, note in
                               derived_quantities(params, v.frequency_hz)},
            } for v in params.ip_variants},
        })
        return
    for variant in params.ip_variants:
        typer.echo(f"# {variant.name}: IP tuned to {variant.frequency_hz:g} Hz")
        for name, value, unit, note in derived_quantities(params, variant.frequency_hz):
            typer.echo(f"{name:<44} {value:>12.5g} {unit:<8} {note}")


@app.command("seed-notes")
@user_errors
def seed_notes_command(
    config: ConfigArg = None,
    set_: SetOpt = None,
    output_format: Annotated[Literal["text", "md"], typer.Option(
        "--format", help="text: wrapped for a terminal; md: the Markdown table of "
        "docs/seed-notes.md.")] = "text",
) -> None:
    """Where the T060037 table and text disagree: what each reading implies."""

    params, _ = _params(config, None, set_)
    render = format_markdown if output_format == "md" else format_text
    typer.echo(render(seed_readings(params)))


# `hamsas fit` and `hamsas synth` live in cli_fit.py, `hamsas montecarlo` in
# cli_montecarlo.py; they register themselves on `app`.
