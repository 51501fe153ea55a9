"""Floor 5: closing the loop with measured data -- the measurement, the table sensor, the
fitter's forward model, the problem, model forms, candidates and rounds, the verdict and
the report (the loop: :mod:`hamsas_cli.fit.loop`), the joint fit of a measurement set
(:mod:`hamsas_cli.fit.joint`), and test data (synth)."""

from hamsas_cli.fit.joint import fit_measurements
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.loop import fit_measurement
from hamsas_cli.fit.measurement import Measurement

__all__ = ["Measurement", "Model", "fit_measurement", "fit_measurements"]
