"""The study commands (``tune``, ``damp``, ``sweep``): parse, call the study of
:mod:`hamsas_cli.studies`, render its report, write its run folder."""

from __future__ import annotations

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
    user_errors,
)
from hamsas_cli.cli.commands import JsonOpt, echo_json, noise_verdict, solve_bytes
from hamsas_cli.config.parameters import (
    config_hash,
    to_yaml,
)
from hamsas_cli.config.types import FREQUENCY
from hamsas_cli.errors import HamsasError
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.hdf5 import (
    FEATURE_UNIT,
    key_unit,
    write_sweep,
)
from hamsas_cli.io.reports import write_damp, write_tune
from hamsas_cli.model.assembly import assemble
from hamsas_cli.noise.budget import noise_budget_memory_bytes
from hamsas_cli.resources import format_count
from hamsas_cli.solve.transmissibility import (
    Transmissibility,
)
from hamsas_cli.studies.damp import damp_memory_bytes, damp_study
from hamsas_cli.studies.inputs import config_noise_inputs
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
                 solve_bytes(params, n, 4 * n_variants + 1)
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
                       f"closed-loop x: {noise_verdict(v.budget_closed_x)}")
            echo_legend("open: without the loop, closed: with it; x margin: the smallest "
                        "requirement margin of x (requirement ASD / table ASD, below 1 a "
                        "violation) in the note's 0.8-1.5 Hz band and over the noise grid; rms: "
                        "over the noise grid [m], the sensor noise's through the loop included "
                        "in closed")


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

        echo_json({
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
