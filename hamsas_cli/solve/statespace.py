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

This is exact for viscous damping. Hysteretic loss ``K''`` (``Z = K + i K'' + ...`` at every
``omega > 0``) has no finite real realisation: it is not causal. It is replaced by the
causal, passive ``K'' h(s)`` with a generalised Maxwell (Prony) series

    h(s) = g_0 + mu s^2 + sum_j g_j s tau_j / (1 + s tau_j),   g_j >= 0, mu >= 0,

fitted so that the ground-to-table transmissibility matches the direct (hysteretic) solve
over a band (:func:`fit_loss`, docs/model.md "State space"). ``g_0 K''`` and ``mu K''`` go
into the stiffness and mass; each branch ``j`` adds, along each eigen-direction
``K'' = sum_i lambda_i v_i v_i^T``, one internal coordinate ``z_ij`` (a spring
``g_j lambda_i`` in series with a dashpot ``g_j lambda_i tau_j``):

    tau_j z_ij' = v_i . q - z_ij,   force on q: -g_j lambda_i v_i (v_i . q - z_ij).

The error left is measured against the direct solve and carried by the result
(:class:`Approximation`); the issue's target (0.5 dB, 3 deg on the baseline over
0.01-100 Hz) is not reachable by any passive causal ``h`` (docs/model.md).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np

from hamsas_cli.dofs import TABLE_DOFS
from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import Model, assemble_terms
from hamsas_cli.solve.modes import modes
from hamsas_cli.solve.transmissibility import transmissibility
from hamsas_cli.units import DB_PER_NEPER

if TYPE_CHECKING:
    import control

DEFAULT_BAND_HZ: tuple[float, float] = (0.01, 100.0)
"""Band [Hz] over which the hysteretic loss is fitted and the error measured."""

TARGET_DB = 0.5
TARGET_DEG = 3.0
"""The accuracy asked of the fit (issue 11): |20 log10 |T_ss/T|| [dB] and |arg(T_ss/T)| [deg].
The fit minimises the larger of the two ratios to these; ``branches=None`` stops at the
fewest branches that meet them, or else that come within :data:`BRANCH_SLACK` of the best."""

SIGNIFICANT = 1e-10
"""Entries of T below this (-200 dB; rounding residue of decoupled pairs) are not fitted
nor counted in the error."""

ERROR_COVERS = ("ground-to-table T[table dof, ground dof], all 36 entries, at every grid "
                "frequency where the direct |T| > 1e-10 (-200 dB); grid: 200 per decade over "
                "the band plus 61 points over +-6 half-widths of each mode with Q >= 5; "
                "force inputs and coordinate outputs not covered")
"""What the measured error of :class:`Approximation` covers (written with it to files)."""

STATIC_STIFFNESS_FLOOR = 0.5
"""The fitted static stiffness ``K + g_0 K''`` is kept >= this fraction of ``K`` along every
lossy direction (``g_0 >= -0.5 / rho``, ``rho`` the largest eigenvalue of ``K^-1 K''``, the
largest loss tangent). A lower floor buys little (baseline: 1.29 dB instead of 1.5 dB at
``g_0 -> -3``) at the cost of a nearly free IP at DC."""

CANDIDATES_PER_DECADE = 8
CANDIDATE_MARGIN_DECADES = 1.0
"""Relaxation frequencies ``1/(2 pi tau)`` the fit may use: log-spaced, this many per decade,
from a decade below the band to a decade above it."""

BRANCH_SLACK = 0.02
"""``branches=None``: the fewest branches whose (first-order) error is within 2 % of the
best of all candidates (baseline: 3 branches; 6 reach 3.013, 3 reach 3.029 x target)."""

_FIT_PER_DECADE, _FIT_WINDOW = 30, (4.0, 17)
_ERROR_PER_DECADE, _ERROR_WINDOW = 200, (6.0, 61)


