"""Figures to files (the figure objects come from :mod:`hamsas_cli.plots`).
"""

from __future__ import annotations

from typing import Any

from hamsas_cli.io.atomic import atomic_path


def save_figure(fig: Any, path) -> None:
    """Save a matplotlib ``Figure`` (from :mod:`hamsas_cli.plots`) as PNG, atomically."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=120)
