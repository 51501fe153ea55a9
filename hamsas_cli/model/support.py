"""The support frame under the IP feet: a prefilter of the ground motion per ground DOF.

The ground sensor sits on the floor; the IP feet stand on a frame that is a mass on a
spring to the floor (``support_resonance`` effect, docs/model.md "Support frame"). Far
heavier than the load the isolator puts on it at its resonance (tens of Hz, far above the
IP and GAS modes), the frame moves as a base-excited oscillator would alone, and the feet
with it::

    x_feet / x_floor = S(f) = (1 + i f/(f0 Q)) / (1 - (f/f0)^2 + i f/(f0 Q))

(viscous damping, time dependence e^{+i omega t}; a structural loss has ``i/Q`` for
``i f/(f0 Q)``; a frame with two modes in one DOF is the modal sum
``1 + sum_k w_k r_k^2 / D_k``). In the model the ground enters only at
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
                             quality_factor: float, loss: str = "viscous",
                             second_hz: float | None = None, share: float = 0.0
                             ) -> np.ndarray:
    """``S(f)``, the feet's motion per unit floor motion: ``1 + sum_k w_k r_k^2 / D_k``
    over the frame's modes in this DOF (docs/model.md sec. 3b), ``r_k = f / f_k``,
    ``D_k = 1 - r_k^2 + i r_k / Q`` (viscous) or ``1 - r_k^2 + i / Q`` (hysteretic).

    Parameters
    ----------
    frequency_hz : (nfreq,) float array_like
        Frequencies [Hz].
    resonance_hz : float
        The frame's (first) resonance ``f0`` as loaded [Hz].
    quality_factor : float
        Its quality factor ``Q`` [1] (both modes').
    loss : {"viscous", "hysteretic"}
        The frame spring's loss: a dashpot, or a structural loss factor ``1/Q``.
    second_hz : float, optional
        A second mode's frequency as loaded [Hz].
    share : float
        The second mode's participation ``w`` (the first has ``1 - w``; 0 without).

    Returns
    -------
    (nfreq,) complex ndarray
        1 at DC. One viscous mode: ``(1 + i r/Q) / (1 - r^2 + i r/Q)``, ``sqrt(1 + Q^2)``
        in magnitude at ``f0``, falling as ``f0 / (Q f)`` far above (the dashpot still
        drives the frame); one hysteretic mode: ``(1 + i/Q) / (1 - r^2 + i/Q)``, falling
        as ``(f0 / f)^2``.
    """
    f = np.asarray(frequency_hz, dtype=float)
    out = 1 + (1 - share) * _mode(f / resonance_hz, quality_factor, loss)
    if second_hz is not None:
        out = out + share * _mode(f / second_hz, quality_factor, loss)
    return out


def _mode(r: np.ndarray, quality_factor: float, loss: str) -> np.ndarray:
    """One frame mode's ``r^2 / D``: the feet's motion relative to the floor per unit floor
    motion, for a mode of participation 1."""
    damping = 1j * (r if loss == "viscous" else 1.0) / quality_factor
    return r**2 / (1 - r**2 + damping)


def frame_factor(support: SupportResonance, frequency_hz: np.ndarray) -> np.ndarray:
    """``S(f)`` of one declared frame resonance (its loss form and second mode)."""
    second = support.second_mode
    return support_transmissibility(
        frequency_hz, support.frequency_hz, support.quality_factor, support.loss,
        None if second is None else second.frequency_hz,
        0.0 if second is None else second.share)


def support_factors(support: Sequence[SupportResonance], frequency_hz: np.ndarray
                    ) -> np.ndarray:
    """``S_j(f)`` of every ground DOF, ``(nfreq, 6)`` complex in :data:`dofs.TABLE_DOFS`
    order (1 where no frame resonance is declared)."""
    f = np.asarray(frequency_hz, dtype=float)
    out = np.ones((len(f), len(dofs.TABLE_DOFS)), dtype=complex)
    for s in support:  # at most one per ground DOF (the schema's rule)
        out[:, dofs.TABLE_DOFS.index(s.dof)] = frame_factor(s, f)
    return out


def support_factor(support: Sequence[SupportResonance], frequency_hz: np.ndarray,
                   dof: str) -> np.ndarray:
    """``S(f)`` of ground DOF ``dof``, ``(nfreq,)`` complex (1 without a frame resonance)."""
    f = np.asarray(frequency_hz, dtype=float)
    for s in support:
        if s.dof == dof:
            return frame_factor(s, f)
    return np.ones(len(f), dtype=complex)
