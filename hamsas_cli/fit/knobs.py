"""The fitted knobs of a DOF, and a model: a configuration with its IP variant, as one value.

A knob is a physical parameter the data of a DOF constrain (docs/fitting.md, "Baseline
fit"): a dotted config key, or ``ip_frequency_hz`` (the IP variant, which is not in the
config's parameters), with physical bounds. :class:`Model` reads and sets knobs by name.

Pure: parameters in, parameters out.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from hamsas_cli.config.edits import (
    DAMPED_ELEMENTS,
    knob_path_damping,
    updated,
    with_inert_fractions_of,
)
from hamsas_cli.config.parameters import Parameters, validate, with_ip_variants
from hamsas_cli.dofs import dof_group


@dataclass(frozen=True)
class Model:
    """A configuration and the IP frequency it is solved at: what the fit moves.

    (Not :class:`hamsas_cli.model.assembly.Model`, the assembled matrices of one.)

    Attributes
    ----------
    params : Parameters
        The configuration (its ``ip_variants`` are not used: the IP frequency is
        ``ip_frequency_hz``).
    ip_frequency_hz : float
        The IP tuning [Hz].
    """

    params: Parameters
    ip_frequency_hz: float

    def knob(self, name: str) -> float:
        """Current value of a knob (its unit: :data:`KNOBS`)."""
        if name == "ip_frequency_hz":
            return self.ip_frequency_hz
        if name == LEG_TRANSVERSE_INERTIA:
            inertia = self.params.ip.inertia_kg_m2
            return math.sqrt(inertia.xx * inertia.yy)
        node = self.params
        for part in name.split("."):
            node = getattr(node, part)
        return float(node)

    def with_knobs(self, values: Mapping[str, float]) -> Model:
        """This model with knob values set (no re-validation: :meth:`config` checks)."""
        values = dict(values)
        f_ip = values.pop("ip_frequency_hz", self.ip_frequency_hz)
        if LEG_TRANSVERSE_INERTIA in values:
            mean = values.pop(LEG_TRANSVERSE_INERTIA)
            xx, yy = "ip.inertia_kg_m2.xx", "ip.inertia_kg_m2.yy"
            if yy in values or xx in values:  # one set too (x or y with rz): the other follows
                given, other = (yy, xx) if yy in values else (xx, yy)
                values[other] = mean**2 / values[given]
            else:
                inertia = self.params.ip.inertia_kg_m2
                scale = mean / math.sqrt(inertia.xx * inertia.yy)
                values |= {xx: inertia.xx * scale, yy: inertia.yy * scale}
        return Model(_edited(self.params, values), f_ip)

    def with_params(self, params: Parameters) -> Model:
        """Other parameters at the same IP frequency."""
        return Model(params, self.ip_frequency_hz)

    def config(self, declared: Parameters | None = None) -> Parameters:
        """The model as a validated configuration (its one IP variant: this frequency);
        with ``declared``, a pure loss form's inert fraction is the declared one
        (:func:`~hamsas_cli.config.edits.with_inert_fractions_of`).

        Raises
        ------
        HamsasError
            The knobs together make no valid configuration (a wand a kilometre long).
        """
        params = self.params if declared is None else with_inert_fractions_of(self.params,
                                                                              declared)
        params = with_ip_variants(params, [self.ip_frequency_hz])
        return validate(params.model_dump(mode="python"), "fitted model")


_LAST_EDIT: list[tuple[Parameters, dict[str, float], Parameters]] = []
"""The last knob edit: the parameters edited, the values set, the result."""


def _edited(params: Parameters, values: dict[str, float]) -> Parameters:
    """``updated(params, values)``; from the last edit's result when that set the same keys
    of the same ``params`` (identical), only the values that differ set again. A fit's
    steps move one knob at a time (the Jacobian's): one node path copied instead of every
    knob's, the same leaves either way."""
    last = _LAST_EDIT[0] if _LAST_EDIT else None
    if last is not None and last[0] is params and last[1].keys() == values.keys():
        changed = {k: v for k, v in values.items() if not _same(v, last[1][k])}
        edited = updated(last[2], changed) if changed else last[2]
    else:
        edited = updated(params, values)
    _LAST_EDIT[:] = [(params, values, edited)]
    return edited


def _same(a: object, b: object) -> bool:
    """Whether ``a`` and ``b`` are the same value to the bit (``0.0`` is not ``-0.0``; a
    NaN never the same, so set again)."""
    if type(a) is float and type(b) is float:
        return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)
    return a is b


