"""State-space form of a :class:`~hamsas_cli.model.Model`, for time-domain work and loops.

With the ground ``u`` prescribed and generalised forces ``F`` on the free coordinates,

    M q'' + C q' + K q = -(M_g u'' + C_g u' + K_g u) + F,

(``M = M_ff``, ``M_g = M_fg`` ...). The ground's acceleration term is removed by splitting
off the direct feed-through ``q = D0 u + r`` with ``D0 = -M^-1 M_g`` (the high-frequency
limit of the response: the wands' and the IP's saturation), which leaves

    M r'' + C r' + K r = -(C' u' + K' u) + F,   C' = C_g + C D0,  K' = K_g + K D0.

The states are ``r`` and ``p = M r' + C' u`` (a momentum), so no derivative of ``u`` is
needed:

    r' = M^-1 p - M^-1 C' u
    p' = -K r - C M^-1 p + (C M^-1 C' - K') u + F.

For a well-conditioned realisation (the resolvent loses up to six digits at 1 kHz
otherwise) the momentum states are scaled by each coordinate's ``sqrt(M_ii K_ii)``:
``s = p / sqrt(M_ii K_ii)`` is in the coordinate's own unit (m or rad), of the size of
``r`` near the coordinate's natural frequency. Outputs are the table's motion
(``O_f q + O_g u``) and every free coordinate ``q``.
This is exact for viscous damping. Hysteretic loss ``K''`` has no real state-space form;
each hysteretic element is replaced by the dashpot ``K''/omega_ref`` that has the same loss
at the element's own tuned frequency ``omega_ref`` (its stage then has the same Q at its
resonance, and a viscous 1/f tail above it): :func:`viscous_equivalent`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import Model, assemble_terms


@dataclass(frozen=True)
class StateSpace:
    """``x' = A x + B u``, ``y = C x + D u`` with named states, inputs and outputs.

    Attributes
    ----------
    a, b, c, d : float ndarray
        The matrices (SI units: inputs m or rad for ground, N or N m for forces).
    states, inputs, outputs : tuple of str
        Names: states ``r:<coordinate>`` and ``s:<coordinate>`` (scaled momentum), both
        in the coordinate's unit [m, rad];
        inputs ``ground.<dof>`` then ``force:<coordinate>``; outputs ``table.<dof>`` then
        ``q:<coordinate>`` (absolute displacement of each free coordinate).
    damping_note : str
        How damping was represented (exact, or the hysteretic approximation used).
    """

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    damping_note: str

    def index(self, kind: str, name: str) -> int:
        """Position of an input or output by name (``kind`` = ``"input"``/``"output"``)."""
        names = self.inputs if kind == "input" else self.outputs
        return names.index(name)


def viscous_equivalent(model: Model) -> tuple[Model, str]:
    """The model with every hysteretic loss term replaced by its equivalent dashpot.

    A loss term ``k''`` on a row becomes a dashpot ``k''/omega_ref`` on the same row, with
    ``omega_ref`` the frequency the element's Q refers to (stored on the term). Returns the
    model unchanged (and says so) when it has no hysteretic loss.
    """
    if not np.any(model.loss):
        return model, "exact: viscous damping only"
    terms = []
    for term in model.terms:
        if term.matrix == "loss":
            if term.reference_angular_frequency is None:
                raise ModelError(f"loss term {term.element} has no reference frequency: "
                                 "cannot make its viscous equivalent")
            terms.append(replace(term, matrix="damping",
                                 coefficient=term.coefficient / term.reference_angular_frequency,
                                 element=term.element + "(viscous equivalent)"))
        else:
            terms.append(term)
    # Rebuilt over the model's own coordinates (an extended model has more; a frozen one
    # fewer than its terms span); the sum may run in another order than the assembly's
    # (effects.summed_matrices): rounding only.
    spans = all(len(t.row) == len(model.coordinates) for t in terms)
    rebuilt = assemble_terms(terms, model.coordinates) if spans else None
    if rebuilt is None or not np.allclose(rebuilt.stiffness, model.stiffness, rtol=0,
                                          atol=1e-12 * np.abs(model.stiffness).max()):
        raise ModelError("the model's terms do not rebuild it (a frozen model?): export the "
                         "full model")
    names = sorted({t.element.rsplit(".", 1)[0] for t in model.terms if t.matrix == "loss"})
    note = ("approximate: hysteretic loss k'' of each element replaced by the dashpot "
            f"k''/omega_ref at the element's tuned frequency ({len(names)} elements); exact "
            "at those resonances, viscous 1/f slope above")
    return replace(rebuilt, parents=model.parents), note


def state_space(model: Model) -> StateSpace:
    """The state-space realisation of the model (module docstring); hysteretic -> viscous."""
    model, note = viscous_equivalent(model)
    f, g = model.free, model.ground
    m = model.mass[f, f]
    c = model.damping[f, f]
    k = model.stiffness[f, f]
    m_inv = np.linalg.inv(m)
    d0 = -m_inv @ model.mass[f, g]
    c_u = model.damping[f, g] + c @ d0
    k_u = model.stiffness[f, g] + k @ d0
    n = model.n_free
    zero, eye = np.zeros((n, n)), np.eye(n)
    a = np.block([[zero, m_inv], [-k, -c @ m_inv]])
    b = np.block([[-m_inv @ c_u, zero], [c @ m_inv @ c_u - k_u, eye]])
    scale = np.sqrt(np.abs(np.diag(m) * np.diag(k)))
    scale = np.concatenate([np.ones(n), np.where(scale > 0, scale, 1.0)])  # x = S x_scaled
    a = a * scale[None, :] / scale[:, None]
    b = b / scale[:, None]
    # outputs: table = O_f q + O_g u with q = D0 u + r; and q itself
    o_f = model.output[:, f]
    o_g = model.output[:, g]
    c_out = np.block([[o_f, np.zeros((o_f.shape[0], n))], [eye, zero]]) * scale[None, :]
    d_out = np.block([[o_f @ d0 + o_g, np.zeros((o_f.shape[0], n))], [d0, zero]])
    coords = model.free_coordinates
    ground_names = model.coordinates[n:]
    table_names = tuple(f"table.{x}" for x in ("x", "y", "z", "rx", "ry", "rz"))
    return StateSpace(
        a=a, b=b, c=c_out, d=d_out,
        states=tuple(f"r:{x}" for x in coords) + tuple(f"s:{x}" for x in coords),
        inputs=tuple(ground_names) + tuple(f"force:{x}" for x in coords),
        outputs=table_names + tuple(f"q:{x}" for x in coords),
        damping_note=note,
    )


def frequency_response(ss: StateSpace, frequency_hz: np.ndarray) -> np.ndarray:
    """``C (i w - A)^-1 B + D`` on a grid, shape (nfreq, noutputs, ninputs), batched."""
    w = 2 * np.pi * np.asarray(frequency_hz, dtype=float)
    n = ss.a.shape[0]
    resolvent = 1j * w[:, None, None] * np.eye(n) - ss.a
    return ss.c @ np.linalg.solve(resolvent, np.broadcast_to(ss.b, (len(w),) + ss.b.shape)) \
        + ss.d
