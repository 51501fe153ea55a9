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

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.parameters import Damping, GASDirection, Parameters
from hamsas_cli.model.terms import Layout, Matrix, Term, TermArrays

N_LEGS = 4
N_FILTERS = 4
#: Corner order used for legs and filters: (+x+y), (-x+y), (-x-y), (+x-y).
CORNER_SIGNS: tuple[tuple[int, int], ...] = ((1, 1), (-1, 1), (-1, -1), (1, -1))
AXES = np.eye(3)
AXIS_INDEX = np.arange(3)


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


SPRING_PARTS: tuple[tuple[str, Matrix], ...] = (
    ("spring", "stiffness"), ("dashpot", "damping"), ("loss", "loss"))
"""The terms of a spring (:func:`_spring_terms`), each on when :func:`spring_form` says."""


def _viscous_share(damping: Damping) -> float:
    """The share of the loss ``1/Q`` a dashpot carries (the rest: a loss stiffness)."""
    return (1.0 if damping.type == "viscous" else 0.0 if damping.type == "hysteretic"
            else damping.viscous_fraction)


def spring_form(damping: Damping | None) -> tuple[bool, bool, bool]:
    """Which of :data:`SPRING_PARTS` a spring with ``damping`` has: the spring always, a
    dashpot for a viscous share, a loss stiffness for the rest (none when lossless)."""
    if damping is None or not math.isfinite(damping.quality_factor):
        return True, False, False
    viscous = _viscous_share(damping)
    return True, viscous > 0, viscous < 1


def spring_coefficients(stiffness: np.ndarray | float, damping: Damping | None,
                        omega_ref: float) -> tuple:
    """``(k, c, k'')``: a spring's stiffness, its dashpot ``c = v k / (Q omega_ref)``
    [N s/m] (a loss angle ``v/Q`` at ``omega_ref``) and its loss stiffness
    ``k'' = (1 - v) k / Q`` [N/m], ``v`` the viscous share (docs/model.md, "Damping");
    elementwise for an array of stiffnesses. The losses are 0 without a finite Q (and
    then off: :func:`spring_form`)."""
    if damping is None or not math.isfinite(damping.quality_factor):
        return stiffness, 0.0 * stiffness, 0.0 * stiffness
    viscous = _viscous_share(damping)
    return (stiffness, viscous * stiffness / (damping.quality_factor * omega_ref),
            (1 - viscous) * stiffness / damping.quality_factor)


def _spring_terms(
    element: str, elongation: np.ndarray, stiffness: float, damping: Damping | None,
    omega_ref: float,
) -> list[Term]:
    """A linear spring of stiffness ``k`` on ``elongation``, with its loss."""
    coefficients = spring_coefficients(stiffness, damping, omega_ref)
    return [Term(f"{element}.{name}", matrix, c, elongation,
                 omega_ref if matrix == "loss" else None)
            for (name, matrix), on, c in zip(SPRING_PARTS, spring_form(damping), coefficients,
                                             strict=True) if on]


def _spring_slots(element: str, form: tuple[bool, ...], row: int, coefficient: int,
                  others: int, reference: int) -> list[tuple[str, Matrix, int, int, int]]:
    """The layout of a spring (:func:`_spring_terms`): its terms on ``row``, the spring's
    coefficient at ``coefficient``, its dashpot's and loss's at ``coefficient + others``
    and ``+ 2 others`` (:func:`spring_coefficients`, stacked), the loss's reference
    frequency at ``reference``."""
    return [(f"{element}.{name}", matrix, row, coefficient + j * others,
             reference if matrix == "loss" else -1)
            for j, ((name, matrix), on) in enumerate(zip(SPRING_PARTS, form, strict=True))
            if on]


def _rigid_body_arrays(
    element: str, body: str, mass_kg: float, inertia_kg_m2: tuple[float, float, float] | None,
    centre_m: np.ndarray,
) -> TermArrays:
    """Kinetic energy of a rigid body: mass on its centre, principal inertias on its rotations."""
    inertia = (0.0, 0.0, 0.0) if inertia_kg_m2 is None else inertia_kg_m2
    layout = _rigid_body_layout(element, tuple(i > 0 for i in inertia))
    rows = _rigid_body_rows(body, np.asarray(centre_m, dtype=float).tobytes(), layout)
    return layout.arrays(rows, np.array([mass_kg, *inertia], dtype=float), ())


