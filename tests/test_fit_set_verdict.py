"""Where a set's single fits start (the declared model in the forms the set ended in), and
what a fitted config writes of a form the fit left."""

from __future__ import annotations

from types import SimpleNamespace

from hamsas_cli.config.edits import knob_path_damping, updated
from hamsas_cli.fit.knobs import Model, active_knobs
from hamsas_cli.fit.set_verdict import formed_declared

GAS = "gas.vertical.damping"


def _joint(final: Model) -> SimpleNamespace:
    """What formed_declared reads of a joint fit: its final model and its problem's DOFs."""
    return SimpleNamespace(fit=SimpleNamespace(model=final),
                           problem=SimpleNamespace(parts=(SimpleNamespace(dof="z"),)))


def test_single_fits_start_in_the_set_s_final_forms_at_the_declared_knobs(baseline):
    """Declared mixed (fraction 0.3); the set ended viscous after its fraction ran to 0.988
    and its frequency moved. The single fits start viscous, every knob at its declared
    value, and have no fraction to fit (a knob of a form the set did not choose)."""
    declared = Model(updated(baseline, {f"{GAS}.type": "mixed", f"{GAS}.viscous_fraction": 0.3}),
                     0.03)
    final = declared.with_params(updated(declared.params, {
        f"{GAS}.type": "viscous", f"{GAS}.viscous_fraction": 0.988,
        "gas.vertical.frequency_hz": 0.0311}))
    start = formed_declared(_joint(final), declared)
    assert knob_path_damping(start.params, "gas.vertical").type == "viscous"
    assert start.params.gas.vertical.frequency_hz == baseline.gas.vertical.frequency_hz
    assert knob_path_damping(start.params, "gas.vertical").viscous_fraction == 0.3
    assert f"{GAS}.viscous_fraction" not in {k.name for k in active_knobs(start.params, "z")}


def test_a_mixed_form_the_set_chose_starts_the_single_fits_mixed(baseline):
    """Declared viscous; the set chose mixed: the single fits fit the fraction too, from
    the form's own start (0.5), not from the set's value."""
    declared = Model(baseline, 0.03)
    final = declared.with_params(updated(baseline, {
        f"{GAS}.type": "mixed", f"{GAS}.viscous_fraction": 0.8}))
    start = formed_declared(_joint(final), declared)
    damping = knob_path_damping(start.params, "gas.vertical")
    assert (damping.type, damping.viscous_fraction) == ("mixed", 0.5)
    assert f"{GAS}.viscous_fraction" in {k.name for k in active_knobs(start.params, "z")}


def test_a_pure_form_s_inert_fraction_is_written_as_declared(baseline):
    """A mixed loss that gave way to viscous leaves its fraction at 0.988 in the fitted
    parameters; a viscous loss ignores it, so the fitted config writes the declared 0.3
    (the user's), while a mixed form keeps its fitted fraction."""
    declared = updated(baseline, {f"{GAS}.viscous_fraction": 0.3})
    left = Model(updated(declared, {f"{GAS}.type": "viscous",
                                    f"{GAS}.viscous_fraction": 0.988}), 0.03)
    assert knob_path_damping(left.config(declared), "gas.vertical").viscous_fraction == 0.3
    assert knob_path_damping(left.config(), "gas.vertical").viscous_fraction == 0.988
    mixed = left.with_params(updated(left.params, {f"{GAS}.type": "mixed"}))
    assert knob_path_damping(mixed.config(declared), "gas.vertical").viscous_fraction == 0.988
