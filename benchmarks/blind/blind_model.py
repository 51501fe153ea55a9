"""Truth plants for the blind benchmark: hamsas matrices in, this file's own physics and solver.

Nothing here imports ``hamsas_cli``. The only thing taken from hamsas is the set of
assembled matrices M, K, C, K'' that ``hamsas transmissibility`` writes into its HDF5 file
(``blind_hamsas.py`` reads them); the response is solved here, and the effects the
declared model lacks are built here as changes to those matrices (extra coordinates,
moved attachment points, a support frame under the legs, a coupling stiffness).

Time convention e^{+i omega t}: Z = K + i K'' + i omega C - omega^2 M.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

DOFS = ("x", "y", "z", "rx", "ry", "rz")
GRAVITY_M_S2 = 9.81


@dataclass
class Plant:
    """A linear plant with prescribed ground coordinates.

    Attributes
    ----------
    coordinates : list of str
        Names, free coordinates first, then the six ``ground.*`` coordinates.
    n_free : int
        Number of free coordinates.
    mass, stiffness, damping, loss : numpy.ndarray
        (n, n) matrices M, K, C (viscous) and K'' (hysteretic).
    output_map : numpy.ndarray
        (6, n) table motion (x y z rx ry rz) from the coordinates.
    notes : dict
        What was done to the plant (for the truth file).
    """

    coordinates: list
    n_free: int
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    loss: np.ndarray
    output_map: np.ndarray
    notes: dict = field(default_factory=dict)

    def index(self, name):
        """Index of a coordinate.

        Parameters
        ----------
        name : str
            Coordinate name, e.g. ``"table.x"``.

        Returns
        -------
        int
            Its row in the matrices.
        """
        return self.coordinates.index(name)


def solve(plant, frequency_hz):
    """Ground-to-output response of a plant, batched over frequency.

    Solves Z_ff q_f = -Z_fg q_g for the six unit ground motions at every frequency in one
    ``numpy.linalg.solve`` call (frequency axis first).

    Parameters
    ----------
    plant : Plant
        Matrices and output map.
    frequency_hz : numpy.ndarray
        (nfreq,) frequencies, > 0.

    Returns
    -------
    numpy.ndarray
        (nfreq, 6, 6) complex: ``[k, i, j]`` = output i per ground coordinate j.
    """
    omega = 2.0 * np.pi * np.asarray(frequency_hz, dtype=float)[:, None, None]
    z = (plant.stiffness + 1j * plant.loss)[None] + 1j * omega * plant.damping[None] \
        - omega ** 2 * plant.mass[None]
    nf = plant.n_free
    q_free = np.linalg.solve(z[:, :nf, :nf], -z[:, :nf, nf:])
    out_free = plant.output_map[:, :nf]
    out_ground = plant.output_map[:, nf:]
    return np.einsum("ij,kjl->kil", out_free, q_free) + out_ground[None]


def solver_check(plant, frequency_hz, reference):
    """Relative difference between this module's solution and hamsas's.

    Parameters
    ----------
    plant : Plant
        As read from the file.
    frequency_hz : numpy.ndarray
        The file's grid.
    reference : numpy.ndarray
        The file's ``transmissibility`` (nfreq, 6, 6).

    Returns
    -------
    dict
        ``diagonal_max_rel``: max over frequencies and DOFs of |dT_dd|/|T_dd|;
        ``matrix_max_rel``: max over frequencies of ||dT|| / ||T|| (Frobenius).
    """
    mine = solve(plant, frequency_hz)
    diff = mine - reference
    idx = np.arange(6)
    diag = np.abs(diff[:, idx, idx]) / np.abs(reference[:, idx, idx])
    frob = np.linalg.norm(diff, axis=(1, 2)) / np.linalg.norm(reference, axis=(1, 2))
    return {"diagonal_max_rel": float(diag.max()), "matrix_max_rel": float(frob.max())}


def mix_damping(viscous, hysteretic, alpha):
    """Mixed loss: a fraction ``alpha`` of one group's viscous dashpot, the rest hysteretic.

    The two plants must differ only in that group's ``damping.type``; the difference of
    their C (and K'') matrices is the group's own term, so every other loss stays whole.

    Parameters
    ----------
    viscous, hysteretic : Plant
        The group viscous, resp. hysteretic; same knobs otherwise.
    alpha : float
        Viscous fraction, 0..1.

    Returns
    -------
    Plant
        C = C_h + alpha (C_v - C_h), K'' = K''_v + (1 - alpha)(K''_h - K''_v).
    """
    for name in ("mass", "stiffness", "output_map"):
        a, b = getattr(viscous, name), getattr(hysteretic, name)
        if not np.allclose(a, b, rtol=1e-12, atol=0.0):
            raise ValueError(f"mixed damping: the two runs differ in {name}")
    damping = hysteretic.damping + alpha * (viscous.damping - hysteretic.damping)
    loss = viscous.loss + (1.0 - alpha) * (hysteretic.loss - viscous.loss)
    return replace(viscous, damping=damping, loss=loss,
                   notes={**viscous.notes, "mixed_viscous_fraction": alpha})


def _grow(plant, new_names):
    """Insert extra free coordinates after the existing free ones (zero rows)."""
    n_old = len(plant.coordinates)
    nf = plant.n_free
    k = len(new_names)
    order = list(range(nf)) + list(range(n_old, n_old + k)) + list(range(nf, n_old))

    def grow(a):
        big = np.zeros((n_old + k, n_old + k))
        big[:n_old, :n_old] = a
        return big[np.ix_(order, order)]

    out = np.zeros((6, n_old + k))
    out[:, :n_old] = plant.output_map
    names = plant.coordinates[:nf] + list(new_names) + plant.coordinates[nf:]
    return Plant(names, nf + k, grow(plant.mass), grow(plant.stiffness),
                 grow(plant.damping), grow(plant.loss), out[:, order], dict(plant.notes))


def _spring(plant, row, stiffness_n_m, quality_factor):
    """Add a spring 1/2 k (row . q)^2 with hysteretic loss k/Q, in place."""
    j = np.outer(row, row)
    plant.stiffness += stiffness_n_m * j
    if np.isfinite(quality_factor):
        plant.loss += stiffness_n_m / quality_factor * j


def add_internal_mode(plant, body_coordinate, mass_fraction, frequency_hz, quality_factor,
                      body_mass):
    """A modal mass inside a rigid body: the body gives it up and holds it on a spring.

    Parameters
    ----------
    plant : Plant
        Base plant (not modified).
    body_coordinate : str
        e.g. ``"table.x"`` or ``"spring_box.rz"``; the mode acts along this coordinate.
    mass_fraction : float
        Fraction of ``body_mass`` moved into the mode.
    frequency_hz : float
        Frequency of the mode with the body held.
    quality_factor : float
        Hysteretic Q of the mode.
    body_mass : float
        The body's own mass [kg] or inertia [kg m^2] along the coordinate.

    Returns
    -------
    Plant
        With one more free coordinate ``internal.<body_coordinate>``.
    """
    new = _grow(plant, [f"internal.{body_coordinate}"])
    b = new.index(body_coordinate)
    p = new.index(f"internal.{body_coordinate}")
    modal = mass_fraction * body_mass
    new.mass[b, b] -= modal
    new.mass[p, p] += modal
    row = np.zeros(len(new.coordinates))
    row[p], row[b] = 1.0, -1.0
    _spring(new, row, (2 * np.pi * frequency_hz) ** 2 * modal, quality_factor)
    new.notes["internal_mode"] = {"coordinate": body_coordinate, "mass_fraction": mass_fraction,
                                  "frequency_hz": frequency_hz, "quality_factor": quality_factor,
                                  "modal_mass": modal}
    return new


def _vertical_point_row(n, iz, irx, iry, cx, cy):
    """Row of u_z = z + c_y r_x - c_x r_y at a point (c_x, c_y, 0)."""
    row = np.zeros(n)
    row[iz], row[irx], row[iry] = 1.0, cy, -cx
    return row


def add_box_vertical(plant, frequency_hz, quality_factor, box_mass_kg, box_inertia_kg_m2,
                     counterweight_mass_kg, leg_spacing_m):
    """Give the spring box its own z, roll, pitch on axial springs at the leg tops.

    The declared model ties the box's z, r_x, r_y to the ground (legs and wires rigid
    axially). Here the GAS vertical filters (springs, losses, wands: every term that
    couples the table's vertical coordinates to the ground's) are re-attached to a new
    box body, which sits on four axial springs (wire and leg in series) at the leg
    positions, the leg tops moving with the ground vertically.

    The box end of a GAS term is rebuilt from its table-ground coupling block B:
    spring-like terms 1/2 k (J_t q_t - J_f q_f)^2 with J_t = J_f give a frame block -B;
    the wand's frame block is (1 + r)^2 / (r (1 + r)) times -B, plus the two transverse
    wands riding on the frame (2 m_c per filter), with r(1 + r) = -B_zz / (4 m_c).

    Parameters
    ----------
    plant : Plant
        Base plant (not modified).
    frequency_hz : float
        Frequency of the box's z alone on the four axial springs (table held).
    quality_factor : float
        Hysteretic Q of the axial springs.
    box_mass_kg : float
        Spring-box mass.
    box_inertia_kg_m2 : tuple of float
        (I_xx, I_yy) of the box (not in the note; a 1.2 x 1.0 m plate is assumed).
    counterweight_mass_kg : float
        Wand counterweight per filter and direction.
    leg_spacing_m : tuple of float
        (x, y) spacing of the legs; springs at (+-x/2, +-y/2).

    Returns
    -------
    Plant
        With free coordinates ``box.z``, ``box.rx``, ``box.ry`` added.
    """
    new = _grow(plant, ["box.z", "box.rx", "box.ry"])
    tv = [new.index(f"table.{d}") for d in ("z", "rx", "ry")]
    gv = [new.index(f"ground.{d}") for d in ("z", "rx", "ry")]
    bv = [new.index(f"box.{d}") for d in ("z", "rx", "ry")]
    t_g = np.ix_(tv, gv)
    g_t = np.ix_(gv, tv)
    t_b = np.ix_(tv, bv)
    b_t = np.ix_(bv, tv)
    b_b = np.ix_(bv, bv)
    b_mass = new.mass[t_g].copy()
    r_one_plus_r = -b_mass[0, 0] / (4.0 * counterweight_mass_kg)
    r = (-1.0 + np.sqrt(1.0 + 4.0 * r_one_plus_r)) / 2.0
    for name in ("stiffness", "damping", "loss", "mass"):
        a = getattr(new, name)
        block = a[t_g].copy()
        if name == "mass":
            frame = -block * ((1.0 + r) / r + 2.0 / (r * (1.0 + r)))
        else:
            frame = -block
        a[t_b] = block
        a[b_t] = block.T
        a[t_g] = 0.0
        a[g_t] = 0.0
        a[b_b] += frame
    new.mass[bv[0], bv[0]] += box_mass_kg
    new.mass[bv[1], bv[1]] += box_inertia_kg_m2[0]
    new.mass[bv[2], bv[2]] += box_inertia_kg_m2[1]
    moving_mass = new.mass[bv[0], bv[0]]
    k_axial = (2 * np.pi * frequency_hz) ** 2 * moving_mass / 4.0
    n = len(new.coordinates)
    for sx in (1, -1):
        for sy in (1, -1):
            cx, cy = sx * leg_spacing_m[0] / 2, sy * leg_spacing_m[1] / 2
            row = _vertical_point_row(n, *bv, cx, cy) - _vertical_point_row(n, *gv, cx, cy)
            _spring(new, row, k_axial, quality_factor)
    new.notes["box_vertical"] = {"frequency_hz": frequency_hz, "quality_factor": quality_factor,
                                 "axial_stiffness_n_m_per_leg": k_axial,
                                 "vertical_wand_arm_ratio": r,
                                 "box_moving_mass_kg": moving_mass,
                                 "box_inertia_kg_m2": list(box_inertia_kg_m2)}
    return new


def lower_gas_horizontal(plant, height_m, table_mass_kg):
    """Move the GAS horizontal attachments to the table ``height_m`` below its centre of mass.

    A point at (c_x, c_y, -h) of the table moves along x by x - h r_y - c_y r_z and along
    y by y + h r_x + c_x r_z. Every term touching ``table.x`` or ``table.y`` is a GAS
    horizontal spring, loss or wand (apart from the table's own mass, removed and put
    back), so the substitution x -> x - h r_y, y -> y + h r_x applied to those terms is
    T^T A T with T the identity plus two entries.

    Parameters
    ----------
    plant : Plant
        Base plant (not modified).
    height_m : float
        h, positive = springs below the centre of mass.
    table_mass_kg : float
        The optical table's mass (its own diagonal term in M).

    Returns
    -------
    Plant
        Same coordinates, x/y coupled to pitch/roll.
    """
    ix, iy = plant.index("table.x"), plant.index("table.y")
    irx, iry = plant.index("table.rx"), plant.index("table.ry")
    n = len(plant.coordinates)
    t = np.eye(n)
    t[ix, iry] = -height_m
    t[iy, irx] = height_m
    own = np.zeros((n, n))
    own[ix, ix] = own[iy, iy] = table_mass_kg

    def move(a, body=None):
        rest = a - body if body is not None else a
        moved = t.T @ rest @ t
        return moved + body if body is not None else moved

    new = replace(plant, mass=move(plant.mass, own), stiffness=move(plant.stiffness),
                  damping=move(plant.damping), loss=move(plant.loss),
                  notes={**plant.notes, "gas_horizontal_height_below_com_m": height_m})
    return new


# The coordinate at the other end of each table DOF's GAS filter (from the assembled K: the
# horizontal filters join the table to the spring box, the vertical ones to the ground).
GAS_ANCHOR = {"x": "spring_box.x", "y": "spring_box.y", "rz": "spring_box.rz",
              "z": "ground.z", "rx": "ground.rx", "ry": "ground.ry"}


def add_support_frame(plant, mass_kg, inertia_kg_m2, frequency_hz, quality_factor):
    """Stand the legs on a frame: a rigid body on springs between the ground and the IP feet.

    The ground sensor stays on the ground; every term the declared model attaches to the
    ground (the IP feet, the GAS vertical filters' lower ends) is moved onto the frame,
    whose six coordinates ``frame.*`` sit on six uncoupled springs to the ground,
    k_i = (2 pi f_i)^2 M_i with hysteretic loss k_i / Q (the frame alone, loads off).

    Parameters
    ----------
    plant : Plant
        Base plant (not modified).
    mass_kg : float
        Frame mass (x, y, z).
    inertia_kg_m2 : float
        Frame inertia about each axis (rx, ry, rz).
    frequency_hz : sequence of float
        (6,) frequency of each frame DOF on its spring, in ``DOFS`` order.
    quality_factor : float
        Hysteretic Q of the frame springs.

    Returns
    -------
    Plant
        Free coordinates ``frame.x`` ... ``frame.rz`` inserted where ``ground.*`` stood.
    """
    nf, n_old = plant.n_free, len(plant.coordinates)
    n = n_old + 6
    ground = [f"ground.{d}" for d in DOFS]
    if plant.coordinates[nf:] != ground:
        raise ValueError(f"support frame: ground coordinates {plant.coordinates[nf:]}")

    def embed(a):
        big = np.zeros((n, n))
        big[:n_old, :n_old] = a          # the old ground rows become the frame's
        return big

    out = np.zeros((6, n))
    out[:, :n_old] = plant.output_map
    new = Plant(plant.coordinates[:nf] + [f"frame.{d}" for d in DOFS] + ground, n_old,
                embed(plant.mass), embed(plant.stiffness), embed(plant.damping),
                embed(plant.loss), out, dict(plant.notes))
    inertia = np.array([mass_kg] * 3 + [inertia_kg_m2] * 3, dtype=float)
    stiffness = (2 * np.pi * np.asarray(frequency_hz, dtype=float)) ** 2 * inertia
    for k, d in enumerate(DOFS):
        f, g = new.index(f"frame.{d}"), new.index(f"ground.{d}")
        new.mass[f, f] += inertia[k]
        row = np.zeros(n)
        row[f], row[g] = 1.0, -1.0
        _spring(new, row, stiffness[k], quality_factor)
    new.notes["support_frame"] = {"mass_kg": mass_kg, "inertia_kg_m2": inertia_kg_m2,
                                  "frequency_hz": [float(v) for v in frequency_hz],
                                  "quality_factor": quality_factor,
                                  "stiffness": [float(v) for v in stiffness]}
    return new


def couple_frame(plant, dof, partner_dof, coupling):
    """Couple two of a support frame's DOFs: a frame spring acting off the frame's centre.

    A spring k_d whose line of action misses the frame's centre by an arm h has energy
    1/2 k_d (u_d - h u_p)^2, u the frame's motion over the ground: a cross stiffness
    -k_d h between DOF d and its partner p (and k_d h^2 more on p). Written here as
    kappa (u_d u_p^T + u_p u_d^T) with kappa = epsilon sqrt(k_d k_p), k the frame springs:
    with the two frequencies close, the frame modes of d and p mix and split into two
    close modes, both seen in d. The stiffness stays positive definite for |epsilon| < 1;
    the cross term carries the frame springs' hysteretic loss kappa / Q.

    Parameters
    ----------
    plant : Plant
        A plant from :func:`add_support_frame` (not modified).
    dof, partner_dof : str
        The frame DOFs coupled.
    coupling : float
        epsilon = kappa / sqrt(k_d k_p).

    Returns
    -------
    Plant
        Same coordinates, K changed.
    """
    spring = plant.notes["support_frame"]["stiffness"]
    n = len(plant.coordinates)
    rows = []
    for d in (dof, partner_dof):
        row = np.zeros(n)
        row[plant.index(f"frame.{d}")], row[plant.index(f"ground.{d}")] = 1.0, -1.0
        rows.append(row)
    kappa = coupling * np.sqrt(spring[DOFS.index(dof)] * spring[DOFS.index(partner_dof)])
    cross = np.outer(rows[0], rows[1]) + np.outer(rows[1], rows[0])
    q = plant.notes["support_frame"]["quality_factor"]
    loss = plant.loss + (kappa / q * cross if np.isfinite(q) else 0.0)   # the same spring's loss
    return replace(plant, stiffness=plant.stiffness + kappa * cross, loss=loss,
                   notes={**plant.notes, "frame_coupling": {
        "dofs": [dof, partner_dof], "coupling": coupling, "stiffness": float(kappa)}})


def add_gas_coupling(plant, from_dof, to_dof, fraction):
    """A coupling stiffness between two table DOFs' GAS deflections.

    Adds kappa (u_a u_b^T + u_b u_a^T) to K, with u_d the deflection of DOF d's filter
    (table minus its ``GAS_ANCHOR``) and kappa = fraction sqrt(k_a k_b), k_d the table's
    own diagonal stiffness: the energy kappa u_a u_b of a filter whose spring axis is
    tilted by about ``fraction``. K stays positive definite for |fraction| < 1.

    Parameters
    ----------
    plant : Plant
        Base plant (not modified).
    from_dof, to_dof : str
        The two DOFs (the coupling is symmetric; the names say which data show it).
    fraction : float
        kappa / sqrt(k_a k_b), about +-0.01.

    Returns
    -------
    Plant
        Same coordinates, K changed.
    """
    n = len(plant.coordinates)
    rows, diag = [], []
    for d in (from_dof, to_dof):
        row = np.zeros(n)
        row[plant.index(f"table.{d}")] = 1.0
        row[plant.index(GAS_ANCHOR[d])] = -1.0
        rows.append(row)
        diag.append(plant.stiffness[plant.index(f"table.{d}"), plant.index(f"table.{d}")])
    kappa = fraction * np.sqrt(diag[0] * diag[1])
    stiffness = plant.stiffness + kappa * (np.outer(rows[0], rows[1]) + np.outer(rows[1], rows[0]))
    return replace(plant, stiffness=stiffness,
                   notes={**plant.notes, "gas_coupling": {
                       "from": from_dof, "to": to_dof, "fraction": fraction,
                       "stiffness": float(kappa)}})
