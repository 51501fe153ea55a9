"""hamsas: the lumped-element model of the Advanced LIGO HAM-SAS attenuator (LIGO-T060037).

Public API::

    from hamsas_cli import load_config, assemble, transmissibility, modes
    params = load_config()                    # the shipped baseline
    model = assemble(params, ip_frequency_hz=0.03)
    T = transmissibility(model, frequency_hz)  # (nfreq, 6, 6) ground -> table
"""

from __future__ import annotations

__version__ = "0.1.0"

from hamsas_cli.config.parameters import Parameters, load_config  # noqa: E402
from hamsas_cli.model.assembly import Model, assemble, freeze  # noqa: E402
from hamsas_cli.solve.modes import Mode, modes  # noqa: E402
from hamsas_cli.solve.transmissibility import Transmissibility, transmissibility  # noqa: E402

__all__ = [
    "Mode",
    "Model",
    "Parameters",
    "Transmissibility",
    "__version__",
    "assemble",
    "freeze",
    "load_config",
    "modes",
    "transmissibility",
]
