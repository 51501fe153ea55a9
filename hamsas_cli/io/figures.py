"""Figures to files (the figure objects come from :mod:`hamsas_cli.plots`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hamsas_cli.errors import DataError
from hamsas_cli.io.atomic import atomic_path

FIGURE_FORMATS = ("png", "pdf", "svg")
"""The formats :func:`save_figure` writes, each named by its file suffix."""

PNG_DPI = 150
"""Resolution of a PNG [dots per inch]: 1200 px across an 8 in figure, sharp on a
projector (print takes the .pdf or .svg)."""

PNG_COMPRESS_LEVEL = 3
"""zlib level of a PNG (lossless at every level: the same pixels). Pillow's default, 6,
took 316 ms of CPU for the six figures of ``hamsas noise configs/baseline.yaml`` (1131 KiB),
289 ms for those of ``damp`` (901 KiB); 3 takes 237 ms (1189 KiB) and 204 ms (986 KiB);
1 is no faster, 0 writes 5 times the bytes."""


def save_figure(fig: Any, path: str | Path) -> None:
    """Save a matplotlib ``Figure`` (from :mod:`hamsas_cli.plots`), atomically, in the
    format its suffix names: ``.png`` (raster, :data:`PNG_DPI`), ``.pdf`` or ``.svg``
    (vector).

    Raises
    ------
    DataError
        If the suffix is not one of :data:`FIGURE_FORMATS` (one line naming the path), or
        the folder cannot be written.
    """
    path = Path(path)
    fmt = path.suffix[1:].lower()
    if fmt not in FIGURE_FORMATS:
        arrived = f"suffix {path.suffix!r}" if path.suffix else "no suffix"
        raise DataError(f"{path}: figure file with {arrived}: expected one of "
                        + ", ".join(f".{f}" for f in FIGURE_FORMATS))
    with atomic_path(path) as tmp, open(tmp, "wb") as file:  # closed even if interrupted
        fig.savefig(file, format=fmt, dpi=PNG_DPI, **(
            {"pil_kwargs": {"compress_level": PNG_COMPRESS_LEVEL}} if fmt == "png" else {}))
