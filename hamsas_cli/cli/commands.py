"""The ``hamsas`` command line: parse, call the library, write files. Nothing physical here."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import typer

from hamsas_cli import dofs, plots
from hamsas_cli.cli.app import (
    ConfigArg,
    Dof,
    FigureFormatOpt,
    ForceOpt,
    IPFreqOpt,
    MaxMemoryOpt,
    OutOpt,
    SetOpt,
    _params,
    app,
    check_band,
    check_key_value,
    check_memory,
    coupling_text,
    echo_legend,
    run_output,
    shown_source,
    user_errors,
)
from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import (
    MAX_POINTS,
    Parameters,
    config_hash,
    to_yaml,
)
from hamsas_cli.config.types import FREQUENCY
from hamsas_cli.errors import HamsasError
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.hdf5 import (
    FEATURE_UNIT,
    key_unit,
    write_noise,
    write_statespace,
    write_sweep,
    write_transmissibility,
)
from hamsas_cli.io.provenance import check_replaceable
from hamsas_cli.io.reports import write_damp, write_tune
from hamsas_cli.model.assembly import assemble
from hamsas_cli.model.derived import derived_quantities
from hamsas_cli.noise.budget import noise_budget, noise_budget_memory_bytes
from hamsas_cli.resources import format_count
from hamsas_cli.solve.features import NOTE_BAND_HZ, cross_coupling
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.statespace import state_space
from hamsas_cli.solve.transmissibility import (
    Solver,
    Transmissibility,
    log_grid,
    plotting_grid,
    transmissibility,
    transmissibility_memory_bytes,
)
from hamsas_cli.studies.damp import damp_memory_bytes, damp_study
from hamsas_cli.studies.inputs import config_noise_inputs
from hamsas_cli.studies.readings import format_markdown, format_text, seed_readings
from hamsas_cli.studies.sweep import (
    configure,
    coupled_mode_hz,
    grid_points,
    grid_size,
    parse_axes,
    sweep_features,
    sweep_memory_bytes,
)
from hamsas_cli.studies.tune import tune_study
from hamsas_cli.units import COUPLING_FLOOR_DB, ROUND_OFF_COUPLING_DB, amplitude_db

JsonOpt = Annotated[bool, typer.Option(
    "--json", help="Print one JSON document instead of the table (units in the key names or "
    "a 'units' field; NaN and infinity as null); files are still written.")]


def _plain(value: Any) -> Any:
    """``value`` as JSON types: numpy scalars and arrays unpacked, NaN and +-inf as None."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, Path):
        return str(value)
    return value


def _echo_json(document: dict[str, Any]) -> None:
    """Print ``document`` as one strict JSON document (no NaN or Infinity tokens)."""
    typer.echo(json.dumps(_plain(document), indent=2, allow_nan=False))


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
                 _solve_bytes(params, len(f), 2 * n_variants + 2, solver), "fewer --points")

    with run_output(ctx, "transmissibility", params, config, out, force) as run:
        computed = [(v, m, r, modes(m)) for v, m, r in _solve_variants(params, f, solver)]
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


def _solve_bytes(params: Parameters, n_points: int, results: int,
                 solver: str = "auto") -> int:
    """Peak memory [bytes] of solving ``params`` on ``n_points`` frequencies with
    ``results`` transmissibilities kept (the first variant's model stands for all)."""
    model = assemble(params, params.ip_variants[0].frequency_hz)
    return transmissibility_memory_bytes(model, n_points, solver, results=results)


def _solve_variants(params: Parameters, frequency_hz: Any, solver: str = "auto"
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
            "verdict": _verdict(budget)}


