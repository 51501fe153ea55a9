"""The solver kernel: omega, dynamic stiffness, first-order eigenproblem, residues,
the batched direct solve and the BLAS-thread guard (one home for each).

Everything the per-model (:mod:`.transmissibility`) and stacked (:mod:`.batch`)
solvers share. Time dependence e^{+i omega t}: ``Z = K + i K'' + i w C - w^2 M``.
"""

from __future__ import annotations

import functools
import sys
from contextlib import AbstractContextManager

import numpy as np

from hamsas_cli.model.assembly import Model

MODAL_CONDITION_LIMIT = 1e6
"""Largest 2-norm condition number of a group's (unit-column) first-order eigenvector
matrix ``V`` for which ``auto`` uses the modal solver.

Measured (benchmarks/bench_solver.py, tests/test_solver.py): the baseline's groups have
cond(V) ~ 1e3 and the modal sum agrees with the direct solve to ~1e-11. Driving the
GAS vertical mode to critical damping (Q -> 0.5, where two poles merge and V becomes
defective) leaves the error at that floor up to cond(V) ~ 3e5 and then grows as
~2.5e-17 cond(V) (2.5e-11 at 9e5, 7e-10 at 3e7, 6e-9 at 2e8). 1e6 therefore keeps the
modal error ~30x inside the 1e-9 target; beyond it the basis is close to defective and
``auto`` uses the direct solve.
"""


def angular_frequency(frequency_hz: np.ndarray) -> np.ndarray:
    """omega = 2 pi f [rad/s] (the one place Hz becomes rad/s)."""
    return 2 * np.pi * np.asarray(frequency_hz, dtype=float)


