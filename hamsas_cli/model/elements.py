"""Physical elements of the HAM-SAS model and their energy terms.

Every term of the kinetic energy, the potential energy and the loss of the
linearised system is written as a square::

    T = 1/2 m (J_m . qdot)^2,   V = 1/2 k (J_k . q)^2,   R = 1/2 c (J_c . qdot)^2,

where ``J`` is a row over all coordinates (free first, then ground; see
:mod:`hamsas_cli.dofs`) expressing one physical quantity (a point's
displacement along one axis, a body's rotation about one axis, a spring's
elongation) in the coordinates. A term contributes ``coefficient * J^T J`` to
its matrix, so every matrix is symmetric by construction and each entry can be
traced to the element that made it. Derivations: ``docs/model.md``.

Damping: ``viscous`` terms go to the damping matrix ``C`` (a dashpot
``c = k / (Q omega_ref)``), ``hysteretic`` terms to the loss stiffness ``K''``
(``k / Q``), so that ``Z = K + i K'' + i omega C - omega^2 M``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Damping, GASDirection, Parameters

Matrix = Literal["mass", "stiffness", "damping", "loss"]

N_LEGS = 4
N_FILTERS = 4
#: Corner order used for legs and filters: (+x+y), (-x+y), (-x-y), (+x-y).
CORNER_SIGNS: tuple[tuple[int, int], ...] = ((1, 1), (-1, 1), (-1, -1), (1, -1))
AXES = np.eye(3)


class Term(NamedTuple):
    """One quadratic energy term ``1/2 coefficient (row . q)^2`` of one element.

    Immutable (a named tuple, not a frozen dataclass: a fit makes ~10^6 of them, and a
    frozen dataclass's ``__init__`` took a tenth of its CPU).

    Attributes
    ----------
    element : str
        Name of the element that made it (e.g. ``"gas[0].vertical.spring"``).
    matrix : {"mass", "stiffness", "damping", "loss"}
        The matrix it adds to.
    coefficient : float
        Mass [kg] or inertia [kg m^2], stiffness [N/m or N m/rad],
        dashpot [N s/m], or loss stiffness [N/m].
    row : (n_coordinates,) float ndarray
        The physical quantity as a linear combination of the coordinates.
    reference_angular_frequency : float or None
        For a loss term: the angular frequency [rad/s] its element's Q refers to (the
        state-space export turns the loss into the dashpot with the same loss there).
    """

    element: str
    matrix: Matrix
    coefficient: float
    row: np.ndarray
    reference_angular_frequency: float | None = None


# --------------------------------------------------------------------------- kinematics
_BODY_COLUMNS: dict[str, np.ndarray] = {
    body: np.array([dofs.index(c) for c in coords])
    for body, coords in dofs.BODY_COORDINATES.items()}
"""Each body's six motion coordinates (:data:`hamsas_cli.dofs.BODY_COORDINATES`) as columns."""


def _row() -> np.ndarray:
    return np.zeros(len(dofs.ALL_COORDINATES))


def point_displacements(body: str, position_m: np.ndarray, directions: np.ndarray = AXES
                        ) -> np.ndarray:
    """Displacements of a body-fixed point along unit directions ``(k, 3)`` (default: x,
    y, z), as coordinate rows ``(k, n_coordinates)``.

    Small rigid motion (t, theta) moves the point at ``r`` by ``t + theta x r``, so
    its component along ``d`` is ``d . t + theta . (r x d)``.
    """
    (r0, r1, r2), d = position_m, np.asarray(directions, dtype=float)
    d0, d1, d2 = d[:, 0], d[:, 1], d[:, 2]
    motion = np.empty((len(d), 6))  # d, then r x d (np.cross is slow)
    motion[:, :3] = d
    motion[:, 3] = r1 * d2 - r2 * d1
    motion[:, 4] = r2 * d0 - r0 * d2
    motion[:, 5] = r0 * d1 - r1 * d0
    rows = np.zeros((len(d), len(dofs.ALL_COORDINATES)))
    rows[:, _BODY_COLUMNS[body]] += motion  # the body's six columns (all distinct)
    return rows


