"""Ground-to-table transmissibility of a :class:`~hamsas_cli.model.Model`.

With the ground prescribed, the free coordinates obey (time dependence e^{+i omega t},
so a lag has negative phase, as in python-control, scipy.signal and LIGO's DTT)::

    Z_ff(w) q_f = -Z_fg(w) x_g,    Z = K + i K'' + i w C - w^2 M,

and the table's motion is ``y = O_f q_f + O_g x_g`` (``O`` the model's output map),
so ``T(w) = O_f (-Z_ff^-1 Z_fg) + O_g``. For the full model ``O_f`` selects the
table rows and ``O_g = 0``: ``T = -(Z_ff^-1 Z_fg)[table rows]`` (docs/model.md).

Two solvers compute it:

``direct``
    One batched ``numpy.linalg.solve`` of the ``(nfreq, n_free, n_free)`` stack.
    Backward stable at every frequency; ~8 us per point for the 12-DOF model.
``modal``
    One eigen-decomposition per coupled group of coordinates, refined
    (:func:`modal_form`, ~1 ms), then ``T`` as a pole-residue sum evaluated as one matrix
    product per chunk of frequencies (:func:`modal_response`); ~0.3 us per point.
    Agrees with ``direct`` to ~1e-11 relative, on resonance too (tests/test_solver.py).

``auto`` (the default) takes ``modal`` unless the eigenvector basis is ill-conditioned
(:data:`MODAL_CONDITION_LIMIT`), and ``direct`` then; ``Transmissibility.solver`` says
which ran. The choice depends on the model only, never on the grid, so the same model
gives the same numbers on any grid. Timings: benchmarks/bench_solver.py.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any, Literal, get_args

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import HamsasWarning, ModelError
from hamsas_cli.model.assembly import (
    Model,
    check_static_stability,
    coupled_groups,
    driven_coordinates,
)
from hamsas_cli.model.support import support_factor, support_factors
from hamsas_cli.solve.features import half_power_band
from hamsas_cli.solve.kernel import (
    MODAL_CONDITION_LIMIT,
    _is_symmetric,
    _refine_eigenpairs,
    angular_frequency,
    batch_direct_response,
    dynamic_stiffness,
    dynamic_stiffness_of,
    first_order_eig,
    modal_dual,
    one_blas_thread,
    residues_and_moments,
)
from hamsas_cli.solve.modes import modes

Solver = Literal["auto", "modal", "direct"]
"""How :func:`transmissibility` solves: ``auto`` picks ``modal`` or ``direct`` per model."""

SOLVERS: tuple[str, ...] = get_args(Solver)


CHUNK_POINTS = 4096
"""Frequencies per block of the modal evaluation: bounds the temporaries to
``~(3 n_free + 3 G + 1) * chunk`` complex numbers (~5 MB for the 12-DOF model),
whatever the grid length."""

UNDAMPED_DAMPING = 1e-12
"""A pole with ``|Re p| <= UNDAMPED_DAMPING |p|`` is undamped (Q > 5e11): what rounding
leaves of a lossless mode (measured ~1e-25 on the baseline with every Q = inf)."""

UNDAMPED_RTOL = 1e-9
"""A grid frequency within this relative distance of an undamped pole lies *on* it.

