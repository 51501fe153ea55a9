"""Strict loading of a hamsas parameter file (YAML) into validated parameters.

The schema is the T060037 parameter table (section 2.3), in SI units with the
unit in each key name. Every failure raises :class:`~hamsas_cli.errors.ConfigError`
with one line: ``<file>: <key.path> = <value>: <what was expected>``.
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import json
import re
from collections.abc import Callable, Sequence
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import (
    AfterValidator,
    BaseModel,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from hamsas_cli.config.effects import Effects  # the optional effects: section (hamsas fit)
from hamsas_cli.config.types import (
    DampingType,
    Finite,
    Fraction,
    NonNegative,
    Positive,
    QualityFactor,
    Strict,
    finite,
)
from hamsas_cli.errors import ConfigError
from hamsas_cli.tables import read_text

SCHEMA_VERSION = 1


# --------------------------------------------------------------------------- YAML
class _FloatSafeLoader(yaml.SafeLoader):
    """SafeLoader that reads ``1e4`` and ``.inf`` style numbers as floats.

    PyYAML follows YAML 1.1, where ``1e4`` (no dot) is a *string*; pygwinc
    installs the same resolver for the same reason.
    """


_FloatSafeLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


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

    xx: Positive
    yy: Positive
    zz: Positive


class FrequencyGrid(Strict):
    """Log-spaced frequency grid [Hz]."""

    fmin_hz: Positive
    fmax_hz: Positive
    points: Annotated[int, Field(ge=2, le=10_000_000)]

    @field_validator("fmax_hz")
    @classmethod
    def _ordered(cls, v: float, info: ValidationInfo) -> float:
        fmin = info.data.get("fmin_hz")
        if fmin is not None and v <= fmin:
            raise ValueError(f"expected a frequency above fmin_hz = {fmin:g}")
        return v


class IPVariant(Strict):
    """One tuning of the inverted pendula."""

    name: Annotated[str, Field(pattern=r"^[A-Za-z0-9_.-]+$", max_length=64)]
    frequency_hz: Positive


Offset3 = Annotated[list[Finite], Field(min_length=3, max_length=3)]
Offsets4 = Annotated[list[Offset3], Field(min_length=4, max_length=4)]
Scales4 = Annotated[list[Positive], Field(min_length=4, max_length=4)]
NO_OFFSETS = [[0.0, 0.0, 0.0]] * 4


class OpticalTable(Strict):
    mass_kg: Positive
    inertia_kg_m2: Inertia
    # asymmetry: centre of mass away from the table's reference point (its nominal COM,
    # where the GAS and IP layouts are centred and the outputs are taken) [m]
    centre_of_mass_offset_m: Offset3 = [0.0, 0.0, 0.0]


class SpringBox(Strict):
    mass_kg: Positive
    inertia_zz_kg_m2: Positive


class GASDirection(Strict):
    """One direction (vertical or horizontal) of the GAS filters, per filter."""

    frequency_hz: Positive
    notch_frequency_hz: Positive
    wand_counterweight_distance_m: Positive
    counterweight_mass_kg: NonNegative
    damping: Damping

    @field_validator("notch_frequency_hz")
    @classmethod
    def _notch_above_resonance(cls, v: float, info: ValidationInfo) -> float:
        f0 = info.data.get("frequency_hz")
        if f0 is not None and v <= f0:
            raise ValueError(
                f"expected a notch above frequency_hz = {f0:g} (a wand notch lies above its "
                "resonance)"
            )
        return v


class FilterScales(Strict):
    """Per-filter stiffness multipliers (1 = nominal), for asymmetry studies."""

    vertical: Annotated[list[Positive], Field(min_length=4, max_length=4)] = [1.0] * 4
    horizontal: Annotated[list[Positive], Field(min_length=4, max_length=4)] = [1.0] * 4


class GAS(Strict):
    """The four GAS filters between spring box (frame) and optical table (payload)."""

    spacing_x_m: Positive
    spacing_y_m: Positive
    vertical: GASDirection
    horizontal: GASDirection
    stiffness_scale: FilterScales = FilterScales()
    # asymmetry: each filter's position offset from its nominal corner [m], same order
    position_offset_m: Offsets4 = NO_OFFSETS


class IPCounterweight(Strict):
    """Extra point mass on the leg axis, at ``position_m`` above the bottom pivot
    (negative: below it, as a counterweight bell). Zero by default: the table's
    leg mass and centre of mass already include the bell."""

    mass_kg: NonNegative
    position_m: Finite
    # What `hamsas tune` may change, and within which physical bounds.
    free: Literal["mass", "position"] = "mass"
    max_mass_kg: Positive = 10.0
    min_position_m: Annotated[float, Field(lt=0), AfterValidator(finite)] = -0.3


class IP(Strict):
    """The four inverted-pendulum legs (identical), at the corners of a rectangle."""

    spacing_x_m: Positive
    spacing_y_m: Positive
    length_m: Positive
    mass_kg: Positive
    centre_of_mass_m: Positive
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
    length_m: Positive
    damping: Damping


DataFile = Annotated[str, Field(min_length=1)]


class GroundNoise(Strict):
    """The reference ground translation: envelope of site spectra, NLNM shape below a join.

    File names are relative to the config file's folder, else to the data shipped with
    hamsas (``data/seismic/``). Horizontal = vertical, as in the note.
    """

    site_spectra: Annotated[list[DataFile], Field(min_length=1)]
    low_noise_model: DataFile
    join_frequency_hz: Positive


class TiltNoise(Strict):
    """Ground tilt (roll, pitch) from Rayleigh waves, yaw from Love waves or zero."""

    phase_velocity: DataFile
    band_hz: Annotated[list[Positive], Field(min_length=2, max_length=2)]
    scale: NonNegative = 1.0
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
    lever_arm_m: Positive


class Noise(Strict):
    """Settings of ``hamsas noise`` (T060037 secs. 4-5)."""

    frequency_grid: FrequencyGrid
    ground: GroundNoise
    tilt: TiltNoise
    requirement: Requirement


class SensorNoise(Strict):
    """A sensor's noise as a displacement-equivalent ASD ``asd_at_1hz (f / 1 Hz)^slope``."""

    asd_at_1hz_m_per_rthz: Positive
    slope: Finite


