"""Model extensions ("effects") and the forward model of a measured transmissibility.

The candidate effects of ``hamsas fit`` (docs/fitting.md) are physical elements, added
to the model as energy terms and coordinates, or to the measuring sensor; none is a
filter on the output curve:

=========================  ==================================================================
``hysteretic_damping``     an element's loss becomes structural, ``k (1 + i/Q)``, instead of a
                           dashpot (config: ``<element>.damping.type``)
``little_pendulum_vertical`` axial springs between leg tops and spring box: the box gets its
                           own ``z, rx, ry`` (three more coordinates; ``effects:`` section)
``internal_resonance``     a modal mass on a spring inside a body (one more coordinate)
``sensor_calibration``     the table sensor's true response differs from the nominal one
``tilt_coupling``          the GAS horizontal springs act below the table's centre of mass,
                           so horizontal drive tilts the table; the inertial sensor reads it
``cross_coupling``         filter-to-filter stiffness asymmetry coupling another DOF in
                           (config: ``gas.stiffness_scale``)
=========================  ==================================================================

:func:`hamsas_cli.model.assembly.assemble_with_effects` builds the extended model (``assemble``
calls it when a config has an ``effects:`` section); :mod:`hamsas_cli.fit.sensor` adds the sensor.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.effects import Effects, InternalResonance
from hamsas_cli.config.parameters import Damping, Parameters
from hamsas_cli.dofs import VERTICAL_DOFS
from hamsas_cli.model.elements import (
    N_LEGS,
    _spring_terms,
    gas_filter_terms,
    ip_leg_terms,
    ip_positions,
    little_pendulum_terms,
    optical_table_terms,
    spring_box_terms,
)
from hamsas_cli.model.terms import Term, TermArrays

SPRING_BOX_VERTICAL: tuple[str, ...] = ("spring_box.z", "spring_box.rx", "spring_box.ry")
"""Coordinates the little-pendulum vertical effect adds (free, after the 12 standard ones)."""


# --------------------------------------------------------------------------- parameters


# --------------------------------------------------------------------------- assembly
def _coordinates(effects: Effects) -> tuple[str, ...]:
    extra: list[str] = []
    if effects.little_pendulum_vertical is not None:
        extra += SPRING_BOX_VERTICAL
    extra += [f"internal[{k}]" for k in range(len(effects.internal_resonance))]
    return dofs.FREE_DOFS + tuple(extra) + dofs.GROUND_DOFS


def _lowered(rows: np.ndarray, height_m: float) -> np.ndarray:
    """Rows ``(..., 18)`` of point displacements (table and spring box, points in the plane
    z = 0) moved to the points ``height_m`` below: ``u_x -> u_x - h theta_y``,
    ``u_y -> u_y + h theta_x`` for each body (docs/fitting.md, tilt_coupling)."""
    rows = rows.copy()
    for body in ("table", "spring_box"):  # (the columns read are never the ones written)
        c = dofs.BODY_COORDINATES[body]
        a_x, a_y = rows[..., dofs.index(c[0])], rows[..., dofs.index(c[1])]
        rows[..., dofs.index(c[4])] += -height_m * a_x
        rows[..., dofs.index(c[3])] += height_m * a_y
    return rows


def _body_coordinate(body: str, dof: str, lpv: bool) -> str:
    axis = dofs.TABLE_DOFS.index(dof)
    if body == "ip_leg":
        return dofs.BODY_COORDINATES["ip"][axis]
    if body == "spring_box" and lpv and dof in VERTICAL_DOFS:
        return f"spring_box.{dof}"
    return dofs.BODY_COORDINATES[body][axis]


def _body_mass(p: Parameters, body: str, dof: str) -> float:
    """Mass [kg] or inertia [kg m^2] of ``body`` along ``dof`` (for internal modes)."""
    rotation = dof in dofs.ANGULAR_DOFS
    if body == "table":
        if not rotation:
            return p.optical_table.mass_kg
        return getattr(p.optical_table.inertia_kg_m2, {"rx": "xx", "ry": "yy", "rz": "zz"}[dof])
    if body == "spring_box":
        if not rotation:
            return p.spring_box.mass_kg
        if dof == "rz":
            return p.spring_box.inertia_zz_kg_m2
        lpv = p.effects.little_pendulum_vertical if p.effects else None
        inertia = lpv.spring_box_inertia_kg_m2 if lpv else None
        return getattr(inertia, "xx" if dof == "rx" else "yy") if inertia else 0.0
    legs = N_LEGS * p.ip.mass_kg
    if dof == "rz":  # the legs' mass about the vertical axis, where the legs stand
        xy = ip_positions(p)[:, :2]
        return p.ip.mass_kg * float(np.sum(xy**2))
    return 0.0 if rotation else legs


def _internal_terms(p: Parameters, k: int, ir: InternalResonance, coordinates: Sequence[str],
                    lpv: bool) -> list[Term]:
    n = len(coordinates)
    body_row = np.zeros(n)
    body_row[coordinates.index(_body_coordinate(ir.body, ir.dof, lpv))] = 1.0
    mode_row = np.zeros(n)
    mode_row[coordinates.index(f"internal[{k}]")] = 1.0
    modal = ir.modal_mass_fraction * max(_body_mass(p, ir.body, ir.dof), 1e-9)
    omega = 2 * math.pi * ir.frequency_hz
    name = f"internal_resonance[{k}].{ir.body}.{ir.dof}"
    terms = [Term(name + ".modal_mass", "mass", modal, mode_row)]
    if ir.body != "ip_leg":  # the rigid body gives the modal mass up (total mass unchanged)
        terms.append(Term(name + ".rigid_mass_removed", "mass", -modal, body_row))
    terms += _spring_terms(name, mode_row - body_row, omega**2 * modal,
                           Damping(type="hysteretic", quality_factor=ir.quality_factor), omega)
    return terms


@dataclass(frozen=True)
class PartTerms:
    """One part of the model's elements: called with ``(params, ip_frequency_hz)``, its
    terms; :attr:`arrays`, the same terms as :class:`~hamsas_cli.model.terms.TermArrays`
    (what the fitter's matrices are summed from)."""

    arrays: Callable[[Parameters, float], TermArrays]

    def __call__(self, params: Parameters, ip_frequency_hz: float) -> list[Term]:
        return self.arrays(params, ip_frequency_hz).terms()


STANDARD_PARTS: tuple[tuple[str, PartTerms], ...] = (
    ("optical_table", PartTerms(lambda p, f_ip: optical_table_terms(p))),
    ("spring_box", PartTerms(lambda p, f_ip: spring_box_terms(p))),
    ("gas_filters", PartTerms(lambda p, f_ip: gas_filter_terms(p))),
    ("little_pendula", PartTerms(lambda p, f_ip: little_pendulum_terms(p))),
    ("ip_legs", PartTerms(ip_leg_terms)),
)
"""The standard elements in independent parts, in the order of
:func:`hamsas_cli.model.elements.all_elements` (whose terms they make together; the fitter checks
this before it relies on them): ``hamsas fit`` rebuilds only the parts a parameter
changes (:mod:`hamsas_cli.fit.forward`)."""


def model_coordinates(params: Parameters) -> tuple[str, ...]:
    """Coordinates of the model ``params`` make: the 12 free, any extra ones, the 6 ground."""
    return dofs.ALL_COORDINATES if params.effects is None else _coordinates(params.effects)


def extended_terms(params: Parameters, terms: Sequence[Term]) -> list[Term]:
    """Standard elements' terms (rows over the 18 standard coordinates) as terms of the
    model ``params`` make (:func:`model_coordinates`), their rows by :func:`extended_rows`.
    Unchanged without effects."""
    if params.effects is None:
        return list(terms)
    return [Term(t.element, t.matrix, t.coefficient, row, t.reference_angular_frequency)
            for t, row in zip(terms, extended_rows(params, terms), strict=True)]


def extended_rows(params: Parameters, terms: Sequence[Term]) -> np.ndarray:
    """The rows of standard elements' terms (over the 18 standard coordinates) carried to
    the coordinates of the model ``params`` make, ``(len(terms), n)``
    (:func:`carried_rows`). The terms' own rows without effects."""
    n = len(dofs.ALL_COORDINATES)
    rows = np.array([t.row for t in terms]).reshape(len(terms), n)
    return carried_rows(carrying(params), tuple(t.element for t in terms), rows)


Carrying = tuple[tuple[str, ...], float, bool] | None
"""What carries standard rows to a model's coordinates (:func:`carrying`)."""


def carrying(params: Parameters) -> Carrying:
    """What :func:`carried_rows` needs of ``params``: None without effects, else the model's
    coordinates, the tilt's height [m] (0 without) and whether the little pendula act
    vertically. Hashable: equal for models whose standard rows carry alike."""
    effects = params.effects
    if effects is None:
        return None
    tilt = effects.tilt_coupling
    return (_coordinates(effects), 0.0 if tilt is None else tilt.height_m,
            effects.little_pendulum_vertical is not None)


def carried_rows(carry: Carrying, elements: tuple[str, ...], rows: np.ndarray) -> np.ndarray:
    """Standard elements' rows ``(m, 18)`` (of the terms of ``elements``) carried to the
    coordinates of a model (``carry``: :func:`carrying`), ``(m, n)``: the GAS rows lowered
    for ``tilt_coupling``; rows embedded into the extended coordinates, with the spring
    box's vertical motion moved from the ground's to its own coordinates for
    ``little_pendulum_vertical`` (every ``ground.z/rx/ry`` entry of a GAS-filter or
    spring-box term is the box's, since the table has its own). ``rows`` themselves
    without effects."""
    if carry is None or not len(rows):
        return rows if carry is None else rows.reshape(0, len(carry[0]))
    coordinates, height_m, vertical = carry
    gas, box = _carried_terms(elements)
    standard = np.array(rows)  # every term's row at once
    if height_m != 0:
        standard[gas] = _lowered(standard[gas], height_m)
    position = np.array([coordinates.index(c) for c in dofs.ALL_COORDINATES])
    moved = {dofs.index(g): coordinates.index(b)
             for g, b in zip(("ground.z", "ground.rx", "ground.ry"), SPRING_BOX_VERTICAL,
                             strict=True)} if vertical else {}
    out = np.zeros((len(rows), len(coordinates)))
    out[:, position] = standard
    if moved:
        for old, new in moved.items():
            out[box, new] += out[box, position[old]]
            out[box, position[old]] = 0.0
    return out


@functools.lru_cache(maxsize=64)
def _carried_terms(elements: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Which of the terms of ``elements`` are the GAS filters', and the GAS filters' or
    the spring box's (the rows a tilt lowers, and those whose vertical motion is the box's)."""
    return (np.array([e.startswith("gas[") for e in elements], dtype=bool),
            np.array([e.startswith(("gas[", "spring_box")) for e in elements], dtype=bool))


def effect_terms(params: Parameters) -> list[Term]:
    """The new elements' terms (over :func:`model_coordinates`): the little pendula's axial
    springs and the spring box's roll/pitch inertia, the internal modes. Empty without
    effects."""
    effects = params.effects
    if effects is None:
        return []
    coordinates = _coordinates(effects)
    n = len(coordinates)
    lpv = effects.little_pendulum_vertical
    terms: list[Term] = []
    if lpv is not None:
        box = [coordinates.index(c) for c in SPRING_BOX_VERTICAL]
        ground = [coordinates.index(c) for c in ("ground.z", "ground.rx", "ground.ry")]
        for axis, name in ((1, "xx"), (2, "yy")):
            row = np.zeros(n)
            row[box[axis]] = 1.0
            terms.append(Term("little_pendulum_vertical.spring_box_inertia", "mass",
                              getattr(lpv.spring_box_inertia_kg_m2, name), row))
        omega = 2 * math.pi * lpv.frequency_hz
        k_axial = omega**2 * params.spring_box.mass_kg / N_LEGS
        # One axial spring per little pendulum, where it hangs: at the IP leg tops.
        for i, (cx, cy, _) in enumerate(ip_positions(params)):
            row = np.zeros(n)  # u_z(c) = z + c_y rx - c_x ry, box minus leg top (= ground)
            for coords, sign in ((box, 1.0), (ground, -1.0)):
                row[coords[0]] += sign
                row[coords[1]] += sign * cy
                row[coords[2]] -= sign * cx
            terms += _spring_terms(f"little_pendulum_vertical[{i}]", row, k_axial,
                                   lpv.damping, omega)
            if lpv.wire_bending_stiffness_n_m_rad > 0:
                for axis, name in ((1, "rx"), (2, "ry")):  # box tilt minus leg-top tilt
                    tilt = np.zeros(n)
                    tilt[box[axis]], tilt[ground[axis]] = 1.0, -1.0
                    terms += _spring_terms(f"little_pendulum_vertical[{i}].{name}.bending",
                                           tilt, lpv.wire_bending_stiffness_n_m_rad,
                                           lpv.damping, omega)
    for k, ir in enumerate(effects.internal_resonance):
        terms += _internal_terms(params, k, ir, coordinates, lpv is not None)
    return terms


def parents(params: Parameters) -> dict[str, str]:
    """The joint each extra coordinate hangs from (for :func:`hamsas_cli.model.freeze`): the
    spring box's vertical motion from the leg tops (= the ground, vertically), and the
    table's from the spring box once the box has its own; an internal mode from its body."""
    effects = params.effects
    out: dict[str, str] = {}
    if effects is None:
        return out
    lpv = effects.little_pendulum_vertical is not None
    if lpv:
        for dof in VERTICAL_DOFS:
            out[f"spring_box.{dof}"] = f"ground.{dof}"
            out[f"table.{dof}"] = f"spring_box.{dof}"
    for k, ir in enumerate(effects.internal_resonance):
        out[f"internal[{k}]"] = _body_coordinate(ir.body, ir.dof, lpv)
    return out


# --------------------------------------------------------------------------- response