There ``|T|`` is ~1/(2 x distance) times the mode's static response (> 5e8), and it is set
by the rounding of the pole (relative ~1e-13 after refinement): the direct and the modal
solve then disagree by up to 1e-4 relative, and the exact answer is the infinity of the
lossless idealisation. Such a point is refused (:func:`undamped_on_grid`), in every
solve: :func:`transmissibility`, the sweeps and the Monte Carlo."""

DIRECT_WORKING_COPIES = 2.5
"""Peak of the direct solve, in complex ``(nfreq, n_free, n_free)`` arrays: building
``Z_ff`` holds ``K + i K'' + i w C``, ``w^2 M`` (real: half a copy) and their difference at
once (tracemalloc on the baseline: 5770 B per point = 2.5 x 16 x 12^2; tests/test_memory.py).
"""


def log_grid(fmin_hz: float, fmax_hz: float, points: int) -> np.ndarray:
    """Log-spaced frequency grid [Hz], both ends included."""
    return np.geomspace(fmin_hz, fmax_hz, points)


@dataclass(frozen=True)
class Transmissibility:
    """Ground-to-table transmissibility on a frequency grid.

    Attributes
    ----------
    frequency_hz : (nfreq,) float ndarray
        Frequency [Hz].
    values : (nfreq, 6, 6) complex ndarray
        ``values[k, i, j]`` = table DOF ``i`` per ground DOF ``j`` at ``frequency_hz[k]``
        [m/m for translations, rad/rad for rotations; no mixed pairs are non-zero in the
        decoupled model]. Time dependence e^{+i omega t}.
    outputs, inputs : tuple of str
        DOF names of the rows (table) and columns (ground), both ``x y z rx ry rz``.
    solver : str
        How it was computed: ``"modal"`` or ``"direct"``.
    """

    frequency_hz: np.ndarray
    values: np.ndarray
    outputs: tuple[str, ...] = dofs.TABLE_DOFS
    inputs: tuple[str, ...] = dofs.TABLE_DOFS
    solver: str = "direct"

    def element(self, output: str, input: str | None = None) -> np.ndarray:
        """One element ``T[output, input]`` (the diagonal one if ``input`` is None)."""
        i = self.outputs.index(output)
        j = self.inputs.index(output if input is None else input)
        return self.values[:, i, j]


@dataclass(frozen=True)
class ModalForm:
    """Pole-residue form of a model's ground-to-table transmissibility, per coupled group.

    ``T(s) = O_g + sum_g [D_g + sum_{j in g} R_j / (s - p_j)]`` exactly, for
    ``s = i omega``, ``omega >= 0`` (:func:`modal_form` derives it). Shapes: ``p`` poles,
    ``G`` coupled groups of free coordinates, ``o`` outputs, ``i`` inputs.

    Attributes
    ----------
    poles : (p,) complex ndarray
        ``p_j`` [rad/s]: the eigenvalues of the first-order form, ``2 n_free`` of them,
        group after group.
    residues : (p, o, i) complex ndarray
        ``R_j`` [rad/s, times the units of T].
    pole_group : (p,) int ndarray
        The group each pole belongs to.
    offset : (o, i) float ndarray
        ``O_g``: ground motion passed straight to the outputs (zero for the table).
    feedthrough : (G, o, i) complex ndarray
        ``D_g = -O_f M^-1 M_fg`` on the group's coordinates: ``T(inf) = O_g + sum_g D_g``
        (the wands' saturation plateau).
    moments : (G, 2, o, i) complex ndarray
        ``m_0 = sum_j R_j`` [rad/s] and ``m_1 = sum_j p_j R_j`` [rad^2/s^2] of each group,
        computed from the matrices (not from the residues): the next terms of
        ``D_g + m_0/s + m_1/s^2 + O(s^-3)``.
    condition : float
        Largest cond(V) (2-norm, unit eigenvector columns) of the first-order eigenvector
        matrices of the groups; ``inf`` if a basis is singular or the matrices are not
        symmetric.
    """

    poles: np.ndarray
    residues: np.ndarray
    pole_group: np.ndarray
    offset: np.ndarray
    feedthrough: np.ndarray
    moments: np.ndarray
    condition: float


def modal_form(model: Model) -> ModalForm:
    r"""Eigen-decompose the model once: poles, residues and exact asymptotes of ``T``.

    Each group of coupled free coordinates (:func:`hamsas_cli.model.assembly.coupled_groups`;
    couplings below 1e-12 of the diagonal are the assembly's rounding residue and are
    dropped there) is decomposed on its own, so structurally decoupled DOFs stay exactly
    decoupled and the degenerate x and y modes do not mix.

    For a group with mass ``M``, damping ``C``, complex stiffness ``K_c = K + i K''`` (all
    symmetric: energy terms) and ground couplings ``M_g, C_g, K_g`` (its rows of the
    ``fg`` blocks), the quadratic eigenproblem ``(K_c + l C + l^2 M) phi = 0`` has ``2n``
    poles ``lambda_j`` with shapes ``phi_j`` (from ``numpy.linalg.eig`` of the first-order
    matrix ``A = [[0, I], [-M^-1 K_c, -M^-1 C]]``, then refined by
    :func:`_refine_eigenpairs`). With the symmetric linearisation
    ``(s B - A') z = 0``, ``A' = [[-K_c, 0], [0, M]]``, ``B = [[C, M], [M, 0]]``,
    ``z_j = [phi_j; lambda_j phi_j]`` and ``N = Z^T B Z``
    (``N_jk = phi_j^T (C + (lambda_j + lambda_k) M) phi_k``, diagonal for distinct poles)::

        Z_ff(s)^-1 = (K_c + s C + s^2 M)^-1 = sum_j phi_j psi_j^T / (s - lambda_j),
        psi^T = N^-1 Phi^T,

    with ``sum_j phi_j psi_j^T = 0`` and ``sum_j lambda_j phi_j psi_j^T = M^-1`` (the
    first two Markov parameters). The ground enters through ``Z_fg(s) = K_g + s C_g +
    s^2 M_g``, a polynomial: dividing it by ``s - lambda_j`` (``s/(s-l) = 1 + l/(s-l)``,
    ``s^2/(s-l) = s + l + l^2/(s-l)``) and using those two sums leaves a proper rational
    function::

        T_g(s) = D_g + sum_j R_j / (s - lambda_j),
        R_j = -O_f phi_j psi_j^T Z_fg(lambda_j),   D_g = -O_f M^-1 M_g.

    **Hysteretic damping.** ``K''`` is a constant loss stiffness for ``omega >= 0``, so
    ``K_c = K + i K''`` is a constant complex symmetric matrix and ``Z_ff(s)`` is still a
    quadratic matrix polynomial in ``s``: the modal form above is exact on
    ``s = i omega``, ``omega >= 0``, with complex poles that no longer come in conjugate
    pairs (a lightly damped pair becomes ``+-i w0 sqrt(1 + i/Q)``, one of them in the
    right half plane: the known non-causality of a frequency-independent loss angle,
    harmless for a frequency response). The physical response at ``omega < 0`` is the
    conjugate (``K - i K''``); neither this form nor the direct solve gives that there.

    The exact ``D_g``, ``m_0``, ``m_1`` (from the ``1/s`` expansion of ``Z_ff^-1 Z_fg``)
    let :func:`modal_response` avoid the cancellation of the plain sum far above a
    group's poles.

    Parameters
    ----------
    model : Model
        The assembled (possibly frozen) model.

    Returns
    -------
    ModalForm
    """
    out_f = model.output[:, model.free]
    offset = model.output[:, model.ground]
    ground = np.arange(model.n_free, len(model.coordinates))
    matrices = (model.mass, model.damping, model.stiffness, model.loss)
    symmetric = all(_is_symmetric(a) for a in matrices)
    if symmetric:
        matrices = tuple((a + a.T) / 2 for a in matrices)
    mass_all, damping_all, stiffness_all, loss_all = matrices
    complex_stiffness = stiffness_all + 1j * loss_all
    groups = coupled_groups(model)
    n_groups = len(groups)
    feedthrough = np.zeros((n_groups, *offset.shape), complex)
    moments = np.zeros((n_groups, 2, *offset.shape), complex)
    poles: list[np.ndarray] = [np.empty(0)] * n_groups
    residues: list[np.ndarray] = [np.empty(0)] * n_groups
    condition = 0.0 if symmetric else math.inf
    # Groups of the same size (and the same kind: lossless ones keep a real A, exact
    # conjugate poles) are decomposed together, stacked on a leading axis.
    lossy = [bool(loss_all[group].any()) for group in groups]
    for n, kind in sorted({(len(group), lossy[g]) for g, group in enumerate(groups)}):
        members = [g for g, group in enumerate(groups) if (len(group), lossy[g]) == (n, kind)]
        idx = np.array([groups[g] for g in members])                      # (b, n)
        ff = (idx[:, :, None], idx[:, None, :])
        fg = (idx[:, :, None], ground[None, None, :])
        stiffness_kind = complex_stiffness if kind else stiffness_all
        mass, damping, stiffness = mass_all[ff], damping_all[ff], stiffness_kind[ff]
        mass_g, damping_g, stiffness_g = mass_all[fg], damping_all[fg], stiffness_kind[fg]
        out = np.swapaxes(out_f[:, idx], 0, 1)                            # (b, n_out, n)
        m_inv, lam, vectors = first_order_eig(mass, damping, stiffness)
        with np.errstate(all="ignore"):
            cond = np.linalg.cond(vectors)
        lam, shapes = _refine_eigenpairs(mass, damping, stiffness, lam, vectors[:, :n])
        psi = modal_dual(shapes, lam, mass, damping)                       # (b, 2n, n)
        cond = np.where(np.isfinite(psi).all(axis=(1, 2)) & np.isfinite(cond), cond, np.inf)
        condition = max(condition, float(cond.max()))
        group_residues, p, group_moments = residues_and_moments(
            (mass, damping, stiffness), (mass_g, damping_g, stiffness_g), m_inv, out,
            lam, shapes, psi)
        for k, g in enumerate(members):
            poles[g], residues[g] = lam[k], group_residues[k]
            feedthrough[g] = -out[k] @ p[k]
            moments[g] = group_moments[k]
    pole_group = np.concatenate([np.full(len(p), g) for g, p in enumerate(poles)])
    return ModalForm(np.concatenate(poles), np.concatenate(residues), pole_group, offset,
                     feedthrough, moments, condition)


def undamped_on_grid(poles: np.ndarray, frequency_hz: np.ndarray) -> np.ndarray:
    """The grid frequency [Hz] each undamped pole lies on (:data:`UNDAMPED_RTOL`), else NaN.

    The one check of "a grid point on an undamped mode", shared by every solver path (a
    stacked solve computes its poles with other rounding than the per-model one, so a
    test for an exactly infinite response would miss it there).

    Parameters
    ----------
    poles : (...) complex ndarray
        Poles [rad/s] (any shape: one model's, or ``(b, p)`` of a stack).
    frequency_hz : (nfreq,) float array_like
        The grid [Hz], in any order.

    Returns
    -------
    (...) float ndarray
        Same shape as ``poles``: NaN for a damped pole or one off the grid.
    """
    f = np.sort(np.ravel(np.asarray(frequency_hz, dtype=float)))
    p = np.asarray(poles)
    target = np.abs(p.imag) / (2 * np.pi)
    if not f.size:
        return np.full(p.shape, np.nan)
    k = np.searchsorted(f, target)
    below, above = f[np.clip(k - 1, 0, f.size - 1)], f[np.clip(k, 0, f.size - 1)]
    nearest = np.where(np.abs(above - target) < np.abs(below - target), above, below)
    hit = ((np.abs(p.real) <= UNDAMPED_DAMPING * np.abs(p))
           & (np.abs(nearest - target) <= UNDAMPED_RTOL * target))
    return np.where(hit, nearest, np.nan)


def modal_response(form: ModalForm, frequency_hz: np.ndarray,
                   chunk: int = CHUNK_POINTS) -> np.ndarray:
    """Evaluate a :class:`ModalForm` on a grid, one matrix product per chunk of points.

    For each group two forms of the same rational function are used, each where it does
    not cancel (``p_j`` the group's poles, ``s = 2 pi i f``)::

        up to the group's highest pole:  T_g = D_g + sum_j R_j / (s - p_j)
        above it, |s| > max |p_j|:       T_g = D_g + m_0/s + m_1/s^2
                                              + sum_j R_j (p_j/s)^2 / (s - p_j)

    Far above the poles the response falls onto the plateau ``D`` as ``m_1/s^2`` while
    the plain terms stay ~``R_j/s``: they cancel, and the plain sum loses digits in
    proportion to ``|s|`` (measured on the baseline: 2e-12 at 10 kHz, 2e-9 at 10 MHz).
    With ``m_0, m_1`` taken from the matrices the remainder decays as ``s^-3`` and has
    no cancellation (a few ulps at any frequency). At and below the poles the plain sum
    is accurate: ``T(0) = D - sum_j R_j/p_j`` equals the static solve to ~1e-12.
    Per chunk of frequencies it is one product ``[weights | coefficients] @ [residues;
    constants]``.

    Parameters
    ----------
    form : ModalForm
        From :func:`modal_form`.
    frequency_hz : (nfreq,) float array_like
        Frequencies [Hz], >= 0 (see :func:`modal_form` on hysteretic damping).
    chunk : int
        Frequencies per block: bounds the temporaries to ``~2 (p + G) chunk`` complex
        numbers.

    Returns
    -------
    (nfreq, o, i) complex ndarray
        ``T`` at each frequency, stored element-major (a transposed view: each element's
        response is contiguous over frequency, as python-control stores it).

    Raises
    ------
    ModelError
        If a frequency falls exactly on a lossless pole.
    """
    omega = angular_frequency(np.atleast_1d(frequency_hz))
    n_groups = len(form.feedthrough)
    n_out, n_in = form.offset.shape
    # Groups in order of their highest pole: the groups a frequency is above are then a
    # prefix of them, and so are their poles.
    high = np.array([np.abs(form.poles[form.pole_group == g]).max() for g in range(n_groups)])
    order = np.argsort(high, kind="stable")
    high = high[order]
    poles = np.concatenate([np.flatnonzero(form.pole_group == g) for g in order])
    prefix = np.concatenate([[0], np.cumsum(np.bincount(form.pole_group)[order])])
    lam = form.poles[poles]
    n_poles = len(lam)
    # Rows: the residues; T(inf); m_0 and m_1 of each group.
    rows = np.concatenate([
        form.residues[poles].reshape(n_poles, -1),
        (form.offset + form.feedthrough.sum(axis=0)).reshape(1, -1),
        form.moments[order, 0].reshape(n_groups, -1),
        form.moments[order, 1].reshape(n_groups, -1),
    ])
    # Only the elements some row touches: the decoupled groups leave most of T exactly 0.
    used = np.flatnonzero((rows != 0).any(axis=0))
    rows = rows[:, used]
    # Element-major storage (each element's response contiguous over frequency, as
    # python-control stores it): only the used rows are written, and the others stay
    # untouched zero pages.
    result = np.zeros((n_out * n_in, len(omega)), complex)
    lam_sq = lam**2
    # The weights are built transposed, (terms, points): every write below is contiguous.
    weights = np.zeros((len(rows), min(chunk, len(omega))), complex)
    weights[n_poles] = 1.0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"), one_blas_thread():
        for start in range(0, len(omega), chunk):
            w = omega[start:start + chunk]
            m = weights[:, :len(w)]
            np.divide(1.0, 1j * w - lam[:, None], out=m[:n_poles])
            above = w > high[:, None]                                   # (G, chunk)
            m[n_poles + 1:n_poles + 1 + n_groups] = np.where(above, -1j / w, 0.0)
            m[n_poles + 1 + n_groups:] = np.where(above, -1.0 / w**2, 0.0)
            # Pole weights times (p/s)^2 for the groups each point is above: per distinct
            # number of such groups in the chunk (a loop over <= G + 1 values).
            count = above.sum(axis=0)
            for k in np.unique(count[count > 0]):
                points = _points(count == k)
                end = prefix[k]
                m[:end, points] *= lam_sq[:end, None] * (-1.0 / w[points] ** 2)
            product = rows.T @ m
            if not np.isfinite(product).all():
                bad = start + int(np.flatnonzero(~np.isfinite(product).all(axis=0))[0])
                pole = lam[np.argmin(np.abs(1j * omega[bad] - lam))]
                raise SingularPoint(
                    float(omega[bad] / (2 * np.pi)),
                    f"the dynamic stiffness is singular at {omega[bad] / (2 * np.pi):.9g} Hz:"
                    " the grid point falls on the undamped mode at "
                    f"{abs(pole.imag) / (2 * np.pi):.9g} Hz; move the grid (--points, "
                    "--fmin, --fmax) or give that element a finite quality_factor")
            result[used, start:start + chunk] = product
    return result.T.reshape(len(omega), n_out, n_in)


def _points(mask: np.ndarray) -> slice | np.ndarray | None:
    """Where ``mask`` holds: None, a slice when contiguous (a sorted grid), else indices."""
    where = np.flatnonzero(mask)
    if where.size == 0:
        return None
    if where[-1] - where[0] + 1 == where.size:
        return slice(int(where[0]), int(where[-1]) + 1)
    return where


def direct_response(model: Model, frequency_hz: np.ndarray) -> np.ndarray:
    """``T`` from one batched solve of ``Z_ff q = -Z_fg`` per frequency (no Python loop).

    Returns
    -------
    (nfreq, 6, 6) complex ndarray

    Raises
    ------
    ModelError
        If a grid point falls exactly on an undamped mode (singular ``Z_ff``).
    """

    f = np.asarray(frequency_hz, dtype=float)
    matrices = {name: getattr(model, name)[None]
                for name in ("mass", "damping", "stiffness", "loss")}
    values = batch_direct_response(matrices, model.output, model.n_free, f)[0]
    if not np.all(np.isfinite(values)):
        z_ff = dynamic_stiffness(model, f)[:, model.free, model.free]
        cond = np.linalg.cond(z_ff)
        worst = int(np.argmax(np.where(np.isfinite(cond), cond, np.inf)))
        raise singular_point_error(model, float(f[worst]))
    return values


def resonance_points(model: Model) -> np.ndarray:
    """Frequencies [Hz] on every resonance, where a solver is hardest: the undamped
    eigenfrequencies (a peak of Q = 5e4 lies within 1/(8 Q^2) = 5e-11 of one), the damped
    ones |Im p| / 2 pi, and the half-power points f0 (1 +- 1/(2Q)). For accuracy checks."""
    found = [m for m in modes(model) if np.isfinite(m.quality_factor)]
    f0 = np.array([m.frequency_hz for m in found])
    q = np.array([m.quality_factor for m in found])
    poles = modal_form(model).poles
    # An undamped pole has no height to show, and a grid point on it is refused.
    poles = poles[np.abs(poles.real) > UNDAMPED_DAMPING * np.abs(poles)]
    damped = np.abs(poles.imag) / (2 * np.pi)
    low, high = half_power_band(f0, q)
    return np.concatenate([f0, damped, high, low])


def plotting_grid(model: Model, frequency_hz: np.ndarray) -> np.ndarray:
    """``frequency_hz`` with the model's resonances and half-power points inside its range
    added (sorted, unique): a curve drawn on it shows every peak at its height, whatever
    the grid (a Q = 2e4 line is narrower than a step of a 3000-point grid); a support
    frame's resonance and half-power points too (no mode of the model's)."""
    f = np.asarray(frequency_hz, dtype=float)
    frame = [point for s in model.support
             for f0 in (s.frequency_hz,) + ((s.second_mode.frequency_hz,) if s.second_mode
                                            else ())
             for point in (f0, *half_power_band(f0, s.quality_factor))]
    extra = np.concatenate([resonance_points(model), frame])
    extra = extra[(extra > f[0]) & (extra < f[-1])]
    return np.union1d(f, extra)


def off_resonance(model: Model, frequency_hz: np.ndarray) -> np.ndarray:
    """Which frequencies lie farther than 3 half-widths (3 f0 / 2Q, at least 1 %) from every
    mode (bool, same shape)."""
    f = np.asarray(frequency_hz, dtype=float)
    found = modes(model)
    f0 = np.array([m.frequency_hz for m in found])
    width = np.maximum(1.5 / np.array([m.quality_factor for m in found]), 0.01)
    return np.all(np.abs(f[:, None] / f0[None, :] - 1) > width, axis=1)


class SingularPoint(ModelError):
    """A grid point on an undamped pole, found by :func:`modal_response` (which has no
    model to name the mode: :func:`transmissibility` re-raises it with the mode)."""

    def __init__(self, frequency_hz: float, message: str) -> None:
        super().__init__(message)
        self.frequency_hz = frequency_hz


def singular_point_error(model: Model, frequency_hz: float) -> ModelError:
    """The error for a grid point on an undamped mode, naming the mode."""
    with warnings.catch_warnings():  # a mode without Q: this error names it already
        warnings.simplefilter("ignore", HamsasWarning)
        mode = min(modes(model), key=lambda m: abs(m.frequency_hz - frequency_hz))
    q = "undefined" if math.isnan(mode.quality_factor) else f"= {mode.quality_factor:g}"
    return ModelError(
        f"the dynamic stiffness is singular at {frequency_hz:.9g} Hz: the grid point falls on "
        f"the undamped mode at {mode.frequency_hz:.9g} Hz ({mode.dominant_dof}, Q {q}); "
        "move the grid (--points, --fmin, --fmax) or give that element a finite "
        "quality_factor"
    )


def transmissibility(model: Model, frequency_hz: np.ndarray,
                     solver: Solver = "auto") -> Transmissibility:
    """Ground-to-table transmissibility ``T(f)``, batched over frequency (no Python loop).

    Parameters
    ----------
    model : Model
        The assembled (possibly frozen) model.
    frequency_hz : (nfreq,) float array_like
        Frequencies [Hz], >= 0.
    solver : {"auto", "modal", "direct"}
        ``modal``: pole-residue sum (:func:`modal_form`, :func:`modal_response`), ~50x
        faster than ``direct``, a batched linear solve per frequency; ``auto``:
        ``modal`` unless a group's eigenvector basis has
        cond(V) > :data:`MODAL_CONDITION_LIMIT`. The two agree to ~1e-11 relative, on
        and off resonance (Q up to 5e4), for the baseline (tests/test_solver.py).

    Returns
    -------
    Transmissibility
        ``values`` (nfreq, 6, 6) complex, each ground column times the support frame's
        ``S_j`` (:func:`supported`); ``solver`` says which one ran.

    Raises
    ------
    ModelError
        If a grid point falls exactly on an undamped mode (singular ``Z_ff``), or
        ``solver`` is not one of the three.
    """
    if solver not in SOLVERS:
        raise ModelError(f"solver must be one of {', '.join(SOLVERS)}; got {solver!r}")
    f = np.asarray(frequency_hz, dtype=float)
    check_static_stability(model)
    form = modal_form(model)  # ~1 ms: its poles say whether a grid point is on a mode
    on_mode = undamped_on_grid(form.poles, f)
    if np.isfinite(on_mode).any():
        raise singular_point_error(model, float(on_mode[np.isfinite(on_mode)][0]))
    if solver != "direct":
        if solver == "modal" and not math.isfinite(form.condition):
            raise ModelError(
                "the modal solver needs a complete eigenvector basis, and this model's is "
                "singular (two poles merged: a critically damped or free mode, or "
                "non-symmetric matrices); use solver='direct' or 'auto'")
        if solver == "modal" or form.condition <= MODAL_CONDITION_LIMIT:
            try:
                values = modal_response(form, f)
            except SingularPoint as exc:  # the same message as the direct solve's
                raise singular_point_error(model, exc.frequency_hz) from None
            return Transmissibility(f, supported(model, f, values), solver="modal")
    return Transmissibility(f, supported(model, f, direct_response(model, f)), solver="direct")


def supported(model: Model, frequency_hz: np.ndarray, values: np.ndarray) -> np.ndarray:
    """``values`` (``(nfreq, 6, 6)`` or a stack ``(..., nfreq, 6, 6)``) with each ground
    column ``j`` multiplied by the support frame's ``S_j`` (:mod:`hamsas_cli.model.support`);
    ``values`` itself without a frame resonance."""
    if not model.support:
        return values
    return values * support_factors(model.support, frequency_hz)[:, None, :]


def transmissibility_memory_bytes(model: Model, n_points: int, solver: Solver = "auto",
                                  results: int = 1) -> int:
    """Peak memory [bytes] of :func:`transmissibility` on ``n_points`` frequencies.

    ``results`` complex ``(nfreq, o, i)`` results alive at once (the one being computed
    included: a command that keeps every IP variant's passes their number), the grid and
    its angular frequencies, plus the solver's working set: for ``modal`` the temporaries
    of one chunk of :data:`CHUNK_POINTS` frequencies (a few MB, whatever the grid), for
    ``direct`` :data:`DIRECT_WORKING_COPIES` complex ``(nfreq, n_free, n_free)`` arrays.
    ``auto`` is estimated for the solver it will pick (the modal form, ~1 ms, says which).
    Allocated bytes, as tracemalloc counts them: within a factor 2 of the measured peak
    (tests/test_memory.py), and above the resident size (the modal result's unused
    elements stay untouched zero pages).

    Parameters
    ----------
    model : Model
        The assembled model.
    n_points : int
        Frequencies of the grid.
    solver : {"auto", "modal", "direct"}
    results : int
        Results of ``n_points`` frequencies held at once (>= 1).
    """
    form = modal_form(model)
    n_out, n_in = form.offset.shape
    modal = solver == "modal" or (solver == "auto" and form.condition <= MODAL_CONDITION_LIMIT)
    points = int(n_points)
    result = points * n_out * n_in * 16
    if modal:
        rows = len(form.poles) + 2 * len(form.feedthrough) + 1
        working = (2 * rows + n_out * n_in) * min(points, CHUNK_POINTS) * 16
    else:
        working = int(DIRECT_WORKING_COPIES * points * model.n_free**2 * 16)
    return max(int(results), 1) * result + working + points * 16


def ground_response(model: Model, frequency_hz: np.ndarray, dof: str) -> np.ndarray:
    """Table motion per unit ground motion in ``dof`` alone: column ``dof`` of the
    transmissibility, ``(nfreq, 6)`` complex [m/m, rad/m, ...].

    Solves only the coupled groups of free coordinates the ground DOF drives (the
    decoupled model's 3 x 3 or 1 x 1 blocks), batched over frequency; equal to
    ``transmissibility(model, f).values[:, :, j]`` (tests/test_fit_effects.py), the
    support frame's ``S_j`` included.
    """
    f = np.asarray(frequency_hz, dtype=float)
    j = model.n_free + dofs.TABLE_DOFS.index(dof)
    kinds = (model.mass, model.stiffness, model.damping, model.loss)
    s = driven_coordinates(kinds, model.n_free, j)
    out = np.zeros((len(f), len(dofs.TABLE_DOFS)), dtype=complex)
    out += model.output[:, j]
    frame = support_factor(model.support, f, dof)[:, None]
    if not len(s):
        return out * frame
    w = angular_frequency(f)[:, None, None]

    def z(rows: Any, cols: Any) -> np.ndarray:
        ix = np.ix_(rows, cols)
        return dynamic_stiffness_of(*(a[ix] for a in kinds), w)

    with np.errstate(all="ignore"):
        q = -np.linalg.solve(z(s, s), z(s, [j]))[..., 0]
    return (out + q @ model.output[:, s].T) * frame
