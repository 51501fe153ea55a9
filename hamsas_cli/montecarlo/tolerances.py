"""Tolerance files of ``hamsas montecarlo``: which config values vary, how, and how much.

A tolerance file (``configs/tolerances.yaml``, shipped as ``hamsas_cli/data/tolerances.yaml``)
maps config key paths to a distribution
and a width::

    schema_version: 1
    parameters:
      gas.stiffness_scale.vertical.*:        # '*': every element of that list
        distribution: normal                 # width = standard deviation
        relative: 0.01                       # of the nominal value
      ip.position_offset_m.*.*:
        distribution: uniform                # nominal +- width, uniformly
        absolute: 0.5e-3                     # in the key's own unit (m)

The keys are dotted paths into the configuration, list indices as numbers
(``gas.position_offset_m.2.0``: filter 2, x). Only the keys of :data:`SUPPORTED` can vary:
those whose effect on the model's energy terms is exactly linear in a coefficient or
affine in a row (docs/montecarlo.md), which lets :mod:`hamsas_cli.montecarlo` build every
variant's matrices without assembling it. Every failure is a one-line
:class:`~hamsas_cli.errors.ConfigError` naming the file, the key path, the value and what
was expected, as :mod:`hamsas_cli.config` does.

Sampling is deterministic: variant ``i`` is drawn from the generator of block
``i // SAMPLE_BLOCK``, seeded by ``numpy.random.SeedSequence(seed).spawn(...)[block]``, so
a variant's values do not depend on how many variants are run, on the chunks the work is
cut into, or on which worker runs them.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    AfterValidator,
    Field,
    ValidationError,
    model_validator,
)

from hamsas_cli.config.parameters import Parameters, error_line, parse_yaml
from hamsas_cli.config.types import Strict, finite
from hamsas_cli.config.yaml_text import MAX_YAML_BYTES, format_value, one_line
from hamsas_cli.errors import ConfigError
from hamsas_cli.tables import read_text

SCHEMA_VERSION = 1
SAMPLE_BLOCK = 64
"""Variants per random-number block (one ``SeedSequence`` child each)."""

Distribution = Literal["normal", "uniform"]

# (pattern, kind, positive): the keys hamsas montecarlo can vary. ``kind`` says how the key
# enters the energy terms (docs/montecarlo.md, "Why the construction is exact"):
#   mass       coefficients of mass terms, gravity anti-springs and pendulum tensions
#              (all linear in the mass; the designed GAS springs and IP flexures stay)
#   inertia    the coefficient of one inertia term
#   stiffness  a multiplier of one designed stiffness (and its loss)
#   position   an offset of an attachment point: rows affine in it
SUPPORTED: tuple[tuple[str, str, bool], ...] = (
    (r"optical_table\.mass_kg", "mass", True),
    (r"optical_table\.inertia_kg_m2\.(xx|yy|zz)", "inertia", True),
    (r"optical_table\.centre_of_mass_offset_m\.[0-2]", "position", False),
    (r"spring_box\.mass_kg", "mass", True),
    (r"spring_box\.inertia_zz_kg_m2", "inertia", True),
    (r"gas\.stiffness_scale\.(vertical|horizontal)\.[0-3]", "stiffness", True),
    (r"gas\.position_offset_m\.[0-3]\.[0-2]", "position", False),
    (r"ip\.mass_kg", "mass", True),
    (r"ip\.flexure_stiffness_scale\.[0-3]", "stiffness", True),
    (r"ip\.position_offset_m\.[0-3]\.[0-2]", "position", False),
)

NORMAL_MAX_RELATIVE = 1 / 8
"""Largest standard deviation of a positive quantity, relative to its value: a sample
then goes negative with probability < 1e-15 (a uniform half-width must stay below 1)."""


Width = Annotated[float, Field(gt=0), AfterValidator(finite)]

MAX_POSITION_WIDTH_M = 1.0
"""Widest tolerance of a position offset [m]: an alignment error of HAM-SAS's parts is
millimetres; one metre is already the size of the whole table (and keeps every draw far
inside the configuration's offset range, 1 km)."""


class Tolerance(Strict):
    """One parameter's spread: a distribution and one width, absolute or relative.

    ``normal``: the width is the standard deviation; ``uniform``: the value is uniform in
    nominal +- width. ``absolute`` is in the key's own unit, ``relative`` a fraction of the
    nominal value's magnitude.
    """

    distribution: Distribution
    absolute: Width | None = None
    relative: Width | None = None
    note: str = ""

    @model_validator(mode="after")
    def _one_width(self) -> Tolerance:
        if (self.absolute is None) == (self.relative is None):
            raise ValueError("expected exactly one of 'absolute' and 'relative' (the width)")
        return self


class ToleranceFile(Strict):
    """A whole tolerance file, validated."""

    schema_version: Literal[1]
    description: str = ""
    parameters: Annotated[dict[str, Tolerance], Field(min_length=1)]


@dataclass(frozen=True)
class Perturbation:
    """One scalar config value that varies.

    Attributes
    ----------
    key : str
        Dotted path into the configuration, indices expanded (``gas.position_offset_m.2.0``).
    nominal : float
        Its value in the configuration [the key's unit].
    distribution : {"normal", "uniform"}
    width : float
        Standard deviation (normal) or half-width (uniform), absolute [the key's unit].
    kind : str
        How it enters the model: ``mass``, ``inertia``, ``stiffness`` or ``position``.
    entry : str
        The tolerance-file key it came from (possibly with ``*``).
    """

    key: str
    nominal: float
    distribution: Distribution
    width: float
    kind: str
    entry: str


@dataclass(frozen=True)
class Tolerances:
    """A loaded tolerance file: its text (stored with results) and its expanded keys."""

    source: str
    text: str
    description: str
    perturbations: tuple[Perturbation, ...]

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(p.key for p in self.perturbations)

    @property
    def widths(self) -> np.ndarray:
        return np.array([p.width for p in self.perturbations])

    @property
    def normal(self) -> np.ndarray:
        return np.array([p.distribution == "normal" for p in self.perturbations])

    @property
    def nominal(self) -> np.ndarray:
        return np.array([p.nominal for p in self.perturbations])


# --------------------------------------------------------------------------- loading
def _describe(error: dict[str, Any], source: str) -> str:
    loc = tuple(error["loc"])
    path = ".".join(format_value(p, 40) if not isinstance(p, str) else _short(p)
                    for p in loc) or "<top level>"
    msg = error["msg"].removeprefix("Value error, ")
    if error["type"] == "extra_forbidden":
        fields = list((Tolerance if "parameters" in loc[:-1] else ToleranceFile).model_fields)
        close = difflib.get_close_matches(_short(str(loc[-1])), fields, n=1)
        hint = f"; did you mean '{close[0]}'?" if close else f"; expected one of {fields}"
        return f"{source}: {path}: unknown key{hint}"
    if error["type"] == "missing":
        return f"{source}: {path}: missing key (required)"
    msg = msg[0].lower() + msg[1:] if msg else "invalid"
    return f"{source}: {path} = {format_value(error.get('input'))}: {msg}"


def _short(text: str, limit: int = 60) -> str:
    """A key as an error line shows it: cut to ``limit`` characters."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


def parse_tolerances(text: str, params: Parameters, source: str = "<tolerances>"
                     ) -> Tolerances:
    """Validate a tolerance file's text against the configuration it perturbs.

    Raises
    ------
    ConfigError
        One line: ``<file>: <key path> = <value>: <what was expected>``.
    """
    data = parse_yaml(text, source)
    try:
        spec = ToleranceFile.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(error_line(exc, source, _describe)) from None
    if params.effects is not None:
        raise ConfigError(f"{source}: the configuration has an effects: section; hamsas "
                          "montecarlo perturbs the 12-DOF model only (remove effects:)")
    config = params.model_dump(mode="python")
    seen: dict[str, str] = {}
    perturbations = []
    for entry, tol in spec.parameters.items():
        where = f"{source}: parameters.{_short(entry)}"
        for key, nominal in _expand(config, entry, where):
            kind, positive = _supported(key, where)
            if key in seen:
                raise ConfigError(f"{where}: {key} is given twice (also by "
                                  f"parameters.{_short(seen[key])}); expected one tolerance "
                                  "per key")
            seen[key] = entry
            width = tol.absolute if tol.absolute is not None else tol.relative * abs(nominal)
            if width == 0:
                raise ConfigError(f"{where}.relative = {tol.relative!r}: {key} is 0 nominally, "
                                  "so a relative width is 0; expected an absolute width")
            if kind == "position" and width > MAX_POSITION_WIDTH_M:
                raise ConfigError(
                    f"{where}: width {width:g} m for {key}: expected at most "
                    f"{MAX_POSITION_WIDTH_M:g} m (an alignment tolerance: the parts are "
                    "placed to millimetres, and a metre is the size of the whole table)")
            if positive:
                limit = (NORMAL_MAX_RELATIVE if tol.distribution == "normal" else 1.0) * nominal
                if not width < limit:
                    raise ConfigError(
                        f"{where}: width {width:g} for {key} = {nominal:g}: expected below "
                        f"{limit:g} ({'1/8 of ' if tol.distribution == 'normal' else ''}the "
                        "value: it must stay positive)")
            perturbations.append(Perturbation(key, float(nominal), tol.distribution,
                                              float(width), kind, entry))
    return Tolerances(source, text, spec.description, tuple(perturbations))


def shipped_tolerances_path() -> Path:
    """Path of the tolerance file shipped inside the package (= configs/tolerances.yaml)."""
    return Path(str(resources.files("hamsas_cli") / "data" / "tolerances.yaml"))


def load_tolerances(path: str | Path | None, params: Parameters) -> Tolerances:
    """Read and validate a tolerance file (the shipped one if ``path`` is None; see
    :func:`parse_tolerances`)."""
    path = shipped_tolerances_path() if path is None else Path(path)
    try:
        text = read_text(path, "a YAML tolerance file", ConfigError, max_bytes=MAX_YAML_BYTES)
        return parse_tolerances(text, params, str(path))
    except ConfigError as exc:  # a file name with a newline must not break the line
        exc.args = (one_line(str(exc)),)
        raise


def _expand(config: Any, entry: str, where: str) -> list[tuple[str, float]]:
    """Every (key, nominal value) a possibly-wildcard entry names."""
    found: list[tuple[str, float]] = []

    def walk(node: Any, parts: list[str], done: list[str]) -> None:
        if not parts:
            if isinstance(node, bool) or not isinstance(node, (int, float)):
                raise ConfigError(f"{where}: {'.'.join(done)} is {_kind(node)}; expected a "
                                  "numeric config value")
            found.append((".".join(done), float(node)))
            return
        part, rest = parts[0], parts[1:]
        here = ".".join([*done, part])
        if isinstance(node, list):
            if part == "*":
                for i, item in enumerate(node):
                    walk(item, rest, [*done, str(i)])
            elif part.isdigit() and int(part) < len(node):
                walk(node[int(part)], rest, [*done, part])
            else:
                raise ConfigError(f"{where}: {here}: expected an index 0-{len(node) - 1} or "
                                  f"'*' ({'.'.join(done)} is a list of {len(node)})")
        elif isinstance(node, dict):
            if part == "*":
                raise ConfigError(f"{where}: {here}: '*' stands for every element of a list, "
                                  f"and {'.'.join(done) or 'the top level'} is a mapping")
            if part not in node:
                close = difflib.get_close_matches(part, [str(k) for k in node], n=1)
                hint = f"; did you mean '{'.'.join([*done, close[0]])}'?" if close else ""
                raise ConfigError(f"{where}: no key '{here}' in the configuration{hint}")
            walk(node[part], rest, [*done, part])
        else:
            raise ConfigError(f"{where}: {'.'.join(done)} is {_kind(node)}, not a mapping or "
                              f"list: '{part}' cannot follow it")

    walk(config, entry.split("."), [])
    return found


def _kind(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, (dict, list)):
        return f"a {'mapping' if isinstance(value, dict) else 'list'}"
    return f"{type(value).__name__} {format_value(value)}"


def _supported(key: str, where: str) -> tuple[str, bool]:
    for pattern, kind, positive in SUPPORTED:
        if re.fullmatch(pattern, key):
            return kind, positive
    allowed = ", ".join(p.replace("\\", "") for p, _, _ in SUPPORTED)
    raise ConfigError(
        f"{where}: {key} cannot vary in hamsas montecarlo: it is not among the keys whose "
        "effect on the energy terms is linear (a coefficient) or affine (a row), which the "
        f"batched construction needs (docs/montecarlo.md); supported: {allowed}")


# --------------------------------------------------------------------------- sampling
def sample_deviations(tolerances: Tolerances, seed: int, start: int, stop: int
                      ) -> np.ndarray:
    """Deviations from nominal of variants ``start .. stop - 1``, shape (n, n_keys).

    Variant ``i`` comes from block ``b = i // SAMPLE_BLOCK``, whose generator is
    ``PCG64(SeedSequence(seed, spawn_key=(b,)))`` (the ``b``-th child of
    ``SeedSequence(seed).spawn``): per block, a standard normal and a uniform draw of shape
    ``(SAMPLE_BLOCK, n_keys)``; key ``k`` takes the normal draw times its width, or
    ``(2 u - 1)`` times its half-width.
    """
    if not (0 <= start <= stop):
        raise ValueError(f"expected 0 <= start <= stop, got {start}, {stop}")
    widths, normal = tolerances.widths, tolerances.normal
    first, last = start // SAMPLE_BLOCK, -(-stop // SAMPLE_BLOCK)
    blocks = []
    for b in range(first, last):  # one generator per block of variants
        gen = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(b,))))
        z = gen.standard_normal((SAMPLE_BLOCK, len(widths)))
        u = gen.random((SAMPLE_BLOCK, len(widths)))
        blocks.append(np.where(normal, z, 2 * u - 1) * widths)
    if not blocks:
        return np.zeros((0, len(widths)))
    values = np.concatenate(blocks)
    offset = start - first * SAMPLE_BLOCK
    return values[offset:offset + stop - start]
