"""``hamsas fit`` and ``hamsas synth``: parse, call fit/synth, write files (registered on
the app of :mod:`hamsas_cli.cli`). Nothing physical here."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import typer

from hamsas_cli import plots
from hamsas_cli.cli.app import (
    Dof,
    FigureFormatOpt,
    ForceOpt,
    MaxMemoryOpt,
    OutOpt,
    SetOpt,
    _params,
    app,
    check_band,
    check_memory,
    check_seed,
    run_output,
    single_ip_frequency,
    stage_reporter,
    user_errors,
)
from hamsas_cli.config.effects import EFFECTS
from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.fitter import fit_measurement, forms_summary
from hamsas_cli.fit.synth import NoiseModel, perturbed, synthesize, with_default_effect
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.fit import fitted_or_refusal, write_fit
from hamsas_cli.io.measured import dtt_channel_listing, read_measurement, write_csv, write_json

FIT_BYTES_PER_POINT = 2500
"""Peak memory of ``hamsas fit`` per measured point [bytes] (tracemalloc: ~2.3 kB)."""

DofOpt = Annotated[Dof, typer.Option("--dof", help="DOF measured.")]

EffectChoice = Literal[("none", *EFFECTS)]  # type: ignore[valid-type]


@app.command("fit")
@user_errors
def fit_command(
    ctx: typer.Context,
    config: Annotated[Path | None, typer.Argument(
        help="YAML parameter file of the declared model (optional: give only the measured "
        "file to use the shipped baseline).")] = None,
    measured: Annotated[Path | None, typer.Argument(
        help="Measured transmissibility: .csv (frequency_hz + real,imag or magnitude_db,"
        "phase_deg [+ coherence]), a hamsas transmissibility.h5, or a DTT .xml.")] = None,
    dof: DofOpt = "z",
    ip_freq: Annotated[float | None, typer.Option(
        "--ip-freq", help="Starting IP frequency [Hz] (default: the config's first variant).")]
    = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    averages: Annotated[int, typer.Option(
        help="Averages behind the coherence (a DTT file's own number wins).")] = 10,
    max_effects: Annotated[int, typer.Option(help="Effects added at most (0-2).")] = 2,
    input_channel: Annotated[str | None, typer.Option(
        help="DTT XML: the ground sensor channel (DTT's A).")] = None,
    output_channel: Annotated[str | None, typer.Option(
        help="DTT XML: the table sensor channel (DTT's B).")] = None,
    list_channels: Annotated[bool, typer.Option(
        "--list-channels", help="DTT XML: print the file's transfer functions, CSD pairs "
        "and ASDs with their averages, one per line, and exit without fitting.")] = False,
    set_: SetOpt = None,
    figure_format: FigureFormatOpt = "png",
    max_memory: MaxMemoryOpt = None,
) -> None:
    """Fit the model to a measured transmissibility, find the missing effect, add it.

    Writes fit.json, fit.h5, fit.png (or .pdf, .svg) and fitted.yaml (the config with the
    effect added, loadable by every other command) into the run folder, and prints the
    verdict first.
    """

    if config is None and measured is None:
        raise HamsasError("hamsas fit: expected a measured file: hamsas fit [CONFIG] MEASURED")
    if list_channels:  # `hamsas fit --list-channels FILE.xml`: what the file holds, no fit
        typer.echo(dtt_channel_listing(measured if measured is not None else config))
        return
    if measured is None:  # `hamsas fit measured.csv`: the shipped baseline is the model
        config, measured = None, config
    params, _ = _params(config, None, set_)
    if averages < 1:
        raise HamsasError(f"--averages = {averages}: expected >= 1")
    if not 0 <= max_effects <= 2:
        raise HamsasError(f"--max-effects = {max_effects}: expected 0, 1 or 2")
    f_ip = single_ip_frequency(params, ip_freq)
    with run_output(ctx, "fit", params, config, out, force, inputs=[("measured", measured)],
                    exclude=("config", "measured")) as run:
        data = read_measurement(measured, dof, input_channel=input_channel,
                                output_channel=output_channel)
        n = len(data.frequency_hz)
        check_memory(max_memory, f"fit: {n} points", FIT_BYTES_PER_POINT * n,
                     "fewer measured points")
        result = fit_measurement(params, f_ip, data, averages=averages,
                                 max_effects=max_effects,
                                 progress=stage_reporter(f"hamsas fit {measured.name}"))
        written = write_fit(run.staging, result, str(measured))
        verdict = result.verdict.replace("_", " ") + (
            f" ({', '.join(result.effects)})" if result.effects else "")
        save_figure(plots.plot_fit(result, f"fit of {measured.name} ({dof}): {verdict}"),
                    run.path(f"fit.{figure_format}"))
        _echo_fit(result, measured, dof)
        if "fitted.yaml" not in written:
            typer.echo(f"fitted.yaml not written: the fitted model is no valid config "
                       f"({fitted_or_refusal(result)[1]})")


def _echo_fit(result, measured: Path, dof: str) -> None:
    """The console report of ``hamsas fit``: the verdict first, then the evidence."""

    typer.echo(f"verdict: {result.verdict.replace('_', ' ')}"
               + (f" ({', '.join(result.effects)})" if result.effects else "")
               + (f"; partial: {', '.join(result.partial)}" if result.partial else ""))
    for dimension, chosen, gain in forms_summary(result):
        typer.echo(f"model form: {dimension} = {chosen} ({gain})")
    for line in result.lines:
        typer.echo(f"{line.kind}: {line.label} at {line.frequency_hz:.4g} Hz "
                   f"({line.deviation_db:+.2g} dB, not fitted)")
    typer.echo(f"{measured} ({dof}): {result.points_total} points, {result.points_used:.0f} "
               f"carrying weight ({result.points_down_weighted} down-weighted); noise from "
               f"{result.sigma_source}, scale {result.noise_scale:.2g}")
    rows = [result.baseline] + ([result.final] if result.final is not result.baseline else [])
    if result.best is not None and result.best is not result.final:
        rows.append(result.best)
    labels = ["baseline" if not fit.effects else "+ " + " + ".join(fit.effects) for fit in rows]
    width = max(44, *map(len, labels))
    typer.echo(f"{'model':<{width}} {'error_dB':>9} {'phase_deg':>9} {'BIC':>11} {'noise?':>6}")
    for fit, label in zip(rows, labels, strict=True):
        typer.echo(f"{label:<{width}} {fit.error_db:>9.3f} {fit.phase_error_deg:>9.2f} "
                   f"{fit.bic:>11.1f} {'yes' if fit.consistent_with_noise else 'no':>6}")
    typer.echo(f"error {result.baseline.error_db:.3g} dB -> {result.final.error_db:.3g} dB; "
               f"effect claimed: {', '.join(result.effects) or 'none'}")
    typer.echo(f"why: {result.reason}")
    for band in (result.best or result.final).bands:
        typer.echo(f"residual left: {band.description}")


@app.command("synth")
@user_errors
def synth_command(
    ctx: typer.Context,
    config: Annotated[Path | None, typer.Argument(
        help="YAML parameter file of the model; default: the shipped baseline.")] = None,
    dof: DofOpt = "z",
    effect: Annotated[EffectChoice, typer.Option(
        help="Effect to put into the data (docs/fitting.md gives each one's values).")]
    = "none",
    seed: Annotated[int, typer.Option(help="Random seed (same seed, same file).")] = 0,
    output: Annotated[Path | None, typer.Option(
        "-o", "--output", help="Write exactly this CSV file (and <name>.truth.json beside "
        "it). Default: a run folder (--out) with measured.csv and measured.truth.json.")]
    = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    ip_freq: Annotated[float | None, typer.Option(
        "--ip-freq", help="IP frequency [Hz] (default: the config's first variant).")] = None,
    fmin: Annotated[float, typer.Option(help="Lowest frequency [Hz].")] = 0.01,
    fmax: Annotated[float, typer.Option(help="Highest frequency [Hz].")] = 100.0,
    points: Annotated[int, typer.Option(help="Log-spaced frequencies.")] = 600,
    perturb: Annotated[float, typer.Option(
        help="Log-normal spread of the true knobs around the config's values.")] = 0.1,
    noise_db: Annotated[float, typer.Option(help="In-band magnitude noise [dB].")] = 0.2,
    noise_deg: Annotated[float, typer.Option(help="In-band phase noise [deg].")] = 1.0,
    floor_db: Annotated[float, typer.Option(help="Sensor noise floor [dB re ground].")]
    = -110.0,
    averages: Annotated[int, typer.Option(help="Averages (sets coherence vs noise).")] = 10,
    set_: SetOpt = None,
) -> None:
    """Measured-like test data: the model plus an effect, perturbed knobs, realistic noise.

    Writes the CSV (frequency_hz, real, imag, coherence) and, beside it, <name>.truth.json
    with the true knob values and effect (for the person testing; hamsas fit never reads it).
    """
    if output is not None and out is not None:
        raise HamsasError(f"-o {output} --out {out}: expected one of them (-o: one file; "
                          "--out: a run folder)")
    if output is not None and output.suffix.lower() != ".csv":
        raise HamsasError(f"-o {output}: expected a file name ending in .csv")

    check_seed(seed)
    check_band("--fmin --fmax", fmin, fmax)
    params, _ = _params(config, None, set_)
    f_ip = single_ip_frequency(params, ip_freq)
    checks = [("--points", points, points >= 2), ("--perturb", perturb, perturb >= 0),
              ("--noise-db", noise_db, noise_db > 0), ("--noise-deg", noise_deg, noise_deg > 0),
              ("--averages", averages, averages >= 1)]
    for name, value, ok in checks:
        if not (ok and math.isfinite(value)):
            raise HamsasError(f"{name} = {value!r}: expected a finite value > 0")
    rng = np.random.default_rng(seed)
    true, true_ip, knobs = perturbed(params, f_ip, dof, rng, perturb)
    if effect != "none":
        true = with_default_effect(true, dof, effect)
    noise = NoiseModel(noise_db, noise_deg, floor_db, averages)
    f = np.geomspace(fmin, fmax, points)
    m = synthesize(true, true_ip, f, dof, noise, rng, str(output or "measured.csv"))
    header = [f"hamsas synth: {dof} transmissibility, seed {seed}, {averages} averages",
              f"noise: {noise_db:g} dB / {noise_deg:g} deg in band, floor {floor_db:g} dB"]
    truth = {"dof": dof, "effect": None if effect == "none" else effect, "seed": seed,
             "knobs": knobs, "ip_frequency_hz": true_ip,
             "effects": true.effects.model_dump(mode="json") if true.effects else None,
             "stiffness_scale": true.gas.stiffness_scale.model_dump(mode="json"),
             "noise": noise.__dict__}
    what = f"({points} points, {fmin:g}-{fmax:g} Hz, effect {effect})"
    if output is not None:
        truth_path = output.with_name(output.stem + ".truth.json")
        write_csv(output, m, header)
        write_json(truth_path, truth)
        typer.echo(f"wrote {output} {what} and {truth_path}")
        return
    with run_output(ctx, "synth", params, config, out, force) as run:
        write_csv(run.path("measured.csv"), m, header)
        write_json(run.path("measured.truth.json"), truth)
        typer.echo(f"synthesized {what}")