def _verdict(budget: Any) -> str:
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
                 _solve_bytes(params, n, n_variants)
                 + noise_budget_memory_bytes(n, budgets=n_variants),
                 "fewer noise.frequency_grid.points")
    with run_output(ctx, "noise", params, config, out, force, quiet=json_) as run:
        inputs = config_noise_inputs(params, source, ground or (), requirement)
        f = inputs.frequency_hz
        computed = _solve_variants(params, f)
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
        _echo_json({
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
                       f"{budget.unit:<4}  {_verdict(budget)}")
    grid = settings.frequency_grid
    echo_legend(f"rms: the table's RMS motion over the noise grid, {grid.fmin_hz:g}-"
                f"{grid.fmax_hz:g} Hz [unit]; margin: requirement ASD / table ASD at a "
                "frequency, below 1 a violation (VIOLATED in: the bands where it is); Nx the "
                "requirement: the ASD there is N times the requirement")


@app.command("tune")
@user_errors
def tune_command(
    ctx: typer.Context,
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    notch_at: Annotated[str, typer.Option(
        help="Where to put the IP counterweight notch: 'gas-horizontal' (the coupled ~1.2 Hz "
        "mode of the tuned system) or a frequency in Hz.")] = "gas-horizontal",
    optimise: Annotated[Dof | None, typer.Option(
        help="Instead of a notch target: minimise the worst requirement violation "
        "(max filtered/requirement in --band) of this DOF (x, y, z, rx, ry, rz) within the "
        "counterweight's bounds.")] = None,
    band: Annotated[tuple[float, float], typer.Option(
        help="Frequency band [Hz] of --optimise (default 0.5-40 Hz: above the microseism, "
        "which the counterweight cannot change).")] = (0.5, 40.0),
    out: OutOpt = None,
    force: ForceOpt = False,
    set_: SetOpt = None,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
) -> None:
    """Tune the IP counterweight (mass or position, as ip.counterweight.free says).

    The note's "most elegant" remedy: the IP's transmissibility zero omega^2 = k/|B| placed
    on the GAS horizontal (coupled ~1.2 Hz) mode. Prints the counterweight, the notch, the
    x transmissibility and requirement margin before/after, and their sensitivity to a 1%
    mistuning; writes <run>/<variant>/tuned.yaml (the tuned config, which every other
    command loads), tune.json and two PNG files.
    """

    check_band("--band", *band, zero_low=True)
    params, source = _params(config, ip_freq, set_)
    target_hz = None
    if optimise is None and notch_at != "gas-horizontal":
        try:
            target_hz = float(notch_at)
        except ValueError:
            raise HamsasError(f"--notch-at = {notch_at!r}: expected 'gas-horizontal' or a "
                              "frequency in Hz") from None
        if not (math.isfinite(target_hz) and FREQUENCY.low <= target_hz <= FREQUENCY.high):
            raise HamsasError(f"--notch-at = {notch_at!r}: expected a frequency from "
                              f"{FREQUENCY.low:g} to {FREQUENCY.high:g} Hz")
    n, n_variants = params.noise.frequency_grid.points, len(params.ip_variants)
    check_memory(max_memory, f"tune: {n:g} points x {n_variants} variants",
                 _solve_bytes(params, n, 4 * n_variants + 1)
                 + noise_budget_memory_bytes(n, budgets=4 * n_variants),
                 "fewer noise.frequency_grid.points")
    with run_output(ctx, "tune", params, config, out, force) as run:
        report = tune_study(params, source, notch_hz=target_hz, optimise=optimise,
                            band_hz=band)
        for v in report.variants:
            write_tune(run.path(v.variant), v, source)
            band = report.note_band_hz
            band_label = f"the note's {band[0]:g}-{band[1]:g} Hz"
            title = f"x, {v.variant}: IP counterweight {v.free} {v.value:.4g} {v.unit}"
            save_figure(plots.plot_transmissibility(
                {"before": v.before.transmissibility, "tuned": v.after.transmissibility},
                ["x"], title, band_hz=band, band_label=band_label),
                run.path(v.variant, f"tune_transmissibility_x.{figure_format}"))
            save_figure(plots.plot_noise(
                {"before": v.before.budget_x, "tuned": v.after.budget_x}, "x",
                report.lever_arm_m, title, band_hz=band, band_label=band_label,
                summary=f"margin in {band[0]:g}\u2013{band[1]:g} Hz "
                f"\u00d7{v.before.min_margin_x_note_band:.3g} \u2192 "
                f"\u00d7{v.after.min_margin_x_note_band:.3g} (tuned); overall "
                f"\u00d7{v.before.min_margin_x:.3g} \u2192 \u00d7{v.after.min_margin_x:.3g}"),
                run.path(v.variant, f"tune_noise_x.{figure_format}"))
            _echo_tune(v)


def _echo_tune(v: Any) -> None:
    """The console table of one variant of ``hamsas tune``."""
    typer.echo(f"# {v.variant}: {v.how}")
    typer.echo(f"counterweight {v.free} = {v.value:.6g} {v.unit} per leg; IP notch "
               + ("none" if v.notch_hz is None else f"{v.notch_hz:.5g} Hz")
               + f"; coupled mode {v.coupled_mode_hz_before:.5g} -> "
                 f"{v.coupled_mode_hz_after:.5g} Hz")
    typer.echo(f"{'x':<20} {'|T| at mode':>12} {'max|T| 0.8-1.5':>15} "
               f"{'margin 0.8-1.5':>15} {'margin (all)':>13} {'rms [m]':>9}")
    rows = [("before", v.before), ("tuned", v.after)] + [
        (f"tuned, {v.free} {s:+d}%", c)
        for s, c in zip(v.mistuning_pct, v.mistuned, strict=True)]
    for label, c in rows:
        typer.echo(f"{label:<20} {c.t_x_at_mode_db:>9.1f} dB "
                   f"{c.peak_t_x_db_note_band:>12.1f} dB "
                   f"{c.min_margin_x_note_band:>15.3g} {c.min_margin_x:>13.3g} "
                   f"{c.rms_x_m:>9.3g}")
    echo_legend("|T|: |T_xx| [dB] at the coupled ~1.2 Hz mode and its largest in the note's "
                "0.8-1.5 Hz band; margin: the smallest requirement margin of x (requirement "
                "ASD / table ASD, below 1 a violation) in that band and over the noise grid; "
                "rms: x's RMS over the noise grid [m]; +-1 %: the tuned value mistuned")


@app.command("damp")
@user_errors
def damp_command(
    ctx: typer.Context,
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    sensor: Annotated[Literal["relative", "inertial"] | None, typer.Option(
        help="relative (spring box to ground) or inertial (geophone on the spring box); "
        "default: the config's feedback.sensor.")] = None,
    gain: Annotated[float | None, typer.Option(
        help="Velocity gain g [N s/m] (the dashpot the loop makes in its band); default: "
        "the config's feedback.gain_n_s_m.")] = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    set_: SetOpt = None,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
) -> None:
    """Velocity damping of the 1.2 Hz mode: a loop on the spring box (the note's third remedy).

    Closes F = -K(s) (y + n) on the spring box along x (y is the same by symmetry) with the
    exact model, and prints the loop's stability margins, the x transmissibility and the x
    noise budget before and after, including the sensor noise the loop injects. Writes
    <run>/<variant>/damp.json and three PNG files.
    """

    overrides = list(set_ or [])
    if sensor is not None:
        overrides.append(f"feedback.sensor={sensor}")
    if gain is not None:
        overrides.append(f"feedback.gain_n_s_m={gain!r}")
    params, source = _params(config, ip_freq, overrides)
    n, n_variants = params.noise.frequency_grid.points, len(params.ip_variants)
    check_memory(max_memory, f"damp: {n:g} points x {n_variants} variants",
                 damp_memory_bytes(n, n_variants), "fewer noise.frequency_grid.points")
    with run_output(ctx, "damp", params, config, out, force) as run:
        report = damp_study(params, source)
        f = report.frequency_hz

        for v in report.variants:
            loop = v.loop
            write_damp(run.path(v.variant), report, v)
            label = f"{report.sensor}, g = {report.gain_n_s_m:g} N s/m"
            closed = "closed loop"
            title = f"x, {v.variant}: velocity damping of the spring box ({label})"
            save_figure(plots.plot_transmissibility(
                {"open loop": Transmissibility(f, loop.open_loop),
                 closed: Transmissibility(f, loop.closed_loop)}, ["x"],
                title, band_hz=report.note_band_hz),
                run.path(v.variant, f"damp_transmissibility_x.{figure_format}"))
            save_figure(plots.plot_noise(
                {"open loop": v.budget_open_x, closed: v.budget_closed_x}, "x",
                report.lever_arm_m, title,
                extra={"sensor noise through the loop": v.sensor_noise_x_asd_m_per_rthz},
                band_hz=report.note_band_hz),
                run.path(v.variant, f"damp_noise_x.{figure_format}"))
            save_figure(plots.plot_loop_gain(
                f, loop.loop_gain, f"loop gain, {v.variant}, {label}"
                + ("" if loop.stable else ": UNSTABLE"),
                gain_margin=loop.gain_margin, phase_margin_deg=loop.phase_margin_deg,
                crossover_hz=loop.crossover_hz, crossings_hz=loop.crossings_hz),
                run.path(v.variant, f"damp_loop_gain.{figure_format}"))

            typer.echo(f"# {v.variant}: {label}, high-pass {report.highpass_hz:g} Hz, low-pass "
                       f"{report.lowpass_hz:g} Hz")
            if loop.stable:
                gain = (f"gain margin x{loop.gain_margin:.3g}" if math.isfinite(loop.gain_margin)
                        else "no phase crossing (gain margin unbounded)")
                phase = (f"phase margin {loop.phase_margin_deg:.3g} deg at "
                         f"{loop.crossover_hz:.3g} Hz" if math.isfinite(loop.crossover_hz)
                         else "no unity-gain crossover (|L| < 1 everywhere)")
                typer.echo(f"loop: stable; {gain}; {phase}")
            else:
                typer.echo("loop: UNSTABLE (its Nyquist plot encircles -1)"
                           + (f"; |L| > 1 at a phase crossing: x{loop.gain_reduction_margin:.3g}"
                              " there" if math.isfinite(loop.gain_reduction_margin) else ""))
            for key, pair in (("max |T_x| 0.8-1.5 Hz [dB]", v.peak_t_x_db_note_band),
                              ("x margin 0.8-1.5 Hz", v.min_margin_x_note_band),
                              ("x margin (all)", v.min_margin_x), ("rms x [m]", v.rms_x_m)):
                typer.echo(f"{key:<26} open {pair.open:>10.4g}   closed {pair.closed:>10.4g}")
            typer.echo(f"{'sensor noise rms x [m]':<26} {v.sensor_noise_rms_x_m:.3g}; "
                       f"closed-loop x: {_verdict(v.budget_closed_x)}")
            echo_legend("open: without the loop, closed: with it; x margin: the smallest "
                        "requirement margin of x (requirement ASD / table ASD, below 1 a "
                        "violation) in the note's 0.8-1.5 Hz band and over the noise grid; rms: "
                        "over the noise grid [m], the sensor noise's through the loop included "
                        "in closed")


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
                 _solve_bytes(params, points, n_variants + 2), "fewer --points")
    f = log_grid(fmin, fmax, points)
    lever_arm_m = params.noise.requirement.lever_arm_m
    solved = [(variant, amplitude_db(cross_coupling(result.values, lever_arm_m),
                                     COUPLING_FLOOR_DB))
              for variant, _, result in _solve_variants(params, f)]
    if json_:
        off_diagonal = ~np.eye(6, dtype=bool)
        _echo_json({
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


@app.command("sweep")
@user_errors
def sweep_command(
    ctx: typer.Context,
    config: ConfigArg = None,
    set_: Annotated[list[str] | None, typer.Option(
        "--set", help="A swept parameter: KEY=start:stop:n, KEY=log:start:stop:n or "
        "KEY=v1,v2,... (any config key, or ip.frequency_hz / ip_frequency_hz for the IP "
        "tuning); several make a product grid.")] = None,
    fix: Annotated[list[str] | None, typer.Option(
        "--fix", help="A fixed override KEY.PATH=VALUE applied to every point.")] = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Sweep parameters: mode, saturation, requirement margins, couplings per grid point.

    Without an ip.frequency_hz axis, the config's first IP variant is used. The noise
    budget's grid and inputs (the noise: section) give the margins. Writes <run>/sweep.h5
    and <run>/sweep_margin.png.
    """

    if not set_:
        raise HamsasError("hamsas sweep: expected at least one --set KEY=start:stop:n")
    check_key_value("--set", set_, config)
    base, source = _params(config, None, fix)
    axes = parse_axes(set_)
    keys = [a.key for a in axes]
    n, size = base.noise.frequency_grid.points, grid_size(axes)
    check_memory(max_memory, f"sweep: {format_count(size)} grid points x {n:g} frequencies",
                 sweep_memory_bytes(size, n), "fewer sweep points")
    points = grid_points(axes)
    with run_output(ctx, "sweep", base, config, out, force, quiet=json_) as run:
        configured = [configure(base, axes, point, source) for point in points]
        models = [assemble(p, f_ip) for p, f_ip in configured]
        inputs = config_noise_inputs(base, source)
        result = sweep_features(models, inputs.frequency_hz, inputs.ground_asd,
                                inputs.requirement_asd, base.noise.requirement.lever_arm_m)
        result["coupled_mode_hz"] = np.array([coupled_mode_hz(m) for m in models])
        write_sweep(run.path("sweep.h5"), keys, points, result, config_yaml=to_yaml(base),
                    config_hash=config_hash(base), source=source)
        save_figure(plots.plot_sweep(points, result["min_margin"], keys,
                                     f"requirement margins: {Path(source).stem}",
                                     band_margin=result["min_margin_x_0.8_1.5hz"]),
                    run.path(f"sweep_margin.{figure_format}"))
        if not json_:
            _echo_sweep(keys, points, result)
    if json_:
        def per_dof(value: Any) -> Any:
            return dict(zip(dofs.TABLE_DOFS, value, strict=True)) if np.ndim(value) else value

        _echo_json({
            "command": "sweep", "keys": keys, "file": run.shown("sweep.h5"),
            "figure": run.shown(f"sweep_margin.{figure_format}"),
            "units": {"values": {k: key_unit(k) for k in keys},
                      **{name: per_dof(FEATURE_UNIT.get(name, "")) for name in result}},
            "points": [{"values": dict(zip(keys, point, strict=True)),
                        **{name: per_dof(values[k]) for name, values in result.items()}}
                       for k, point in enumerate(points)],
        })


def _echo_sweep(keys: list[str], points: np.ndarray, result: dict[str, Any]) -> None:
    """The console table of ``hamsas sweep``: one row per grid point."""
    header = "".join(f"{k:>16}" for k in keys)
    typer.echo(f"{header} {'mode_hz':>8} {'Tx10Hz_dB':>9} "
               + "".join(f"{'margin_' + d:>10}" for d in dofs.TABLE_DOFS)
               + f" {'x_0.8-1.5':>10} {'coupl_dB':>9}")
    for k, point in enumerate(points):
        typer.echo("".join(f"{v:>16.6g}" for v in point)
                   + f" {result['coupled_mode_hz'][k]:>8.4f} {result['t_x_10hz_db'][k]:>9.1f}"
                   + "".join(f"{m:>10.3g}" for m in result["min_margin"][k])
                   + f" {result['min_margin_x_0.8_1.5hz'][k]:>10.3g}"
                   + " " + coupling_text(result['max_cross_coupling_db'][k], 9))
    echo_legend("mode_hz: the coupled horizontal mode (~1.2 Hz) [Hz]; Tx10Hz_dB: |T_xx| at "
                "10 Hz [dB]; margin_<dof>: the smallest requirement margin (requirement ASD / "
                "table ASD) over the noise grid, below 1 a violation; x_0.8-1.5: x's in the "
                "note's 0.8-1.5 Hz band; coupl_dB: the largest cross-coupling max |T_ij|/|T_jj| "
                "over the grid [dB]")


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


@app.command("modes")
@user_errors
def modes_command(
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    set_: SetOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Modal table for each IP variant: frequency, Q, dominant DOF and body."""
    params, _ = _params(config, ip_freq, set_)
    tables = [(v, modes(assemble(params, v.frequency_hz))) for v in params.ip_variants]
    if json_:
        _echo_json({
            "command": "modes",
            "units": {"frequency_hz": "Hz", "quality_factor": "", "energy_fraction": ""},
            "notes": {"quality_factor": "null: infinite (a lossless mode)"},
            "variants": {v.name: {
                "ip_frequency_hz": v.frequency_hz,
                "modes": [{"mode": i, "frequency_hz": m.frequency_hz,
                           "quality_factor": m.quality_factor, "dominant_dof": m.dominant_dof,
                           "body": m.body, "energy_fraction": m.energy_fraction,
                           "element": dofs.MODE_ELEMENT.get(m.dominant_dof, "")}
                          for i, m in enumerate(mode_list, start=1)],
            } for v, mode_list in tables},
        })
        return
    for variant, mode_list in tables:
        typer.echo(f"# {variant.name}: IP tuned to {variant.frequency_hz:g} Hz")
        typer.echo(f"{'mode':>4} {'frequency_hz':>13} {'Q':>9}  {'dominant_dof':<15} "
                   f"{'body':<11} {'energy':>6}  mode of")
        for i, m in enumerate(mode_list, start=1):
            q = ("inf" if math.isinf(m.quality_factor) else "undefined"
                 if math.isnan(m.quality_factor) else f"{m.quality_factor:.3g}")
            typer.echo(f"{i:>4} {m.frequency_hz:>13.5g} {q:>9}  {m.dominant_dof:<15} "
                       f"{m.body:<11} {m.energy_fraction:>6.2f}  "
                       f"{dofs.MODE_ELEMENT.get(m.dominant_dof, '')}")
    echo_legend("frequency_hz: undamped natural frequency [Hz]; Q: modal quality factor; "
                "dominant_dof: the coordinate with the largest share of the mode's kinetic "
                "energy (ip.*: the IP leg tops), energy: that share (0-1); mode of: the "
                "element that sets it")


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
        _echo_json({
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
