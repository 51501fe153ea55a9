"""Strict loading of a hamsas parameter file (YAML) into validated parameters.

The schema is the T060037 parameter table (section 2.3), in SI units with the
unit in each key name. Every failure raises :class:`~hamsas_cli.errors.ConfigError`
with one line: ``<file>: <key.path> = <value>: <what was expected>``.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import math
import os
import re
from collections.abc import Callable, Sequence
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal, get_args, get_origin

import yaml
from pydantic import (
    BaseModel,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from hamsas_cli.config.dotted import apply_overrides, ip_variant, set_dotted, variant_name
from hamsas_cli.config.effects import Effects  # the optional effects: section (hamsas fit)
from hamsas_cli.config.types import (
    LENGTH,
    MASS,
    CounterweightMass,
    DampingRatio,
    DampingType,
    Fraction,
    Frequency,
    Gravity,
    IPFrequency,
    Length,
    Mass,
    MomentOfInertia,
    NoiseASD,
    Offset,
    QualityFactor,
    Range,
    Slope,
    StiffnessScale,
    Strict,
    TiltScale,
    VelocityGain,
)
from hamsas_cli.config.yaml_text import (
    MAX_YAML_BYTES,
    format_value,
    load_yaml,
    shortened,
)
from hamsas_cli.errors import ConfigError
from hamsas_cli.run_layout import reserved_name_problem
from hamsas_cli.tables import read_text

SCHEMA_VERSION = 1


# --------------------------------------------------------------------------- types


class Damping(Strict):
    """Loss of one element, given as the quality factor of the element's own stage.

    Q is that of the oscillator the element makes when the rest is held (the GAS
    filter with the spring box held, the IP with the payload rigid on it), at the
    frequency it is tuned to. Coupled modes then get their own Q (``hamsas modes``):
    a fixed dashpot gives a mode at a higher frequency a lower Q.
    ``viscous``: a dashpot ``c = k / (Q omega_0)`` (the report's choice, sec. 2);
    ``hysteretic``: a loss stiffness ``k / Q`` (structural damping, exact in the
    frequency domain); ``mixed``: both, the loss ``1/Q`` at the tuned frequency split
    into a dashpot carrying ``viscous_fraction`` of it and a loss stiffness carrying the
    rest (docs/model.md 2.6). ``quality_factor: .inf`` means lossless.
    """

    type: DampingType = "viscous"
    quality_factor: QualityFactor
    viscous_fraction: Fraction = 0.5


class Inertia(Strict):
    """Principal moments of inertia about the body's centre of mass [kg m^2]."""

    xx: MomentOfInertia
    yy: MomentOfInertia
    zz: MomentOfInertia


MAX_POINTS = 10_000_000
"""Most points of a frequency grid (the memory estimate refuses far fewer on most machines)."""


class FrequencyGrid(Strict):
    """Log-spaced frequency grid [Hz]."""

    fmin_hz: Frequency
    fmax_hz: Frequency
    points: Annotated[int, Field(ge=2, le=MAX_POINTS)]

    @field_validator("fmax_hz")
    @classmethod
    def _ordered(cls, v: float, info: ValidationInfo) -> float:
        fmin = info.data.get("fmin_hz")
        if fmin is not None and v <= fmin:
            raise ValueError(f"expected a frequency above fmin_hz = {fmin:g}")
        return v


class IPVariant(Strict):
    """One tuning of the inverted pendula.

    The name becomes the variant's folder in a run (``<run>/<name>/``): it is none of
    the run's own file names and does not start with ``.``
    (:func:`hamsas_cli.run_layout.reserved_name_problem`). It must not lie: a name of
    the form hamsas derives from a frequency (``ip<N>mhz``, :func:`variant_name`) must
    be the one of ``frequency_hz``
    (``ip30mhz`` runs 30 mHz); any other name (``remedy``, ``ip_soft``) is free. A
    ``--set ip_variants.0.frequency_hz=0.04`` renames ``ip30mhz`` to ``ip40mhz``
    (:func:`set_dotted`); a file saying ``{name: ip30mhz, frequency_hz: 0.04}`` is refused.
    """

    name: Annotated[str, Field(pattern=r"^[A-Za-z0-9_.-]+$", max_length=64)]
    frequency_hz: IPFrequency

    @field_validator("name")
    @classmethod
    def _name_is_a_folder_of_its_own(cls, v: str) -> str:
        problem = reserved_name_problem(v)  # the name becomes <run>/<name>/
        if problem:
            raise ValueError(problem)
        return v

    @field_validator("frequency_hz")
    @classmethod
    def _name_tells_frequency(cls, v: float, info: ValidationInfo) -> float:
        name = info.data.get("name")
        if name is not None and DERIVED_NAME.fullmatch(name) and name != variant_name(v):
            raise ValueError(f"expected the frequency its name {name} says, or the name "
                             f"{variant_name(v)} (or one not of the form ip<N>mhz)")
        return v


DERIVED_NAME = re.compile(r"ip[0-9][0-9pe-]*mhz")
"""The form of the variant names :func:`variant_name` derives from a frequency."""


Offset3 = Annotated[list[Offset], Field(min_length=3, max_length=3)]
Offsets4 = Annotated[list[Offset3], Field(min_length=4, max_length=4)]
Scales4 = Annotated[list[StiffnessScale], Field(min_length=4, max_length=4)]
NO_OFFSETS = [[0.0, 0.0, 0.0]] * 4


class OpticalTable(Strict):
    mass_kg: Mass
    inertia_kg_m2: Inertia
    # asymmetry: centre of mass away from the table's reference point (its nominal COM,
    # where the GAS and IP layouts are centred and the outputs are taken) [m]
    centre_of_mass_offset_m: Offset3 = [0.0, 0.0, 0.0]


class SpringBox(Strict):
    mass_kg: Mass
    inertia_zz_kg_m2: MomentOfInertia


class GASDirection(Strict):
    """One direction (vertical or horizontal) of the GAS filters, per filter."""

    frequency_hz: Frequency
    notch_frequency_hz: Frequency
    wand_counterweight_distance_m: Length
    counterweight_mass_kg: CounterweightMass
    damping: Damping

    @field_validator("notch_frequency_hz")
    @classmethod
    def _notch_above_resonance(cls, v: float, info: ValidationInfo) -> float:
        # 1 ppm above at least: the wand's arm ratio solves a quadratic whose leading
        # coefficient m_c (1 - (f0/fn)^2) must not round to zero
        f0 = info.data.get("frequency_hz")
        if f0 is not None and v <= f0 * (1 + NOTCH_MARGIN):
            raise ValueError(
                f"expected a notch above frequency_hz = {f0:g} (a wand notch lies above its "
                f"resonance, by {NOTCH_MARGIN:g} of it at least)"
            )
        return v


class FilterScales(Strict):
    """Per-filter stiffness multipliers (1 = nominal), for asymmetry studies."""

    vertical: Scales4 = [1.0] * 4
    horizontal: Scales4 = [1.0] * 4


class GAS(Strict):
    """The four GAS filters between spring box (frame) and optical table (payload)."""

    spacing_x_m: Length
    spacing_y_m: Length
    vertical: GASDirection
    horizontal: GASDirection
    stiffness_scale: FilterScales = FilterScales()
    # asymmetry: each filter's position offset from its nominal corner [m], same order
    position_offset_m: Offsets4 = NO_OFFSETS


class IPCounterweight(Strict):
    """Extra point mass on the leg axis, at ``position_m`` above the bottom pivot
    (negative: below it, as a counterweight bell). Zero by default: the table's
    leg mass and centre of mass already include the bell."""

    mass_kg: CounterweightMass
    position_m: Offset
    # What `hamsas tune` may change, and within which physical bounds.
    free: Literal["mass", "position"] = "mass"
    max_mass_kg: Mass = 10.0
    min_position_m: Annotated[Offset, Field(lt=0)] = -0.3


class IP(Strict):
    """The four inverted-pendulum legs (identical), at the corners of a rectangle."""

    spacing_x_m: Length
    spacing_y_m: Length
    length_m: Length
    mass_kg: Mass
    centre_of_mass_m: Length
    centre_of_mass_measured_from: Literal["bottom", "top"]
    inertia_kg_m2: Inertia
    counterweight: IPCounterweight
    damping: Damping
    # asymmetry, per leg (+x+y, -x+y, -x-y, +x-y): position offset [m] and a multiplier
    # of the flexure stiffness (the net IP stiffness is ~1/400 of it, so 0.1 % here moves
    # that leg's net stiffness by ~40 %)
    position_offset_m: Offsets4 = NO_OFFSETS
    flexure_stiffness_scale: Scales4 = [1.0] * 4

    @field_validator("centre_of_mass_m")
    @classmethod
    def _com_on_leg(cls, v: float, info: ValidationInfo) -> float:
        length = info.data.get("length_m")
        if length is not None and v >= length:
            raise ValueError(f"expected a distance below length_m = {length:g} (on the leg)")
        return v

    @property
    def centre_of_mass_from_bottom_m(self) -> float:
        """Distance of the leg's centre of mass above the bottom flexure [m]."""
        if self.centre_of_mass_measured_from == "bottom":
            return self.centre_of_mass_m
        return self.length_m - self.centre_of_mass_m


class LittlePendulum(Strict):
    length_m: Length
    damping: Damping


DataFile = Annotated[str, Field(min_length=1)]


class GroundNoise(Strict):
    """The reference ground translation: envelope of site spectra, NLNM shape below a join.

    File names are relative to the config file's folder, else to the data shipped with
    hamsas (``data/seismic/``). Horizontal = vertical, as in the note.
    """

    site_spectra: Annotated[list[DataFile], Field(min_length=1)]
    low_noise_model: DataFile
    join_frequency_hz: Frequency


class TiltNoise(Strict):
    """Ground tilt (roll, pitch) from Rayleigh waves, yaw from Love waves or zero."""

    phase_velocity: DataFile
    band_hz: Annotated[list[Frequency], Field(min_length=2, max_length=2)]
    scale: TiltScale = 1.0
    yaw: Literal["love", "zero"] = "love"

    @field_validator("band_hz")
    @classmethod
    def _band_ordered(cls, v: list[float]) -> list[float]:
        if v[1] <= v[0]:
            raise ValueError("expected [low, high] with high > low")
        return v


class Requirement(Strict):
    """The isolation requirement (translation ASD); angular DOFs through a lever arm."""

    file: DataFile
    column: Annotated[str, Field(min_length=1)]
    lever_arm_m: Length


class Noise(Strict):
    """Settings of ``hamsas noise`` (T060037 secs. 4-5)."""

    frequency_grid: FrequencyGrid
    ground: GroundNoise
    tilt: TiltNoise
    requirement: Requirement


class SensorNoise(Strict):
    """A sensor's noise as a displacement-equivalent ASD ``asd_at_1hz (f / 1 Hz)^slope``."""

    asd_at_1hz_m_per_rthz: NoiseASD
    slope: Slope


class Geophone(Strict):
    """An inertial velocity sensor: proof-mass resonance and damping ratio."""

    frequency_hz: Frequency
    damping_ratio: DampingRatio


class Feedback(Strict):
    """Velocity damping of the spring box (T060037 sec. 6, third remedy): ``hamsas damp``.

    The force ``F = -gain s HP(s) LP(s) y`` acts on the spring box along x and y, ``y`` the
    sensor's displacement reading (relative to the ground, or inertial through a
    geophone); HP a first-order high-pass, LP a second-order Butterworth low-pass.
    """

    sensor: Literal["relative", "inertial"]
    gain_n_s_m: VelocityGain
    highpass_hz: Frequency
    lowpass_hz: Frequency
    geophone: Geophone
    relative_noise: SensorNoise
    inertial_noise: SensorNoise


class Parameters(Strict):
    """A whole hamsas configuration, validated."""

    schema_version: Literal[1]
    name: str
    description: str = ""
    gravity_m_s2: Gravity
    frequency_grid: FrequencyGrid
    ip_variants: Annotated[list[IPVariant], Field(min_length=1)]
    optical_table: OpticalTable
    spring_box: SpringBox
    gas: GAS
    ip: IP
    little_pendulum: LittlePendulum
    effects: Effects | None = None  # model extensions, off by default (effect_config.py)
    noise: Noise
    feedback: Feedback

    @model_validator(mode="after")
    def _unique_variant_names(self) -> Parameters:
        names = [v.name for v in self.ip_variants]
        if len(set(names)) != len(names):
            raise ValueError(f"ip_variants: names must be unique, got {format_value(names)}")
        return self

    @model_validator(mode="after")
    def _wands_buildable(self) -> Parameters:
        for name in ("vertical", "horizontal"):
            problem = wand_problem(getattr(self.gas, name), self.optical_table.mass_kg / 4)
            if problem:
                raise ValueError(f"gas.{name}: {problem}")
        return self


NOTCH_MARGIN = 1e-6
"""Least relative distance of a wand notch above its resonance."""


def wand_problem(direction: GASDirection, payload_mass_kg: float) -> str:
    """Why no wand of physical size puts ``direction``'s notch where it is asked ("" if one does).

    The arm ratio ``r = b/a`` solves ``m_c (1 - rho) r^2 + m_c r - rho M = 0``
    (``rho = (f0/fn)^2``, :func:`hamsas_cli.model.elements.wand_arm_ratio`), here in the
    form without cancellation. The payload arm ``a = b / r`` must be a length of the
    schema's range (a far notch over a heavy counterweight asks for a kilometre lever; a
    light counterweight under a heavy payload for a sub-micron one), and the wand's
    effective mass ``M + m_c r^2`` a mass of its range (it enters the mass matrix).
    """
    m_c = direction.counterweight_mass_kg
    if m_c == 0:
        return ""
    rho = (direction.frequency_hz / direction.notch_frequency_hz) ** 2
    m = payload_mass_kg
    r = 2 * rho * m / (m_c + math.sqrt(m_c * m_c + 4 * m_c * (1 - rho) * rho * m))
    b = direction.wand_counterweight_distance_m
    what = (f"a notch at {direction.notch_frequency_hz:g} Hz over the "
            f"{direction.frequency_hz:g} Hz resonance, with {m_c:g} kg at "
            f"{b:g} m against {m:g} kg of payload per filter,")
    arm = b / r if r > 0 else math.inf
    if not LENGTH.low <= arm <= LENGTH.high:
        return (f"{what} needs a wand payload arm b/r = {arm:.3g} m: expected "
                f"{LENGTH.low:g} to {LENGTH.high:g} m (change the counterweight or move the "
                "notch)")
    m_eff = m + m_c * r * r
    if m_eff > MASS.high:
        return (f"{what} gives the wand an effective mass M + m_c r^2 = {m_eff:.3g} kg: "
                f"expected at most {MASS.high:g} kg (a lighter counterweight or a farther "
                "notch)")
    return ""


# --------------------------------------------------------------------------- loading
def baseline_path() -> Path:
    """Path of the baseline configuration shipped inside the package."""
    return Path(str(resources.files("hamsas_cli") / "data" / "baseline.yaml"))


def read_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML mapping with the float-safe loader; errors are one-line ConfigErrors.

    The file must be a regular file of at most :data:`MAX_YAML_BYTES` (a FIFO or a device
    would block or never end), and within the loader's limits (:class:`_FloatSafeLoader`).
    """
    path = Path(path)
    text = read_text(path, "a YAML parameter file", ConfigError, max_bytes=MAX_YAML_BYTES)
    return parse_yaml(text, source=str(path))


def parse_yaml(text: str, source: str = "<string>") -> dict[str, Any]:
    """Parse YAML text into a mapping (see :func:`read_yaml`)."""
    data = load_yaml(text, source)
    if data is None:
        raise ConfigError(f"{source}: the file is empty: expected a mapping of keys (a file "
                          "with only some keys starts with `extends: baseline`)")
    if not isinstance(data, dict):
        raise ConfigError(
            f"{source}: top level is {type(data).__name__}, expected a mapping of keys"
        )
    return data


def _strip(annotation: Any) -> tuple[Any, list[Any]]:
    """``Annotated[T, *meta]`` -> ``(T, meta)`` (nested ones flattened)."""
    meta: list[Any] = []
    while get_origin(annotation) is Annotated:
        annotation, *more = get_args(annotation)
        meta += more
    return annotation, meta


def _leaf_at(loc: Sequence[int | str]) -> tuple[type[BaseModel] | None, list[Any]]:
    """The pydantic model class and the field metadata found at a key path: the model for
    key suggestions, the metadata for the :class:`Range` of a number."""
    model: Any = Parameters
    annotation: Any = Parameters
    meta: list[Any] = []
    for part in loc:
        if isinstance(part, int):  # an element of a list field
            args = get_args(annotation)
            if get_origin(annotation) is not list or not args:
                return None, []
            annotation, meta = _strip(args[0])
        else:
            field = model.model_fields.get(part) if hasattr(model, "model_fields") else None
            if field is None:
                return None, []
            annotation, meta = _strip(field.annotation)
            meta = [*field.metadata, *meta]
        candidates = (annotation, *get_args(annotation))
        model = next((a for a in candidates
                      if isinstance(a, type) and issubclass(a, BaseModel)), None)
    return model, meta


def _model_at(loc: Sequence[int | str]) -> type[BaseModel] | None:
    """The pydantic model class found at a key path (for key suggestions)."""
    return _leaf_at(loc)[0]


def _range_at(loc: Sequence[int | str]) -> Range | None:
    """The physical :class:`Range` of the number at a key path, if it has one."""
    for item in _leaf_at(loc)[1]:
        func = getattr(item, "func", None)
        if isinstance(func, Range):
            return func
    return None


def _key(part: int | str) -> str:
    text = shortened(str(part), 40)
    return text if text.isprintable() and text.strip() == text and text else repr(text)


# pydantic error types that a number's range explains better than their own message
_NUMBER_ERRORS = frozenset({"float_type", "float_parsing", "int_type", "int_parsing",
                            "greater_than", "greater_than_equal", "less_than",
                            "less_than_equal", "finite_number"})


def _describe(error: dict[str, Any], source: str, shown_path: str | None = None) -> str:
    """One error as ``<source>: <key.path> = <value>: <what was expected>``
    (``shown_path`` replaces the key path; empty: ``<source> = <value>: ...``)."""
    loc = tuple(error["loc"])
    path = (".".join(_key(p) for p in loc) or "<top level>") if shown_path is None \
        else shown_path
    kind = error["type"]
    msg = error["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    msg = shortened(msg[0].lower() + msg[1:], 400) if msg else "invalid"
    if kind == "extra_forbidden":
        parent = _model_at(loc[:-1])
        hint = ""
        if parent is not None:
            close = difflib.get_close_matches(shortened(str(loc[-1]), 40),
                                              list(parent.model_fields), n=1)
            if close:
                hint = f"; did you mean '{close[0]}'?"
            else:
                hint = f"; expected one of {sorted(parent.model_fields)}"
        return f"{source}: {path}: unknown key{hint}"
    if kind == "missing":
        return f"{source}: {path}: missing key (required)"
    if not loc and kind == "value_error":  # a check across sections, worded with its keys
        return f"{source}: {msg}"
    if kind in _NUMBER_ERRORS:
        ranged = _range_at(loc)
        if ranged is not None and ranged.expected not in msg:
            msg = f"{msg}; {ranged.expected}"
    where = f"{source}: {path}" if path else source
    return f"{where} = {format_value(error.get('input'))}: {msg}"


def error_line(exc: ValidationError, source: str,
               describe: Callable[[dict[str, Any], str], str] | None = None) -> str:
    """A pydantic ValidationError as the one line a user reads (the first error, counted).

    A misspelt key shows up as "unknown" and "missing" together; the unknown one, with
    its suggestion, is the line that tells the user what to fix, so it comes first.
    ``describe`` words one error (default: for a :class:`Parameters` file).
    """
    errors = sorted(exc.errors(), key=lambda e: e["type"] != "extra_forbidden")
    line = (describe or _describe)(errors[0], source)
    if len(errors) > 1:
        line += f" (and {len(errors) - 1} more error{'s' if len(errors) > 2 else ''})"
    return line


def validate(data: dict[str, Any], source: str = "<config>",
             overrides: Sequence[str] = (),
             files: Sequence[tuple[str, dict[str, Any]]] = ()) -> Parameters:
    """Validate a raw mapping into :class:`Parameters`; one-line ConfigError on failure.

    With ``overrides`` (the ``--set KEY=VALUE`` items applied to ``data``), an error at or
    below a key they set is blamed on ``--set``; any other names the file *with* them
    (a ``--set`` can make another key invalid: ``ip.length_m`` below the leg's centre of
    mass). With ``files`` (an ``extends:`` chain, :func:`read_config`), an error is blamed
    on the first file of the chain that sets its key (or a key above or below it), else
    on ``source``.
    """
    try:
        return Parameters.model_validate(data)
    except ValidationError as exc:
        describe = _blame(overrides, files) if overrides or files else None
        raise ConfigError(error_line(exc, source, describe)) from None


def _blame(overrides: Sequence[str], files: Sequence[tuple[str, dict[str, Any]]]
           ) -> Callable[[dict[str, Any], str], str]:
    keys = [item.partition("=")[0].strip() for item in overrides]
    shown = shortened(" ".join(shortened(item, 40) for item in overrides), 120)

    def describe(error: dict[str, Any], source: str) -> str:
        path = ".".join(str(p) for p in error["loc"])
        if any(path == key or path.startswith(key + ".") for key in keys):
            return "--set " + _describe(error, "--set").removeprefix("--set: ")
        source = next((name for name, own in files if _sets(own, error["loc"])), source)
        return _describe(error, f"{source} with --set {shown}" if overrides else source)

    return describe


def _sets(own: Any, loc: Sequence[int | str]) -> bool:
    """Whether a file's own mapping sets the key path ``loc``, a key below it, or a list or
    value above it (which replaces the base's whole)."""
    for part in loc:
        if not isinstance(own, dict):
            return True
        if part not in own:
            return False
        own = own[part]
    return True


MAX_EXTENDS = 8
"""Most bases under one parameter file (``extends:`` chain A -> B -> baseline: 2)."""


def read_config(path: str | Path | None = None
                ) -> tuple[dict[str, Any], list[tuple[str, dict[str, Any]]]]:
    """The raw mapping of a parameter file, its ``extends:`` chain merged in.

    A file saying ``extends: baseline`` (the shipped baseline) or ``extends: <path>``
    (relative to that file's folder, symlinks resolved as for the data files it names;
    ``./baseline`` for a file of that name) carries only its changes: the result is its
    base, recursively, deep-merged with them (mappings key by key; lists and values
    replace), without ``extends``. A file that extends must give its own ``name:`` (an
    inherited one would say the base ran). Every file of the chain is read by
    :func:`read_yaml` (its size, kind, aliases, duplicate keys).

    Parameters
    ----------
    path : str or Path, optional
        The parameter file; None: the shipped baseline.

    Returns
    -------
    data : dict
        The merged mapping, to validate.
    files : list of (str, dict)
        Each file of the chain as named in error lines, with its own mapping (without
        ``extends``), the given file first (:func:`validate` blames a key on them).

    Raises
    ------
    ConfigError
        One line naming the file and key: a file unreadable or invalid YAML, an
        ``extends`` not a string, a cycle or a chain longer than :data:`MAX_EXTENDS`, a
        ``name`` missing from a file that extends.
    """
    path = baseline_path() if path is None else Path(path)
    files: list[tuple[str, dict[str, Any]]] = []
    seen: list[str] = []  # the files' real paths
    where = ""
    while True:
        try:
            own = read_yaml(path)
        except ConfigError as exc:  # a base: say which file names it
            raise ConfigError(f"{where}: {exc}" if where else str(exc)) from None
        files.append((str(path), own))
        seen.append(os.path.realpath(path))
        base = own.pop("extends", None)
        if base is None:
            if "schema_version" not in own:
                raise ConfigError(f"{path}: neither extends: nor schema_version: a file with "
                                  "only some keys needs `extends: baseline` first (docs/"
                                  "config.md); a full configuration says `schema_version: 1`")
            break
        where = f"{path}: extends = {format_value(base)}"
        if not isinstance(base, str) or not base.strip() or "\0" in base:
            raise ConfigError(f"{where}: expected 'baseline' or the path of a parameter file "
                              "(relative to this file's folder)")
        if "name" not in own:
            raise ConfigError(f"{path}: name: missing key (required in a file that extends "
                              "another: an inherited name would say the base ran)")
        path = baseline_path() if base == "baseline" else Path(seen[-1]).parent / base
        chain = " -> ".join(name for name, _ in files) + f" -> {path}"
        if os.path.realpath(path) in seen:  # (no Path.resolve: a symlink loop raises)
            raise ConfigError(f"{where}: a cycle {shortened(chain, 400)}: expected a chain "
                              "ending at a file without extends")
        if len(files) > MAX_EXTENDS:
            raise ConfigError(f"{where}: more than {MAX_EXTENDS} bases "
                              f"({shortened(chain, 400)}): expected at most {MAX_EXTENDS}")
    data: dict[str, Any] = {}
    for _, own in reversed(files):
        data = merged(data, own)
    return data, files


def merged(base: dict[str, Any], changes: dict[str, Any]) -> dict[str, Any]:
    """``base`` deep-merged with ``changes``: mappings key by key, lists and values replace."""
    out = dict(base)
    for key, value in changes.items():
        both = isinstance(value, dict) and isinstance(out.get(key), dict)
        out[key] = merged(out[key], value) if both else value
    return out


def load_config(
    path: str | Path | None = None,
    overrides: Sequence[str] = (),
) -> Parameters:
    """Load, override and validate a parameter file (the shipped baseline if ``path`` is None).

    The file's ``extends:`` chain is merged first (:func:`read_config`); the result is
    validated as a whole config, an error naming the file of the chain that sets the key.
    """
    data, files = read_config(path)
    source = files[0][0]
    data = apply_overrides(data, overrides, source)
    return validate(data, source, overrides, files)


def config_hash(params: Parameters) -> str:
    """SHA-256 of the resolved configuration (canonical JSON), stored with every result."""
    text = json.dumps(params.model_dump(mode="json"), sort_keys=True, allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def to_yaml(params: BaseModel) -> str:
    """A validated section (the resolved configuration by default use) as YAML text; the
    whole :class:`Parameters` round-trips through :func:`validate`."""
    return yaml.safe_dump(params.model_dump(mode="python"), sort_keys=False)


def differences(a: BaseModel, b: BaseModel) -> list[str]:
    """The differences of two resolved configurations, one line per dotted key.

    Keys are those of ``--set`` (list indices as numbers), values as YAML writes them:
    ``key: <a> -> <b>`` for a changed value, ``- key: <a>`` for a key only ``a`` has,
    ``+ key: <b>`` for one only ``b`` has; no line if they are the same.
    """
    old, new = _flat(a.model_dump(mode="python")), _flat(b.model_dump(mode="python"))
    lines = []
    for key in {**old, **new}:
        if key not in new:
            lines.append(f"- {key}: {_scalar(old[key])}")
        elif key not in old:
            lines.append(f"+ {key}: {_scalar(new[key])}")
        elif _scalar(old[key]) != _scalar(new[key]):
            lines.append(f"{key}: {_scalar(old[key])} -> {_scalar(new[key])}")
    return lines


def _flat(node: Any, prefix: str = "") -> dict[str, Any]:
    """A dump as ``{dotted key: value}``, down to values and empty mappings or lists."""
    items = node.items() if isinstance(node, dict) else \
        enumerate(node) if isinstance(node, list) else ()
    out: dict[str, Any] = {}
    for key, value in items:
        out.update(_flat(value, f"{prefix}.{key}" if prefix else str(key)))
    return out or {prefix: node}


def _scalar(value: Any) -> str:
    """A value as YAML writes it, on one line (a string with a newline double-quoted)."""
    style = '"' if isinstance(value, str) and not value.isprintable() else None
    text = yaml.safe_dump(value, default_flow_style=True, default_style=style,
                          width=math.inf)
    return text.removesuffix("...\n").strip()


def with_ip_variants(params: Parameters, frequencies_hz: Sequence[float]) -> Parameters:
    """Replace the IP variants by the given frequencies (the CLI's ``--ip-freq``).

    An invalid frequency is a one-line ConfigError ``--ip-freq = <value>: <expected>``
    (the range of ``ip_variants.*.frequency_hz``).
    """
    data = params.model_dump(mode="python")
    set_dotted(data, "ip_variants", [ip_variant(f, "--ip-freq") for f in frequencies_hz],
               "--ip-freq")

    def describe(error: dict[str, Any], source: str) -> str:
        loc = tuple(error["loc"])
        if loc[:1] == ("ip_variants",) and loc[2:] == ("frequency_hz",):
            return _describe(error, source, shown_path="")
        return _describe(error, source)

    try:
        return Parameters.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(error_line(exc, "--ip-freq", describe)) from None