@functools.lru_cache(maxsize=64)
def _rigid_body_layout(element: str, spinning: tuple[bool, ...]) -> Layout:
    """Candidates: rows the centre's x, y, z then the rotations; coefficients the mass
    then the three inertias."""
    return Layout.of([(element + ".mass", "mass", k, 0, -1) for k in range(3)]
                     + [(element + ".inertia", "mass", 3 + k, 1 + k, -1)
                        for k in range(3) if spinning[k]])


@functools.lru_cache(maxsize=256)
def _rigid_body_rows(body: str, centre: bytes, layout: Layout) -> np.ndarray:
    """A rigid body's terms' rows: its centre's x, y, z and its rotations, per layout."""
    rotations = [body_rotation(body, k) for k in range(3)]
    return layout.rows(np.vstack([point_displacements(body, np.frombuffer(centre)),
                                  *rotations]))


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
def optical_table_terms(p: Parameters) -> TermArrays:
    """The optical table: rigid body, centre of mass at the origin (plus its offset)."""
    t = p.optical_table
    inertia = (t.inertia_kg_m2.xx, t.inertia_kg_m2.yy, t.inertia_kg_m2.zz)
    return _rigid_body_arrays("optical_table", "table", t.mass_kg, inertia,
                              np.asarray(t.centre_of_mass_offset_m, dtype=float))


def optical_table(p: Parameters) -> list[Term]:
    """:func:`optical_table_terms` as Terms."""
    return optical_table_terms(p).terms()


def gas_positions(p: Parameters) -> np.ndarray:
    """(4, 3) positions of the GAS filters [m]: the nominal corners plus their offsets."""
    return corners(p.gas.spacing_x_m, p.gas.spacing_y_m) + np.asarray(p.gas.position_offset_m)


def ip_positions(p: Parameters) -> np.ndarray:
    """(4, 3) positions of the IP legs (and little pendula) [m]: corners plus offsets."""
    return corners(p.ip.spacing_x_m, p.ip.spacing_y_m) + np.asarray(p.ip.position_offset_m)


def spring_box_terms(p: Parameters) -> TermArrays:
    """The spring box (GAS frame): x, y, yaw free; its roll/pitch inertia is not in the
    table and would multiply ground coordinates only, so it is left out."""
    b = p.spring_box
    return _rigid_body_arrays(
        "spring_box", "spring_box", b.mass_kg, (0.0, 0.0, b.inertia_zz_kg_m2), np.zeros(3)
    )


def spring_box(p: Parameters) -> list[Term]:
    """:func:`spring_box_terms` as Terms."""
    return spring_box_terms(p).terms()


def gas_filter_terms(p: Parameters) -> TermArrays:
    """Four GAS filters: three orthogonal springs and three wands each (T060037 sec. 2.1).

    Spring ``i`` along axis ``d`` joins the spring-box point to the table point at
    the filter's position. Wand along ``d``: a massless lever pivoting on the box,
    payload arm ``a`` on the table, counterweight ``m_c`` at arm ``b = r a`` on the
    other side; the counterweight moves by ``(1 + r) u_box - r u_table`` along ``d``
    and with the box across it.
    """
    payload = p.optical_table.mass_kg / N_FILTERS
    h, v = p.gas.horizontal, p.gas.vertical
    designs = (wand_design(h, payload), wand_design(v, payload))
    layout = _gas_layout(spring_form(h.damping), spring_form(v.damping),
                         h.counterweight_mass_kg > 0, v.counterweight_mass_kg > 0)
    rows = _gas_rows(gas_positions(p).tobytes(), designs[0].arm_ratio, designs[1].arm_ratio,
                     layout)
    scale = p.gas.stiffness_scale
    # per direction and filter: its spring times the filter's scale, then its losses
    springs = [spring_coefficients(np.array(filters, dtype=float) * design.stiffness_n_m,
                                   d.damping, 2 * math.pi * d.frequency_hz)
               for filters, design, d in ((scale.horizontal, designs[0], h),
                                          (scale.vertical, designs[1], v))]
    coefficients = np.concatenate([*springs[0], *springs[1],
                                   [h.counterweight_mass_kg, v.counterweight_mass_kg]])
    return layout.arrays(rows, coefficients, [2 * math.pi * h.frequency_hz,
                                              2 * math.pi * v.frequency_hz])