@dataclass(frozen=True)
class Approximation:
    """How the damping was realised, and the error measured against the direct solve.

    Attributes
    ----------
    method : {"exact", "maxwell"}
        ``exact``: viscous damping only, nothing approximated. ``maxwell``: hysteretic loss
        ``i K''`` replaced by ``h(s) K''`` (module docstring).
    band_hz : (float, float)
        Band [Hz] of the fit and of the error.
    branches : int
        Maxwell branches ``j`` (0 when exact).
    directions : int
        Eigen-directions of ``K''`` (its rank), each realised with every branch.
    extra_states : int
        ``branches * directions`` internal states.
    branch_hz : tuple of float
        Relaxation frequencies ``1 / (2 pi tau_j)`` [Hz].
    branch_weight : tuple of float
        ``g_j`` [1]: branch stiffness over the loss stiffness ``K''``.
    static_offset : float
        ``g_0`` [1]: ``g_0 K''`` added to the stiffness (storage correction).
    inertance_s2 : float
        ``mu`` [s^2]: ``mu K''`` added to the mass (keeps the high-Q little-pendulum modes,
        whose damping is the IP loss alone, on their frequency).
    max_error_db, max_error_deg : float
        Largest ``|20 log10 |T_ss / T||`` [dB] and ``|arg(T_ss / T)|`` [deg] over
        :func:`error_grid` and the ground-to-table entries above :data:`SIGNIFICANT`.
    worst_db_hz, worst_deg_hz : float
        Where they occur [Hz].
    worst_db_entry, worst_deg_entry : str
        Which entry, ``"<table dof>/<ground dof>"``.
    predicted_ratio : float
        The fit's first-order minimax value: predicted max(error_db / 0.5, error_deg / 3).
    best_ratio : float
        The same with every candidate branch allowed: the best a passive ``h`` does here.
    """

    method: str
    band_hz: tuple[float, float]
    branches: int = 0
    directions: int = 0
    extra_states: int = 0
    branch_hz: tuple[float, ...] = ()
    branch_weight: tuple[float, ...] = ()
    static_offset: float = 0.0
    inertance_s2: float = 0.0
    max_error_db: float = math.nan
    max_error_deg: float = math.nan
    worst_db_hz: float = math.nan
    worst_deg_hz: float = math.nan
    worst_db_entry: str = ""
    worst_deg_entry: str = ""
    predicted_ratio: float = math.nan
    best_ratio: float = math.nan

    def loss_factor(self, frequency_hz: np.ndarray) -> np.ndarray:
        """``h(i omega)`` [1] at ``frequency_hz`` [Hz]: the realised stand-in for ``i``."""
        w = 2 * np.pi * np.asarray(frequency_hz, dtype=float)
        tau = 1 / (2 * np.pi * np.asarray(self.branch_hz, dtype=float))
        return (self.static_offset - self.inertance_s2 * w**2
                + maxwell_stiffness(w, tau) @ np.asarray(self.branch_weight, dtype=float))

    def summary(self) -> str:
        """One line: what was used and the measured error."""
        lo, hi = self.band_hz
        err = (f"measured vs direct over {lo:g}-{hi:g} Hz: max {self.max_error_db:.3g} dB "
               f"({self.worst_db_entry} at {self.worst_db_hz:.4g} Hz), "
               f"{self.max_error_deg:.3g} deg ({self.worst_deg_entry} at "
               f"{self.worst_deg_hz:.4g} Hz)")
        if self.method == "exact":
            return f"exact: viscous damping only; {err}"
        met = self.max_error_db <= TARGET_DB and self.max_error_deg <= TARGET_DEG
        best = f"{self.best_ratio * TARGET_DB:.2g} dB/{self.best_ratio * TARGET_DEG:.2g} deg"
        verdict = (f"within {TARGET_DB:g} dB/{TARGET_DEG:g} deg" if met else
                   "this error is the export's bound: no passive first-order fit does better "
                   f"than ~{best} (docs/model.md)")
        return (f"fitted: hysteretic K'' as a Maxwell series, {self.branches} branches x "
                f"{self.directions} directions ({self.extra_states} states) + static offset "
                f"+ inertance; {err}; {verdict}")


