"""``hamsas synth``: parse, call fit/synth, write the CSV and its truth (registered on the
app of :mod:`hamsas_cli.cli`). Nothing physical here."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
import typer

from hamsas_cli.cli.app import (
    Dof,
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
    user_errors,
)
from hamsas_cli.config.effects import EFFECTS
from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.measurement import MAX_POINTS as MAX_MEASURED_POINTS
from hamsas_cli.fit.sensor import produced_inputs
from hamsas_cli.fit.synth import (
    MAGNITUDE_NOISE,
    NOISE_FLOOR,
    PERTURBATION,
    PHASE_NOISE,
    NoiseModel,
    perturbed,
    synthesize,
    with_default_effect,
)
from hamsas_cli.io.measured import write_csv, write_json
from hamsas_cli.io.provenance import SYNTH_TRUTH_SCHEMA, check_replaceable

SYNTH_BYTES_PER_POINT = 1200
"""Peak memory of ``hamsas synth`` per point [bytes], beyond its start-up: the maximum
resident size grows by 1.2 kB per point from 4000 to 20000 points (66 to 85 MB, most of it
:data:`hamsas_cli.resources.RUN_BYTES`). Re-measure: ``python benchmarks/bench_memory.py
--only synth``."""

DofOpt = Annotated[Dof, typer.Option("--dof", help="DOF measured.")]

EffectChoice = Literal[("none", *EFFECTS)]  # type: ignore[valid-type]


@app.command("synth")
@user_errors
def synth_command(
    ctx: typer.Context,
    config: Annotated[Path | None, typer.Argument(
        help="YAML parameter file of the model; default: the shipped baseline.")] = None,
    dof: DofOpt = "z",
    input_: Annotated[Dof | None, typer.Option(
        "--input", help="Ground DOF driven (default: --dof). Another DOF writes the reading "
        "of --dof off the diagonal, with a '# input:' line that hamsas fit reads; a pair the "
        "model does not produce is refused.")] = None,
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
    max_memory: MaxMemoryOpt = None,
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
    if output is not None:
        check_replaceable([output, output.with_name(output.stem + ".truth.json")], force)

    check_seed(seed)
    check_band("--fmin --fmax", fmin, fmax)
    params, _ = _params(config, None, set_)
    f_ip = single_ip_frequency(params, ip_freq)
    if not 2 <= points <= MAX_MEASURED_POINTS:  # from the integer, before any array
        raise HamsasError(f"--points {points}: expected 2 to {MAX_MEASURED_POINTS} (the most "
                          "hamsas fit reads)")
    check_memory(max_memory, f"synth: {points} points", SYNTH_BYTES_PER_POINT * points,
                 "fewer --points")
    for name, limits, value in (("--perturb", PERTURBATION, perturb),
                                ("--noise-db", MAGNITUDE_NOISE, noise_db),
                                ("--noise-deg", PHASE_NOISE, noise_deg),
                                ("--floor-db", NOISE_FLOOR, floor_db)):
        limits.check(name, value)
    if averages < 1:
        raise HamsasError(f"--averages = {averages}: expected >= 1")
    rng = np.random.default_rng(seed)
    true, true_ip, knobs = perturbed(params, f_ip, dof, rng, perturb)
    if effect != "none":
        true = with_default_effect(true, dof, effect)
    driven = input_ or dof
    _check_produced(true, true_ip, dof, driven, effect)
    noise = NoiseModel(noise_db, noise_deg, floor_db, averages)
    f = np.geomspace(fmin, fmax, points)
    m = synthesize(true, true_ip, f, dof, noise, rng, str(output or "measured.csv"), driven)
    of = f" of ground {driven}" if driven != dof else ""
    header = [f"hamsas synth: {dof} transmissibility{of}, seed {seed}, {averages} averages",
              f"noise: {noise_db:g} dB / {noise_deg:g} deg in band, floor {floor_db:g} dB"]
    header += [f"input: {driven}"] if driven != dof else []
    truth = {"schema": SYNTH_TRUTH_SCHEMA, "dof": dof, "input": driven,
             "effect": None if effect == "none" else effect, "seed": seed,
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


def _check_produced(true, ip_frequency_hz: float, dof: str, driven: str, effect: str
                    ) -> None:
    """One line (exit 2) when the model ``hamsas synth`` writes (``true``, with ``effect``)
    gives no reading of ``dof`` with the ground driven in ``driven``."""
    if driven == dof:
        return
    inputs = produced_inputs(true, ip_frequency_hz, dof)
    if driven not in inputs:
        raise HamsasError(f"--dof {dof} --input {driven}: the model (effect {effect}) gives no "
                          f"{dof} reading of ground {driven}: expected --input one of "
                          f"{', '.join(inputs)}")
