"""Normal modes of a :class:`~hamsas_cli.model.Model`: frequency, Q, dominant DOF.

The modes of the isolator's coordinates only: a support frame under the IP feet
(``support_resonance``, :mod:`hamsas_cli.model.support`) is a filter of the ground input,
no coordinate, and its resonance is not listed (docs/model.md sec. 3b).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.errors import HamsasWarning
from hamsas_cli.model.assembly import Model, check_static_stability, coupled_groups


@dataclass(frozen=True)
class Mode:
    """One damped normal mode.

    Attributes
    ----------
    frequency_hz : float
        Undamped natural frequency (``K``, ``M`` alone) [Hz]: the frequency an element is
        "tuned to". With viscous damping the peak of |T| lies somewhat below it (2.5 %
        for Q = 3); a lightly damped mode peaks at it.
    quality_factor : float
        Modal quality factor; ``inf`` for a lossless mode; NaN where it is undefined (a
        mode without positive modal stiffness: :func:`modes` warns, naming it).
    dominant_dof : str
        Coordinate holding the largest share of the mode's kinetic energy.
    body : str
        Body owning ``dominant_dof``.
    energy_fraction : float
        That share (0..1).
    shape : (n_free,) float ndarray
        Displacement mode shape, normalised to unit largest component.
    """

    frequency_hz: float
    quality_factor: float
    dominant_dof: str
    body: str
    energy_fraction: float
    shape: np.ndarray


def generalized_eigh(stiffness: np.ndarray, mass: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (ascending) and eigenvectors of ``K phi = lambda M phi``, symmetric ``K``
    and symmetric positive definite ``M``: ``lambda = w^2`` [rad^2/s^2] and the mode shapes
    as columns, ``phi^T M phi = I``.

    LAPACK's route for this problem (``?sygv``, which ``scipy.linalg.eigh(K, M)`` calls)
    in numpy's linear algebra: with the Cholesky factor ``M = L L^T`` and ``y = L^T phi``
    the problem is the standard symmetric one ``(L^-1 K L^-T) y = lambda y``, solved by
    ``numpy.linalg.eigh`` (the same divide-and-conquer ``?syevd``); ``phi = L^-T y``.
    Here rather than scipy's because importing scipy.linalg costs more than importing
    numpy, and ``hamsas modes`` needs nothing else from it (benchmarks/bench_startup.py).
    The two agree to the problem's conditioning: residuals ``|K phi - lambda M phi|``
    alike (~1e-13 of ``|K| |phi|``). A mass matrix that is not positive definite raises
    ``numpy.linalg.LinAlgError``, as scipy's does.
    """
    factor = np.linalg.cholesky(mass)
    reduced = np.linalg.solve(factor, np.linalg.solve(factor, stiffness).T)
    eigenvalues, y = np.linalg.eigh(reduced)  # reads one triangle: symmetric up to round-off
    return eigenvalues, np.linalg.solve(factor.T, y)


def modes(model: Model) -> list[Mode]:
    """Normal modes of the free coordinates, sorted by frequency.

    For each coupled group of coordinates, the undamped problem ``K phi = w^2 M phi``
    gives the natural frequency and the (real) mode shape; the quality factor is that
    of the modal projection of the losses::

        1/Q = w (phi^T C phi) / (phi^T K phi) + (phi^T K'' phi) / (phi^T K phi),

    exact for a single DOF with either kind of damping, and the usual light-damping
    approximation for coupled modes (it neglects the damping's coupling of modes).

    A mode whose modal stiffness ``phi^T K phi`` is not positive (a zero-frequency mode
    that the stability tolerance lets through) has no Q: it is NaN, with a
    :class:`~hamsas_cli.errors.HamsasWarning` naming the mode.
    """
    check_static_stability(model)
    result: list[Mode] = []
    for group in coupled_groups(model):
        idx = np.ix_(group, group)
        m, k = model.mass[idx], model.stiffness[idx]
        c, loss = model.damping[idx], model.loss[idx]
        omega_sq, shapes = generalized_eigh(k, m)
        for w2, phi in zip(omega_sq, shapes.T, strict=True):
            omega = math.sqrt(max(w2, 0.0))
            energy = np.abs(phi * (m @ phi))
            energy = energy / energy.sum()
            j = int(np.argmax(energy))
            name = model.free_coordinates[group[j]]
            k_modal = phi @ k @ phi
            if k_modal > 0:
                inv_q = (omega * (phi @ c @ phi) + phi @ loss @ phi) / k_modal
                quality = math.inf if inv_q <= 0 else 1.0 / inv_q
            else:  # a rigid-body (zero-frequency) mode has no Q
                quality = math.nan
                warnings.warn(HamsasWarning(
                    f"the mode at {omega / (2 * math.pi):.6g} Hz ({name}) has a modal "
                    f"stiffness phi^T K phi = {k_modal:.3g}, not > 0: its Q is undefined "
                    "(NaN)"), stacklevel=2)
            shape = np.zeros(model.n_free)
            shape[group] = phi / phi[np.argmax(np.abs(phi))]
            result.append(Mode(omega / (2 * math.pi), quality, name, dofs.body_of(name),
                               float(energy[j]), shape))
    return sorted(result, key=lambda mode: mode.frequency_hz)
