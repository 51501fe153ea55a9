"""Floor 2: the parameter file -- schema, strict loading, ``--set``, error lines, hash, edits.

The only room that knows YAML. ``from hamsas_cli.config import load_config, Parameters``.
"""

from hamsas_cli.config.dotted import apply_overrides
from hamsas_cli.config.parameters import (
    Parameters,
    baseline_path,
    config_hash,
    load_config,
    to_yaml,
    validate,
    with_ip_variants,
)

__all__ = ["Parameters", "apply_overrides", "baseline_path", "config_hash", "load_config",
           "to_yaml", "validate", "with_ip_variants"]
