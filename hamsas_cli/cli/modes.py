"""``hamsas modes``: the modal table of each IP variant, printed (no files written).

A module of its own so that the quickest solve command imports the model and the modal
solver alone, not the figures, HDF5 writers, noise budget or state space of the commands
that write files (``tests/test_startup.py``, ``benchmarks/bench_startup.py``).
"""

from __future__ import annotations

import math

import typer

from hamsas_cli import dofs
from hamsas_cli.cli.app import (
    ConfigArg,
    IPFreqOpt,
    SetOpt,
    _params,
    app,
    echo_legend,
    user_errors,
)
from hamsas_cli.cli.json_out import JsonOpt, echo_json
from hamsas_cli.model.assembly import assemble
from hamsas_cli.solve.modes import modes


@app.command("modes")
@user_errors
def modes_command(
    config: ConfigArg = None,
    ip_freq: IPFreqOpt = None,
    set_: SetOpt = None,
    json_: JsonOpt = False,
) -> None:
    """Modal table for each IP variant: frequency, Q, dominant DOF and body.

    The isolator's modes only: a support_resonance (the frame under the IP feet) filters
    the ground input and is not listed.
    """
    params, _ = _params(config, ip_freq, set_)
    tables = [(v, modes(assemble(params, v.frequency_hz))) for v in params.ip_variants]
    if json_:
        echo_json({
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
