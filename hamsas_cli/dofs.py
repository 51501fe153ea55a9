"""Degrees of freedom of the HAM-SAS lumped model, written down once.

Coordinates (all absolute, measured in the inertial frame, small motion)::

                 z ^
                   |        optical table (6 DOF: x y z rx ry rz)
          =========+=========   <- GAS filters: 3 orthogonal springs + 3 wands each,
          |    spring box     |     frame = spring box, payload = table
          |  (x, y, rz free;  |
          |   z, rx, ry = ground)
          +---o---------o-----+  <- little pendula (length l), one per leg
              |         |
              |  IP legs (collective x, y, rz of the leg tops; vertical rigid)
              |         |
          ////o/////////o//////  ground (6 DOF, prescribed: x0 y0 z0 rx0 ry0 rz0)

* Right-handed frame, z up, origin at the optical-table centre of mass.
* Translations in metres, rotations in radians (rx = roll about x, ry = pitch
  about y, rz = yaw about z); a small rotation theta moves a body point r by
  theta x r.
* ``ip.x`` and ``ip.y`` are the horizontal displacements of the leg tops (all
  four move together: collective tilt ``(ip.x - x0) / L``); ``ip.rz`` is the
  collective yaw of the pattern of leg tops about the vertical axis.
* The spring box's z, rx, ry and the leg tops' z, rx, ry follow the ground
  (the little pendula and the legs are rigid axially, as in T060037 sec. 2).

The free coordinates come first, then the six ground coordinates: every matrix
of :mod:`hamsas_cli.model` is ``(n_free + 6, n_free + 6)`` in this order.
"""

from __future__ import annotations

import numpy as np

TABLE_DOFS: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")
"""Short names of the table (and ground) rigid-body DOFs, in output order."""

FREE_DOFS: tuple[str, ...] = (
    "table.x",
    "table.y",
    "table.z",
    "table.rx",
    "table.ry",
    "table.rz",
    "spring_box.x",
    "spring_box.y",
    "spring_box.rz",
    "ip.x",
    "ip.y",
    "ip.rz",
)
"""The 12 free coordinates, in matrix order."""

GROUND_DOFS: tuple[str, ...] = tuple(f"ground.{d}" for d in TABLE_DOFS)
"""The 6 prescribed ground coordinates, after the free ones."""

ALL_COORDINATES: tuple[str, ...] = FREE_DOFS + GROUND_DOFS

N_FREE = len(FREE_DOFS)
N_GROUND = len(GROUND_DOFS)

#: For each body: the coordinate name that carries each of its six rigid-body
#: motions (x, y, z, rx, ry, rz). Motions a body does not have as a free DOF are
#: tied to the ground's.
BODY_COORDINATES: dict[str, tuple[str, ...]] = {
    "table": tuple(f"table.{d}" for d in TABLE_DOFS),
    "spring_box": (
        "spring_box.x",
        "spring_box.y",
        "ground.z",
        "ground.rx",
        "ground.ry",
        "spring_box.rz",
    ),
    "ip": ("ip.x", "ip.y", "ground.z", "ground.rx", "ground.ry", "ip.rz"),
    "ground": GROUND_DOFS,
}

#: What sets the mode a free coordinate dominates (``hamsas modes``): the table's x, y and
#: yaw ride on the IP legs, its z, roll and pitch on the GAS vertical springs; the spring
#: box moves against the table on the GAS horizontal springs, and the IP leg tops
#: (``ip.*``) between flexure and wires: the little-pendulum mode (T060037 sec. 4, 103 Hz).
MODE_ELEMENT: dict[str, str] = {
    "table.x": "IP", "table.y": "IP", "table.rz": "IP yaw",
    "table.z": "GAS vertical", "table.rx": "GAS roll", "table.ry": "GAS pitch",
    "spring_box.x": "GAS horizontal", "spring_box.y": "GAS horizontal",
    "spring_box.rz": "GAS yaw",
    "ip.x": "little pendulum", "ip.y": "little pendulum", "ip.rz": "little pendulum yaw",
}

#: The joint each free coordinate hangs from: freezing a DOF makes it move
#: rigidly with its parent (the report's "freeze all DOF but one" check).
PARENT: dict[str, str] = {
    "table.x": "spring_box.x",
    "table.y": "spring_box.y",
    "table.z": "ground.z",
    "table.rx": "ground.rx",
    "table.ry": "ground.ry",
    "table.rz": "spring_box.rz",
    "spring_box.x": "ip.x",
    "spring_box.y": "ip.y",
    "spring_box.rz": "ip.rz",
    "ip.x": "ground.x",
    "ip.y": "ground.y",
    "ip.rz": "ground.rz",
}

#: SI unit of each coordinate.
ANGULAR_DOFS: tuple[str, ...] = ("rx", "ry", "rz")
"""The rotations among :data:`TABLE_DOFS` (the rest are translations)."""

IS_ANGULAR = np.array([d in ANGULAR_DOFS for d in TABLE_DOFS])
"""(6,) bool: which of :data:`TABLE_DOFS` is a rotation."""


def unit(dof: str) -> str:
    """SI unit of a motion in ``dof`` (a table DOF, or a coordinate ``"body.dof"``)."""
    return "rad" if dof.split(".")[-1] in ANGULAR_DOFS else "m"


UNITS: dict[str, str] = {name: unit(name) for name in ALL_COORDINATES}


_COLUMN: dict[str, int] = {name: i for i, name in enumerate(ALL_COORDINATES)}


def index(name: str) -> int:
    """Column of coordinate ``name`` in the ``(n_free + 6)`` coordinate vector (a dict
    look-up: the model's builders ask it millions of times in a fit)."""
    try:
        return _COLUMN[name]
    except KeyError:
        raise ValueError(f"{name!r} is not a coordinate") from None


def body_of(name: str) -> str:
    """Body that owns a coordinate (``"table.x"`` -> ``"table"``)."""
    return name.split(".")[0]


def transmissibility_unit(dof: str, input_dof: str | None = None) -> str:
    """Unit of a ground-to-table transmissibility element with output ``dof`` and input
    ``input_dof`` (default: ``dof``, the diagonal)."""
    return f"{unit(dof)}/{unit(input_dof or dof)}"


VERTICAL_DOFS = ("z", "rx", "ry")


HORIZONTAL_DOFS = ("x", "y", "rz")


def dof_group(dof: str) -> str:
    """``"vertical"`` for z, roll, pitch; ``"horizontal"`` for x, y, yaw."""
    return "vertical" if dof in VERTICAL_DOFS else "horizontal"