@dataclass(frozen=True)
class Knob:
    """A fitted parameter: a dotted config key (or ``ip_frequency_hz``), its bounds and unit.

    Positive knobs are fitted as their logarithm (``log=True``), signed ones (a height)
    as they are; the bounds are physical (a GAS filter between 5 mHz and 1 Hz, a Q
    between 0.3 and 1000, ...).
    """

    name: str
    lower: float
    upper: float
    unit: str
    log: bool = True

    def to_x(self, value: np.ndarray | float) -> np.ndarray:
        return np.log(value) if self.log else np.asarray(value, dtype=float)

    def from_x(self, x: np.ndarray | float) -> np.ndarray:
        return np.exp(x) if self.log else np.asarray(x, dtype=float)


def unit_suffix(unit: str) -> str:
    """`` <unit>`` to print after a knob's value, or "" for a dimensionless one (unit
    ``"1"``: a quality factor, a gain)."""
    return "" if unit in ("", "1") else f" {unit}"


LEG_TRANSVERSE_INERTIA = "ip.inertia_kg_m2.xx_yy"
"""Knob: the IP legs' pitch and roll inertia about their centre of mass (``xx``, ``yy``)
scaled together, their ratio kept; its value is their geometric mean [kg m^2] (an
axisymmetric leg has ``xx = yy``)."""
VERTICAL = (
    Knob("gas.vertical.frequency_hz", 0.005, 1.0, "Hz"),
    Knob("gas.vertical.notch_frequency_hz", 2.0, 500.0, "Hz"),
    Knob("gas.vertical.damping.quality_factor", 0.3, 1000.0, "1"),
)
_HORIZONTAL = (
    Knob("ip_frequency_hz", 0.005, 0.3, "Hz"),
    Knob("ip.damping.quality_factor", 0.3, 1000.0, "1"),
    Knob("gas.horizontal.frequency_hz", 0.05, 1.5, "Hz"),
    Knob("gas.horizontal.notch_frequency_hz", 2.0, 500.0, "Hz"),
    Knob("gas.horizontal.damping.quality_factor", 0.3, 1000.0, "1"),
    Knob("little_pendulum.length_m", 0.003, 0.3, "m"),
    Knob("little_pendulum.damping.quality_factor", 1.0, 1e5, "1"),
)
KNOBS: dict[str, tuple[Knob, ...]] = {
    "z": VERTICAL,
    "rx": VERTICAL,
    "ry": VERTICAL,
    # The IP leg's pitch (x) or roll (y) inertia sets its percussion mass B, i.e. the IP
    # plateau and notch; its counterweight moves the same B and is left out (degenerate).
    "x": _HORIZONTAL + (Knob("ip.inertia_kg_m2.yy", 1e-4, 1.0, "kg m^2"),),
    "y": _HORIZONTAL + (Knob("ip.inertia_kg_m2.xx", 1e-4, 1.0, "kg m^2"),),
    # Yaw of the table moves each leg's top along its own tangent: pitch and roll both.
    "rz": _HORIZONTAL + (Knob(LEG_TRANSVERSE_INERTIA, 1e-4, 1.0, "kg m^2"),),
}
"""The physical knobs fitted for each DOF (docs/fitting.md, "Baseline fit")."""


def damped_elements(params: Parameters, dof: str) -> tuple[str, ...]:
    """The lossy elements a measurement of ``dof`` sees: its group's, and the GAS vertical
    springs in x or y once a ``tilt_coupling`` couples them in (they set the tilt mode)."""
    elements = DAMPED_ELEMENTS[dof_group(dof)]
    tilted = params.effects is not None and params.effects.tilt_coupling is not None
    if dof in ("x", "y") and tilted:
        elements += DAMPED_ELEMENTS["vertical"]
    return elements


def active_knobs(params: Parameters, dof: str) -> tuple[Knob, ...]:
    """The DOF's knobs that the configuration makes meaningful (a Q of ``inf`` stays), and
    the viscous fraction of every element whose loss is ``mixed``."""
    out = []
    for k in KNOBS[dof]:
        value = Model(params, 1.0).knob(k.name) if k.name != "ip_frequency_hz" else 1.0
        if math.isfinite(value):
            out.append(k)
    for element in damped_elements(params, dof):
        damping = knob_path_damping(params, element)
        if damping.type == "mixed" and math.isfinite(damping.quality_factor):
            out.append(Knob(f"{element}.damping.viscous_fraction", 0.0, 1.0, "1", log=False))
    return tuple(out)
