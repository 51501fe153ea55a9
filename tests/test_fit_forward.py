"""The fitter's forward model (hamsas_cli/fit_forward.py): the same response as the plain
forward model, parts that sum to the assembled model, a Jacobian equal to a finite
difference of the whole response."""

from __future__ import annotations

import numpy as np
import pytest

from hamsas_cli.config.edits import cross_coupled, mass_offset, updated, with_effects
from hamsas_cli.config.effects import (
    EffectDamping,
    InternalResonance,
    LittlePendulumVertical,
    SensorCalibration,
    SensorCoupling,
    SupportResonance,
    TiltCoupling,
)
from hamsas_cli.errors import ModelError
from hamsas_cli.fit.forward import Forward, model_parts
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.sensor import measured_response
from hamsas_cli.model.assembly import assemble, summed_matrices
from hamsas_cli.model.elements import all_elements
from hamsas_cli.model.extensions import STANDARD_PARTS

F = np.geomspace(0.01, 100, 300)
IR = InternalResonance(body="table", dof="x", frequency_hz=18.0, quality_factor=25.0,
                       modal_mass_fraction=0.04)


def _structures(baseline):
    """(name, dof, params) of model structures the fitter meets."""
    return [
        ("plain_x", "x", baseline),
        ("plain_z", "z", baseline),
        ("plain_rz", "rz", baseline),
        ("hysteretic_y", "y", updated(baseline, {"gas.horizontal.damping.type": "hysteretic"})),
        ("internal_x", "x", with_effects(baseline, internal_resonance=[IR])),
        ("tilt_x", "x", with_effects(baseline, tilt_coupling=TiltCoupling(height_m=0.004))),
        ("sensor_y", "y", with_effects(baseline, sensor_calibration=[SensorCalibration(
            dof="y", frequency_hz=0.23, quality_factor=0.8)])),
        ("lpv_rx", "rx", with_effects(baseline, little_pendulum_vertical=LittlePendulumVertical(
            frequency_hz=15.0, damping=EffectDamping(quality_factor=30.0)))),
        ("cross_z", "z", cross_coupled(baseline, "z", "rx", 0.2)),
        ("support_x", "x", with_effects(baseline, support_resonance=[SUPPORT])),
        ("coupled_x", "x", _coupled(baseline, {"offset": 0.03, "lever": 0.5})),
    ]


SUPPORT = SupportResonance(dof="x", frequency_hz=20.0, quality_factor=15.0)
SUPPORT_OWN = (("support.frequency_hz", 20.0), ("support.quality_factor", 15.0))
"""The support frame's own parameters as extra knobs (a list entry has no dotted key)."""


def _own(params, own):
    """``params`` with the extra knobs' values set: a dotted key, the support frame's, or
    the couplings'."""
    if "offset" in own:
        return _coupled(params, own)
    if "support.frequency_hz" not in own:
        return updated(params, own)
    return with_effects(params, support_resonance=[SupportResonance(
        dof="x", frequency_hz=own["support.frequency_hz"],
        quality_factor=own["support.quality_factor"])])


def _coupled(params, own):
    """The table's centre of mass ``offset`` [m] off the yaw axis in y, and the x sensor
    ``lever`` [m] off it (reading ``x - lever rz``)."""
    return with_effects(mass_offset(params, 1, own["offset"]), sensor_coupling=[
        SensorCoupling(dof="x", from_dof="rz", coefficient=-own["lever"])])


def _pair(model):
    return model.params, model.ip_frequency_hz


def _forward(params, dof, extra=()):
    """A Forward over the DOF's knobs (and ``extra`` own keys: (key, value)), as the fitter
    builds it: log coordinates, 0.3 per unit."""
    knobs = [k.name for k in active_knobs(params, dof)] + [key for key, _ in extra]
    origin = np.log([Model(params, 0.03).knob(k) for k in knobs[: len(knobs) - len(extra)]]
                    + [v for _, v in extra])

    def build(x):
        values = dict(zip(knobs, np.exp(origin + 0.3 * x).tolist(), strict=True))
        own = {k: values.pop(k) for k, _ in extra}
        model = Model(params, 0.03).with_knobs(values)
        return model.with_params(_own(model.params, own))

    return Forward(F, dof, build, np.zeros(len(knobs))), build, len(knobs)