def dynamic_stiffness_of(mass: np.ndarray, stiffness: np.ndarray, damping: np.ndarray,
                         loss: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """``Z = K + i K'' + i w C - w^2 M`` (e^{+i omega t}): the one home of the formula.

    Parameters
    ----------
    mass, stiffness, damping, loss : ndarray
        ``M`` [kg ...], ``K`` [N/m ...], ``C`` [N s/m ...], ``K''`` [N/m ...] (or blocks of
        them, or their derivatives), all of one shape.
    omega : ndarray
        Angular frequency [rad/s], shaped by the caller to broadcast against them (e.g.
        ``(nfreq, 1, 1)`` for a frequency-first stack).

    Notes
    -----
    Real matrices (the model's own) give their real part ``K - w^2 M`` and imaginary part
    ``K'' + w C`` straight into the result, without the complex temporaries the complex
    expression makes (7x faster on a (600, 7, 8) stack). For finite inputs with ``C`` and
    ``K''`` >= 0 (the model's) these are the same floats, signed zeros included: every term
    the complex products add besides them is a product with an exact zero, and their sums
    start from ``+0``, so that a ``-0`` of ``K`` or ``K''`` comes out ``+0`` (the closing
    ``+ 0.0`` here). With a derivative's negative entries an exact zero may carry the
    other sign, which no sum or product with it sees.
    """
    if any(np.iscomplexobj(a) for a in (mass, stiffness, damping, loss, omega)):
        return stiffness + 1j * loss + 1j * omega * damping - omega**2 * mass
    shape = np.broadcast_shapes(np.shape(mass), np.shape(stiffness), np.shape(damping),
                                np.shape(loss), np.shape(omega))
    out = np.empty(shape, dtype=complex)
    np.subtract(stiffness, np.multiply(omega**2, mass, out=out.real), out=out.real)
    np.add(loss, np.multiply(omega, damping, out=out.imag), out=out.imag)
    out += 0.0  # -0 -> +0, as in the complex sums
    return out


def dynamic_stiffness(model: Model, frequency_hz: np.ndarray) -> np.ndarray:
    """Z(w) = K + i K'' + i w C - w^2 M, shape (nfreq, n, n) complex, over all coordinates."""
    w = angular_frequency(frequency_hz)[:, None, None]
    return dynamic_stiffness_of(model.mass, model.stiffness, model.damping, model.loss, w)


def _is_symmetric(a: np.ndarray) -> bool:
    """Symmetric to rounding (1e-12 of the largest entry)?"""
    return bool(np.abs(a - a.T).max(initial=0.0) <= 1e-12 * np.abs(a).max(initial=0.0))


def _refine_eigenpairs(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray,
                       lam: np.ndarray, shapes: np.ndarray,
                       steps: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Newton steps on ``(K_c + l C + l^2 M) phi = 0``, ``phi_0^H phi = 1``, all pairs at once.

    ``numpy.linalg.eig`` of the first-order matrix ``A`` (which mixes ``M^-1 K`` of the
    94 Hz little pendula with the 30 mHz IP modes in one group) has a backward error
    ~eps ||A||: the low modes' poles and shapes come out with relative errors up to ~3e-11.
    The residual of the second-order problem, computed from the original ``M, C, K_c``,
    is accurate to ~eps |K| |phi| instead, and one Newton step on the bordered system
    (Ruhe's method; quadratic convergence) brings each simple pair to that accuracy: a
    second step changes the baseline's response by < 1e-12 (measured). A step that is
    not finite, or that would move a pole by more than 1e-3 of its distance to the next
    (a nearly defective pair, where Newton can jump to the partner pole), is dropped.

    Parameters
    ----------
    mass, damping, stiffness : (b, n, n) ndarray
        ``M``, ``C``, ``K_c`` of ``b`` groups of the same size (``K_c`` may be complex).
    lam : (b, p) complex ndarray
        Poles [rad/s] from the first-order eigen-decomposition, ``p = 2 n``.
    shapes : (b, n, p) complex ndarray
        Displacement parts of its eigenvectors (any scaling).

    Returns
    -------
    lam, shapes
        Refined poles and unit-norm shapes.
    """
    b, n, p = shapes.shape
    shapes = shapes / np.linalg.norm(shapes, axis=1, keepdims=True)
    lam = lam.copy()
    jacobian = np.zeros((b, p, n + 1, n + 1), complex)
    rhs = np.zeros((b, p, n + 1, 1), complex)
    for _ in range(steps):
        cm, mm = damping @ shapes, mass @ shapes                          # (b, n, p)
        residual = stiffness @ shapes + lam[:, None, :] * cm + lam[:, None, :] ** 2 * mm
        pole = lam[:, :, None, None]
        jacobian[:, :, :n, :n] = (stiffness[:, None] + pole * damping[:, None]
                                  + pole**2 * mass[:, None])
        jacobian[:, :, :n, n] = np.swapaxes(cm + 2 * lam[:, None, :] * mm, 1, 2)
        jacobian[:, :, n, :n] = np.swapaxes(shapes.conj(), 1, 2)
        rhs[:, :, :n, 0] = -np.swapaxes(residual, 1, 2)
        with np.errstate(all="ignore"):
            try:
                step = np.linalg.solve(jacobian, rhs)[..., 0]               # (b, p, n + 1)
            except np.linalg.LinAlgError:
                break
        # Accept a step only if it stays well inside the pole's own neighbourhood: near a
        # double pole (critical damping) Newton could jump to the partner and collapse the
        # basis; there the unrefined pair (error ~ eps cond(V)) is kept.
        gap = np.abs(lam[:, :, None] - lam[:, None, :])
        gap[:, np.arange(p), np.arange(p)] = np.inf
        ok = np.isfinite(step).all(axis=-1) & (np.abs(step[..., n]) < 1e-3 * gap.min(axis=-1))
        shapes = shapes + np.where(ok[:, None, :], np.swapaxes(step[..., :n], 1, 2), 0)
        lam = lam + np.where(ok, step[..., n], 0)
    return lam, shapes / np.linalg.norm(shapes, axis=1, keepdims=True)


def first_order_eig(mass: np.ndarray, damping: np.ndarray, stiffness: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stacked eigen-decomposition of ``A = [[0, I], [-M^-1 K_c, -M^-1 C]]``.

    Parameters
    ----------
    mass, damping, stiffness : (b, n, n) ndarray
        ``M``, ``C``, ``K_c`` of ``b`` groups (or models) of the same size (``K_c`` may be
        complex; a real one keeps ``A`` real, with exact conjugate poles).

    Returns
    -------
    m_inv : (b, n, n) ndarray
        ``M^-1``.
    poles : (b, 2n) complex ndarray
        Eigenvalues of ``A`` [rad/s].
    vectors : (b, 2n, 2n) complex ndarray
        Its eigenvectors (unit columns); the first ``n`` rows are the shapes.
    """
    b, n = mass.shape[0], mass.shape[1]
    m_inv = np.linalg.inv(mass)
    state = np.zeros((b, 2 * n, 2 * n), stiffness.dtype)
    state[:, :n, n:] = np.eye(n)
    state[:, n:, :n] = -m_inv @ stiffness
    state[:, n:, n:] = -m_inv @ damping
    poles, vectors = np.linalg.eig(state)
    return m_inv, poles, vectors


def modal_dual(shapes: np.ndarray, poles: np.ndarray, mass: np.ndarray, damping: np.ndarray
               ) -> np.ndarray:
    """``psi^T = N^-1 Phi^T``, ``N_jk = phi_j^T (C + (p_j + p_k) M) phi_k``: (b, p, n).

    A singular ``N`` leaves its stack entry NaN (the others are solved one by one).
    """
    shapes_t = np.swapaxes(shapes, 1, 2)
    norm = (shapes_t @ damping @ shapes
            + (poles[:, :, None] + poles[:, None, :]) * (shapes_t @ mass @ shapes))
    with np.errstate(all="ignore"):
        try:
            return np.linalg.solve(norm, shapes_t)
        except np.linalg.LinAlgError:  # one singular N in the stack: solve them one by one
            out = np.full(shapes_t.shape, np.nan, complex)
            for i in range(len(norm)):  # only on failure, for the failing stack
                try:
                    out[i] = np.linalg.solve(norm[i], shapes_t[i])
                except np.linalg.LinAlgError:
                    pass
            return out


def residues_and_moments(free: tuple[np.ndarray, np.ndarray, np.ndarray],
                         ground: tuple[np.ndarray, np.ndarray, np.ndarray],
                         m_inv: np.ndarray, out: np.ndarray, poles: np.ndarray,
                         shapes: np.ndarray, psi: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Residues, static coupling and moments of a stack of groups (:func:`modal_form`).

    Parameters
    ----------
    free : tuple of (b, n, n) ndarray
        ``M, C, K_c`` of the groups' free coordinates.
    ground : tuple of (b, n, n_in) ndarray
        ``M_g, C_g, K_g``: their couplings to the ground.
    m_inv : (b, n, n) ndarray
        ``M^-1``.
    out : (b, n_out, n) or (n_out, n) ndarray
        ``O_f`` on the groups' coordinates.
    poles : (b, p) complex ndarray
    shapes : (b, n, p) complex ndarray
    psi : (b, p, n) complex ndarray
        From :func:`modal_dual`.

    Returns
    -------
    residues : (b, p, n_out, n_in) complex ndarray
        ``R_j = -O_f phi_j psi_j^T Z_fg(p_j)``.
    static : (b, n, n_in) ndarray
        ``M^-1 M_g`` (``D = -O_f M^-1 M_g``).
    moments : (b, 2, n_out, n_in) ndarray
        ``m_0 = -O_f a_1``, ``m_1 = -O_f a_2`` of
        ``Z_ff^-1 Z_fg = M^-1 M_g + a_1 / s + a_2 / s^2 + O(s^-3)``.
    """
    mass, damping, stiffness = free
    mass_g, damping_g, stiffness_g = ground
    # psi_j^T Z_fg(lambda_j), (b, p, n_in), and O_f phi_j, (b, n_out, p).
    pole = poles[:, :, None, None]
    z_fg = (stiffness_g[:, None] + pole * damping_g[:, None] + pole**2 * mass_g[:, None])
    response_in = np.einsum("bjk,bjkl->bjl", psi, z_fg)
    response_out = out @ shapes
    residues = -np.swapaxes(response_out, 1, 2)[..., None] * response_in[:, :, None]
    static = m_inv @ mass_g
    a_1 = m_inv @ (damping_g - damping @ static)
    a_2 = m_inv @ (stiffness_g - damping @ (m_inv @ damping_g)
                   + (damping @ (m_inv @ damping) - stiffness) @ static)
    return residues, static, np.stack([-(out @ a_1), -(out @ a_2)], axis=1)


@functools.cache
def _blas_controller(scipy_loaded: bool) -> object:
    """threadpoolctl's controller of the loaded BLAS libraries (made once, and once more
    when scipy's linear algebra has loaded: scipy carries an OpenBLAS of its own, which a
    controller made before it loaded does not know, and would leave on every thread)."""
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def one_blas_thread() -> AbstractContextManager[object]:
    """Run BLAS on one thread while the context lasts (threadpoolctl).

    The products here (and in the fit and the Monte Carlo chunks) are small (~1e6
    multiply-adds); a second OpenBLAS thread gains nothing on them and, on a busy machine,
    costs its wake-up latency on every call: measured 5x slower (2.1 vs 0.44 us per point)
    on a 2-core machine with one core taken by another job. The limit is process-wide
    while it lasts (threadpoolctl's design).
    """
    controller = _blas_controller("scipy.linalg" in sys.modules)
    return controller.limit(limits=1, user_api="blas")  # type: ignore[attr-defined]


def batch_direct_response(matrices: dict[str, np.ndarray], output: np.ndarray, n_free: int,
                          frequency_hz: np.ndarray) -> np.ndarray:
    """``T`` of a stack of models by one stacked linear solve per frequency: (b, nfreq, o, i).

    Non-finite where a model's dynamic stiffness is singular (an undamped mode on a grid
    point).
    """
    w = angular_frequency(np.atleast_1d(frequency_hz))[None, :, None, None]
    f, g = slice(0, n_free), slice(n_free, None)
    kinds = [matrices[k] for k in ("mass", "stiffness", "damping", "loss")]
    z_ff = dynamic_stiffness_of(*(a[:, None, f, f] for a in kinds), w)
    z_fg = dynamic_stiffness_of(*(a[:, None, f, g] for a in kinds), w)
    with np.errstate(all="ignore"):
        try:
            q = -np.linalg.solve(z_ff, z_fg)
        except np.linalg.LinAlgError:
            q = np.full(z_fg.shape, np.nan, complex)
    return output[:, :n_free] @ q + output[:, n_free:]


def _blocks(matrices: dict[str, np.ndarray], n_free: int):
    f, g = slice(0, n_free), slice(n_free, None)
    mass, damping = matrices["mass"], matrices["damping"]
    stiffness = matrices["stiffness"] + 1j * matrices["loss"]
    return ((mass[:, f, f], damping[:, f, f], stiffness[:, f, f]),
            (mass[:, f, g], damping[:, f, g], stiffness[:, f, g]))
