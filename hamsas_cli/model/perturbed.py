"""Many perturbed variants of one model, built exactly without assembling each one.

Every matrix is a sum of energy terms ``c (J . q)^2`` (:mod:`hamsas_cli.model.elements`). For the
tolerance keys of :data:`hamsas_cli.montecarlo.tolerances.SUPPORTED`, each term's coefficient
``c`` is
linear in the parameter deviations ``d`` and each row ``J`` affine in them::

    c(d) = c_0 + d . c',     J(d) = J_0 + sum_k d_k J'_k,

so one assembly at nominal and one per parameter (a step of one width) give ``c'`` and
``J'``, and every variant's ``X = sum_t c_t(d) J_t(d)^T J_t(d)`` is a few ``einsum`` over a
stack of variants: exact to rounding, with no Python loop per variant.
:func:`perturbed_model` checks the construction: each parameter at a second step, and all
of them together at one joint point, against a real assembly (to 1e-10 relative).

**Designs stay at nominal.** The config derives some stiffnesses from the masses (the
GAS spring that puts the table on its frequency, the wand arm ratio, the IP flexure that
tunes the IP to ``ip_frequency_hz``, the reference frequencies of the dashpots). In a
tolerance study those parts are made once, to the nominal design: a mass error then
*detunes* the GAS and the IP rather than retuning them. :func:`frozen_design_terms` is
that model: the physical dependences on the masses stay (the gravity anti-spring of the IP
legs and the pendulum tensions are ``m g`` terms, linear in the mass), the designed ones are
taken from the nominal configuration. With no mass perturbed it is the ordinary
assembly, term for term (tests/test_montecarlo.py).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from hamsas_cli import dofs
from hamsas_cli.config.dotted import get_dotted
from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.model.elements import (
    AXES,
    all_elements,
    gas_positions,
    ip_design,
    little_pendulum_frequency_hz,
    point_displacement,
    wand_design,
)
from hamsas_cli.model.terms import Term

MATRICES = ("mass", "damping", "stiffness", "loss")
LINEARITY_TOLERANCE = 1e-10
"""Largest relative mismatch between the linear construction and a real assembly: the
construction is exact, so this only leaves room for rounding (measured ~1e-15)."""

_GAS_STIFFNESS = re.compile(r"gas\[(\d)\]\.([xyz])\.(spring|dashpot|loss)")
_GAS_WAND = re.compile(r"gas\[(\d)\]\.([xyz])\.wand_counterweight")
_IP_FLEXURE = re.compile(r"ip_leg\[\d\]\.[xy]\.flexure")
_IP_LOSS = re.compile(r"ip_leg\[\d\]\.[xy]\.(loss|dashpot)")
_PENDULUM_DASHPOT = re.compile(r"little_pendulum\[\d\]\.[xy]\.dashpot")


def frozen_design_terms(nominal: Parameters, variant: Parameters,
                        ip_frequency_hz: float) -> list[Term]:
    """The variant's energy terms with the designed quantities taken from the nominal design.

    The variant's own terms (:func:`hamsas_cli.model.elements.all_elements`), with each quantity
    the config *derives* for a design target replaced by its nominal value; everything the
    variant sets itself (stiffness scales, Q, positions, masses) stays:

    - GAS springs, dashpots and losses: times ``k_design,nominal / k_design,variant`` (the
      spring that puts the nominal payload on ``frequency_hz``); wand rows with the nominal
      arm ratio ``r``.
    - IP flexures: times ``k_flex,nominal / k_flex,variant``; the IP loss (a fraction of the
      net stiffness the IP was designed to) times ``k_net,nominal / k_net,variant``. The
      gravity anti-spring is the variant's (``(W L + sum m g d) / L^2``, linear in the
      masses): the IP detunes.
    - Little pendula: the variant's tension ``W / l``; a dashpot keeps the nominal reference
      frequency (times ``omega_variant / omega_nominal``).

    With the masses at nominal every ratio is exactly 1 and the terms are the variant's.

    Raises
    ------
    ModelError
        If the variant's terms do not match the nominal ones one to one (an element
        switched on or off).
    """
    terms0 = all_elements(nominal, ip_frequency_hz)
    terms = all_elements(variant, ip_frequency_hz)
    if [(t.element, t.matrix) for t in terms0] != [(t.element, t.matrix) for t in terms]:
        raise ModelError("a perturbed variant has other energy terms than the nominal model "
                         "(an element switched on or off); expected the same elements")

    def wand(p: Parameters, axis: str):
        return wand_design(p.gas.vertical if axis == "z" else p.gas.horizontal,
                           p.optical_table.mass_kg / 4)

    ip0, ip = ip_design(nominal, ip_frequency_hz), ip_design(variant, ip_frequency_hz)
    pendulum = (little_pendulum_frequency_hz(variant)
                / little_pendulum_frequency_hz(nominal))
    positions = gas_positions(variant)
    wand_count: dict[str, int] = {}
    out = []
    for t0, t in zip(terms0, terms, strict=True):
        name, coefficient, row = t.element, t.coefficient, t.row
        if m := _GAS_STIFFNESS.fullmatch(name):
            axis = m[2]
            coefficient *= wand(nominal, axis).stiffness_n_m / wand(variant, axis).stiffness_n_m
        elif m := _GAS_WAND.fullmatch(name):
            i, axis = int(m[1]), m[2]
            k = wand_count[name] = wand_count.get(name, -1) + 1  # 0, 1, 2: x, y, z
            if k == "xyz".index(axis):  # the lever's own axis: (1 + r) u_box - r u_table
                shift = wand(nominal, axis).arm_ratio - wand(variant, axis).arm_ratio
                if shift:
                    pos, d = positions[i], AXES[k]
                    row = row + shift * (point_displacement("spring_box", pos, d)
                                         - point_displacement("table", pos, d))
        elif _IP_FLEXURE.fullmatch(name):
            coefficient *= ip0.flexure_stiffness_n_m / ip.flexure_stiffness_n_m
        elif _IP_LOSS.fullmatch(name):
            coefficient *= ip0.net_stiffness_n_m / ip.net_stiffness_n_m
        elif _PENDULUM_DASHPOT.fullmatch(name):
            coefficient *= pendulum
        out.append(Term(name, t.matrix, coefficient, row, t0.reference_angular_frequency))
    return out


@dataclass(frozen=True)
class PerturbedModel:
    """The matrices of any variant as exact functions of the parameter deviations.

    Per matrix (``mass``, ``damping``, ``stiffness``, ``loss``): ``fixed`` is the sum of
    the terms no parameter touches; the others are stacked over the ``t`` varying terms.

    Attributes
    ----------
    keys : tuple of str
        The varying config keys (``P`` of them), in the order of the deviations.
    fixed : dict of (n, n) float ndarray
    coefficient : dict of (t,) float ndarray
        ``c_0`` of each varying term [its matrix's units].
    coefficient_slope : dict of (t, P) float ndarray
        ``dc/dd_k`` [per unit of key k].
    row : dict of (t, n) float ndarray
        ``J_0`` of each varying term.
    row_slope : dict of (t, P, n) float ndarray
        ``dJ/dd_k``.
    output : (6, n) float ndarray
        Table motion from the coordinates (as :class:`~hamsas_cli.model.Model`).
    n_free : int
    """

    keys: tuple[str, ...]
    fixed: dict[str, np.ndarray]
    coefficient: dict[str, np.ndarray]
    coefficient_slope: dict[str, np.ndarray]
    row: dict[str, np.ndarray]
    row_slope: dict[str, np.ndarray]
    output: np.ndarray
    n_free: int

    @functools.cached_property
    def _slopes(self) -> dict[str, np.ndarray]:
        """``row_slope`` as (P, t n): one matrix product gives every variant's rows."""
        return {name: np.moveaxis(s, 1, 0).reshape(len(self.keys), -1)
                for name, s in self.row_slope.items()}

    def matrices(self, deviations: np.ndarray) -> dict[str, np.ndarray]:
        """``M, C, K, K''`` of every variant: dict of (b, n, n), for (b, P) deviations."""
        d = np.atleast_2d(np.asarray(deviations, dtype=float))
        out = {}
        for name in MATRICES:
            t, n = self.row[name].shape
            c = self.coefficient[name] + d @ self.coefficient_slope[name].T       # (b, t)
            rows = self.row[name] + (d @ self._slopes[name]).reshape(len(d), t, n)  # (b, t, n)
            x = np.swapaxes(rows, 1, 2) @ (c[..., None] * rows)                   # (b, n, n)
            out[name] = self.fixed[name] + (x + np.swapaxes(x, 1, 2)) / 2
        return out


def _stack(terms: Sequence[Term]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Coefficients (t,) and rows (t, n) of each matrix's terms, in term order."""
    n = len(dofs.ALL_COORDINATES)
    out = {}
    for name in MATRICES:
        chosen = [t for t in terms if t.matrix == name]
        out[name] = (np.array([t.coefficient for t in chosen], dtype=float),
                     np.array([t.row for t in chosen], dtype=float).reshape(len(chosen), n))
    return out


def _matrices_of(terms: Sequence[Term]) -> dict[str, np.ndarray]:
    return {name: (rows.T * c) @ rows for name, (c, rows) in _stack(terms).items()}


def perturbed_model(nominal: Parameters, keys: Sequence[str], steps: Sequence[float],
                  ip_frequency_hz: float, check: np.ndarray | None = None) -> PerturbedModel:
    """Build the linear-in-parameter model of the variants of ``nominal`` in ``keys``.

    Parameters
    ----------
    nominal : Parameters
    keys : sequence of str
        Supported config keys (:data:`hamsas_cli.montecarlo.tolerances.SUPPORTED`).
    steps : sequence of float
        A step per key for the differences (the tolerance width: inside the valid range).
    ip_frequency_hz : float
        The IP tuning of the nominal design [Hz].
    check : (P,) float ndarray, optional
        A joint deviation at which the construction is compared with a real assembly
        (default: each key at 0.7 of its step, alternating in sign).

    Raises
    ------
    ModelError
        If a coefficient is not linear or a row not affine in a key (to
        :data:`LINEARITY_TOLERANCE`), alone or jointly.
    """
    keys, steps = tuple(keys), np.asarray(steps, dtype=float)
    data = nominal.model_dump(mode="python")
    values0 = np.array([float(get_dotted(data, k)) for k in keys])

    def stacks(deviation: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        variant = with_values(nominal, dict(zip(keys, map(float, values0 + deviation),
                                                  strict=True)), "montecarlo (a variant)")
        return _stack(frozen_design_terms(nominal, variant, ip_frequency_hz))

    base = _stack(frozen_design_terms(nominal, nominal, ip_frequency_hz))
    n_keys = len(keys)
    slopes = {name: (np.zeros((len(c), n_keys)), np.zeros((len(c), n_keys, rows.shape[1])))
              for name, (c, rows) in base.items()}
    for k in range(n_keys):
        unit = np.zeros(n_keys)
        unit[k] = steps[k]
        for name, (c, rows) in stacks(unit).items():
            slopes[name][0][:, k] = (c - base[name][0]) / steps[k]
            slopes[name][1][:, k] = (rows - base[name][1]) / steps[k]
        back = -1.5 * unit  # a second point: the key alone, on the other side
        _compare(base, slopes, back, stacks(back), f"{keys[k]} alone")
    if check is None:
        check = 0.7 * steps * np.where(np.arange(n_keys) % 2, -1.0, 1.0)
    _compare(base, slopes, np.asarray(check, dtype=float), stacks(np.asarray(check)),
             "all keys together")

    fixed, coefficient, coefficient_slope, row, row_slope = {}, {}, {}, {}, {}
    for name, (c, rows) in base.items():
        dc, dr = slopes[name]
        varying = (dc != 0).any(axis=1) | (dr != 0).any(axis=(1, 2))
        still = ~varying
        fixed[name] = (rows[still].T * c[still]) @ rows[still]
        coefficient[name], coefficient_slope[name] = c[varying], dc[varying]
        row[name], row_slope[name] = rows[varying], dr[varying]
    output = np.zeros((len(dofs.TABLE_DOFS), len(dofs.ALL_COORDINATES)))
    for i, dof in enumerate(dofs.TABLE_DOFS):
        output[i, dofs.index(f"table.{dof}")] = 1.0
    return PerturbedModel(keys, fixed, coefficient, coefficient_slope, row, row_slope, output,
                        dofs.N_FREE)


def _compare(base: dict, slopes: dict, deviation: np.ndarray, actual: dict, what: str) -> None:
    """The linear prediction at ``deviation`` against the real terms there."""
    for name, (c0, rows0) in base.items():
        dc, dr = slopes[name]
        c_pred = c0 + dc @ deviation
        rows_pred = rows0 + np.einsum("k,tkn->tn", deviation, dr)
        c_act, rows_act = actual[name]
        c_scale = np.maximum(np.abs(c0), np.abs(c_act))
        r_scale = np.maximum(np.abs(rows0).max(axis=1), np.abs(rows_act).max(axis=1))
        bad_c = np.abs(c_pred - c_act) > LINEARITY_TOLERANCE * np.maximum(c_scale, 1e-300)
        bad_r = (np.abs(rows_pred - rows_act).max(axis=1)
                 > LINEARITY_TOLERANCE * np.maximum(r_scale, 1e-300))
        if bad_c.any() or bad_r.any():
            raise ModelError(f"the {name} terms are not linear in the tolerance keys ({what}): "
                             "the batched Monte Carlo construction would not be exact; "
                             "expected only keys of hamsas_cli.montecarlo.tolerances.SUPPORTED")