@pytest.mark.parametrize("index", range(11))
def test_response_equals_the_plain_forward_model(baseline, index):
    name, dof, params = _structures(baseline)[index]
    forward, build, n = _forward(params, dof)
    rng = np.random.default_rng(index)
    for _ in range(3):  # moving points, so that cached parts are reused and rebuilt
        x = rng.normal(scale=0.2, size=n)
        forward.log_jacobian(x, np.full(n, 10.0))  # measures the parts' dependencies
        x2 = x.copy()
        x2[rng.integers(n)] += 0.1  # one knob moved: only the parts that depend on it rebuilt
        for point in (x, x2):
            # The same linear systems solved by two routes: rounding only.
            np.testing.assert_allclose(forward.response(point),
                                       measured_response(*_pair(build(point)), F, dof), rtol=1e-9)


def test_a_knob_of_another_dof_moved_keeps_the_response_right(baseline):
    # x read over the knobs of x and z, as in a joint fit: moving z's knobs one at a time
    # (a profile scan) may reuse x's last solve, which must then still be x's response
    names = list(dict.fromkeys(k.name for dof in ("x", "z") for k in active_knobs(baseline,
                                                                                   dof)))
    origin = np.log([Model(baseline, 0.03).knob(k) for k in names])

    def build(x):
        return Model(baseline, 0.03).with_knobs(
            dict(zip(names, np.exp(origin + 0.3 * x).tolist(), strict=True)))

    forward = Forward(F, "x", build, np.zeros(len(names)))
    x = np.zeros(len(names))
    forward.log_jacobian(x, np.full(len(names), 10.0))
    for k in range(len(names)):
        x = x.copy()
        x[k] += 0.1
        # The same linear systems solved by two routes: rounding only.
        np.testing.assert_allclose(forward.response(x),
                                   measured_response(*_pair(build(x)), F, "x"), rtol=1e-9)


@pytest.mark.parametrize("index", range(11))
def test_jacobian_equals_a_finite_difference_of_the_whole_response(baseline, index):
    name, dof, params = _structures(baseline)[index]
    extra = ((("effects.tilt_coupling.height_m", 0.004),) if name == "tilt_x"
             else SUPPORT_OWN if name == "support_x"
             else (("offset", 0.03), ("lever", 0.5)) if name == "coupled_x" else ())
    forward, build, n = _forward(params, dof, extra)
    x = np.random.default_rng(10 + index).normal(scale=0.1, size=n)
    jac = forward.log_jacobian(x, np.full(n, 10.0))

    def log_response(point):
        return np.log(measured_response(*_pair(build(point)), F, dof))

    # Central differences with h = 1e-4: truncation ~h^2 |f'''| and rounding ~1e-12/h,
    # both far below the forward model's own one-sided step error (next line).
    reference = np.empty_like(jac)
    for k in range(n):
        e = np.zeros(n)
        e[k] = 1e-4
        reference[:, k] = (log_response(x + e) - log_response(x - e)) / 2e-4
    # One-sided step h = 1e-6: error h/2 |d2 ln T/dx2|, up to ~1e-3 of a column's largest
    # entry at a sharp notch or resonance (measured 3e-4 at most on these structures).
    scale = np.abs(reference).max(axis=0)
    assert np.all(np.abs(jac - reference).max(axis=0) <= 2e-3 * scale + 1e-12), (
        np.abs(jac - reference).max(axis=0) / scale)


def test_parts_make_the_terms_of_all_elements_and_sum_to_the_model(baseline):
    terms = [t for _, part in STANDARD_PARTS for t in part(baseline, 0.03)]
    reference = all_elements(baseline, 0.03)
    assert [(t.element, t.matrix, t.coefficient) for t in terms] == [
        (t.element, t.matrix, t.coefficient) for t in reference]
    assert all(np.array_equal(a.row, b.row) for a, b in zip(terms, reference, strict=True))
    params = with_effects(baseline, internal_resonance=[IR],
                          tilt_coupling=TiltCoupling(height_m=0.01))
    model = assemble(params, 0.03)
    parts = model_parts(params, 0.03)
    assert [name for name, _ in parts][-1] == "effects"
    total = {kind: sum(summed_matrices(part(params, 0.03), len(model.coordinates))[kind]
                       for _, part in parts) for kind in ("mass", "stiffness", "loss")}
    for kind, matrix in total.items():
        reference = getattr(model, kind)
        # Summed part by part instead of in one product: rounding only.
        np.testing.assert_allclose(matrix, reference, rtol=0,
                                   atol=1e-12 * np.abs(reference).max())


def test_dependencies_are_measured_from_the_parts(baseline):
    forward, _, n = _forward(baseline, "x")
    forward.log_jacobian(np.zeros(n), np.full(n, 10.0))
    knobs = [k.name for k in active_knobs(baseline, "x")]
    depends = {name: {knobs[k] for k in np.flatnonzero(d)}
               for (name, _), d in zip(forward.parts, forward.depends, strict=True)}
    assert depends["optical_table"] == set() and depends["spring_box"] == set()
    assert depends["gas_filters"] == {k for k in knobs if k.startswith("gas.horizontal")}
    assert depends["little_pendula"] >= {"little_pendulum.length_m"}
    assert "ip_frequency_hz" in depends["ip_legs"]