def axis_displacements(body: str, position_m: np.ndarray) -> np.ndarray:
    """:func:`point_displacements` along x, y and z, ``(3, n_coordinates)``, read-only:
    cached on the point's exact position (its bytes), since the elements ask for the same
    few points at every evaluation of a fit."""
    return _axis_rows(body, np.asarray(position_m, dtype=float).tobytes())


@functools.lru_cache(maxsize=1024)
def _axis_rows(body: str, position: bytes) -> np.ndarray:
    rows = point_displacements(body, np.frombuffer(position))
    rows.flags.writeable = False
    return rows


def point_displacement(body: str, position_m: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Displacement of a body-fixed point along one unit direction, as a coordinate row
    (:func:`point_displacements`)."""
    return point_displacements(body, position_m, np.asarray(direction, dtype=float)[None])[0]


def body_rotation(body: str, axis: int) -> np.ndarray:
    """Rotation of a body about global axis ``axis`` (0 = x, 1 = y, 2 = z), as a row."""
    row = _row()
    row[dofs.index(dofs.BODY_COORDINATES[body][3 + axis])] = 1.0
    return row


def _spring_terms(
    element: str, elongation: np.ndarray, stiffness: float, damping: Damping | None,
    omega_ref: float,
) -> list[Term]:
    """A linear spring of stiffness ``k`` on ``elongation``, with its loss."""
    terms = [Term(element + ".spring", "stiffness", stiffness, elongation)]
    if damping is None or not math.isfinite(damping.quality_factor):
        return terms
    viscous = (1.0 if damping.type == "viscous" else 0.0 if damping.type == "hysteretic"
               else damping.viscous_fraction)
    if viscous > 0:  # a dashpot with loss angle viscous/Q at omega_ref
        c = viscous * stiffness / (damping.quality_factor * omega_ref)
        terms.append(Term(element + ".dashpot", "damping", c, elongation))
    if viscous < 1:  # a loss stiffness with the rest of it, at every frequency
        terms.append(Term(element + ".loss", "loss",
                          (1 - viscous) * stiffness / damping.quality_factor,
                          elongation, reference_angular_frequency=omega_ref))
    return terms


def _rigid_body_terms(
    element: str, body: str, mass_kg: float, inertia_kg_m2: tuple[float, float, float] | None,
    centre_m: np.ndarray,
) -> list[Term]:
    """Kinetic energy of a rigid body: mass on its centre, principal inertias on its rotations."""
    centre = point_displacements(body, centre_m)
    terms = [Term(element + ".mass", "mass", mass_kg, centre[k]) for k in range(3)]
    if inertia_kg_m2 is not None:
        terms += [
            Term(element + ".inertia", "mass", inertia_kg_m2[k], body_rotation(body, k))
            for k in range(3)
            if inertia_kg_m2[k] > 0
        ]
    return terms


def corners(spacing_x_m: float, spacing_y_m: float) -> np.ndarray:
    """Positions (4, 3) [m] of the corners of a rectangle centred on the origin, z = 0."""
    return np.array([[sx * spacing_x_m / 2, sy * spacing_y_m / 2, 0.0] for sx, sy in CORNER_SIGNS])


# --------------------------------------------------------------------------- wands
def wand_arm_ratio(
    resonance_hz: float, notch_hz: float, payload_mass_kg: float, counterweight_mass_kg: float
) -> float:
    """Arm ratio r = b/a of a wand that puts the notch at ``notch_hz`` (docs/physics.md, GAS stage).

    With the wand's effective mass, the stage resonance is
    ``w0^2 = k / (M + m_c r^2)`` and the notch ``wn^2 = k / (m_c r (1 + r))``; eliminating
    ``k`` gives ``m_c (1 - rho) r^2 + m_c r - rho M = 0`` with ``rho = (f0/fn)^2``,
    whose positive root is returned.
    """
    rho = (resonance_hz / notch_hz) ** 2
    a = counterweight_mass_kg * (1.0 - rho)
    b = counterweight_mass_kg
    c = -rho * payload_mass_kg
    return (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)


@dataclass(frozen=True)
class WandDesign:
    """Derived geometry and stiffness of one GAS direction (per filter)."""

    arm_ratio: float  # r = b / a
    counterweight_arm_m: float  # b, pivot to counterweight
    payload_arm_m: float  # a, pivot to payload attachment (derived)
    stiffness_n_m: float  # spring stiffness k per filter
    effective_mass_kg: float  # M + m_c r^2
    saturation: float  # m_c r (1 + r) / (M + m_c r^2) = (f0/fn)^2


def wand_design(direction: GASDirection, payload_mass_kg: float) -> WandDesign:
    """Spring stiffness and wand geometry of one direction of one GAS filter."""
    m_c = direction.counterweight_mass_kg
    omega0 = 2 * math.pi * direction.frequency_hz
    b = direction.wand_counterweight_distance_m
    if m_c == 0:
        return WandDesign(0.0, b, math.inf, omega0**2 * payload_mass_kg, payload_mass_kg, 0.0)
    r = wand_arm_ratio(direction.frequency_hz, direction.notch_frequency_hz, payload_mass_kg, m_c)
    m_eff = payload_mass_kg + m_c * r**2
    return WandDesign(r, b, b / r, omega0**2 * m_eff, m_eff, m_c * r * (1 + r) / m_eff)


# --------------------------------------------------------------------------- elements
def optical_table(p: Parameters) -> list[Term]:
    """The optical table: rigid body, centre of mass at the origin (plus its offset)."""
    t = p.optical_table
    inertia = (t.inertia_kg_m2.xx, t.inertia_kg_m2.yy, t.inertia_kg_m2.zz)
    return _rigid_body_terms("optical_table", "table", t.mass_kg, inertia,
                             np.asarray(t.centre_of_mass_offset_m, dtype=float))


def gas_positions(p: Parameters) -> np.ndarray:
    """(4, 3) positions of the GAS filters [m]: the nominal corners plus their offsets."""
    return corners(p.gas.spacing_x_m, p.gas.spacing_y_m) + np.asarray(p.gas.position_offset_m)


def ip_positions(p: Parameters) -> np.ndarray:
    """(4, 3) positions of the IP legs (and little pendula) [m]: corners plus offsets."""
    return corners(p.ip.spacing_x_m, p.ip.spacing_y_m) + np.asarray(p.ip.position_offset_m)


def spring_box(p: Parameters) -> list[Term]:
    """The spring box (GAS frame): x, y, yaw free; its roll/pitch inertia is not in the
    table and would multiply ground coordinates only, so it is left out."""
    b = p.spring_box
    return _rigid_body_terms(
        "spring_box", "spring_box", b.mass_kg, (0.0, 0.0, b.inertia_zz_kg_m2), np.zeros(3)
    )


def gas_filters(p: Parameters) -> list[Term]:
    """Four GAS filters: three orthogonal springs and three wands each (T060037 sec. 2.1).

    Spring ``i`` along axis ``d`` joins the spring-box point to the table point at
    the filter's position. Wand along ``d``: a massless lever pivoting on the box,
    payload arm ``a`` on the table, counterweight ``m_c`` at arm ``b = r a`` on the
    other side; the counterweight moves by ``(1 + r) u_box - r u_table`` along ``d``
    and with the box across it.
    """
    payload = p.optical_table.mass_kg / N_FILTERS
    designs = {"horizontal": wand_design(p.gas.horizontal, payload),
               "vertical": wand_design(p.gas.vertical, payload)}
    terms: list[Term] = []
    for i, pos in enumerate(gas_positions(p)):
        u_table, u_box = axis_displacements("table", pos), axis_displacements("spring_box", pos)
        for axis in range(3):
            kind = "vertical" if axis == 2 else "horizontal"
            direction, design = getattr(p.gas, kind), designs[kind]
            scale = getattr(p.gas.stiffness_scale, kind)[i]
            name = f"gas[{i}].{'xyz'[axis]}"
            terms += _spring_terms(name, u_table[axis] - u_box[axis],
                                   scale * design.stiffness_n_m,
                                   direction.damping, 2 * math.pi * direction.frequency_hz)
            m_c = direction.counterweight_mass_kg
            if m_c > 0:
                r = design.arm_ratio
                for k in range(3):
                    row = (1 + r) * u_box[k] - r * u_table[k] if k == axis else u_box[k].copy()
                    terms.append(Term(name + ".wand_counterweight", "mass", m_c, row))
    return terms


@dataclass(frozen=True)
class LegPart:
    """A rigid part of an IP leg: mass, height above the bottom flexure, inertias."""

    mass_kg: float
    height_m: float
    inertia_kg_m2: tuple[float, float, float]  # about its own centre of mass

    def top_effective_mass(self, length_m: float, axis: int) -> float:
        """``m delta^2 + I/L^2``: mass felt at the leg top for motion along ``axis``."""
        delta = self.height_m / length_m
        inertia = self.inertia_kg_m2[1 - axis]  # x motion tilts about y, y about x
        return self.mass_kg * delta**2 + inertia / length_m**2

    def percussion_mass(self, length_m: float, axis: int) -> float:
        """``m delta (1 - delta) - I/L^2``: ground-to-top inertial coupling (docs/physics.md B)."""
        delta = self.height_m / length_m
        inertia = self.inertia_kg_m2[1 - axis]
        return self.mass_kg * delta * (1 - delta) - inertia / length_m**2


def leg_parts(p: Parameters) -> list[LegPart]:
    """The leg as the table gives it, plus the optional extra counterweight."""
    ip = p.ip
    parts = [LegPart(ip.mass_kg, ip.centre_of_mass_from_bottom_m,
                     (ip.inertia_kg_m2.xx, ip.inertia_kg_m2.yy, ip.inertia_kg_m2.zz))]
    if ip.counterweight.mass_kg > 0:
        parts.append(LegPart(ip.counterweight.mass_kg, ip.counterweight.position_m, (0, 0, 0)))
    return parts


def supported_mass_kg(p: Parameters) -> float:
    """Mass hanging from the little pendula: table, spring box, GAS wand counterweights."""
    wands = N_FILTERS * (2 * p.gas.horizontal.counterweight_mass_kg
                         + p.gas.vertical.counterweight_mass_kg)
    return p.optical_table.mass_kg + p.spring_box.mass_kg + wands


@dataclass(frozen=True)
class IPDesign:
    """Derived stiffnesses of one IP leg (per leg)."""

    net_stiffness_n_m: float  # k_ip = flexure - gravity, at the leg top
    flexure_stiffness_n_m: float  # k_theta / L^2
    flexure_angular_stiffness_n_m_rad: float  # k_theta
    gravity_antispring_n_m: float  # (W L + sum m g d) / L^2 (subtracted)
    load_per_leg_n: float  # W
    rigid_payload_mass_kg: float  # A of docs/physics.md, whole system (x direction)
    percussion_mass_kg: float  # B of docs/physics.md, whole system (x direction)


def ip_design(p: Parameters, ip_frequency_hz: float) -> IPDesign:
    """Flexure stiffness that tunes the IP alone (payload rigid on the legs) to ``f_ip``.

    ``A = M_supported + n sum(m delta^2 + I_yy/L^2)``, ``k_ip = (2 pi f_ip)^2 A / n``;
    the flexure must supply ``k_ip`` plus the gravity anti-spring
    ``(W L + sum m g d) / L^2`` (``W`` the load on one leg top).
    """
    L = p.ip.length_m
    parts = leg_parts(p)
    m_top = sum(part.top_effective_mass(L, 0) for part in parts)
    b_leg = sum(part.percussion_mass(L, 0) for part in parts)
    a_total = supported_mass_kg(p) + N_LEGS * m_top
    k_net = (2 * math.pi * ip_frequency_hz) ** 2 * a_total / N_LEGS
    w = supported_mass_kg(p) * p.gravity_m_s2 / N_LEGS
    k_grav = (w * L + sum(part.mass_kg * p.gravity_m_s2 * part.height_m for part in parts)) / L**2
    k_flex = k_net + k_grav
    return IPDesign(k_net, k_flex, k_flex * L**2, k_grav, w, a_total, N_LEGS * b_leg)


def ip_legs(p: Parameters, ip_frequency_hz: float) -> list[Term]:
    """Four inverted-pendulum legs: flexure at the ground, leg top on the ``ip`` coordinates.

    A part at height ``d`` (``delta = d/L``) moves by ``(1 - delta) u_pivot + delta u_top``
    horizontally and with the ground vertically; the leg tilts by
    ``(u_top - u_pivot)/L`` (about y for x motion, about -x for y motion) and
    turns with the ground about z (the flexure is stiff in torsion).
    """
    L = p.ip.length_m
    design = ip_design(p, ip_frequency_hz)
    omega_ip = 2 * math.pi * ip_frequency_hz
    parts = leg_parts(p)
    terms: list[Term] = []
    for i, pos in enumerate(ip_positions(p)):
        name = f"ip_leg[{i}]"
        pivot, top = axis_displacements("ground", pos), axis_displacements("ip", pos)
        tilt = [-(top[1] - pivot[1]) / L, (top[0] - pivot[0]) / L, body_rotation("ground", 2)]
        for j, part in enumerate(parts):
            delta = part.height_m / L
            pname = f"{name}.part[{j}]"
            for k in range(2):
                row = (1 - delta) * pivot[k] + delta * top[k]
                terms.append(Term(pname + ".mass", "mass", part.mass_kg, row))
            terms.append(Term(pname + ".mass", "mass", part.mass_kg, pivot[2].copy()))
            for k in range(3):
                if part.inertia_kg_m2[k] > 0:
                    terms.append(Term(pname + ".inertia", "mass", part.inertia_kg_m2[k], tilt[k]))
        for k in range(2):
            deflection = top[k] - pivot[k]
            axis = "xy"[k]
            terms.append(Term(f"{name}.{axis}.flexure", "stiffness",
                              design.flexure_stiffness_n_m * p.ip.flexure_stiffness_scale[i],
                              deflection))
            terms.append(Term(f"{name}.{axis}.gravity_antispring", "stiffness",
                              -design.gravity_antispring_n_m, deflection))
            # The loss is attributed to the net restoring stiffness, so that Q is the IP
            # mode's quality factor (docs/model.md, "Damping").
            terms += _spring_terms(f"{name}.{axis}", deflection, design.net_stiffness_n_m,
                                   p.ip.damping, omega_ip)[1:]
    return terms


def little_pendulum_stiffness_n_m(p: Parameters) -> float:
    """Horizontal stiffness of one little pendulum, tension / length = W / l."""
    return supported_mass_kg(p) * p.gravity_m_s2 / N_LEGS / p.little_pendulum.length_m


def little_pendulum_frequency_hz(p: Parameters) -> float:
    """Leg-top effective mass on the little-pendulum stiffness (spring box held)."""
    m_top = sum(part.top_effective_mass(p.ip.length_m, 0) for part in leg_parts(p))
    return math.sqrt(little_pendulum_stiffness_n_m(p) / m_top) / (2 * math.pi)


def little_pendula(p: Parameters) -> list[Term]:
    """Four short pendula from the leg tops to the spring box: horizontal springs W/l."""
    k = little_pendulum_stiffness_n_m(p)
    omega_ref = 2 * math.pi * little_pendulum_frequency_hz(p)
    terms: list[Term] = []
    for i, pos in enumerate(ip_positions(p)):
        swings = axis_displacements("spring_box", pos) - axis_displacements("ip", pos)
        for axis in range(2):
            swing = swings[axis]
            terms += _spring_terms(f"little_pendulum[{i}].{'xy'[axis]}", swing, k,
                                   p.little_pendulum.damping, omega_ref)
    return terms


def all_elements(p: Parameters, ip_frequency_hz: float) -> list[Term]:
    """Every energy term of the HAM-SAS model for one IP tuning."""
    return (
        optical_table(p)
        + spring_box(p)
        + gas_filters(p)
        + little_pendula(p)
        + ip_legs(p, ip_frequency_hz)
    )
