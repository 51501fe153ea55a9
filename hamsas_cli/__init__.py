"""hamsas: the lumped-element model of the Advanced LIGO HAM-SAS attenuator (LIGO-T060037).

Public API (``dir(hamsas_cli)`` lists it; README, "Python API")::

    from hamsas_cli import load_config, assemble, transmissibility, modes
    params = load_config()                      # the shipped baseline
    model = assemble(params, ip_frequency_hz=0.03)
    T = transmissibility(model, frequency_hz)   # T.values: (nfreq, 6, 6) ground -> table
"""

from __future__ import annotations

import importlib

from hamsas_cli.version import __version__

_API = {
    "Mode": "hamsas_cli.solve.modes", "modes": "hamsas_cli.solve.modes",
    "Model": "hamsas_cli.model.assembly", "assemble": "hamsas_cli.model.assembly",
    "freeze": "hamsas_cli.model.assembly",
    "Parameters": "hamsas_cli.config.parameters", "load_config": "hamsas_cli.config.parameters",
    "Transmissibility": "hamsas_cli.solve.transmissibility",
    "transmissibility": "hamsas_cli.solve.transmissibility",
}
"""The public API, by the module each name lives in: imported on first use (PEP 562), so
that ``import hamsas_cli`` is instant and the ``hamsas`` entry point
(:mod:`hamsas_cli.__main__`) handles Ctrl-C and SIGTERM before any heavy import."""


def __getattr__(name: str):
    if name in _API:
        return getattr(importlib.import_module(_API[name]), name)
    raise AttributeError(f"module 'hamsas_cli' has no attribute {name!r}")


__all__ = ["__version__", *_API]


def __dir__() -> list[str]:
    return sorted(__all__)