def test_a_model_that_fails_gives_nan_and_a_zero_jacobian(baseline):
    def build(x):
        if x[0] > 0.5:
            raise ModelError("test: no model here")
        return Model(baseline, 0.03)

    forward = Forward(F, "x", build, np.zeros(1))
    assert np.all(np.isfinite(forward.response(np.zeros(1))))
    assert np.all(np.isnan(forward.response(np.ones(1))))
    assert not np.any(forward.log_jacobian(np.ones(1), np.full(1, 10.0)))


def test_a_part_reused_across_carryings_gives_each_its_own_matrices(baseline):
    """A part keeps its rows carried to the model's coordinates per carrying (the
    coordinates, the tilt's height, a vertical little pendulum): the same part asked for
    models of one structure but another tilt height, or another carrying, in turn, gives
    what a part never asked before gives for each (a key that left out the height would
    answer with the first model's lowered GAS rows)."""
    tilts = [with_effects(baseline, tilt_coupling=TiltCoupling(height_m=h)) for h in
             (0.01, 0.02)]
    vertical = with_effects(baseline, tilt_coupling=TiltCoupling(height_m=0.01),
                            little_pendulum_vertical=LittlePendulumVertical(
                                frequency_hz=15.0, damping=EffectDamping(quality_factor=30.0)))
    kept = dict(model_parts(tilts[0], 0.03))
    for params in (*tilts, vertical, tilts[0], tilts[1]):
        n = len(assemble(params, 0.03).coordinates)
        for name, fresh in model_parts(params, 0.03):
            if name in kept:
                assert kept[name].matrices(params, 0.03, n).tobytes() == fresh.matrices(
                    params, 0.03, n).tobytes(), name


def test_knob_edits_in_turn_each_equal_an_edit_of_their_own_configuration(baseline):
    """A knob edit starts from the last one when it sets the same parameters of the same
    configuration, and sets again only the values that differ (fit/knobs.py: _edited).
    Edits in turn -- one value moved, moved back, a zero's sign flipped, the same values on
    another configuration -- each equal ``updated`` of their own configuration, leaf for
    leaf (``repr``: -0.0 is not 0.0)."""
    h, v, q = ("gas.horizontal.frequency_hz", "gas.vertical.frequency_hz",
               "ip.damping.quality_factor")
    other = updated(baseline, {"ip.length_m": 0.6})  # a leaf no edit sets
    for params, values in [(baseline, {h: 0.1, v: 0.2, q: 3.0}),
                           (baseline, {h: 0.1, v: 0.25, q: 3.0}),
                           (baseline, {h: 0.1, v: 0.2, q: 3.0}),
                           (baseline, {h: 0.0, v: 0.2, q: 3.0}),
                           (baseline, {h: -0.0, v: 0.2, q: 3.0}),
                           (other, {h: -0.0, v: 0.2, q: 3.0}),
                           (baseline, {h: -0.0, v: 0.2, q: 3.0})]:
        edited = Model(params, 0.03).with_knobs(values).params
        assert repr(edited.model_dump()) == repr(updated(params, values).model_dump())


def test_the_product_of_the_nonzero_rows_alone_is_the_whole_product_bit_for_bit():
    """forward._rows_product, the Jacobian's ``dZ [q; 1]``: the rows of ``a`` that are not
    all zero multiplied alone, +0 elsewhere, are the whole product's floats (a row of a
    BLAS product does not depend on the rows beside it), for the shapes the Jacobian meets
    (driven coordinates m, parameters, frequencies; three rows in four zero); where ``b``
    is not finite, the whole product (``0 * inf`` is NaN, not +0)."""
    from hamsas_cli.fit.forward import _rows_product

    rng = np.random.default_rng(7)
    for m in (1, 2, 5, 13):
        for n_x in (1, 3, 9):
            for n_f in (1, 2, 300):
                a = rng.normal(size=(4 * n_x * m, m + 1))
                a[rng.random(len(a)) < 0.75] = 0.0
                b = rng.normal(size=(m + 1, n_f)) + 1j * rng.normal(size=(m + 1, n_f))
                assert _rows_product(a, b).tobytes() == (a @ b).tobytes(), (m, n_x, n_f)
    b[0, 0] = np.inf
    with np.errstate(invalid="ignore"):
        assert _rows_product(a, b).tobytes() == (a @ b).tobytes()
        assert np.isnan((a @ b)[~a.any(axis=1)]).any()  # (what the whole product gives)
