"""Edits of validated parameters: dotted-key updates, effects, damping form, asymmetry.

The one home of every parameter edit (the fitter's inner loop, ``hamsas synth``, the
studies). No re-validation here: callers keep values within valid bounds.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel

from hamsas_cli.config.dotted import set_dotted
from hamsas_cli.config.effects import Effects
from hamsas_cli.config.parameters import Parameters, validate

#: Damped elements whose loss may be hysteretic instead of viscous, per DOF group.
DAMPED_ELEMENTS: dict[str, tuple[str, ...]] = {
    "vertical": ("gas.vertical",),
    "horizontal": ("gas.horizontal", "ip", "little_pendulum"),
}


#: Stiffness-scale patterns over the filters (+x+y, -x+y, -x-y, +x-y) that couple a DOF
#: to a partner: (partner, filter direction, pattern). Springs along the axes at the
#: corners: a pattern odd in y couples z-roll and x-yaw, odd in x couples z-pitch and
#: y-yaw, odd in x and y couples roll-pitch.
_ODD_Y = (1.0, 1.0, -1.0, -1.0)


_ODD_X = (1.0, -1.0, -1.0, 1.0)


_ODD_XY = (1.0, -1.0, 1.0, -1.0)


CROSS_COUPLINGS: dict[str, tuple[tuple[str, str, tuple[float, ...]], ...]] = {
    "z": (("rx", "vertical", _ODD_Y), ("ry", "vertical", _ODD_X)),
    "rx": (("z", "vertical", _ODD_Y), ("ry", "vertical", _ODD_XY)),
    "ry": (("z", "vertical", _ODD_X), ("rx", "vertical", _ODD_XY)),
    "x": (("rz", "horizontal", _ODD_Y),),
    "y": (("rz", "horizontal", _ODD_X),),
    "rz": (("x", "horizontal", _ODD_Y), ("y", "horizontal", _ODD_X)),
}


#: The table's centre of mass off its axes in the horizontal plane couples DOFs through the
#: mass matrix: per index of ``optical_table.centre_of_mass_offset_m`` (0: along x, 1: along
#: y), the (rotation, translation) pairs it couples. Off by ``e`` in y, the mass moves by
#: ``x - e rz`` along x and ``z + e rx`` along z; off by ``e`` in x, by ``y + e rz`` and
#: ``z - e ry`` (docs/fitting.md, "Candidates").
MASS_COUPLINGS: dict[int, tuple[tuple[str, str], ...]] = {
    0: (("rz", "y"), ("ry", "z")),
    1: (("rz", "x"), ("rx", "z")),
}


def mass_offset(params: Parameters, axis: int, offset_m: float) -> Parameters:
    """``params`` with the table's centre of mass moved to ``offset_m`` [m] along ``axis``
    (0: x, 1: y; :data:`MASS_COUPLINGS`), its other offsets kept."""
    offset = list(params.optical_table.centre_of_mass_offset_m)
    offset[axis] = offset_m
    return updated(params, {"optical_table.centre_of_mass_offset_m": offset})


def updated(params: Parameters, values: Mapping[str, Any]) -> Parameters:
    """``params`` with dotted keys replaced (``"gas.vertical.frequency_hz": 0.04``).

    No re-validation (this is the fitter's inner loop): callers keep values within
    bounds that are valid. Every key must exist already (``effects`` may be None and is
    then created). Each changed node is copied once, whatever the number of keys in it.
    """
    tree: dict[str, Any] = {}
    for key, value in values.items():
        node = tree
        *path, leaf = key.split(".")
        for part in path:
            node = node.setdefault(part, {})
        node[leaf] = value
    return _set(params, tree)


def _set(node: Any, tree: Mapping[str, Any]) -> Any:
    update = {}
    for head, sub in tree.items():
        if isinstance(sub, dict):
            child = getattr(node, head)
            if child is None and head == "effects":
                child = _NO_EFFECTS
            update[head] = _set(child, sub)
        else:
            update[head] = sub
    return _copied(node, update)


_NO_EFFECTS = Effects()
"""The empty ``effects:`` section, made (validated) once: the models are frozen, so every
edit that creates the section starts from this one (the fitter's candidates create it at
every evaluation: 1.4 s of a 20 s fit built a new one each time)."""


def _copied(node: BaseModel, update: Mapping[str, Any]) -> BaseModel:
    """``node.model_copy(update=update)`` (a shallow copy, fields replaced, no validation),
    without pydantic's generic copy of the extra and private fields, which the config's
    frozen, ``extra="forbid"`` models do not have (a third of the fitter's edit time).
    Any other model is copied by ``model_copy``."""
    if node.__pydantic_extra__ is not None or node.__pydantic_private__ is not None:
        return node.model_copy(update=update)
    new = type(node).__new__(type(node))
    object.__setattr__(new, "__dict__", {**node.__dict__, **update})
    object.__setattr__(new, "__pydantic_extra__", None)
    object.__setattr__(new, "__pydantic_fields_set__", node.__pydantic_fields_set__ | set(update))
    object.__setattr__(new, "__pydantic_private__", None)
    return new


def with_effects(params: Parameters, **changes: Any) -> Parameters:
    """``params`` with fields of its ``effects`` section set (the section created if absent)."""
    effects = params.effects or _NO_EFFECTS
    return _copied(params, {"effects": _copied(effects, changes)})


def knob_path_damping(params: Parameters, element: str) -> Any:
    """The ``damping`` of a config element given by its dotted path (``"gas.vertical"``)."""
    node: Any = params
    for part in element.split("."):
        node = getattr(node, part)
    return node.damping


def with_inert_fractions_of(params: Parameters, declared: Parameters) -> Parameters:
    """``params`` with the ``viscous_fraction`` of every damped element whose loss is not
    ``mixed`` taken from ``declared``: there it is inert (a pure form ignores it), so a
    fitted config keeps the user's value instead of one a mixed form left behind on its way
    to the pure one."""
    inert = {f"{e}.damping.viscous_fraction": knob_path_damping(declared, e).viscous_fraction
             for group in DAMPED_ELEMENTS.values() for e in group
             if knob_path_damping(params, e).type != "mixed"
             and knob_path_damping(params, e).viscous_fraction
             != knob_path_damping(declared, e).viscous_fraction}
    return updated(params, inert) if inert else params


def hysteretic(params: Parameters, element: str) -> Parameters:
    """``params`` with the loss of ``element`` (e.g. ``"gas.vertical"``) made hysteretic."""
    return updated(params, {f"{element}.damping.type": "hysteretic"})


def cross_coupled(params: Parameters, dof: str, partner: str, asymmetry: float) -> Parameters:
    """``params`` with the filter stiffness asymmetry that couples ``partner`` into ``dof``:
    ``stiffness_scale = nominal * (1 + asymmetry * pattern)`` (:data:`CROSS_COUPLINGS`)."""
    for other, direction, pattern in CROSS_COUPLINGS[dof]:
        if other == partner:
            scale = getattr(params.gas.stiffness_scale, direction)
            new = [s * (1 + asymmetry * p) for s, p in zip(scale, pattern, strict=True)]
            return updated(params, {f"gas.stiffness_scale.{direction}": new})
    raise ValueError(f"no cross coupling of {partner} into {dof}")


def with_values(params: Parameters, changes: Mapping[str, Any], source: str = "") -> Parameters:
    """A copy of ``params`` with dotted keys changed, validated again (the checked edit).

    Parameters
    ----------
    params : Parameters
        The configuration to start from.
    changes : mapping of str to value
        ``{"ip.spacing_x_m": 1.1, "gas.stiffness_scale.vertical.1": 1.02}``: dotted key paths
        into the configuration, list indices as numbers.
    source : str
        Name used in a validation error (default: the changes themselves).

    Raises
    ------
    ConfigError
        If a key does not exist or a changed value is not valid.
    """
    where = source or ", ".join(f"{k}={v!r}" for k, v in changes.items())
    data = params.model_dump(mode="python")
    for key, value in changes.items():
        set_dotted(data, key, value, where)
    return validate(data, where)
