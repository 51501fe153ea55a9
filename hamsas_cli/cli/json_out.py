"""A command's ``--json`` output: the option and one strict JSON document on stdout."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import typer

JsonOpt = Annotated[bool, typer.Option(
    "--json", help="Print one JSON document instead of the table (units in the key names or "
    "a 'units' field; NaN and infinity as null); files are still written.")]


def json_plain(value: Any) -> Any:
    """``value`` as JSON types: numpy scalars and arrays unpacked, NaN and +-inf as None."""
    if isinstance(value, dict):
        return {str(k): json_plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [json_plain(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, Path):
        return str(value)
    return value


def echo_json(document: dict[str, Any]) -> None:
    """Print ``document`` as one strict JSON document (no NaN or Infinity tokens)."""
    typer.echo(json.dumps(json_plain(document), indent=2, allow_nan=False))
