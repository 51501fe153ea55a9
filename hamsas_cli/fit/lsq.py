"""The weighted least-squares solve of a problem's knobs, and their uncertainties.

``scipy.optimize.least_squares`` on the normalised log residual (:mod:`problem`), in
coordinates relative to the start, with profile scans that look for a better basin and,
for measurements with flat gains, those gains profiled out (docs/fitting.md, "Baseline
fit"). Uncertainties come from the weighted Jacobian.

Pure: arrays in, arrays out.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager
from typing import Literal

import numpy as np

from hamsas_cli.fit.forward import Forward, PartMatrices
from hamsas_cli.fit.knobs import Knob, Model
from hamsas_cli.fit.problem import Problem
from hamsas_cli.solve.kernel import one_blas_thread

SCAN_ROUNDS = 2
"""Profile scans (each followed by a local fit from the best point found) per solve."""
_SCAN_LOCAL = np.arange(-8, 9) / 10
"""Offsets of the local profile grid, in solver units (0.3 in ln: +-27 % in 3 % steps)."""
_SCAN_GLOBAL = 16
"""Points of the coarse profile grid across each knob's whole bounds."""
LOG_STEP = 0.3
"""A unit step of the solver's coordinate of a log knob: a 35 % change."""


class _Stacked:
    """The :class:`Forward` of each measurement of a problem, their outputs stacked; the
    model's matrices, the same whatever is measured, built once for all of them
    (:class:`~hamsas_cli.fit.forward.PartMatrices`)."""

    def __init__(self, problem: Problem, build: Callable[[np.ndarray], Model],
                 x0: np.ndarray, names: Sequence[str]) -> None:
        matrices = PartMatrices(build, x0, names)
        self.forwards = [Forward(problem.frequency_hz[p.points], p.dof, build, x0, names,
                                 input=p.input, sensor=p.sensor, matrices=matrices)
                         for p in problem.parts]

    def response(self, x: np.ndarray) -> np.ndarray:
        out = [f.response(x) for f in self.forwards]
        return out[0] if len(out) == 1 else np.concatenate(out)

    def log_jacobian(self, x: np.ndarray, upper: np.ndarray) -> np.ndarray:
        out = [f.log_jacobian(x, upper) for f in self.forwards]
        return out[0] if len(out) == 1 else np.concatenate(out)


