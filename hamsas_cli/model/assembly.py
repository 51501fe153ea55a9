"""Assembly of the HAM-SAS matrices from the elements, and freezing of DOFs.

``assemble(params, ip_frequency_hz)`` sums the energy terms of
:mod:`hamsas_cli.model.elements` into mass ``M``, stiffness ``K``, viscous damping
``C`` and hysteretic loss ``K''`` matrices over all coordinates (free first,
then ground), and an output map from the coordinates to the table's absolute
motion. The ground enters as prescribed base motion (docs/model.md).
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.effects import SupportResonance
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.model.elements import all_elements
from hamsas_cli.model.extensions import effect_terms, extended_terms, model_coordinates, parents
from hamsas_cli.model.terms import Term


@dataclass(frozen=True)
class Model:
    """Linear HAM-SAS model over ``coordinates`` (free ones first, then the 6 ground ones).

    Attributes
    ----------
    coordinates : tuple of str
        Coordinate names, ``n_free`` free ones then ``ground.x ... ground.rz``.
    n_free : int
        Number of free coordinates.
    mass, stiffness, damping, loss : (n, n) float ndarray
        ``M`` [kg, kg m, kg m^2], ``K`` [N/m, N, N m/rad], viscous ``C`` [N s/m ...]
        and hysteretic loss stiffness ``K''`` (same units as ``K``); ``n = n_free + 6``.
    output : (6, n) float ndarray
        Table centre-of-mass motion (x, y, z, rx, ry, rz) as a combination of the coordinates.
    terms : tuple of Term
        The energy terms the matrices were summed from (provenance).
    parents : mapping of str to str
        The joint each extra coordinate of an extended model hangs from (and any standard
        one it re-hangs), on top of :data:`dofs.PARENT`; used by :func:`freeze`.
    support : tuple of SupportResonance
        The support frame's resonances under the IP feet, per ground DOF (no coordinate:
        every response driven in that DOF is multiplied by its
        :func:`~hamsas_cli.model.support.support_transmissibility`).
    """

    coordinates: tuple[str, ...]
    n_free: int
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    loss: np.ndarray
    output: np.ndarray
    terms: tuple[Term, ...] = field(default=(), repr=False)
    parents: Mapping[str, str] = field(default_factory=dict, repr=False)
    support: tuple[SupportResonance, ...] = ()

    @property
    def free(self) -> slice:
        return slice(0, self.n_free)

    @property
    def ground(self) -> slice:
        return slice(self.n_free, None)

    @property
    def free_coordinates(self) -> tuple[str, ...]:
        return self.coordinates[: self.n_free]


def assemble_terms(terms: Sequence[Term],
                   coordinates: Sequence[str] = dofs.ALL_COORDINATES) -> Model:
    """Sum energy terms into the matrices (``coefficient J^T J``) over ``coordinates``: the
    full 12-DOF model's by default, or an extended model's (free ones, then the 6 ground)."""
    coordinates = tuple(coordinates)
    n = len(coordinates)
    matrices = {name: np.zeros((n, n)) for name in ("mass", "stiffness", "damping", "loss")}
    for term in terms:
        matrices[term.matrix] += term.coefficient * np.outer(term.row, term.row)
    output = np.zeros((len(dofs.TABLE_DOFS), n))
    for i, dof in enumerate(dofs.TABLE_DOFS):
        output[i, coordinates.index(f"table.{dof}")] = 1.0
    return Model(coordinates, n - dofs.N_GROUND, output=output, terms=tuple(terms),
                 **matrices)


def assemble(params: Parameters, ip_frequency_hz: float) -> Model:
    """The HAM-SAS model for one IP tuning, assembled from its physical elements.

    With an ``effects:`` section the extended model of :mod:`hamsas_cli.model.extensions` is built
    instead (more coordinates when an effect needs them); without, the 12-DOF one.
    """
    if params.effects is not None:

        return assemble_with_effects(params, ip_frequency_hz)
    return assemble_terms(all_elements(params, ip_frequency_hz))


def freeze(model: Model, keep: Iterable[str]) -> Model:
    """Freeze every free DOF not in ``keep``: it then moves rigidly with its parent joint.

    A frozen coordinate is replaced by its parent's (:data:`dofs.PARENT`, followed up
    the chain to a kept or ground coordinate), i.e. ``q_full = R q_kept`` and the
    matrices become ``R^T M R`` etc. Freezing everything but ``ip.x`` leaves the
    inverted pendulum carrying the whole payload rigidly: the report's check.
    """
    keep = list(keep)
    unknown = [k for k in keep if k not in model.free_coordinates]
    if unknown:
        raise ModelError(f"cannot keep {unknown}: free coordinates are {model.free_coordinates}")
    kept = [c for c in model.free_coordinates if c in keep] + list(
        model.coordinates[model.n_free :]
    )

    parents = {**dofs.PARENT, **model.parents}

    def source(name: str) -> str:
        while name not in kept:
            name = parents[name]
        return name

    reduction = np.zeros((len(model.coordinates), len(kept)))
    for i, name in enumerate(model.coordinates):
        reduction[i, kept.index(source(name))] = 1.0

    def project(a: np.ndarray) -> np.ndarray:
        return reduction.T @ a @ reduction

    return Model(
        tuple(kept),
        len(kept) - dofs.N_GROUND,
        project(model.mass),
        project(model.stiffness),
        project(model.damping),
        project(model.loss),
        model.output @ reduction,
        model.terms,
        model.parents,
        model.support,
    )


STABILITY_TOLERANCE = 1e-9
"""Relative tolerance of the static-stability test (docs/model.md, "Static stability").

