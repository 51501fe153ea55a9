"""An effect's identity: what kind it is, where it acts and the parameters of its structure.

The fit names every effect it tries by a typed value, :class:`Effect`; the labels the user
reads (``sensor_calibration(rx)``, ``cross_coupling(rz->x)``, ``anti_alias(z, 4 poles)``)
are rendered from it, never parsed back.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal

from hamsas_cli.fit.knobs import Knob

EffectKind = Literal[
    "little_pendulum_vertical", "internal_resonance", "sensor_calibration", "tilt_coupling",
    "sensor_gain", "time_delay", "anti_alias", "sensor_response", "sensor_shelf",
    "cross_coupling", "support_resonance", "sensor_coupling"]
CouplingVia = Literal["centre_of_mass"]
"""A plant cross coupling other than the GAS filters' stiffness asymmetry: the table's
centre of mass off the yaw axis (a coupling through the mass matrix)."""


@dataclass(frozen=True)
class Effect:
    """A candidate effect's identity.

    Attributes
    ----------
    kind : EffectKind
        The effect (the ``effects:`` key of the config it becomes, or ``sensor_gain``, a flat
        gain of the measurement).
    where : str
        Where it acts: a DOF or sensor channel (``"rx"``), a body's DOF (``"table.z"``), a
        ``from->to`` pair of DOFs (``"rz->x"``), or ``""`` (the whole plant: a tilt, the
        little pendulum's vertical mode).
    order : int or None
        Poles of a readout filter (``anti_alias``, ``sensor_response``), stages of a
        calibration shelf (``sensor_shelf``, one pole and one zero each), a support
        frame's modes in its DOF (``support_resonance``: 2, or None for one).
    compensated : int
        Poles of a sensor response that the readout compensates (0: none).
    loss : str or None
        ``tilt_coupling``: the GAS vertical loss form tried with it, when not the declared;
        ``support_resonance``: the frame's loss form, when not viscous.
    via : CouplingVia or None
        ``cross_coupling``: the element that couples, when not the GAS filters' stiffness
        asymmetry (whose ``where`` is ``from->to``; a mass coupling's is ``rz<->x``).
    """

    kind: EffectKind
    where: str = ""
    order: int | None = None
    compensated: int = 0
    loss: str | None = None
    via: CouplingVia | None = None

    @property
    def label(self) -> str:
        """The name the user reads (fit.json ``effect_labels``, the terminal)."""
        if self.kind == "tilt_coupling":
            return self.kind + (f"(gas.vertical {self.loss})" if self.loss else "")
        if self.kind == "anti_alias":
            return f"{self.kind}({self.where}, {self.order} poles)"
        if self.kind == "sensor_shelf":
            return f"{self.kind}({self.where}, {self.order} pole{'s' * (self.order != 1)})"
        if self.kind == "sensor_response":
            return (f"{self.kind}({self.where}, {self.order} poles"
                    + (f", {self.compensated} compensated)" if self.compensated else ")"))
        if self.kind == "support_resonance":
            return (f"{self.kind}({self.where}" + (f", {self.loss}" if self.loss else "")
                    + (f", {self.order} modes)" if self.order else ")"))
        if self.via is not None:
            return f"{self.kind}({self.where}, {self.via.replace('_', ' ')})"
        return f"{self.kind}({self.where})" if self.where else self.kind

    @property
    def readout(self) -> bool:
        """Whether it acts in the sensor's readout (per sensor channel), not the plant."""
        return self.kind in ("sensor_calibration", "sensor_gain", "time_delay", "anti_alias",
                             "sensor_response", "sensor_coupling", "sensor_shelf")


GAIN_RANGE = (0.5, 2.0)
"""Plausible flat gain of the table sensor's calibration, measured/true: a chain off by more
than a factor 2 has a wrong channel, unit or sensitivity, not a calibration error."""
GAIN = Knob("sensor_gain.gain", *GAIN_RANGE, "1")
"""The flat gain of ``sensor_gain`` as a fitted parameter (profiled, never bounded by the
solver; its bounds here are the plausible range)."""


def prefix(effect: Effect, earlier: Sequence[Effect]) -> str:
    """What the names of ``effect``'s own parameters start with in a model whose
    ``earlier`` effects come before it: ``<kind>.`` (``sensor_calibration.frequency_hz``),
    or ``<kind>(<where>).`` when an earlier one is of its kind elsewhere (two sensors'
    gains: ``sensor_gain.gain`` and ``sensor_gain(x_s3).gain``): every name in a model is
    one parameter's; the first effect of a kind keeps the plain name. Display only: which
    effect a parameter belongs to is its :attr:`FittedParameter.effect`."""
    clash = any(e.kind == effect.kind and e.where != effect.where for e in earlier)
    return f"{effect.kind}({effect.where})." if clash else f"{effect.kind}."


def gain_knobs(effects: Sequence[Effect]) -> tuple[tuple[Effect, Knob], ...]:
    """Each ``sensor_gain`` of ``effects`` with its gain as a fitted parameter (:data:`GAIN`
    named by :func:`prefix`), in order: the gains the solver profiles out."""
    return tuple((e, replace(GAIN, name=prefix(e, effects[:k]) + "gain"))
                 for k, e in enumerate(effects) if e.kind == "sensor_gain")


def labels(effects: tuple[Effect, ...]) -> tuple[str, ...]:
    """Each effect's label, in order."""
    return tuple(e.label for e in effects)