@dataclass(frozen=True)
class StateSpace:
    """``x' = A x + B u``, ``y = C x + D u`` with named states, inputs and outputs.

    Attributes
    ----------
    a, b, c, d : float ndarray
        The matrices (SI units: inputs m or rad for ground, N or N m for forces).
    states, inputs, outputs : tuple of str
        Names (letters, digits and ``_`` only: python-control and Matlab accept them):
        states ``r_<coordinate>`` and ``s_<coordinate>`` (scaled momentum), both in the
        coordinate's unit [m, rad], then ``maxwell_<direction>_<branch>`` (internal
        coordinates along the eigen-directions of ``K''``, unit of ``v . q``);
        inputs ``ground_<dof>`` then ``force_<coordinate>``; outputs ``table_<dof>`` then
        ``q_<coordinate>`` (absolute displacement of each free coordinate). A coordinate
        ``spring_box.x`` is spelled ``spring_box_x``.
    damping_note : str
        How damping was represented and the measured error (:meth:`Approximation.summary`).
    approximation : Approximation or None
        The same, as numbers (None for a state space read from a version-1 file).
    """

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    d: np.ndarray
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    damping_note: str
    approximation: Approximation | None = field(default=None)

    def index(self, kind: str, name: str) -> int:
        """Position of an input or output by name (``kind`` = ``"input"``/``"output"``)."""
        names = self.inputs if kind == "input" else self.outputs
        return names.index(name)