class Geophone(Strict):
    """An inertial velocity sensor: proof-mass resonance and damping ratio."""

    frequency_hz: Positive
    damping_ratio: Positive


class Feedback(Strict):
    """Velocity damping of the spring box (T060037 sec. 6, third remedy): ``hamsas damp``.

    The force ``F = -gain s HP(s) LP(s) y`` acts on the spring box along x and y, ``y`` the
    sensor's displacement reading (relative to the ground, or inertial through a
    geophone); HP a first-order high-pass, LP a second-order Butterworth low-pass.
    """

    sensor: Literal["relative", "inertial"]
    gain_n_s_m: Positive
    highpass_hz: Positive
    lowpass_hz: Positive
    geophone: Geophone
    relative_noise: SensorNoise
    inertial_noise: SensorNoise


class Parameters(Strict):
    """A whole hamsas configuration, validated."""

    schema_version: Literal[1]
    name: str
    description: str = ""
    gravity_m_s2: Positive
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
            raise ValueError(f"variant names must be unique, got {names}")
        return self


# --------------------------------------------------------------------------- loading
def baseline_path() -> Path:
    """Path of the baseline configuration shipped inside the package."""
    return Path(str(resources.files("hamsas_cli") / "data" / "baseline.yaml"))


def read_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML mapping with the float-safe loader; errors are one-line ConfigErrors."""
    path = Path(path)
    return parse_yaml(read_text(path, "a YAML parameter file", ConfigError), source=str(path))


def parse_yaml(text: str, source: str = "<string>") -> dict[str, Any]:
    """Parse YAML text into a mapping (see :func:`read_yaml`)."""
    try:
        data = yaml.load(text, Loader=_FloatSafeLoader)  # noqa: S506 (SafeLoader subclass)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise ConfigError(f"{source}:{where}: {problem} (expected valid YAML)") from None
    if not isinstance(data, dict):
        raise ConfigError(
            f"{source}: top level is {type(data).__name__}, expected a mapping of keys"
        )
    return data


def _format_value(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _model_at(loc: Sequence[int | str]) -> type[BaseModel] | None:
    """The pydantic model class found at a key path (for key suggestions)."""
    model: Any = Parameters
    for part in loc:
        if isinstance(part, int):
            continue
        field = model.model_fields.get(part) if hasattr(model, "model_fields") else None
        if field is None:
            return None
        ann = field.annotation
        args = getattr(ann, "__args__", ())
        candidates = (ann, *args)
        model = next((a for a in candidates
                      if isinstance(a, type) and issubclass(a, BaseModel)), None)
        if model is None:
            return None
    return model


def _key(part: int | str) -> str:
    text = str(part)
    return text if text.isprintable() and text.strip() == text and text else repr(text)


def _describe(error: dict[str, Any], source: str) -> str:
    loc = tuple(error["loc"])
    path = ".".join(_key(p) for p in loc) or "<top level>"
    kind = error["type"]
    msg = error["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if kind == "extra_forbidden":
        parent = _model_at(loc[:-1])
        hint = ""
        if parent is not None:
            close = difflib.get_close_matches(str(loc[-1]), list(parent.model_fields), n=1)
            if close:
                hint = f"; did you mean '{close[0]}'?"
            else:
                hint = f"; expected one of {sorted(parent.model_fields)}"
        return f"{source}: {path}: unknown key{hint}"
    if kind == "missing":
        return f"{source}: {path}: missing key (required)"
    return f"{source}: {path} = {_format_value(error.get('input'))}: {msg[0].lower() + msg[1:]}"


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


def validate(data: dict[str, Any], source: str = "<config>") -> Parameters:
    """Validate a raw mapping into :class:`Parameters`; one-line ConfigError on failure."""
    try:
        return Parameters.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(error_line(exc, source)) from None


def apply_overrides(data: dict[str, Any], overrides: Sequence[str], source: str) -> dict[str, Any]:
    """Apply dotted ``key.path=value`` overrides (value parsed as YAML) to a copy of ``data``."""
    data = copy.deepcopy(data)
    for item in overrides:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected KEY.PATH=VALUE")
        key, _, raw = item.partition("=")
        set_dotted(data, key.strip(), yaml.load(raw, Loader=_FloatSafeLoader),  # noqa: S506
                   f"{source}: --set {key}")
    return data


def _walk(data: Any, parts: Sequence[str], where: str) -> Any:
    """The node of a config dump at the path ``parts`` (list indices as numbers)."""
    node = data
    for i, part in enumerate(parts):
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            raise ConfigError(f"{where}: no key '{'.'.join(parts[: i + 1])}' in the configuration")
    return node


def get_dotted(data: dict[str, Any], key: str, where: str = "") -> Any:
    """The value at the dotted ``key`` of a config dump (list indices as numbers)."""
    return _walk(data, key.split("."), where or key)


def set_dotted(data: dict[str, Any], key: str, value: Any, where: str) -> None:
    """Set the dotted ``key`` (list indices as numbers) of a config dump, in place.

    The one walker of dotted keys (``--set``, :func:`hamsas_cli.config.edits.with_values`).
    A missing intermediate key is a ConfigError naming it; an unknown last key is left for
    :func:`validate` to refuse (with its suggestion).
    """
    *path, last = key.split(".")
    node = _walk(data, path, where)
    if isinstance(node, list) and last.isdigit() and int(last) < len(node):
        node[int(last)] = value
    elif isinstance(node, dict):
        node[last] = value  # unknown keys are then rejected by validate()
    else:
        raise ConfigError(f"{where}: '{last}' is not a key of a mapping")


def load_config(
    path: str | Path | None = None,
    overrides: Sequence[str] = (),
) -> Parameters:
    """Load, override and validate a parameter file (the shipped baseline if ``path`` is None)."""
    path = baseline_path() if path is None else Path(path)
    data = read_yaml(path)
    data = apply_overrides(data, overrides, str(path))
    return validate(data, str(path))


def config_hash(params: Parameters) -> str:
    """SHA-256 of the resolved configuration (canonical JSON), stored with every result."""
    text = json.dumps(params.model_dump(mode="json"), sort_keys=True, allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def to_yaml(params: BaseModel) -> str:
    """A validated section (the resolved configuration by default use) as YAML text; the
    whole :class:`Parameters` round-trips through :func:`validate`."""
    return yaml.safe_dump(params.model_dump(mode="python"), sort_keys=False)


def variant_name(frequency_hz: float) -> str:
    """Conventional variant name for an IP frequency, e.g. 0.03 -> ``ip30mhz``."""
    return f"ip{frequency_hz * 1e3:g}mhz".replace(".", "p")


def with_ip_variants(params: Parameters, frequencies_hz: Sequence[float]) -> Parameters:
    """Replace the IP variants by the given frequencies (the CLI's ``--ip-freq``)."""
    data = params.model_dump(mode="python")
    set_dotted(data, "ip_variants",
               [{"name": variant_name(f), "frequency_hz": f} for f in frequencies_hz], "--ip-freq")
    return validate(data, "--ip-freq")
