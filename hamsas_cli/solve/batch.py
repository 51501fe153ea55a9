"""Ground-to-table transmissibility of a stack of models at once (Monte Carlo variants).

The same pole-residue form as :func:`hamsas_cli.solve.transmissibility.modal_form` (its
docstring derives
it, hysteretic loss included), computed for ``b`` models in stacked calls, each model's
free coordinates taken as one coupled group (a tolerance study couples them all)::

    T(s) = T(inf) + sum_j R_j / (s - p_j),    R_j = -O_f phi_j psi_j^T Z_fg(p_j),

and, above a model's highest pole, the moment form of
:func:`hamsas_cli.solve.transmissibility.modal_response`
(``T(inf) + m_0/s + m_1/s^2 + sum_j R_j (p_j/s)^2 / (s - p_j)``), which does not cancel.

The eigenpairs come from one stacked ``numpy.linalg.eig`` of the first-order matrices and
one refinement step that uses the computed basis itself as the inverse
(:func:`_refine`): for each pair, the first-order correction of the symmetric
linearisation ``(s B - A') z = 0`` driven by the second-order residual
``r_j = (K_c + p_j C + p_j^2 M) phi_j``::

    [N y]_l = -z_l^T [r_j; 0]   ->   dp_j = y_j,   dphi_j = sum_{k != j} y_k phi_k / (p_j - p_k),

``N = Z^T B Z``. It is Newton's step with the basis as the approximate inverse: one stacked
matrix product instead of a bordered solve per pole (~0.1 ms per 12-DOF model instead of
~0.2 ms), and it brings the response to the per-model solver's to ~1e-13
(tests/test_montecarlo.py). Pairs closer than the correction can resolve (a degenerate
x/y pair of a symmetric variant) are left as a subspace: their mutual term is dropped.

Per model, ``condition`` bounds cond(V) of the eigenvector matrix from above
(:func:`_condition`), to compare with :data:`hamsas_cli.solve.kernel.MODAL_CONDITION_LIMIT`; the
caller solves the models above it with :func:`batch_direct_response` (a stacked
``numpy.linalg.solve``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hamsas_cli.solve.kernel import (
    _blocks,
    angular_frequency,
    first_order_eig,
    modal_dual,
    residues_and_moments,
)


@dataclass(frozen=True)
class BatchModalForm:
    """Pole-residue form of ``b`` models' transmissibilities (``e`` = outputs x inputs).

    Attributes
    ----------
    poles : (b, p) complex ndarray
        [rad/s], ``p = 2 n_free`` per model.
    residues : (b, p, e) complex ndarray
        ``R_j`` flattened over (output, input) [rad/s times the units of T].
    constant : (b, e) complex ndarray
        ``T(inf) = O_g - O_f M^-1 M_g``.
    moments : (b, 2, e) complex ndarray
        ``m_0``, ``m_1`` of the ``1/s`` expansion, from the matrices.
    highest_pole : (b,) float ndarray
        ``max_j |p_j|`` [rad/s]: above it the moment form is used.
    condition : (b,) float ndarray
        Frobenius cond(V) of the first-order eigenvectors, >= the 2-norm one (``inf``:
        singular basis).
    shape : tuple of int
        ``(n_out, n_in)``.
    """

    poles: np.ndarray
    residues: np.ndarray
    constant: np.ndarray
    moments: np.ndarray
    highest_pole: np.ndarray
    condition: np.ndarray
    shape: tuple[int, int]

    def __len__(self) -> int:
        return len(self.poles)

    def take(self, index: np.ndarray | slice) -> BatchModalForm:
        """The forms of a subset of the models."""
        return BatchModalForm(self.poles[index], self.residues[index], self.constant[index],
                              self.moments[index], self.highest_pole[index],
                              self.condition[index], self.shape)


def _refine(mass, damping, stiffness, poles, shapes, dual):
    """One first-order correction of all eigenpairs (see the module docstring)."""
    residual = (stiffness @ shapes + (damping @ shapes) * poles[:, None, :]
                + (mass @ shapes) * poles[:, None, :] ** 2)                       # (b, n, p)
    projected = dual @ residual                           # [k, j] = psi_k^T r_j, (b, p, p)
    p = poles.shape[1]
    gap = poles[:, None, :] - poles[:, :, None]                               # p_j - p_k
    gap[:, np.arange(p), np.arange(p)] = np.inf
    with np.errstate(all="ignore"):
        coefficient = -projected / gap
    # A coefficient that is not small means the pair is (nearly) degenerate: the correction
    # is meaningless there, and any basis of the pair's subspace is as good.
    coefficient = np.where(np.isfinite(coefficient) & (np.abs(coefficient) < 1e-3),
                           coefficient, 0.0)
    step = -np.diagonal(projected, axis1=1, axis2=2)
    poles = poles + np.where(np.isfinite(step), step, 0.0)
    shapes = shapes + shapes @ coefficient
    return poles, shapes / np.linalg.norm(shapes, axis=1, keepdims=True)


def _condition(psi: np.ndarray, poles: np.ndarray, mass: np.ndarray, damping: np.ndarray
               ) -> np.ndarray:
    """Frobenius condition number of the unit-column first-order eigenvector matrix ``V``.

    ``Z = [Phi; Phi Lambda]`` has the inverse ``N^-1 Z^T B = [psi C + Lambda psi M, psi M]``
    (``N`` is diagonal, or block-diagonal on equal poles, so it commutes with
    ``Lambda``), and ``V = Z D^-1`` with ``D_j = |z_j| = sqrt(1 + |p_j|^2)`` (unit shapes):
    ``cond_F(V) = sqrt(2 n) |D Z^-1|_F``, from products already at hand instead of an SVD
    per model. ``cond_2 <= cond_F <= 2 n cond_2``, so comparing it with
    :data:`hamsas_cli.solve.kernel.MODAL_CONDITION_LIMIT` is, if anything, stricter than the
    single-model solver's test; ``inf`` for a non-finite basis.
    """
    psi_m = psi @ mass
    inverse_c = psi @ damping + poles[:, :, None] * psi_m
    scale = 1 + np.abs(poles) ** 2                                               # D_j^2
    with np.errstate(all="ignore"):
        frobenius = np.sqrt((scale * ((np.abs(inverse_c) ** 2).sum(axis=2)
                                      + (np.abs(psi_m) ** 2).sum(axis=2))).sum(axis=1))
        condition = np.sqrt(poles.shape[1]) * frobenius
    return np.where(np.isfinite(condition), condition, np.inf)


def batch_modal_form(matrices: dict[str, np.ndarray], output: np.ndarray, n_free: int
                     ) -> BatchModalForm:
    """Pole-residue forms of a stack of models.

    Parameters
    ----------
    matrices : dict of (b, n, n) float ndarray
        ``mass``, ``damping``, ``stiffness``, ``loss`` of each model over all coordinates
        (free first, then ground), symmetric.
    output : (o, n) float ndarray
        Outputs from the coordinates (the same for every model).
    n_free : int

    Returns
    -------
    BatchModalForm
    """
    free, ground = _blocks(matrices, n_free)
    mass, damping, stiffness = free
    b, n = mass.shape[0], n_free
    out_f, out_g = output[:, :n_free], output[:, n_free:]
    m_inv, poles, vectors = first_order_eig(mass, damping, stiffness)
    shapes = vectors[:, :n] / np.linalg.norm(vectors[:, :n], axis=1, keepdims=True)
    poles, shapes = _refine(mass, damping, stiffness, poles, shapes,
                            modal_dual(shapes, poles, mass, damping))
    psi = modal_dual(shapes, poles, mass, damping)                               # (b, p, n)
    condition = _condition(psi, poles, mass, damping)
    residues, p_static, moments = residues_and_moments(free, ground, m_inv, out_f, poles,
                                                       shapes, psi)
    n_out, n_in = output.shape[0], out_g.shape[1]
    residues = residues.reshape(b, 2 * n, -1)
    constant = (out_g - out_f @ p_static).reshape(b, -1).astype(complex)
    moments = moments.reshape(b, 2, -1)
    return BatchModalForm(poles, residues, constant, moments, np.abs(poles).max(axis=1),
                          condition, (n_out, n_in))


class ResponseEvaluator:
    """Evaluates forms of up to ``max_models`` models on one grid, reusing its buffers.

    ``T = rows^T w`` with complex weights ``w = a + i c`` is computed as one real product
    ``[[X, -Y], [Y, X]] @ [a; c]`` (``X + i Y = rows^T``), element-major, so ``|T|^2`` needs
    no complex arithmetic; the weights ``1 / (i w - p) = conj(d) / |d|^2``,
    ``d = -Re p + i (w - Im p)``, are built in real arithmetic too (numpy's complex
    division is ~3x slower). Above a model's highest pole the moment form of
    :func:`hamsas_cli.solve.transmissibility.modal_response` is used. The buffers are allocated
    once: fresh
    multi-megabyte temporaries per call cost as much as the arithmetic (page faults).
    Keep ``max_models * nfreq`` to a few 1e3 so that they stay in cache.
    """

    def __init__(self, frequency_hz: np.ndarray, max_models: int) -> None:
        self.omega = angular_frequency(np.atleast_1d(frequency_hz))
        self.max_models = max_models
        self._buffers: dict[str, np.ndarray] = {}

    def _buffer(self, name: str, shape: tuple[int, ...]) -> np.ndarray:
        full = (self.max_models, *shape[1:])
        if name not in self._buffers or self._buffers[name].shape != full:
            self._buffers[name] = np.zeros(full)
        return self._buffers[name][:shape[0]]

    def parts(self, form: BatchModalForm) -> np.ndarray:
        """Real parts then imaginary parts of ``T``: (b, 2 e, nfreq), a reused buffer."""
        omega, nf = self.omega, len(self.omega)
        b, p = form.poles.shape
        if b > self.max_models:
            raise ValueError(f"at most {self.max_models} models per call, got {b}")
        above = omega[None, :] > form.highest_pole[:, None]                        # (b, f)
        moments = bool(above.any())  # the moment rows are needed only above a pole
        blocks = [form.residues, form.constant[:, None]] + ([form.moments] if moments else [])
        rows = np.swapaxes(np.concatenate(blocks, axis=1), 1, 2)                 # (b, e, q)
        q = rows.shape[2]
        real_rows = np.ascontiguousarray(
            np.block([[rows.real, -rows.imag], [rows.imag, rows.real]]))         # (b, 2e, 2q)
        weights = self._buffer(f"weights{q}", (b, 2 * q, nf))
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            if moments:  # the moment form somewhere: complex weights (not the usual case)
                w = 1.0 / (1j * omega[None, None, :] - form.poles[:, :, None])       # (b, p, f)
                inv_s = np.where(above, 1.0 / (1j * omega[None, :]), 0.0)[:, None, :]
                w *= np.where(above[:, None, :], (form.poles[:, :, None] * inv_s) ** 2, 1.0)
                w = np.concatenate([w, np.ones_like(inv_s), inv_s, inv_s**2], axis=1)
                weights[:, :q], weights[:, q:] = w.real, w.imag
            else:
                # a + i c = 1 / (i w - p): with n = -1 / |i w - p|^2, a = Re p n and
                # c = (w - Im p) n.
                im = self._buffer("im", (b, p, nf))
                norm = self._buffer("norm", (b, p, nf))
                np.subtract(omega[None, None, :], form.poles.imag[:, :, None], out=im)
                np.multiply(im, im, out=norm)
                np.add(norm, (form.poles.real**2)[:, :, None], out=norm)
                np.divide(-1.0, norm, out=norm)
                np.multiply(norm, form.poles.real[:, :, None], out=weights[:, :p])
                np.multiply(norm, im, out=weights[:, q:q + p])
                weights[:, p] = 1.0
                weights[:, q + p] = 0.0
        out = self._buffer("parts", (b, real_rows.shape[1], nf))
        return np.matmul(real_rows, weights, out=out)

    def abs2(self, form: BatchModalForm) -> np.ndarray:
        """``|T|^2``, element-major: (b, o, i, nfreq) float, a reused buffer."""
        parts = self.parts(form)
        b, e = len(form), parts.shape[1] // 2
        out = self._buffer("abs2", (b, e, len(self.omega)))
        np.multiply(parts[:, :e], parts[:, :e], out=out)
        square = self._buffer("square", (b, e, len(self.omega)))
        np.multiply(parts[:, e:], parts[:, e:], out=square)
        out += square
        return out.reshape(b, *form.shape, -1)


def batch_modal_response(form: BatchModalForm, frequency_hz: np.ndarray) -> np.ndarray:
    """Evaluate the forms on one grid: (b, nfreq, o, i) complex (:class:`ResponseEvaluator`)."""
    parts = ResponseEvaluator(frequency_hz, len(form)).parts(form)
    e = parts.shape[1] // 2
    values = parts[:, :e] + 1j * parts[:, e:]
    return np.moveaxis(values, 2, 1).reshape(len(form), -1, *form.shape)


