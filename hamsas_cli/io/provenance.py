"""What every hamsas file says about where it came from (one writer for all schemas).

Root attributes of every HDF5 file (and variables of the MAT export): ``schema``,
``schema_version``, ``hamsas_version``, ``config_yaml`` (the resolved configuration),
``config_hash`` (its SHA-256), ``source`` (the config file or command line it came from),
plus what the schema adds (docs/output.md).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import h5py
import numpy as np

from hamsas_cli.version import __version__


def provenance(schema: str, schema_version: int, *, config_yaml: str, config_hash: str,
               source: str, **extra: Any) -> dict[str, Any]:
    """The root attributes of a file of ``schema`` (the schema's own ones in ``extra``)."""
    return dict(schema=schema, schema_version=schema_version, hamsas_version=__version__,
                config_yaml=config_yaml, config_hash=config_hash, source=source, **extra)


def strings(values: Sequence[str]) -> np.ndarray:
    """A string dataset's values (variable-length UTF-8)."""
    return np.array(values, dtype=h5py.string_dtype())
