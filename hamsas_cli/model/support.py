"""The support frame under the IP feet: a prefilter of the ground motion per ground DOF.

The ground sensor sits on the floor; the IP feet stand on a frame that is a mass on a
spring to the floor (``support_resonance`` effect, docs/model.md "Support frame"). Far
heavier than the load the isolator puts on it at its resonance (tens of Hz, far above the
IP and GAS modes), the frame moves as a base-excited oscillator would alone, and the feet
with it::

    x_feet / x_floor = S(f) = (1 + i f/(f0 Q)) / (1 - (f/f0)^2 + i f/(f0 Q))

(viscous damping, time dependence e^{+i omega t}). In the model the ground enters only at
the feet (the IP flexures' pivots, and the legs' and spring box's vertical motion, which
the legs carry rigidly from the feet), so a response driven in DOF ``j`` is the plain one
times ``S_j``: column ``j`` of the transmissibility, exactly. The frame adds no coordinate
(``hamsas modes`` does not list it).

Pure: arrays and validated parameters in, arrays out.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.effects import SupportResonance


def support_transmissibility(frequency_hz: np.ndarray, resonance_hz: float,
                             quality_factor: float) -> np.ndarray:
    """``S(f)``, the feet's motion per unit floor motion of a viscously damped frame.

    Parameters
    ----------
    frequency_hz : (nfreq,) float array_like
        Frequencies [Hz].
    resonance_hz : float
        The frame's resonance ``f0`` as loaded [Hz].
    quality_factor : float
        Its quality factor ``Q`` [1].

    Returns
    -------
    (nfreq,) complex ndarray
        1 at DC, ``sqrt(1 + Q^2)`` in magnitude at ``f0``, falling as ``f0 / (Q f)`` far
        above it (one power of f: the dashpot still drives the frame).
    """
    r = np.asarray(frequency_hz, dtype=float) / resonance_hz
    damping = 1j * r / quality_factor
    return (1 + damping) / (1 - r**2 + damping)


def support_factors(support: Sequence[SupportResonance], frequency_hz: np.ndarray
                    ) -> np.ndarray:
    """``S_j(f)`` of every ground DOF, ``(nfreq, 6)`` complex in :data:`dofs.TABLE_DOFS`
    order (1 where no frame resonance is declared)."""
    f = np.asarray(frequency_hz, dtype=float)
    out = np.ones((len(f), len(dofs.TABLE_DOFS)), dtype=complex)
    for s in support:  # at most one per ground DOF (the schema's rule)
        out[:, dofs.TABLE_DOFS.index(s.dof)] = support_transmissibility(
            f, s.frequency_hz, s.quality_factor)
    return out


def support_factor(support: Sequence[SupportResonance], frequency_hz: np.ndarray,
                   dof: str) -> np.ndarray:
    """``S(f)`` of ground DOF ``dof``, ``(nfreq,)`` complex (1 without a frame resonance)."""
    f = np.asarray(frequency_hz, dtype=float)
    for s in support:
        if s.dof == dof:
            return support_transmissibility(f, s.frequency_hz, s.quality_factor)
    return np.ones(len(f), dtype=complex)
