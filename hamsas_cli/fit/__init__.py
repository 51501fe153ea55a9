"""Floor 5: closing the loop with measured data -- the measurement, the table sensor, the
fitter's forward model, the problem, model forms, candidates and rounds, the verdict and
the report (the loop: :mod:`hamsas_cli.fit.loop`), and test data (synth)."""

from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import Measurement

__all__ = ["Measurement", "Model", "fit_measurement"]
