"""``hamsas fit``: parse, call fit, write files (registered on the app of
:mod:`hamsas_cli.cli`; ``hamsas synth`` is :mod:`.synth`'s). Nothing physical here."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Annotated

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
    check_memory,
    run_output,
    single_ip_frequency,
    stage_reporter,
    user_errors,
)
from hamsas_cli.dofs import TABLE_DOFS, transmissibility_unit
from hamsas_cli.errors import HamsasError
from hamsas_cli.fit.forms import form_variants
from hamsas_cli.fit.input_checks import (
    InputMistake,
    decisive,
    likely_input_mistakes,
    stop_reason,
)
from hamsas_cli.fit.joint import fit_measurements
from hamsas_cli.fit.knobs import Model, unit_suffix
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import MeasurementSet, check_pairs
from hamsas_cli.fit.plausibility import far_knobs, plausibility_warning
from hamsas_cli.fit.report import MISREAD_CONFIG, forms_summary, misread
from hamsas_cli.fit.sensor import producible_pairs
from hamsas_cli.fit.set_verdict import (
    disagreements,
    entry_fits,
    entry_verdict,
    formed_declared,
    set_verdict,
    shown_ambiguous,
    single_fits,
)
from hamsas_cli.io.dtt import dtt_channel_listing
from hamsas_cli.io.figures import save_figure
from hamsas_cli.io.fit import (
    errors_report,
    fitted_or_refusal,
    held_report,
    implausible_report,
    write_fit,
)
from hamsas_cli.io.joint_fit import write_joint_fit
from hamsas_cli.io.measurement_set import (
    SET_SUFFIXES,
    is_set_file,
    read_measurement_set,
    single_measurement_set,
)
from hamsas_cli.io.run import folder_name

FIT_BYTES_PER_POINT = 11_000
"""Peak memory of ``hamsas fit`` per measured point [bytes], beyond its start-up and
:data:`hamsas_cli.resources.RUN_BYTES`: the high-water mark grows from 172 MB at 4000 to
347 MB at 20000 synth points, 10.9 kB per point (the fit, fit.png and fit.h5; 3.5 kB,
measured as the slope of ru_maxrss, left a 20000-point fit 1.28x over its estimate).
Re-measure: ``python benchmarks/bench_memory.py --only fit``. docs/reliability.md."""

@app.command("fit")
@user_errors
def fit_command(
    ctx: typer.Context,
    config: Annotated[Path | None, typer.Argument(
        help="YAML parameter file of the declared model (optional: give only the measured "
        "file or set to use the shipped baseline).")] = None,
    measured: Annotated[Path | None, typer.Argument(
        help="Measured transmissibility: .csv (frequency_hz + real,imag or magnitude_db,"
        "phase_deg [+ coherence]), a hamsas transmissibility.h5, a DTT .xml or .txt; or a "
        "measurement set .yaml (top level 'measurements:', docs/fitting.md).")] = None,
    dof: Annotated[Dof | None, typer.Option(
        "--dof", help="DOF measured (default: the one the file states; required when it "
        "states none).")] = None,
    ip_freq: Annotated[float | None, typer.Option(
        "--ip-freq", help="Starting IP frequency [Hz] (default: the config's first variant).")]
    = None,
    out: OutOpt = None,
    force: ForceOpt = False,
    averages: Annotated[int, typer.Option(
        help="Averages behind the coherence (a set entry's or a DTT file's own number "
        "wins).")] = 10,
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
    effect added, named <config>-fit-<measurement>, loadable by every other command) into
    the run folder, and prints the verdict first. A set of several measurements (or one off
    the diagonal) is fitted jointly: one model; fit.json, fit.h5, fit.png
    (one panel pair per measurement) and fitted.yaml.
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
    measurements, inputs = _measurements(measured, dof, input_channel, output_channel)
    if any(e.input_dof != e.dof for e in measurements.entries):
        check_pairs(measurements, producible_pairs(params, f_ip))
    n = measurements.points
    check_memory(max_memory, f"fit: {n} points", FIT_BYTES_PER_POINT * n,
                 "fewer measured points")
    variants = {d: form_variants(params, d) for d in TABLE_DOFS}
    mistakes = [likely_input_mistakes(params, f_ip, e.measurement, e.input_dof, variants)
                for e in measurements.entries]
    name = fitted_name(params.name, measurements.name)
    entry = measurements.entries[0]
    with run_output(ctx, "fit", params, config, out, force, inputs=inputs,
                    exclude=("config", "measured")) as run:
        if len(measurements) > 1 or entry.input_dof != entry.dof:
            _fit_jointly(run.staging, Model(params, f_ip), measurements, averages, name,
                         mistakes, max_effects, run.path(f"fit.{figure_format}"))
            return
        _fit_alone(run.staging, Model(params, f_ip), measurements, averages, name,
                   mistakes[0], max_effects, run.path(f"fit.{figure_format}"),
                   inputs[0][0] == "set")


def _fit_alone(folder: Path, model: Model, measurements: MeasurementSet, averages: int,
               name: str, mistakes: Sequence[InputMistake], max_effects: int, figure: Path,
               from_set: bool) -> None:
    """``hamsas fit FILE`` (or a set of one diagonal entry): the fit, fit.json, fit.h5,
    fitted.yaml, the figure and the console report. A measurement read wrongly beyond
    doubt (:func:`~hamsas_cli.fit.input_checks.decisive`) is refitted without its effect
    search and writes no fitted.yaml."""
    entry = measurements.entries[0]
    file = Path(entry.path).name
    stop = decisive(mistakes)
    result = fit_measurement(model, entry.measurement, averages=entry.averages or averages,
                             max_effects=0 if stop else max_effects,
                             progress=stage_reporter(
                                 f"hamsas fit {Path(measurements.source).name}"))
    if stop:
        result = misread(result, stop_reason([(file, stop)]))
    notes = {"measurement_set": measurements.source if from_set else None,
             "input": entry.input_dof, "likely_input_mistakes": _mistakes(mistakes),
             "effects_searched": stop is None and max_effects > 0}
    written = write_fit(folder, result, entry.path, name, notes)
    verdict = result.verdict.replace("_", " ") + (
        f" ({', '.join(result.effects)})" if result.effects else "")
    save_figure(plots.plot_fit(result, f"fit of {file} ({entry.dof}): {verdict}"), figure)
    _echo_fit(result, Path(entry.path), entry.dof, mistakes, stop is not None)
    if "fitted.yaml" not in written:
        typer.echo("fitted.yaml not written: " + (
            MISREAD_CONFIG if stop else
            f"the fitted model is no valid config ({fitted_or_refusal(result)[1]})"))


def _mistakes(mistakes: Sequence[InputMistake]) -> list[dict[str, object]]:
    """fit.json's ``likely_input_mistakes`` of one measurement."""
    return [{"kind": m.kind, "misfit": m.misfit, "corrected_misfit": m.corrected_misfit,
             "cause": m.cause} for m in mistakes]


