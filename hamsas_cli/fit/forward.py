"""The fitter's forward model: a measured response and its Jacobian in the fitted parameters.

``hamsas fit`` evaluates one model structure (the declared model, perhaps with effects) at
thousands of parameter vectors. :class:`Forward` does each evaluation as
:func:`hamsas_cli.fit.sensor.measured_response` does -- assemble, solve the coupled groups
of free coordinates the ground DOF drives, read the table sensor -- with two savings
(docs/fitting.md, "Speed"):

- **Parts.** The matrices are summed part by part
(:data:`hamsas_cli.model.extensions.STANDARD_PARTS`
  and the effects' own elements); a part is rebuilt only when a parameter it depends on
  changed. Which parameters a part depends on is *measured*, not declared: the first
  Jacobian rebuilds every part at every step and records which ones changed (once per
  model structure and set of parameter names: later instances reuse it). The matrices do
  not depend on what is measured: the Forwards of every measurement of a problem share one
  :class:`PartMatrices` (a six-measurement set built each part six times per step).
- **Linearised solve.** The Jacobian is not a finite difference of the whole response
  (an assembly *and* a solve per parameter) but of the matrices only::

      Z_ss q = -Z_sj                         (s: driven free coordinates, j: ground DOF)
      dq/dx_k = -Z_ss^-1 (dZ_ss/dx_k q + dZ_sj/dx_k),
      dZ/dx_k = (Z(x + h e_k) - Z(x)) / h    (only the parts that depend on x_k)

  with one batched solve for all right-hand sides. The sensor (tilt term, calibration)
  and the support frame's ``S`` of the driven ground DOF (a factor on the column) are
  linear in the table motion for fixed parameters: the derivative is the readout of
  ``S dq`` plus the finite difference of ``S`` and the readout themselves.

The Jacobian equals scipy's two-point difference of the whole response to that
difference's own truncation error (tests/test_fit_forward.py); the residual itself is
exact, so the fitted values do not depend on it, only the path to them.

Pure: arrays and parameters in, arrays out.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.edits import DAMPED_ELEMENTS, knob_path_damping
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.fit.knobs import Model
from hamsas_cli.fit.sensor import reads_alike, sensor_signal
from hamsas_cli.model.assembly import (
    coupling_pattern,
    driven_coordinates,
    kind_groups,
    summed_kinds,
    table_output,
)
from hamsas_cli.model.elements import all_elements
from hamsas_cli.model.extensions import (
    STANDARD_PARTS,
    PartTerms,
    carried_rows,
    carrying,
    effect_terms,
    extended_terms,
    model_coordinates,
)
from hamsas_cli.model.support import support_factor
from hamsas_cli.model.terms import Term, TermArrays, term_arrays
from hamsas_cli.solve.kernel import angular_frequency, dynamic_stiffness_of

Build = Callable[[np.ndarray], Model]
"""Parameter vector (the fitter's coordinates) -> the model (params, IP frequency [Hz])."""

DIFF_STEP = 1e-6
"""Relative step of the matrices' finite difference, ``h = 1e-6 max(1, |x|)``."""


@dataclass(frozen=True)
class _Part:
    """One part of the model: its terms over the model's coordinates when called (the
    standard ones ``carried`` there by :func:`~hamsas_cli.model.extensions.extended_terms`),
    and its matrices straight from its term arrays (:meth:`matrices`)."""

    make: PartTerms
    carried: bool
    _rows: dict = field(default_factory=dict, compare=False, repr=False)

    def __call__(self, params: Parameters, ip_frequency_hz: float) -> list[Term]:
        terms = self.make(params, ip_frequency_hz)
        return extended_terms(params, terms) if self.carried else terms

    def matrices(self, params: Parameters, ip_frequency_hz: float, n: int) -> np.ndarray:
        """``(4, n, n)`` the part's mass, stiffness, damping and loss, as
        :func:`~hamsas_cli.model.assembly.summed_matrices` of its terms gives them (the
        same products), without making a term."""
        arrays = self.make.arrays(params, ip_frequency_hz)
        if not arrays.elements:  # (the effects part of a model whose effects add no term)
            return np.zeros((4, n, n))
        groups = kind_groups(arrays.matrices)
        return summed_kinds(self._rows_by_kind(params, arrays, groups),
                            [arrays.coefficients[g] for g in groups], n)

    def _rows_by_kind(self, params: Parameters, arrays: TermArrays,
                      groups: tuple[np.ndarray, ...]) -> list[np.ndarray]:
        """The arrays' rows, carried to the model's coordinates if the part is
        (:func:`~hamsas_cli.model.extensions.carried_rows`), per matrix kind; kept for the
        rows (an element's rows are the same array while its geometry is), the carrying
        and the kinds."""
        carry = carrying(params) if self.carried else None
        # (the kinds by identity: a layout's tuple, the same object while its structure is)
        key = (id(arrays.rows), carry, id(arrays.matrices))
        kept = self._rows.get(key)
        if kept is None or kept[0] is not arrays.rows or kept[1] is not arrays.matrices:
            if len(self._rows) > 64:
                self._rows.clear()
            rows = (carried_rows(carry, arrays.elements, arrays.rows) if carry is not None
                    else arrays.rows)
            kept = self._rows[key] = (arrays.rows, arrays.matrices, [rows[g] for g in groups])
        return kept[2]


def model_parts(params: Parameters, ip_frequency_hz: float) -> list[tuple[str, _Part]]:
    """The parts whose matrices sum to ``assemble(params, ip_frequency_hz)``'s.

    The standard elements part by part when :data:`~hamsas_cli.model.extensions.STANDARD_PARTS`
    makes exactly the terms of :func:`~hamsas_cli.model.elements.all_elements` (else, should an
    element be added to one and not the other, all of them as one part), carried to the
    model's coordinates; then the effects' own elements. Each part is called for its terms,
    or asked for its ``matrices(params, ip_frequency_hz, n)`` (``(4, n, n)``).
    """
    names = [e for _, part in STANDARD_PARTS
             for e in part.arrays(params, ip_frequency_hz).elements]
    standard: Sequence[tuple[str, PartTerms]] = STANDARD_PARTS
    if names != [t.element for t in all_elements(params, ip_frequency_hz)]:
        standard = (("all_elements", PartTerms(lambda p, f_ip: term_arrays(
            all_elements(p, f_ip), len(dofs.ALL_COORDINATES)))),)
    effects = PartTerms(lambda p, f_ip: term_arrays(effect_terms(p), len(model_coordinates(p))))
    return [(name, _Part(part, True)) for name, part in standard] + [
        ("effects", _Part(effects, False))]


_DRIVEN_CACHE: dict[bytes, np.ndarray] = {}
_DEPENDS_CACHE: dict[tuple, np.ndarray] = {}


def _unpacked(model: Model) -> tuple[Parameters, float]:
    return model.params, model.ip_frequency_hz


def _structure(params: Parameters) -> tuple:
    """What decides which parts a parameter can change, beyond its name: the damping form
    of every lossy element and the effects present (not their values)."""
    damping = tuple(knob_path_damping(params, e).type
                    for group in DAMPED_ELEMENTS.values() for e in group)
    effects = params.effects
    present = () if effects is None else tuple(
        (name, tuple((getattr(v, "body", ""), getattr(v, "dof", "")) for v in value)
         if isinstance(value, list) else value is not None) for name, value in effects)
    return damping, present


def _driven(matrices: np.ndarray, n_free: int, j: int) -> np.ndarray:
    """Free coordinates in the coupled groups that ground column ``j`` drives, over the
    summed pattern of the given matrices (as :func:`hamsas_cli.model.assembly.coupled_groups`:
    couplings below 1e-12 of the diagonal are assembly rounding)."""
    key = (coupling_pattern(matrices, n_free).tobytes()
           + (np.abs(matrices[:, :n_free, j]).sum(axis=0) > 0).tobytes())
    if key not in _DRIVEN_CACHE:  # the pattern is the structure's: a handful per fit
        if len(_DRIVEN_CACHE) > 256:
            _DRIVEN_CACHE.clear()
        _DRIVEN_CACHE[key] = driven_coordinates(matrices, n_free, j)
    return _DRIVEN_CACHE[key]


def _batched_solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a^-1 b`` per frequency, ``a`` (nf, m, m), ``b`` (nf, m, k); a division for m = 1
    (a vertical DOF's single driven coordinate), where LAPACK's per-matrix call would
    cost more than the arithmetic."""
    if a.shape[-1] == 1:
        return b / a
    return np.linalg.solve(a, b)


def _rows_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a @ b`` for an ``a`` of mostly zero rows (a parameter's ``dZ`` of one kind touches
    few of the driven coordinates' rows: three in four are zero on the x tilt case): the
    product of its other rows alone, the same numbers -- BLAS gives a row of a product the
    same floats whatever rows come with it (gemm; a lone row is a gemv: the whole product
    then), and a zero row's are ``+0`` (every term ``0 * b``), unless ``b`` is not finite
    (``0 * inf``: the whole product then)."""
    rows = a.any(axis=1)
    n = np.count_nonzero(rows)
    if n < 2 or n == len(rows) or not np.isfinite(b).all():
        return a @ b
    out = np.zeros((len(a), b.shape[1]), dtype=np.result_type(a, b))
    out[rows] = a[rows] @ b
    return out


def _selected(a: np.ndarray, selection: np.ndarray) -> np.ndarray:
    """``a @ selection.T`` for a ``selection`` of zeros and at most one 1 per row (the
    table's output map on some coordinates), ``a`` ``(..., m)``: ``a``'s columns copied to
    their rows' places, zeros elsewhere. The same floats as the product: every sum in it is
    exact (one term times 1, the others times 0) and starts from +0, so that its zeros are
    +0 (``+ 0.0`` makes a copied -0 one); without a stacked matmul's per-matrix calls (5x
    faster on the Jacobian's (600, 5, 7) stack), unless ``a`` is not finite (``inf * 0``:
    the product then)."""
    if not np.isfinite(a).all():
        return a @ selection.T
    rows, columns = np.nonzero(selection)
    out = np.zeros((*a.shape[:-1], len(selection)), dtype=np.result_type(a, selection))
    out[..., rows] = a[..., columns] + 0.0
    return out


class PartMatrices:
    """The model's matrices part by part at a parameter vector, and their finite
    differences, cached. They do not depend on what is measured, so the :class:`Forward`
    of every measurement of a problem shares one (each part rebuilt once per step, not once
    per measurement: docs/fitting.md, "Speed").

    Parameters are those of :class:`Forward` (``build``, ``x0``, ``names``).
    """

    def __init__(self, build: Build, x0: np.ndarray, names: Sequence[str] | None = None
                 ) -> None:
        self.build = build
        x0 = np.asarray(x0, dtype=float)
        params, fi = _unpacked(build(x0))
        self.params = params
        self.parts = model_parts(params, fi)
        self.coordinates = model_coordinates(params)
        self.n = len(self.coordinates)
        n_x = len(np.atleast_1d(x0))
        # Which parameters each part depends on: unknown (all) until the first Jacobian,
        # unless measured before for this structure and these names.
        self._key = None if names is None else (
            tuple(names), _structure(params), tuple(n for n, _ in self.parts))
        known = _DEPENDS_CACHE.get(self._key) if self._key is not None else None
        self._depends = (np.ones((len(self.parts), n_x), dtype=bool) if known is None
                         else known.copy())  # (part, parameter)
        self._measured = known is not None
        self._built = np.zeros(len(self.parts), dtype=bool)
        self._part_x = np.zeros((len(self.parts), n_x))  # the x each was last built at
        self._part_m: list[np.ndarray] = [np.zeros((4, self.n, self.n)) for _ in self.parts]
        self._at: tuple[np.ndarray, Parameters, float, np.ndarray] | None = None
        self._steps: tuple[np.ndarray, np.ndarray, list[Parameters], np.ndarray] | None = None

    @property
    def depends(self) -> list[np.ndarray]:
        """Which parameters each part depends on, ``(n_x,)`` bool per part (all until the
        first Jacobian has measured it)."""
        return list(self._depends)

    def _part_matrices(self, i: int, params: Parameters, fi: float) -> np.ndarray:
        return self.parts[i][1].matrices(params, fi, self.n)

    def at(self, x: np.ndarray) -> tuple[Parameters, float, np.ndarray]:
        """The model at ``x`` and its (4, n, n) mass, stiffness, damping and loss (parts
        rebuilt as needed). Raises what the model's build raises."""
        if self._at is not None and np.array_equal(self._at[0], x):
            return self._at[1:]
        self._at = None
        params, fi = _unpacked(self.build(x))
        # rebuilt: the parts never built, and those a parameter they depend on moved for
        moved = ((self._part_x != x) & self._depends).any(axis=1)
        for i in np.flatnonzero(~self._built | moved):
            self._part_m[i] = self._part_matrices(i, params, fi)
            self._part_x[i], self._built[i] = x, True
        total = np.zeros((4, self.n, self.n))
        for m in self._part_m:
            total += m
        self._at = (x.copy(), params, fi, total)
        return params, fi, total

    def derivatives(self, x: np.ndarray, h: np.ndarray
                    ) -> tuple[list[Parameters], np.ndarray]:
        """The model at ``x + h_k e_k`` for every ``k``, and ``(n_x, 4, n, n)`` the
        matrices' finite differences ``dZ/dx_k`` (only the parts that depend on ``x_k``).
        The first call measures which parts each parameter changes. Raises what the
        model's build raises."""
        if (self._steps is not None and np.array_equal(self._steps[0], x)
                and np.array_equal(self._steps[1], h)):
            return self._steps[2], self._steps[3]
        self.at(x)
        n_x = len(x)
        found = np.zeros((len(self.parts), n_x), dtype=bool)
        d_mats = np.zeros((n_x, 4, self.n, self.n))
        steps: list[Parameters] = []
        for k in range(n_x):
            xk = x.copy()
            xk[k] += h[k]
            pk, fk = _unpacked(self.build(xk))
            steps.append(pk)
            for i in range(len(self.parts)):
                if not self._depends[i, k]:
                    continue
                change = self._part_matrices(i, pk, fk) - self._part_m[i]
                if change.any():
                    found[i, k] = True
                    d_mats[k] += change / h[k]
        if not self._measured:
            self._depends, self._measured = found, True
            if self._key is not None:
                if len(_DEPENDS_CACHE) > 256:
                    _DEPENDS_CACHE.clear()
                _DEPENDS_CACHE[self._key] = found.copy()
        self._steps = (x.copy(), h.copy(), steps, d_mats)
        return steps, d_mats


class Forward:
    """Measured response of one model structure as a function of a parameter vector.

    Parameters
    ----------
    frequency_hz : (nfreq,) float ndarray
        Frequencies [Hz].
    dof : str
        The measured DOF (the table sensor of ``dof`` read).
    build : callable
        Parameter vector -> :class:`~hamsas_cli.fit.knobs.Model`; every vector gives a model
        of the same structure (coordinates and parts).
    x0 : (n,) float ndarray
        A first parameter vector (sets up the structure).
    names : sequence of str, optional
        What each parameter is (a config key): with it, which parts each one changes is
        measured once for a model structure and reused by later instances.
    input : str, optional
        The ground DOF driven (default: ``dof``).
    matrices : PartMatrices, optional
        The matrices of the same ``build``, shared with other measurements' Forwards
        (default: its own).
    sensor : str, optional
        The sensor of ``dof`` that read it (default: the DOF's own): which readout
        effects act (:func:`~hamsas_cli.config.effects.reads`).
    """

    def __init__(self, frequency_hz: np.ndarray, dof: str, build: Build, x0: np.ndarray,
                 names: Sequence[str] | None = None, input: str | None = None,
                 matrices: PartMatrices | None = None, sensor: str | None = None) -> None:
        self.f = np.asarray(frequency_hz, dtype=float)
        self.w = angular_frequency(self.f)
        self.dof = dof
        self.sensor = sensor
        self.build = build
        self.matrices = matrices or PartMatrices(build, x0, names)
        self.coordinates = self.matrices.coordinates
        self.n = len(self.coordinates)
        self.n_free = self.n - dofs.N_GROUND
        self.input = input or dof
        self.j = self.n_free + dofs.TABLE_DOFS.index(self.input)
        self.output = table_output(self.coordinates)
        # The last response: x, params, matrices, table column, driven set, q, Z_ss, reading.
        self._point: tuple[np.ndarray, Parameters, np.ndarray, np.ndarray, np.ndarray,
                           np.ndarray, np.ndarray, np.ndarray] | None = None
        self._solved: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] | None = None

    @property
    def parts(self) -> list[tuple[str, _Part]]:
        """The model's parts (:func:`model_parts`)."""
        return self.matrices.parts

    @property
    def depends(self) -> list[np.ndarray]:
        """Which parameters each part of the model depends on (measured at the first
        Jacobian)."""
        return self.matrices.depends

    # ------------------------------------------------------------------ pieces
    def _z(self, block: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``Z_ss`` ``(nfreq, m, m)`` and ``Z_sj`` ``(nfreq, m, 1)`` of ``block``, the
        ``(4, m, m + 1)`` mass, stiffness, damping and loss of the driven coordinates ``s``
        in rows and ``s`` then the ground column ``j`` in columns (:meth:`_block`)."""
        z = dynamic_stiffness_of(*block, self.w[:, None, None])
        return z[..., :-1], z[..., -1:]

    def _block(self, mats: np.ndarray, s: np.ndarray) -> np.ndarray:
        """The ``(4, m, m + 1)`` matrices' rows ``s`` and columns ``s`` then ``j``."""
        return mats[:, s[:, None], np.append(s, self.j)]

    def _frame(self, params: Parameters) -> np.ndarray:
        """The support frame's ``S`` of the driven ground DOF, ``(nfreq, 1)`` (1 without)."""
        support = params.effects.support_resonance if params.effects else ()
        return support_factor(support, self.f, self.input)[:, None]

    # ------------------------------------------------------------------ public
    def response(self, x: np.ndarray) -> np.ndarray:
        """The measured response at ``x``, ``(nfreq,)`` complex (NaN where it fails)."""
        x = np.array(x, dtype=float)
        try:
            params, _, mats = self.matrices.at(x)
            s = _driven(mats, self.n_free, self.j)
            block = self._block(mats, s)  # all the solve below reads
            if (self._solved is not None and np.array_equal(self._solved[0], s)
                    and np.array_equal(self._solved[1], block)):
                q, z_ss = self._solved[2:]  # a knob of another DOF moved: the same solve
            else:
                q = np.zeros((len(self.f), len(s)), dtype=complex)
                z_ss, z_sj = self._z(block)
                if len(s):
                    with np.errstate(all="ignore"):
                        q = -_batched_solve(z_ss, z_sj)[..., 0]
                self._solved = (s, block, q, z_ss)
            column = self.output[:, self.j] + q @ self.output[:, s].T
            reading = sensor_signal(params, self.f, column * self._frame(params), self.dof,
                                    self.sensor)
        except (ModelError, np.linalg.LinAlgError):
            self._point = None
            return np.full(len(self.f), np.nan + 0j)
        self._point = (x, params, mats, column, s, q, z_ss, reading)
        return reading

    def log_jacobian(self, x: np.ndarray, upper: np.ndarray) -> np.ndarray:
        """``d ln(response) / d x``, ``(nfreq, len(x))`` complex, at ``x``.

        Steps ``h = 1e-6 max(1, |x_k|)``, backward where ``x_k + h`` passes ``upper``.
        Zero where the response fails.
        """
        x = np.array(x, dtype=float)
        if self._point is None or not np.array_equal(self._point[0], x):
            self.response(x)
        n_x = len(x)
        if self._point is None:
            return np.zeros((len(self.f), n_x), dtype=complex)
        _, params, mats, column, s_x, q_x, z_x, reading = self._point
        frame = self._frame(params)
        h = DIFF_STEP * np.maximum(1.0, np.abs(x))
        h = np.where(x + h > upper, -h, h)
        try:
            steps, d_mats = self.matrices.derivatives(x, h)
        except (ModelError, np.linalg.LinAlgError):
            return np.zeros((len(self.f), n_x), dtype=complex)
        # The driven set over the model and its derivatives (a parameter may couple more).
        s = _driven(np.concatenate([mats, np.abs(d_mats).sum(axis=0)]), self.n_free, self.j)
        dq = np.zeros((len(self.f), len(s), n_x), dtype=complex)
        if len(s):
            same = np.array_equal(s, s_x)  # then Z_ss and q are the response's
            with np.errstate(all="ignore"):
                if same:
                    z_ss, q = z_x, q_x
                else:
                    z_ss, z_sj = self._z(self._block(mats, s))
                    q = -_batched_solve(z_ss, z_sj)[..., 0]
                # dZ_k [q; 1] for every k at once, kind by kind (mass, stiffness, damping,
                # loss), then combined as Z = K + i K'' + i w C - w^2 M.
                block = d_mats[:, :, s[:, None], np.append(s, self.j)]
                q1 = np.concatenate([q, np.ones((len(self.f), 1))], axis=1)
                p = _rows_product(block.reshape(-1, len(s) + 1), q1.T).reshape(n_x, 4, len(s), -1)
                w = self.w
                rhs = -dynamic_stiffness_of(p[:, 0], p[:, 1], p[:, 2], p[:, 3], w)
                dq = _batched_solve(z_ss, rhs.transpose(2, 1, 0))
        d_columns = _selected(dq.transpose(0, 2, 1), self.output[:, s])  # (nfreq, n_x, 6)
        # the sensor of S dq, every parameter's in one call (its params are x's) ...
        d_reading = sensor_signal(params, self.f, d_columns * frame[:, :, None], self.dof,
                                  self.sensor)
        for k, pk in enumerate(steps):  # ... then the sensor's own difference
            if not reads_alike(pk, params):  # (0 when nothing it reads moved)
                d_reading[:, k] += (sensor_signal(pk, self.f, column * self._frame(pk),
                                                  self.dof, self.sensor) - reading) / h[k]
        with np.errstate(all="ignore"):
            out = d_reading / reading[:, None]
        return np.where(np.isfinite(out), out, 0.0)
