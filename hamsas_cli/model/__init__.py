"""Floor 3: physical elements -> ONE assembly of M, K, K'', C (freezing, static stability),
the effects' extra elements, derived quantities and perturbed (Monte Carlo) models."""

from hamsas_cli.model.assembly import Model, assemble, check_static_stability, freeze

__all__ = ["Model", "assemble", "check_static_stability", "freeze"]