def _fit_jointly(folder: Path, model: Model, measurements: MeasurementSet, averages: int,
                 name: str, mistakes: Sequence[Sequence[InputMistake]], max_effects: int,
                 figure: Path) -> None:
    """``hamsas fit SET.yaml`` of several measurements (or one off the diagonal): the joint
    fit, each measurement scored against its one model, the single fits' disagreements,
    fit.json, fit.h5, fitted.yaml and the figure. An entry read wrongly beyond doubt
    (:func:`~hamsas_cli.fit.input_checks.decisive`) is left out and reported; when every
    entry is, the set is refitted without its effect search."""
    stops = [decisive(m) for m in mistakes]
    misread_entries = [(e.file, stop) for e, stop in zip(measurements.entries, stops,
                                                         strict=True) if stop]
    kept = [k for k, stop in enumerate(stops) if stop is None] or list(range(len(stops)))
    whole, measurements = measurements, replace(
        measurements, entries=tuple(measurements.entries[k] for k in kept))
    searched = len(misread_entries) < len(whole) and max_effects > 0
    progress = stage_reporter(f"hamsas fit {Path(measurements.source).name}")
    joint = fit_measurements(model, measurements, averages=averages,
                             max_effects=max_effects if searched else 0, progress=progress)
    fits, as_given = entry_fits(joint), entry_fits(joint, model)
    refitted = entry_fits(replace(joint, fit=joint.baseline)) if joint.claimed else fits
    apart = (disagreements(measurements, single_fits(formed_declared(joint, model),
                                                     measurements, averages=averages))
             if len(measurements) > 1 else ())
    far = far_knobs(joint.fit.parameters, {name: model.knob(name) for name in joint.knob_names})
    verdict = set_verdict(joint, measurements, fits, apart, far)
    if misread_entries:
        verdict = (("unexplained_residual", stop_reason(misread_entries))
                   if len(misread_entries) == len(whole) else
                   (verdict[0], f"{verdict[1]}; {stop_reason(misread_entries, True)}"))
    alike = shown_ambiguous(joint, far)
    not_fitted = [{"file": e.file, "dof": e.dof, "input": e.input_dof,
                   "likely_input_mistakes": _mistakes(m)}
                  for k, (e, m) in enumerate(zip(whole.entries, mistakes, strict=True))
                  if k not in kept]
    written = write_joint_fit(folder, joint, measurements, (as_given, refitted, fits),
                              verdict, name,
                              [{"likely_input_mistakes": _mistakes(mistakes[k]),
                                "errors": errors_report(declared, refit, fit),
                                "verdict": "unexplained_residual" if stops[k] else
                                entry_verdict(refit, fit, bool(far), bool(alike))}
                               for k, declared, refit, fit in zip(kept, as_given, refitted,
                                                                  fits, strict=True)],
                              apart, implausible_report(far) | held_report(joint.held)
                              | {"ambiguous_effects": list(alike), "effects_searched": searched,
                                 "not_fitted": not_fitted},
                              stop_reason(misread_entries) if len(misread_entries) == len(whole)
                              else "")
    labels = ", ".join(joint.fit.effect_labels)
    words = verdict[0].replace("_", " ") + (
        f"; ambiguous: {' or '.join(alike)}" if alike else
        (f" ({labels})" if verdict[0] == "effect_found" else f"; partial: {labels}")
        if labels else "")
    save_figure(plots.plot_set_fit(
        [(f"{Path(e.file).name} ({e.label})", transmissibility_unit(e.dof, e.input_dof),
          e.measurement.frequency_hz, e.measurement.values) for e in measurements.entries],
        as_given, refitted, fits if joint.claimed else None,
        f"joint fit of {Path(measurements.source).name}: {words}"), figure)
    fitted_of = (f"{len(measurements)} of {len(whole)} measurements; not fitted: "
                 + ", ".join(f for f, _ in misread_entries) + " (likely input mistake)"
                 if len(measurements) < len(whole) else
                 f"{len(measurements)} measurement{'s' if len(measurements) > 1 else ''}"
                 + ("; likely input mistake: no effect searched" if misread_entries else ""))
    typer.echo(f"verdict: {words} (joint fit of {fitted_of})"
               + (f"; {warning}" if (warning := plausibility_warning(far)) else ""))
    for e, found in zip(whole.entries, mistakes, strict=True):
        for mistake in found:
            typer.echo(f"likely input mistake: {e.file}: {mistake.cause}")
    _echo_joint(joint, measurements, (as_given, refitted, fits), apart, model)
    typer.echo(f"why: {verdict[1]}")
    if "fitted.yaml" not in written:
        every = len(misread_entries) == len(whole)
        typer.echo("fitted.yaml not written: " + (
            MISREAD_CONFIG if every else "the fitted model is no valid config")
            + " (fit.json: fitted_config_refused says why)")


