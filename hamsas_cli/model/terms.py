"""Energy terms: one :class:`Term` each, or many as arrays (:class:`TermArrays`).

A term ``1/2 coefficient (row . q)^2`` adds ``coefficient J^T J`` to its matrix
(:mod:`hamsas_cli.model.elements`, whose elements make them). The fitter sums a part's
matrices straight from its terms as arrays; an element makes those from a
:class:`Layout` (which terms it has: its structure), its rows (its geometry) and its
coefficients, so that neither the structure nor the rows are made again at each
evaluation (docs/fitting.md, "Speed").
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, NamedTuple

import numpy as np

Matrix = Literal["mass", "stiffness", "damping", "loss"]


class Term(NamedTuple):
    """One quadratic energy term ``1/2 coefficient (row . q)^2`` of one element.

    Immutable (a named tuple, not a frozen dataclass: a fit makes ~10^6 of them, and a
    frozen dataclass's ``__init__`` took a tenth of its CPU).

    Attributes
    ----------
    element : str
        Name of the element that made it (e.g. ``"gas[0].vertical.spring"``).
    matrix : {"mass", "stiffness", "damping", "loss"}
        The matrix it adds to.
    coefficient : float
        Mass [kg] or inertia [kg m^2], stiffness [N/m or N m/rad],
        dashpot [N s/m], or loss stiffness [N/m].
    row : (n_coordinates,) float ndarray
        The physical quantity as a linear combination of the coordinates.
    reference_angular_frequency : float or None
        For a loss term: the angular frequency [rad/s] its element's Q refers to (the
        state-space export turns the loss into the dashpot with the same loss there).
    """

    element: str
    matrix: Matrix
    coefficient: float
    row: np.ndarray
    reference_angular_frequency: float | None = None


class TermArrays(NamedTuple):
    """Energy terms as arrays, in their order: what a list of :class:`Term` holds one by
    one. The matrices are summed straight from these
    (:func:`hamsas_cli.model.assembly.summed_kinds`, by the fitter's part matrices,
    ``hamsas_cli.fit.forward._Part``), without a Term each (the fitter's
    inner loop); :meth:`terms` makes the Terms (provenance).

    Attributes
    ----------
    elements, matrices : tuple of str
        Each term's element name and matrix (:class:`Term`).
    coefficients : (m,) float ndarray
        Each term's coefficient (:class:`Term`).
    rows : (m, n_coordinates) float ndarray
        Each term's row; read-only, shared by the calls of an element at the same geometry.
    references : (m,) float ndarray
        Each term's reference angular frequency [rad/s], NaN where it has none.
    """

    elements: tuple[str, ...]
    matrices: tuple[Matrix, ...]
    coefficients: np.ndarray
    rows: np.ndarray
    references: np.ndarray

    def terms(self) -> list[Term]:
        """The terms, one :class:`Term` each."""
        references = [None if w != w else w for w in self.references.tolist()]  # NaN: none
        return list(map(Term, self.elements, self.matrices, self.coefficients.tolist(),
                        self.rows, references))


def term_arrays(terms: Sequence[Term], n: int) -> TermArrays:
    """``terms`` (rows over ``n`` coordinates) as :class:`TermArrays`."""
    return TermArrays(
        tuple(t.element for t in terms), tuple(t.matrix for t in terms),
        np.array([t.coefficient for t in terms], dtype=float).reshape(len(terms)),
        np.array([t.row for t in terms], dtype=float).reshape(len(terms), n),
        np.array([math.nan if t.reference_angular_frequency is None
                  else t.reference_angular_frequency for t in terms], dtype=float))


@dataclass(frozen=True, eq=False)
class Layout:
    """Which terms an element makes and in what order (its structure: what is switched on),
    each term's row, coefficient and reference frequency given as its index into the
    element's candidates (rows, coefficients, reference frequencies: fixed arrays of
    the element's quantities, whatever is on). Made once per structure (cached)."""

    elements: tuple[str, ...]
    matrices: tuple[Matrix, ...]
    row: np.ndarray
    coefficient: np.ndarray
    reference: np.ndarray  # -1: the last candidate, NaN (none)

    @classmethod
    def of(cls, slots: Sequence[tuple[str, Matrix, int, int, int]]) -> Layout:
        """From each term's (element, matrix, row, coefficient, reference) in order."""
        names, matrices, row, coefficient, reference = zip(*slots, strict=True) if slots else (
            (), (), (), (), ())
        return cls(tuple(names), tuple(matrices), np.array(row, dtype=int),
                   np.array(coefficient, dtype=int), np.array(reference, dtype=int))

    def rows(self, candidates: np.ndarray) -> np.ndarray:
        """Each term's row from the candidate rows, read-only."""
        rows = candidates[self.row]
        rows.flags.writeable = False
        return rows

    def arrays(self, rows: np.ndarray, coefficients: np.ndarray, references: Sequence[float]
               ) -> TermArrays:
        """The terms, from their rows (:meth:`rows`) and the candidate coefficients and
        reference frequencies."""
        return TermArrays(self.elements, self.matrices, np.asarray(coefficients)[self.coefficient],
                          rows, np.array([*references, math.nan])[self.reference])
