"""Floor 5: closing the loop with measured data -- the measurement, the table sensor, the
fitter's forward model, candidates and fit, and test data (synth)."""

from hamsas_cli.fit.fitter import fit_measurement
from hamsas_cli.fit.measurement import Measurement

__all__ = ["Measurement", "fit_measurement"]