def _echo_joint(joint, measurements: MeasurementSet, models, apart, model: Model) -> None:
    """The console report of a joint fit between the verdict and the reason: the forms,
    each measurement's errors, lines and bands, the disagreements, the knobs and effects."""
    as_given, refitted, fits = models
    for dimension, chosen, gain in forms_summary(joint.forms):
        typer.echo(f"model form: {dimension} = {chosen} ({gain})")
    for e, fit, refit, declared, scale, lines in zip(
            measurements.entries, fits, refitted, as_given, joint.noise_scales,
            joint.lines or [()] * len(fits), strict=True):
        typer.echo(f"{e.file} ({e.label}): {len(e.measurement)} points, error as given "
                   f"{declared.error_db:.3g} dB, {declared.phase_error_deg:.3g} deg -> "
                   f"refitted {refit.error_db:.3g} dB, {refit.phase_error_deg:.3g} deg"
                   + (f" -> final {fit.error_db:.3g} dB, {fit.phase_error_deg:.3g} deg"
                      if joint.claimed else "")
                   + f", noise scale {scale:.2g}, "
                   f"{'at' if fit.consistent_with_noise else 'not at'} the noise")
        for line in lines:
            typer.echo(f"  {_line_text(line)}")
        for band in fit.bands:
            typer.echo(f"  residual left: {_band_text(band)}")
    for d in apart:
        typer.echo(f"disagreement: {d.description}")
    knobs = joint.knob_names
    for p in joint.fit.parameters:  # the knobs declared -> fitted, each effect's own values
        typer.echo((f"knob {p.name}: {model.knob(p.name):.6g} (declared) -> " if p.name in knobs
                    else f"effect {p.name}: ") + _value(p)
                   + (f" ({p.effect.label})" if p.effect is not None else ""))
    for h in joint.held:
        typer.echo(f"knob held: {h.text}")