@functools.lru_cache(maxsize=64)
def _gas_layout(horizontal: tuple[bool, ...], vertical: tuple[bool, ...], wand_h: bool,
                wand_v: bool) -> Layout:
    """Candidates: rows the 12 springs (filter, axis) then the 36 counterweights'
    (filter, axis, direction); coefficients per direction (horizontal, vertical) the
    filters' springs, dashpots and losses (4 each), then the two counterweight masses;
    references the two directions' angular frequencies."""
    slots: list[tuple[str, Matrix, int, int, int]] = []
    for i in range(N_FILTERS):
        for axis in range(3):
            vertical_axis = axis == 2
            name = f"gas[{i}].{'xyz'[axis]}"
            spring = 3 * i + axis
            slots += _spring_slots(name, vertical if vertical_axis else horizontal, spring,
                                   3 * N_FILTERS * vertical_axis + i, N_FILTERS,
                                   int(vertical_axis))
            if wand_v if vertical_axis else wand_h:
                slots += [(name + ".wand_counterweight", "mass", 12 + 3 * spring + k,
                           24 + vertical_axis, -1) for k in range(3)]
    return Layout.of(slots)


@functools.lru_cache(maxsize=256)
def _gas_rows(positions: bytes, ratio_h: float, ratio_v: float, layout: Layout
              ) -> np.ndarray:
    """The GAS terms' rows at the filters' positions and the wands' arm ratios."""
    table, box, springs = _gas_points(positions)
    wands = np.repeat(box[:, None], 3, axis=1)  # (filter, axis, direction, n)
    r = np.array([ratio_h, ratio_h, ratio_v])[:, None]  # along its own axis:
    wands[:, AXIS_INDEX, AXIS_INDEX] = (1 + r) * box - r * table  # (1 + r) u_box - r u_table
    return layout.rows(np.concatenate([springs, wands.reshape(-1, springs.shape[-1])]))


@functools.lru_cache(maxsize=64)
def _gas_points(positions: bytes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The table's and the spring box's x, y, z at each filter ``(4, 3, n)``, and the
    springs' elongations ``(12, n)`` (filter, axis), read-only (an arm ratio moves alone
    when a GAS frequency is fitted)."""
    points = np.frombuffer(positions).reshape(N_FILTERS, 3)
    table = np.array([axis_displacements("table", pos) for pos in points])
    box = np.array([axis_displacements("spring_box", pos) for pos in points])
    springs = (table - box).reshape(-1, table.shape[-1])
    for a in (table, box, springs):
        a.flags.writeable = False
    return table, box, springs


def gas_filters(p: Parameters) -> list[Term]:
    """:func:`gas_filter_terms` as Terms."""
    return gas_filter_terms(p).terms()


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


def ip_leg_terms(p: Parameters, ip_frequency_hz: float) -> TermArrays:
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
    layout = _ip_layout(tuple(tuple(i > 0 for i in part.inertia_kg_m2) for part in parts),
                        spring_form(p.ip.damping))
    rows = _ip_rows(ip_positions(p).tobytes(), L, tuple(part.height_m for part in parts),
                    layout)
    # The loss is attributed to the net restoring stiffness, so that Q is the IP
    # mode's quality factor (docs/model.md, "Damping").
    _, dashpot, loss = spring_coefficients(design.net_stiffness_n_m, p.ip.damping, omega_ip)
    coefficients = np.concatenate([
        [part.mass_kg for part in parts], [i for part in parts for i in part.inertia_kg_m2],
        design.flexure_stiffness_n_m * np.array(p.ip.flexure_stiffness_scale, dtype=float),
        [-design.gravity_antispring_n_m, dashpot, loss]])
    return layout.arrays(rows, coefficients, [omega_ip])


@functools.lru_cache(maxsize=64)
def _ip_layout(spinning: tuple[tuple[bool, ...], ...], form: tuple[bool, ...]) -> Layout:
    """Candidates, per leg: rows each part's x, y, z, the leg's three tilts, its two
    deflections; coefficients the parts' masses, their inertias (three each), the four
    legs' flexures, the gravity anti-spring, the net stiffness's dashpot and loss."""
    n_parts = len(spinning)
    per_leg = 3 * n_parts + 5
    flexure = 4 * n_parts
    slots: list[tuple[str, Matrix, int, int, int]] = []
    for i in range(N_LEGS):
        name, first = f"ip_leg[{i}]", i * per_leg
        for j, spins in enumerate(spinning):
            pname = f"{name}.part[{j}]"
            slots += [(pname + ".mass", "mass", first + 3 * j + k, j, -1) for k in range(3)]
            slots += [(pname + ".inertia", "mass", first + 3 * n_parts + k,
                       n_parts + 3 * j + k, -1) for k in range(3) if spins[k]]
        for k in range(2):
            deflection, axis = first + 3 * n_parts + 3 + k, "xy"[k]
            slots += [(f"{name}.{axis}.flexure", "stiffness", deflection, flexure + i, -1),
                      (f"{name}.{axis}.gravity_antispring", "stiffness", deflection,
                       flexure + 4, -1)]
            slots += _spring_slots(f"{name}.{axis}", (False, *form[1:]), deflection,
                                   flexure + 4, 1, 0)
    return Layout.of(slots)


@functools.lru_cache(maxsize=256)
def _ip_rows(positions: bytes, length_m: float, heights_m: tuple[float, ...], layout: Layout
             ) -> np.ndarray:
    """The IP legs' rows at the legs' positions, for their length and parts' heights."""
    L, rotation = length_m, body_rotation("ground", 2)
    candidates = []
    for pos in np.frombuffer(positions).reshape(N_LEGS, 3):
        pivot, top = axis_displacements("ground", pos), axis_displacements("ip", pos)
        for height in heights_m:
            delta = height / L
            candidates += [(1 - delta) * pivot[k] + delta * top[k] for k in range(2)]
            candidates.append(pivot[2])
        candidates += [-(top[1] - pivot[1]) / L, (top[0] - pivot[0]) / L, rotation]
        candidates += [top[k] - pivot[k] for k in range(2)]
    return layout.rows(np.array(candidates))


