"""The noise inputs a study reads: the config's ``noise:`` section on its own grid."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from hamsas_cli.config.parameters import Parameters
from hamsas_cli.noise.ground import NoiseInputs, load_noise_inputs
from hamsas_cli.solve.transmissibility import log_grid


def config_noise_inputs(params: Parameters, source: str | Path,
                        ground_files: Sequence[Path] = (),
                        requirement_file: Path | None = None) -> NoiseInputs:
    """Ground and requirement ASDs on the log grid of ``noise.frequency_grid``.

    Parameters
    ----------
    params : Parameters
        The configuration (its ``noise:`` section).
    source : str or Path
        The config file the parameters came from: its data-file names resolve against it.
    ground_files, requirement_file
        Files replacing the config's site spectra and requirement
        (:func:`hamsas_cli.noise.ground.load_noise_inputs`).
    """
    g = params.noise.frequency_grid
    f = log_grid(g.fmin_hz, g.fmax_hz, g.points)
    return load_noise_inputs(params.noise, Path(source), f, ground_files, requirement_file)