def _measurements(measured: Path, dof: str | None, input_channel: str | None,
                  output_channel: str | None
                  ) -> tuple[MeasurementSet, list[tuple[str, Path]]]:
    """The measurement set of ``hamsas fit`` (a set file, or one file as a set of one) and
    the run's input files (the set file and every measured file it names)."""
    is_set = is_set_file(measured)
    if measured.suffix.lower() in SET_SUFFIXES and not is_set:
        raise HamsasError(f"{measured}: a YAML file without 'measurements:' (a config?): "
                          "expected a measured file or a measurement set: hamsas fit "
                          "[CONFIG] MEASURED")
    if not is_set:
        single = single_measurement_set(measured, dof, input_channel=input_channel,
                                        output_channel=output_channel)
        return single, [("measured", measured)]
    given = [name for name, value in (("--dof", dof), ("--input-channel", input_channel),
                                      ("--output-channel", output_channel)) if value]
    if given:
        raise HamsasError(f"{measured}: {', '.join(given)}: a measurement set gives each "
                          "entry's own (dof, input_channel, output_channel); expected none "
                          "of them with a set")
    measurements = read_measurement_set(measured)
    return measurements, [("set", measured)] + [("measured", Path(e.path))
                                                 for e in measurements.entries]


def fitted_name(config_name: str, measurement_name: str) -> str:
    """The fitted config's ``name``: ``<config name>-fit-<set or file stem>`` in the
    characters a run folder's name keeps, at most 64 (so that later runs of fitted.yaml
    land in their own ``out/<name>/``, not in the declared config's)."""
    return folder_name(f"{config_name}-fit-{measurement_name}")[:64]


def _band_text(band) -> str:
    """A residual band's line; one that noise alone makes somewhere in the measurement as
    often as the chi^2 test's false alarm says so (it counts against no fit)."""
    return band.description + (f" (within chance: {band.significance:.2g} sigma; noise "
                               "alone makes one somewhere)" if band.chance else "")


def _reached(reach) -> str:
    """`` 1.21 -> 0.23 dB``; with the phase error too when the magnitude's moved by less
    than 5 % (an effect accepted for what it does to the phase, as a delay)."""
    (a, b), (pa, pb) = reach.error_db, reach.phase_error_deg
    phase = f", {pa:.3g} -> {pb:.3g} deg" if abs(b - a) < 0.05 * a else ""
    return f" {a:.3g} -> {b:.3g} dB{phase}"