class Objective:
    """The normalised residual of a problem as a function of the solver's coordinates.

    The coordinates are relative to the start, ``x = ln(v / v0) / 0.3`` (a unit step is a
    35 % change) or ``(v - v0) / (range / 20)`` for a signed knob. ``gains``: where each
    flat gain ``g_b`` acts (a ``sensor_gain``'s ``Effect.where``: a DOF's sensors or one
    sensor, :meth:`Problem.read_by`); ``ln g_b`` only shifts ``Re r`` of the points read
    there, so the gains are profiled out at every evaluation: ``ln g`` is the weighted
    linear least squares of ``Re r`` on the blocks' indicator columns ``G``,
    ``(G^T W G)^-1 G^T W Re r`` -- each block's weighted mean of ``Re r`` when the blocks
    are disjoint, as one sensor's are from another's (variable projection, exact;
    docs/fitting.md, "The loop", 3: `sensor_gain`).
    """

    def __init__(self, problem: Problem, knobs: Sequence[Knob], start: Sequence[float],
                 model: Callable[[np.ndarray], Model], gains: Sequence[str] = ()) -> None:
        self.problem, self.knobs = problem, tuple(knobs)
        w_m = 1 / problem.sigma**2  # weights of Re r
        # (n, B): 1 on the points gain b scales, 0 elsewhere; (B, n): ln g = mean @ Re r
        self.blocks = np.zeros((len(problem.frequency_hz), len(gains)))
        for b, where in enumerate(gains):
            self.blocks[problem.read_by(where), b] = 1.0
        weighted = self.blocks.T * w_m
        self.mean = np.linalg.solve(weighted @ self.blocks, weighted) if gains else None
        self.step = np.array([LOG_STEP if k.log else (k.upper - k.lower) / 20 for k in knobs])
        start = np.asarray(start, dtype=float)
        self._log = np.array([k.log for k in knobs], dtype=bool)
        self.origin = np.array([k.to_x(v) for k, v in zip(knobs, start, strict=True)])
        self.lower = (np.array([k.to_x(k.lower) for k in knobs]) - self.origin) / self.step
        self.upper = (np.array([k.to_x(k.upper) for k in knobs]) - self.origin) / self.step
        span = self.upper - self.lower
        self.x0 = np.clip(np.zeros(len(knobs)), self.lower + 1e-9 * span,
                          self.upper - 1e-9 * span)
        self.forward = _Stacked(problem, lambda x: model(self.values(x)), self.x0,
                                [k.name for k in knobs])

    def values(self, x: np.ndarray) -> np.ndarray:
        """The knobs' values at ``x``: each one's :meth:`~hamsas_cli.fit.knobs.Knob.from_x`,
        the log knobs' ``exp`` in one call (the same numbers: numpy's exp of an array is
        its exp of each element; it runs at every evaluation, once per step)."""
        v = self.origin + self.step * x
        v[self._log] = np.exp(v[self._log])
        return v

    def log_ratio(self, x: np.ndarray) -> np.ndarray:
        """``ln(data / model)`` at ``x``, the flat gains profiled out when there are any."""
        r = self.problem.log_ratio(self.forward.response(x))
        return r if self.mean is None else r - self.blocks @ (self.mean @ r.real)

    def residual(self, x: np.ndarray) -> np.ndarray:
        return self.problem.weighted(self.log_ratio(x))

    def unprojected(self, x: np.ndarray) -> np.ndarray:
        """``d z / d x`` with the gains held (:class:`Forward`'s, by linearised solves)."""
        p = self.problem
        d = -self.forward.log_jacobian(x, self.upper)  # d r / d x, r = ln(data / model)
        return (np.concatenate([d.real, d.imag])
                / np.concatenate([p.sigma, p.phase_sigma])[:, None])

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        j = self.unprojected(x)
        if self.mean is not None:  # minus d(ln g)/dx = mean @ d Re r / dx, in the gains'
            n, sigma = len(self.problem.frequency_hz), self.problem.sigma  # real rows
            j[:n] -= (self.blocks / sigma[:, None]) @ (self.mean @ (sigma[:, None] * j[:n]))
        return j

    def gains_and_columns(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The profiled gains at ``x`` ``(B,)`` and their columns of the Jacobian,
        ``d z / d ln g_b`` ``(2N, B)``."""
        r = self.problem.log_ratio(self.forward.response(x))
        g = np.exp(self.mean @ r.real)
        return g, np.concatenate([-self.blocks / self.problem.sigma[:, None],
                                  np.zeros_like(self.blocks)])


def one_solver_thread() -> AbstractContextManager[object]:
    """One BLAS thread while the context lasts, for the solver's own library too: scipy
    (and its OpenBLAS) loaded first, so that the limit covers it. Without it, the
    least-squares SVDs of a six-measurement set ran on every thread of a busy machine:
    0.36 s each against 6 ms on one (7200 x 11, load 12 on 2 cores)."""
    from scipy.optimize import least_squares  # noqa: F401 (loads late: bench_startup.py)

    return one_blas_thread()


def solve(problem: Problem, knobs: Sequence[Knob], start: Sequence[float],
          model: Callable[[np.ndarray], Model], max_nfev: int, robust: bool = False,
          scan: Literal["full", "coarse"] | None = None, gains: Sequence[str] = ()
          ) -> tuple[np.ndarray, np.ndarray, float]:
    """Weighted least squares over ``knobs`` from ``start``. Returns (values, J, chi2).

    The coordinates (:class:`Objective`) are scaled by the Jacobian's column norms
    (``x_scale="jac"``: the well-determined knobs and the loose ones, a notch above the
    band, move in proportion; measured 15-30 % faster than unit scaling on the benchmark's
    x cases). ``J`` is returned per unit of the knob's own log (or value). ``robust``
    first runs a Cauchy loss (residuals beyond a few sigma count less), which keeps a
    sharp feature that is still misplaced (a wand notch) from pushing the solver into a
    wrong basin; ``scan`` then looks for a better basin (:func:`profile_scan`) and refits
    from it. ``gains``: where each flat gain acts; those gains, profiled out
    (:class:`Objective`), are returned after the knobs' values, their columns after theirs
    in ``J`` (the unprojected Jacobian, for the uncertainties).
    """
    from scipy.optimize import least_squares  # loads late (start-up: benchmarks/bench_startup.py)

    objective = Objective(problem, knobs, start, model, gains)
    o = objective
    options = dict(bounds=(o.lower, o.upper), method="trf", x_scale="jac", jac=o.jacobian,
                   ftol=1e-6, xtol=1e-6, gtol=1e-8)
    x, jac = o.x0, np.zeros((2 * len(problem.frequency_hz), 0))
    if len(knobs):  # (flat gains alone have nothing but themselves to fit)
        x0 = o.x0
        if robust:
            x0 = least_squares(o.residual, x0, loss="cauchy", f_scale=3.0, max_nfev=max_nfev,
                               **options).x
        sol = least_squares(o.residual, x0, max_nfev=max_nfev, **options)
        for _ in range(SCAN_ROUNDS if scan else 0):
            x_scan, chi2_scan = profile_scan(o.residual, sol.x, o.lower, o.upper,
                                             fine=scan == "full")
            if chi2_scan > 2 * sol.cost - 1.0:
                break
            sol = least_squares(o.residual, x_scan, max_nfev=max_nfev, **options)
        x, jac = sol.x, sol.jac
    z = o.residual(x)
    if not gains:
        return o.values(x), jac / o.step, float(z @ z)
    g, columns = o.gains_and_columns(x)
    jac = o.unprojected(x) / o.step if len(knobs) else jac
    return np.r_[o.values(x), g], np.column_stack([jac, columns]), float(z @ z)


def profile_scan(residual: Callable[[np.ndarray], np.ndarray], x: np.ndarray,
                 lower: np.ndarray, upper: np.ndarray, fine: bool = True
                 ) -> tuple[np.ndarray, float]:
    """Each coordinate alone over a grid, the others held, greedily (docs/fitting.md).

    A local least-squares fit stops in the nearest basin, and the complex log residual
    has narrow ones: a resonance near the end of the band whose one outermost point
    flips by pi in phase, a sharp notch a few percent off. The grid -- fine near the
    current value (3 % steps over +-27 %), coarse across the bounds -- finds a better
    basin when one coordinate is in the wrong one; the caller refits from there.
    Returns the best point and its chi^2.
    """
    best_x = np.array(x, dtype=float)
    best = float(np.sum(residual(best_x) ** 2))
    for i in range(len(best_x)):
        grid = np.linspace(lower[i], upper[i], _SCAN_GLOBAL)
        if fine:
            grid = np.concatenate([best_x[i] + _SCAN_LOCAL, grid])
        span = upper[i] - lower[i]
        grid = np.clip(grid, lower[i] + 1e-9 * span, upper[i] - 1e-9 * span)
        centre = best_x[i]
        for g in grid:
            if g == centre:
                continue
            trial = best_x.copy()
            trial[i] = g
            chi2 = float(np.sum(residual(trial) ** 2))
            if chi2 < best:
                best, best_x = chi2, trial
    return best_x, best


def uncertainties(knobs: Sequence[Knob], values: np.ndarray, jac: np.ndarray) -> np.ndarray:
    """Standard uncertainties from ``(J^T J)^-1`` in the fitted coordinates (``inf`` where
    the data do not constrain a knob); a log knob's is ``value * sigma(ln value)``."""
    if jac.size == 0:
        return np.zeros(0)
    _, s, vt = np.linalg.svd(jac, full_matrices=False)
    keep = s > 1e-8 * s[0] if s.size else s
    inv = np.where(keep, 1 / np.where(keep, s, 1) ** 2, np.inf)
    with np.errstate(invalid="ignore"):
        var = np.einsum("ij,j,ji->i", vt.T, inv, vt) if np.all(keep) else (
            np.array([np.inf if np.any(np.abs(vt[~keep, i]) > 1e-6) else
                      float(np.sum(vt[keep, i] ** 2 * inv[keep])) for i in range(len(values))]))
    scale = np.array([v if k.log else 1.0 for k, v in zip(knobs, values, strict=True)])
    return np.abs(scale) * np.sqrt(var)
