"""The names a run folder's top level holds, written down once (docs/runs.md).

A run folder holds the files below at its top level, and one sub-folder per IP variant,
named by the variant (``ip30mhz/``). A variant's name therefore becomes a path, and may
be none of these names (:func:`reserved_name_problem`, used by the config's validation),
nor one that leaves the run folder (``.``, ``..``) or hides (a leading ``.``: the staging
folders and their lock files).
"""

from __future__ import annotations

from hamsas_cli.dofs import TABLE_DOFS

FIGURE_FORMATS: tuple[str, ...] = ("png", "pdf", "svg")
"""The figure formats a run may write (``--format``)."""

MANIFEST = "manifest.json"
"""The run's manifest (hamsas_cli/io/run.py)."""

RUN_FILES: tuple[str, ...] = (
    MANIFEST,
    "transmissibility_x_variants.{format}",                       # transmissibility
    *(f"noise_{dof}.{{format}}" for dof in TABLE_DOFS),            # noise
    "sweep.h5", "sweep_margin.{format}",                            # sweep
    "montecarlo.h5", "montecarlo_bands.{format}",                   # montecarlo
    "montecarlo_cross_coupling.{format}", "montecarlo_margins.{format}",
    "fit.json", "fit.h5", "fitted.yaml", "fit.{format}",            # fit
    "measured.csv", "measured.truth.json",                          # synth
)
"""Every file a run writes at its top level, ``{format}`` standing for a figure format
(the files a run writes per variant are inside the variant's folder)."""

RESERVED_NAMES: frozenset[str] = frozenset(
    name.format(format=fmt).lower() for name in RUN_FILES for fmt in FIGURE_FORMATS)
"""The top-level names of :data:`RUN_FILES`, lower case (a case-insensitive file system
takes ``Manifest.json`` for ``manifest.json``)."""


def reserved_name_problem(name: str) -> str | None:
    """Why ``name`` may not name a folder at a run's top level, or None if it may."""
    if name.startswith("."):
        return ("expected a name that does not start with '.' ('.' and '..' leave the "
                "run folder, '.name' is hidden)")
    if name.lower() in RESERVED_NAMES:
        return ("expected a name that is not one of a run folder's own files "
                "(docs/runs.md lists them)")
    return None