def _verdict_line(result, stopped: bool = False) -> str:
    """The first line of stdout: the verdict, the claimed effects, what each partial one
    reached and the plausibility warning (``stopped``: no effect searched, a likely input
    mistake)."""
    reach = {r.label: r for r in result.reached}
    partial = [label + (_reached(reach[label]) if label in reach else "")
               for label in result.partial]
    return (f"verdict: {result.verdict.replace('_', ' ')}"
            + (" (likely input mistake: no effect searched)" if stopped else "")
            + (f" ({', '.join(result.effects)})" if result.effects else "")
            + (f"; ambiguous: {' or '.join(result.ambiguous)}" if result.ambiguous
               else f"; partial: {', '.join(partial)}" if partial else "")
            + (f"; {result.warning}" if result.warning else ""))


def _line_text(line) -> str:
    """A measurement line or isolated point in words (given no weight, not fitted)."""
    return (f"{line.kind}: {line.label} at {line.frequency_hz:.4g} Hz "
            f"({line.deviation_db:+.2g} dB, not fitted)")


def _value(p, value: float | None = None) -> str:
    """A fitted parameter ``value ± sigma unit`` (its own value when ``value`` is None)."""
    sigma = f" ± {p.uncertainty:.2g}" if math.isfinite(p.uncertainty) else " (unconstrained)"
    return f"{p.value if value is None else value:.4g}{sigma}{unit_suffix(p.unit)}"


def _echo_fit(result, measured: Path, dof: str, mistakes: Sequence[InputMistake] = (),
              stopped: bool = False) -> None:
    """The console report of ``hamsas fit``: the verdict first, then the evidence
    (``stopped``: no effect searched, a likely input mistake)."""

    typer.echo(_verdict_line(result, stopped))
    for mistake in mistakes:
        typer.echo(f"likely input mistake: {measured.name}: {mistake.cause}")
    for dimension, chosen, gain in forms_summary(result.forms):
        typer.echo(f"model form: {dimension} = {chosen} ({gain})")
    for line in result.lines:
        typer.echo(_line_text(line))
    typer.echo(f"{measured} ({dof}): {result.points_total} points, {result.points_used:.0f} "
               f"carrying weight ({result.points_down_weighted} down-weighted); noise from "
               f"{result.sigma_source}, scale {result.noise_scale:.2g}")
    for p, declared in result.moved_knobs():
        typer.echo(f"knob moved: {p.name} {declared:.4g} -> {_value(p)}")
    for h in result.held:
        typer.echo(f"knob held: {h.text}")
    for label, own in result.effect_parameters():
        typer.echo(f"effect: {label}: " + (", ".join(
            f"{p.own} {_value(p)}" for p in own) or "no own parameter"))
    rows = [result.baseline] + ([result.final] if result.final is not result.baseline else [])
    if result.best is not None and result.best is not result.final:
        rows.append(result.best)
    labels = ["refitted (forms chosen)" if not fit.effects
              else "+ " + " + ".join(fit.effect_labels) for fit in rows]
    if result.declared is not None:
        rows, labels = [result.declared] + rows, ["declared (as given)"] + labels
    width = max(44, *map(len, labels))
    typer.echo(f"{'model':<{width}} {'error_dB':>9} {'phase_deg':>9} {'BIC':>11} {'noise?':>6}")
    for fit, label in zip(rows, labels, strict=True):
        typer.echo(f"{label:<{width}} {fit.error_db:>9.3f} {fit.phase_error_deg:>9.2f} "
                   f"{fit.bic:>11.1f} {'yes' if fit.consistent_with_noise else 'no':>6}")
    steps = ([("as given", result.declared)] if result.declared is not None else []) + [
        ("refitted", result.baseline), ("final", result.final)]
    typer.echo("error: " + " -> ".join(f"{name} {fit.error_db:.3g} dB, "
                                       f"{fit.phase_error_deg:.3g} deg" for name, fit in steps)
               + f"; effect claimed: {', '.join(result.effects) or 'none'}")
    typer.echo(f"why: {result.reason}")
    for band in (result.best or result.final).bands:
        typer.echo(f"residual left: {_band_text(band)}")
