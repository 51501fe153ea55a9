"""Floor 3: ground models (Peterson, site envelopes, tilt), their inputs, the noise budget."""

from hamsas_cli.noise.budget import DofBudget, noise_budget
from hamsas_cli.noise.ground import NoiseInputs, load_noise_inputs

__all__ = ["DofBudget", "NoiseInputs", "load_noise_inputs", "noise_budget"]