def ip_legs(p: Parameters, ip_frequency_hz: float) -> list[Term]:
    """:func:`ip_leg_terms` as Terms."""
    return ip_leg_terms(p, ip_frequency_hz).terms()


def little_pendulum_stiffness_n_m(p: Parameters) -> float:
    """Horizontal stiffness of one little pendulum, tension / length = W / l."""
    return supported_mass_kg(p) * p.gravity_m_s2 / N_LEGS / p.little_pendulum.length_m


def little_pendulum_frequency_hz(p: Parameters) -> float:
    """Leg-top effective mass on the little-pendulum stiffness (spring box held)."""
    m_top = sum(part.top_effective_mass(p.ip.length_m, 0) for part in leg_parts(p))
    return math.sqrt(little_pendulum_stiffness_n_m(p) / m_top) / (2 * math.pi)


def little_pendulum_terms(p: Parameters) -> TermArrays:
    """Four short pendula from the leg tops to the spring box: horizontal springs W/l."""
    k = little_pendulum_stiffness_n_m(p)
    omega_ref = 2 * math.pi * little_pendulum_frequency_hz(p)
    layout = _pendulum_layout(spring_form(p.little_pendulum.damping))
    rows = _pendulum_rows(ip_positions(p).tobytes(), layout)
    coefficients = np.array(spring_coefficients(k, p.little_pendulum.damping, omega_ref),
                            dtype=float)
    return layout.arrays(rows, coefficients, [omega_ref])


@functools.lru_cache(maxsize=64)
def _pendulum_layout(form: tuple[bool, ...]) -> Layout:
    """Candidates: rows each pendulum's x and y swing; coefficients the spring, its dashpot
    and loss."""
    return Layout.of([slot for i in range(N_LEGS) for axis in range(2)
                      for slot in _spring_slots(f"little_pendulum[{i}].{'xy'[axis]}", form,
                                                2 * i + axis, 0, 1, 0)])


@functools.lru_cache(maxsize=256)
def _pendulum_rows(positions: bytes, layout: Layout) -> np.ndarray:
    """The little pendula's terms' rows: each one's x and y swing (box minus leg top)."""
    swings = [axis_displacements("spring_box", pos)[:2] - axis_displacements("ip", pos)[:2]
              for pos in np.frombuffer(positions).reshape(N_LEGS, 3)]
    return layout.rows(np.concatenate(swings))


def little_pendula(p: Parameters) -> list[Term]:
    """:func:`little_pendulum_terms` as Terms."""
    return little_pendulum_terms(p).terms()


def all_elements(p: Parameters, ip_frequency_hz: float) -> list[Term]:
    """Every energy term of the HAM-SAS model for one IP tuning."""
    return (
        optical_table(p)
        + spring_box(p)
        + gas_filters(p)
        + little_pendula(p)
        + ip_legs(p, ip_frequency_hz)
    )