A model is statically stable when the lowest eigenvalue of its free stiffness ``K_ff`` is
not below ``-STABILITY_TOLERANCE`` times the largest eigenvalue magnitude. Round-off in
the assembly and in ``eigh`` is ~``n eps ||K||`` (~4e-15 of the largest for 18
coordinates), so 1e-9 is far above it; the softest physical direction of the baseline
(the IP legs' net stiffness, 4.2 N/m of a 7.6e5 largest eigenvalue at 30 mHz) sits at
5.5e-6 of it (2.5e-6 at 20 mHz), three decades
above the tolerance. Within the tolerance a direction is neutral (a free mode), not
unstable."""


def statically_stable(stiffness_ff: np.ndarray) -> np.ndarray:
    """Whether each free stiffness matrix of a stack is statically stable, ``(...)`` bool.

    The one criterion every command uses (:data:`STABILITY_TOLERANCE`). A Cholesky
    factorisation that succeeds proves all of them positive definite (the usual case,
    cheap); otherwise the lowest eigenvalues decide.
    """
    k = np.asarray(stiffness_ff, dtype=float)
    try:
        np.linalg.cholesky(k)
        return np.ones(k.shape[:-2], bool)
    except np.linalg.LinAlgError:
        values = np.linalg.eigvalsh(k)
        return values[..., 0] >= -STABILITY_TOLERANCE * np.abs(values).max(axis=-1)


def check_static_stability(model: Model) -> None:
    """Raise a ModelError if the free coordinates' stiffness has a negative direction.

    A negative eigenvalue of ``K_ff`` (beyond :data:`STABILITY_TOLERANCE` of the largest)
    is a static instability -- e.g. an IP leg whose flexure is weaker than its gravity
    anti-spring. Its frequency response would be finite numbers with no physical meaning.
    """
    k = model.stiffness[: model.n_free, : model.n_free]
    if statically_stable(k):
        return
    values, vectors = np.linalg.eigh(k)
    dominant = model.free_coordinates[int(np.argmax(np.abs(vectors[:, 0])))]
    raise ModelError(
        f"the model is statically unstable: its stiffness is negative "
        f"(eigenvalue {values[0]:.4g}, SI) along a direction dominated by {dominant} (e.g. "
        "an IP whose "
        "flexure is weaker than its gravity anti-spring: check ip.flexure_stiffness_scale,"
        " the masses and ip_variants)")


def assemble_with_effects(params: Parameters, ip_frequency_hz: float) -> Model:
    """The model with the ``effects:`` section's elements (docs/fitting.md).

    The standard elements are built as usual, carried over to the extended coordinates
    (:func:`extended_terms`), and the new elements' terms added (:func:`effect_terms`).
    """
    coordinates = model_coordinates(params)
    terms = (extended_terms(params, all_elements(params, ip_frequency_hz))
             + effect_terms(params))
    model = _sum_terms(terms, coordinates, len(coordinates) - dofs.N_GROUND, parents(params))
    support = tuple(params.effects.support_resonance) if params.effects else ()
    return replace(model, support=support) if support else model


MATRIX_KINDS = ("mass", "stiffness", "damping", "loss")
"""The matrices a term adds to, in the order of :func:`summed_kinds`'s stack."""


def summed_matrices(terms: Sequence[Term], n: int) -> dict[str, np.ndarray]:
    """``sum coefficient J^T J`` of ``terms`` per matrix kind (:func:`summed_kinds`),
    ``(n, n)`` each, exactly symmetric."""
    rows = np.array([t.row for t in terms]).reshape(len(terms), n)
    coefficients = np.array([t.coefficient for t in terms], dtype=float)
    groups = kind_groups(tuple(t.matrix for t in terms))  # the terms of each kind, in order
    stack = summed_kinds([rows[g] for g in groups], [coefficients[g] for g in groups], n)
    return dict(zip(MATRIX_KINDS, stack, strict=True))


def summed_kinds(rows: Sequence[np.ndarray], coefficients: Sequence[np.ndarray], n: int
                 ) -> np.ndarray:
    """``sum coefficient J^T J`` of the terms of each kind of :data:`MATRIX_KINDS`, given
    per kind (their rows ``(m_k, n)`` and coefficients ``(m_k,)``, in order), as one product
    per kind: ``(4, n, n)``, each exactly symmetric."""
    out = np.zeros((len(MATRIX_KINDS), n, n))
    for k, (r, c) in enumerate(zip(rows, coefficients, strict=True)):
        if not len(c):
            continue
        product = r.T @ (c[:, None] * r)
        out[k] = (product + product.T) / 2  # exactly symmetric despite BLAS order
    return out


@functools.lru_cache(maxsize=256)
def kind_groups(matrix: tuple[str, ...]) -> tuple[np.ndarray, ...]:
    """The indices of the terms of each matrix kind (``matrix``: each term's), in order,
    per kind of :data:`MATRIX_KINDS` (cached: an element's kinds are its structure's)."""
    chosen: dict[str, list[int]] = {kind: [] for kind in MATRIX_KINDS}
    for i, kind in enumerate(matrix):
        chosen[kind].append(i)
    return tuple(np.array(chosen[kind], dtype=int) for kind in MATRIX_KINDS)


def table_output(coordinates: Sequence[str]) -> np.ndarray:
    """(6, n) map from the coordinates to the table's motion (x, y, z, rx, ry, rz)."""
    output = np.zeros((len(dofs.TABLE_DOFS), len(coordinates)))
    for i, dof in enumerate(dofs.TABLE_DOFS):
        output[i, list(coordinates).index(f"table.{dof}")] = 1.0
    return output


def _sum_terms(terms: Sequence[Term], coordinates: tuple[str, ...], n_free: int,
               joints: Mapping[str, str]) -> Model:
    """The model of ``terms`` over ``coordinates`` (matrices by :func:`summed_matrices`)."""
    return Model(coordinates, n_free, output=table_output(coordinates), terms=tuple(terms),
                 parents=joints, **summed_matrices(terms, len(coordinates)))


def coupled_groups(model: Model) -> list[np.ndarray]:
    """Sets of free coordinates coupled by any matrix (connected components).

    In the symmetric model these are the x, y, z, roll, pitch and yaw chains; an
    asymmetry merges them. Solving each group alone keeps degenerate modes of
    different groups (x and y) from mixing in the eigenvectors.
    """
    linked = coupling_pattern((model.mass, model.stiffness, model.damping, model.loss),
                              model.n_free)
    labels = component_labels(linked)
    # a group's label is its lowest coordinate, the one labelled with itself (np.unique
    # would do, and import numpy.ma at start-up: tests/test_startup.py)
    lowest = np.flatnonzero(labels == np.arange(len(labels)))
    return [np.flatnonzero(labels == g) for g in lowest]


def component_labels(linked: np.ndarray) -> np.ndarray:
    """``(n,)`` int: for each node of the undirected graph ``linked`` (an ``(n, n)`` bool
    adjacency), the lowest node of its connected component.

    The transitive closure by repeated squaring of the reachability matrix (at most
    log2(n) products of an n <= ~20 matrix): what ``scipy.sparse.csgraph`` would give,
    without its import at start-up.
    """
    reach = linked | linked.T | np.eye(len(linked), dtype=bool)
    while True:
        wider = reach @ reach
        if np.array_equal(wider, reach):
            return reach.argmax(axis=1)
        reach = wider


COUPLING_TOLERANCE = 1e-12
"""An off-diagonal entry below this fraction of its diagonals' geometric mean is assembly
rounding, not a coupling (the symmetric model's exact zeros come out ~1e-17 relative)."""


def coupling_pattern(matrices: Sequence[np.ndarray], n_free: int) -> np.ndarray:
    """``(n_free, n_free)`` bool: which free coordinates any of ``matrices`` couples.

    The one test of "coupled" (:func:`coupled_groups`, :func:`driven_coordinates`):
    ``sum |A_ij| > COUPLING_TOLERANCE sqrt(sum |A_ii| sum |A_jj|)`` over the matrices.
    """
    stack = matrices if isinstance(matrices, np.ndarray) else np.stack(matrices)
    pattern = np.abs(stack[:, :n_free, :n_free]).sum(axis=0)  # (one after the other, in order)
    diag = np.diag(pattern)
    return pattern > COUPLING_TOLERANCE * np.sqrt(np.outer(diag, diag))


def driven_coordinates(matrices: Sequence[np.ndarray], n_free: int, j: int) -> np.ndarray:
    """Free coordinates (sorted indices) in the coupled groups that ground column ``j``
    drives through any of ``matrices`` (the only ones a ground motion in ``j`` moves)."""
    linked = coupling_pattern(matrices, n_free)
    drive = sum(np.abs(a[:n_free, j]) for a in matrices) > 0
    labels = component_labels(linked)
    return np.flatnonzero(np.isin(labels, labels[drive]))