def maxwell_stiffness(angular_frequency: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """Complex stiffness of unit Maxwell branches, ``i w tau / (1 + i w tau)`` [1].

    A spring ``k`` in series with a dashpot ``k tau``: internal coordinate ``v`` with
    ``k tau v' = k (u - v)``, force ``k (u - v) = k u i w tau / (1 + i w tau)``. Storage
    ``(w tau)^2 / (1 + (w tau)^2)``, loss ``w tau / (1 + (w tau)^2)``: at ``w tau = 1`` both
    are 1/2 (loss tangent 1, the largest); the loss falls as ``w tau`` (a dashpot ``k tau``)
    below and as ``1 / (w tau)`` above, where the branch is a spring ``k``.

    Parameters
    ----------
    angular_frequency : (nfreq,) float ndarray
        ``w`` [rad/s].
    tau : (nbranch,) float ndarray
        Relaxation times [s].

    Returns
    -------
    (nfreq, nbranch) complex ndarray
    """
    x = 1j * np.asarray(angular_frequency, dtype=float)[:, None] * np.asarray(tau)[None, :]
    return x / (1 + x)


def signal_name(name: str) -> str:
    """``name`` with every run of characters other than letters, digits, ``_`` made one ``_``.

    python-control refuses ``.`` in signal names and parses ``[i]`` as an index; Matlab
    wants identifiers. ``"spring_box.x"`` -> ``"spring_box_x"``, ``"internal[1]"`` ->
    ``"internal_1"``.
    """
    return re.sub(r"[^A-Za-z0-9_]+", "_", name).strip("_")


def _grid(model: Model, band_hz: tuple[float, float], per_decade: int,
          window: tuple[float, int]) -> np.ndarray:
    """Log grid over the band plus, for every mode in it, points over +-w half-widths."""
    lo, hi = band_hz
    points = [np.geomspace(lo, hi, int(math.ceil(math.log10(hi / lo) * per_decade)) + 1)]
    half_widths, n = window
    for mode in modes(model):
        q = mode.quality_factor
        if math.isfinite(q) and q >= 5 and lo <= mode.frequency_hz <= hi:
            f = mode.frequency_hz * (1 + np.linspace(-half_widths, half_widths, n) / (2 * q))
            points.append(f[(f >= lo) & (f <= hi)])
    return np.unique(np.concatenate(points))


def error_grid(model: Model, band_hz: tuple[float, float] = DEFAULT_BAND_HZ) -> np.ndarray:
    """Frequencies [Hz] the error is measured on: 200 per decade over the band, plus 61
    points over +-6 half-widths ``f/(2Q)`` of every mode in the band with ``Q >= 5`` (the
    little-pendulum modes have Q ~ 2e4: 4 mHz wide at 94.6 Hz). Denser than the fit's grid."""
    return _grid(model, band_hz, _ERROR_PER_DECADE, _ERROR_WINDOW)


def _check_band(band_hz: tuple[float, float]) -> tuple[float, float]:
    lo, hi = (float(x) for x in band_hz)
    if not (0 < lo < hi and math.isfinite(hi)):
        raise ModelError(f"approximation band {lo:g}-{hi:g} Hz: expected 0 < fmin < fmax")
    return lo, hi


def _loss_response(model: Model, w: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Table response ``T`` and ``dT/dh`` for ``Z = K + h K'' + i w C - w^2 M``.

    ``T = O_f X + O_g`` with ``X = -Z_ff^-1 Z_fg``, so ``dX/dh = -Z_ff^-1 (K''_ff X + K''_fg)``.
    At ``h = i`` this is the direct (hysteretic) solve.
    """
    f, g = model.free, model.ground
    z = (model.stiffness + h[:, None, None] * model.loss + 1j * w[:, None, None] * model.damping
         - w[:, None, None] ** 2 * model.mass)
    x = -np.linalg.solve(z[:, f, f], z[:, f, g])
    dx = -np.linalg.solve(z[:, f, f], model.loss[f, f] @ x + model.loss[f, g])
    o_f = model.output[:, f]
    return o_f @ x + model.output[:, g], o_f @ dx


def _minimax(rows: tuple[np.ndarray, np.ndarray], basis: np.ndarray,
             bounds: list[tuple[float | None, float | None]]) -> tuple[float, np.ndarray]:
    """min t s.t. |Re(J (B x) - J i)| <= t tol_dB, |Im(...)| <= t tol_deg (an LP).

    ``rows`` = (frequency index, ``J = dlnT/dh``) of every fitted entry; ``B x = h``.
    """
    from scipy.optimize import linprog  # loads late (start-up: benchmarks/bench_startup.py)

    index, jac = rows
    a = jac[:, None] * basis[index]
    b = 1j * jac
    blocks, rhs = [], []
    for part, tol in ((np.real, TARGET_DB / DB_PER_NEPER), (np.imag, math.radians(TARGET_DEG))):
        ar, br = part(a) / tol, part(b) / tol
        one = np.ones((len(br), 1))
        blocks += [np.hstack([ar, -one]), np.hstack([-ar, -one])]
        rhs += [br, -br]
    cost = np.zeros(basis.shape[1] + 1)
    cost[-1] = 1.0
    res = linprog(cost, A_ub=np.vstack(blocks), b_ub=np.concatenate(rhs),
                  bounds=bounds + [(0, None)], method="highs")
    if res.status != 0:
        raise ModelError(f"the hysteretic-loss fit failed: {res.message}")
    return float(res.x[-1]), res.x[:-1]


def fit_loss(model: Model, band_hz: tuple[float, float] = DEFAULT_BAND_HZ,
             branches: int | None = None) -> Approximation:
    """Fit the causal ``h(s)`` that stands in for ``i`` in ``i K''`` (module docstring).

    Minimises, to first order in ``h - i``, the larger of ``error_dB / 0.5`` and
    ``error_deg / 3`` over every ground-to-table entry above :data:`SIGNIFICANT` on a grid
    (30 per decade over the band, 17 points over +-4 half-widths of each mode with Q >= 5):
    a linear program in ``g_0 >= -STATIC_STIFFNESS_FLOOR / rho``, ``mu >= 0``, ``g_j >= 0``
    (``rho`` the largest loss tangent, eigenvalue of ``K_ff^-1 K''_ff``) over the candidate
    relaxation frequencies (:data:`CANDIDATES_PER_DECADE`). Its solution is sparse; branches
    are then dropped one at a time (the one whose loss raises the optimum least, the LP
    re-solved) down to ``branches``, or, when None, while the optimum stays <= 1 (the
    target) or within :data:`BRANCH_SLACK` of the all-candidate optimum.

    Parameters
    ----------
    model : Model
        A model with hysteretic loss (``model.loss`` not all zero).
    band_hz : (float, float)
        Band [Hz] of the fit.
    branches : int or None
        Most Maxwell branches to use (>= 1); None: as above.

    Returns
    -------
    Approximation
        With the fitted ``h`` and ``predicted_ratio``; the measured error is filled in by
        :func:`state_space`.
    """
    from scipy.linalg import eigh  # loads late (start-up: benchmarks/bench_startup.py)

    lo, hi = _check_band(band_hz)
    if branches is not None and branches < 1:
        raise ModelError(f"--branches {branches}: expected at least 1")
    f_hz = _grid(model, (lo, hi), _FIT_PER_DECADE, _FIT_WINDOW)
    w = 2 * np.pi * f_hz
    t, jac = _loss_response(model, w, np.full(len(w), 1j))
    keep = (np.abs(t) > SIGNIFICANT) & (np.abs(jac) > 0)
    index = np.nonzero(keep)[0]
    ratio = jac[keep] / t[keep]  # d ln T / dh of every fitted entry
    # identical rows (x and y of the symmetric model) once: the LP is the same, 1/3 smaller
    _, first = np.unique(np.column_stack([index, ratio.real, ratio.imag]), axis=0,
                         return_index=True)
    rows = (index[first], ratio[first])
    free = model.free
    rho = float(eigh(model.loss[free, free], model.stiffness[free, free],
                     eigvals_only=True)[-1])
    w_top = 2 * np.pi * hi
    fixed = np.stack([np.ones(len(w)), -(w / w_top) ** 2], axis=1)
    fixed_bounds = [(-STATIC_STIFFNESS_FLOOR / rho, None), (0.0, None)]

    def solve(candidates: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        basis = np.hstack([fixed, maxwell_stiffness(w, 1 / (2 * np.pi * candidates))])
        ratio, x = _minimax(rows, basis, fixed_bounds + [(0.0, None)] * len(candidates))
        used = x[2:] > 1e-9 * max(x[2:].max(initial=0.0), 1e-300)
        return ratio, candidates[used], np.concatenate([x[:2], x[2:][used]])

    decades = math.log10(hi / lo) + 2 * CANDIDATE_MARGIN_DECADES
    candidates = np.geomspace(lo / 10**CANDIDATE_MARGIN_DECADES, hi * 10**CANDIDATE_MARGIN_DECADES,
                              int(round(decades * CANDIDATES_PER_DECADE)) + 1)
    best, support, x = solve(candidates)
    limit = max(1.0, (1 + BRANCH_SLACK) * best)
    ratio = best
    while len(support) > (branches or 1):
        trials = [solve(np.delete(support, k)) for k in range(len(support))]
        trial = min(trials, key=lambda item: item[0])
        if branches is None and trial[0] > limit:
            break
        ratio, support, x = trial
    if len(support) == 0:
        raise ModelError("the hysteretic-loss fit used no Maxwell branch")
    lam = np.linalg.eigvalsh(model.loss)
    rank = int(np.count_nonzero(lam > 1e-12 * lam.max()))
    return Approximation(
        method="maxwell", band_hz=(lo, hi), branches=len(support), directions=rank,
        extra_states=len(support) * rank, branch_hz=tuple(float(v) for v in support),
        branch_weight=tuple(float(v) for v in x[2:]), static_offset=float(x[0]),
        inertance_s2=float(x[1] / w_top**2), predicted_ratio=ratio, best_ratio=best)


def _realise(model: Model, fit: Approximation | None) -> tuple[np.ndarray, ...]:
    """A, B, C, D and the internal-state names of ``M, C, K + h(s) K''`` (module docstring)."""
    f, g = model.free, model.ground
    n = model.n_free
    mass, stiffness = model.mass, model.stiffness
    directions = np.zeros((len(model.coordinates), 0))
    kappa = tau = np.zeros(0)
    names: list[str] = []
    if fit is not None:
        lam, vec = np.linalg.eigh(model.loss)
        on = lam > 1e-12 * lam.max()
        lam, vec = lam[on], vec[:, on]
        weight = np.asarray(fit.branch_weight)
        tau_j = 1 / (2 * np.pi * np.asarray(fit.branch_hz))
        stiffness = stiffness + (fit.static_offset + weight.sum()) * model.loss
        mass = mass + fit.inertance_s2 * model.loss
        # one column per (direction i, branch j): v_i, kappa_ij = g_j lambda_i, tau_j
        directions = np.repeat(vec, len(weight), axis=1)
        kappa = np.outer(lam, weight).ravel()
        tau = np.tile(tau_j, len(lam))
        names = [f"maxwell_{i + 1}_{j + 1}" for i in range(len(lam)) for j in range(len(weight))]
    nz = len(kappa)
    m = mass[f, f]
    c = model.damping[f, f]
    k = stiffness[f, f]
    m_inv = np.linalg.inv(m)
    d0 = -m_inv @ mass[f, g]
    c_u = model.damping[f, g] + c @ d0
    k_u = stiffness[f, g] + k @ d0
    v_f, v_g = directions[f], directions[g]
    zero, eye = np.zeros((n, n)), np.eye(n)
    a = np.block([[zero, m_inv, np.zeros((n, nz))],
                  [-k, -c @ m_inv, v_f * kappa],
                  [v_f.T / tau[:, None], np.zeros((nz, n)), -np.diag(1 / tau)]])
    b = np.block([[-m_inv @ c_u, zero],
                  [c @ m_inv @ c_u - k_u, eye],
                  [(v_f.T @ d0 + v_g.T) / tau[:, None], np.zeros((nz, n))]])
    scale = np.sqrt(np.abs(np.diag(m) * np.diag(k)))
    scale = np.concatenate([np.ones(n), np.where(scale > 0, scale, 1.0), np.ones(nz)])
    a = a * scale[None, :] / scale[:, None]  # x = S x_scaled
    b = b / scale[:, None]
    # outputs: table = O_f q + O_g u with q = D0 u + r; and q itself
    o_f = model.output[:, f]
    o_g = model.output[:, g]
    c_out = np.block([[o_f, np.zeros((o_f.shape[0], n + nz))],
                      [eye, np.zeros((n, n + nz))]]) * scale[None, :]
    d_out = np.block([[o_f @ d0 + o_g, np.zeros((o_f.shape[0], n))], [d0, zero]])
    return a, b, c_out, d_out, tuple(names)


def measure_error(model: Model, ss: StateSpace,
                  band_hz: tuple[float, float] = DEFAULT_BAND_HZ) -> dict[str, float | str]:
    """Error of the state space's ground-to-table response against the direct solve.

    On :func:`error_grid`, over the 36 entries ``T[table dof, ground dof]`` where the direct
    ``|T| > SIGNIFICANT`` (-200 dB): ``max |20 log10 |T_ss/T||`` [dB], ``max |arg(T_ss/T)|``
    [deg], and where each occurs.

    Returns
    -------
    dict
        ``max_error_db``, ``worst_db_hz``, ``worst_db_entry``, ``max_error_deg``,
        ``worst_deg_hz``, ``worst_deg_entry``.
    """
    grid = error_grid(model, _check_band(band_hz))
    direct = transmissibility(model, grid, solver="direct").values
    fitted = frequency_response(ss, grid)[:, :6, :6]
    significant = np.abs(direct) > SIGNIFICANT
    ratio = np.where(significant, fitted / np.where(significant, direct, 1.0), 1.0)
    err_db = np.abs(DB_PER_NEPER * np.log(np.abs(ratio)))
    err_deg = np.abs(np.degrees(np.angle(ratio)))
    out: dict[str, float | str] = {}
    for key, err in (("db", err_db), ("deg", err_deg)):
        k, i, j = np.unravel_index(int(np.argmax(err)), err.shape)
        out[f"max_error_{key}"] = float(err[k, i, j])
        out[f"worst_{key}_hz"] = float(grid[k])
        out[f"worst_{key}_entry"] = f"{TABLE_DOFS[i]}/{TABLE_DOFS[j]}"
    return out


def state_space(model: Model, band_hz: tuple[float, float] = DEFAULT_BAND_HZ,
                branches: int | None = None) -> StateSpace:
    """The state-space realisation of the model (module docstring), with its measured error.

    Parameters
    ----------
    model : Model
        The assembled model (full, extended or frozen).
    band_hz : (float, float)
        Band [Hz] of the hysteretic fit and of the error measurement.
    branches : int or None
        Maxwell branches for a hysteretic model (:func:`fit_loss`); ignored when the damping
        is viscous only (exact, no extra states).

    Returns
    -------
    StateSpace
        ``approximation`` says what was used and the error measured by :func:`measure_error`.

    Raises
    ------
    ModelError
        If the model has a support frame resonance (``support_resonance``): it is a filter
        of the ground input, not of the plant, and is refused rather than left out.
    """
    if model.support:
        raise ModelError(
            "effects.support_resonance filters the ground input and is no state of the "
            "isolator: remove it to export the plant (docs/model.md, Support frame)")
    band_hz = _check_band(band_hz)
    fit = fit_loss(model, band_hz, branches) if np.any(model.loss) else None
    a, b, c, d, internal = _realise(model, fit)
    coords = model.free_coordinates
    ground_names = model.coordinates[model.n_free:]
    states = (tuple(f"r_{signal_name(x)}" for x in coords)
              + tuple(f"s_{signal_name(x)}" for x in coords) + internal)
    inputs = (tuple(signal_name(x) for x in ground_names)
              + tuple(f"force_{signal_name(x)}" for x in coords))
    outputs = (tuple(f"table_{x}" for x in TABLE_DOFS)
               + tuple(f"q_{signal_name(x)}" for x in coords))
    for kind, names in (("state", states), ("input", inputs), ("output", outputs)):
        if len(set(names)) != len(names):
            raise ModelError(f"two {kind}s of the state space have the same name: {names}")
    ss = StateSpace(a=a, b=b, c=c, d=d, states=states, inputs=inputs, outputs=outputs,
                    damping_note="")
    approximation = replace(fit if fit is not None else Approximation("exact", band_hz),
                            **measure_error(model, ss, band_hz))
    return replace(ss, approximation=approximation, damping_note=approximation.summary())


def to_control(ss: StateSpace) -> control.StateSpace:
    """The state space as a python-control system, with its signal names.

    Returns
    -------
    control.StateSpace
        ``control.ss(A, B, C, D, inputs=..., outputs=..., states=...)``; continuous time,
        SI units as :class:`StateSpace`.
    """
    import control  # loads late: 1.3 s of start-up for every command otherwise

    return control.ss(ss.a, ss.b, ss.c, ss.d, inputs=list(ss.inputs), outputs=list(ss.outputs),
                      states=list(ss.states))


def frequency_response(ss: StateSpace, frequency_hz: np.ndarray) -> np.ndarray:
    """``C (i w - A)^-1 B + D`` on a grid, shape (nfreq, noutputs, ninputs), batched."""
    w = 2 * np.pi * np.asarray(frequency_hz, dtype=float)
    n = ss.a.shape[0]
    resolvent = 1j * w[:, None, None] * np.eye(n) - ss.a
    return ss.c @ np.linalg.solve(resolvent, np.broadcast_to(ss.b, (len(w),) + ss.b.shape)) \
        + ss.d


def viscous_equivalent(model: Model) -> tuple[Model, str]:
    """The model with every hysteretic loss term replaced by its equivalent dashpot.

    The state-space export's former stand-in for hysteretic loss (no longer used by
    :func:`state_space`: 13 dB off at 1 Hz on the baseline). A loss term ``k''`` on a row
    becomes a dashpot ``k''/omega_ref`` on the same row, with ``omega_ref`` the frequency
    the element's Q refers to (stored on the term). Returns the model unchanged (and says
    so) when it has no hysteretic loss.
    """
    if not np.any(model.loss):
        return model, "exact: viscous damping only"
    terms = []
    for term in model.terms:
        if term.matrix == "loss":
            if term.reference_angular_frequency is None:
                raise ModelError(f"loss term {term.element} has no reference frequency: "
                                 "cannot make its viscous equivalent")
            terms.append(term._replace(
                matrix="damping", coefficient=term.coefficient / term.reference_angular_frequency,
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
