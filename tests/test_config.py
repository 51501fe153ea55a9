"""Tier 5: every user-facing config error is one clear line; the loader never crashes."""

from __future__ import annotations

import copy
import math
import re
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hamsas_cli.config.parameters import (
    baseline_path,
    config_hash,
    load_config,
    parse_yaml,
    read_yaml,
    validate,
)
from hamsas_cli.errors import ConfigError

REPO = Path(__file__).resolve().parents[1]


def test_shipped_baseline_is_configs_baseline():
    assert (REPO / "configs" / "baseline.yaml").read_bytes() == baseline_path().read_bytes()


def test_baseline_values_are_the_table(baseline):
    """Spot checks against T060037 sec. 2.3, typed in from the note."""
    assert baseline.optical_table.mass_kg == 906.0
    assert baseline.optical_table.inertia_kg_m2.yy == 531.6
    assert baseline.ip.length_m == 0.685
    assert baseline.gas.horizontal.wand_counterweight_distance_m == 0.242
    assert [v.frequency_hz for v in baseline.ip_variants] == [0.03, 0.02]
    assert math.isinf(baseline.little_pendulum.damping.quality_factor)


def test_exponent_without_dot_is_a_float():
    """PyYAML alone reads 1e3 as a string (YAML 1.1); our loader must not."""
    assert parse_yaml("a: 1e3\nb: .inf\nc: -2.5E-4\n") == {"a": 1000.0, "b": math.inf, "c": -2.5e-4}


def raw_baseline() -> dict:
    return read_yaml(baseline_path())


def error_for(data: dict) -> str:
    with pytest.raises(ConfigError) as info:
        validate(data, "cfg.yaml")
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("cfg.yaml: ")
    return message


@pytest.mark.parametrize(
    ("path", "value", "expected"),
    [
        (("optical_table", "mass_kg"), -3.0, r"optical_table\.mass_kg = -3\.0: input should be greater than 0"),
        (("optical_table", "mass_kg"), 0, r"optical_table\.mass_kg = 0: input should be greater than 0"),
        (("optical_table", "mass_kg"), "heavy", r"optical_table\.mass_kg = 'heavy': input should be a valid number"),
        (("optical_table", "mass_kg"), math.nan, r"optical_table\.mass_kg = nan: "),
        (("gas", "vertical", "notch_frequency_hz"), 0.01, r"gas\.vertical\.notch_frequency_hz = 0\.01: expected a notch above frequency_hz = 0\.03"),
        (("ip", "damping", "quality_factor"), -1.0, r"ip\.damping\.quality_factor = -1\.0: input should be greater than 0"),
        (("ip", "damping", "quality_factor"), math.nan, r"ip\.damping\.quality_factor = nan: expected a number, not NaN"),
        (("ip", "damping", "type"), "coulomb", r"ip\.damping\.type = 'coulomb': input should be 'viscous', 'hysteretic' or 'mixed'"),
        (("ip", "centre_of_mass_m"), 0.9, r"ip\.centre_of_mass_m = 0\.9: expected a distance below length_m = 0\.685"),
        (("frequency_grid", "points"), 1.5, r"frequency_grid\.points = 1\.5: input should be a valid integer"),
        (("gas", "stiffness_scale", "vertical"), [1, 1], r"gas\.stiffness_scale\.vertical = \[1, 1\]: list should have at least 4 items"),
    ],
)
def test_bad_values_name_file_key_value_and_expectation(path, value, expected):
    data = raw_baseline()
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    message = error_for(data)
    assert re.search(expected, message), message


def test_unknown_key_suggests_the_closest():
    data = raw_baseline()
    data["optical_table"]["mass_kgs"] = 906.0
    assert "optical_table.mass_kgs: unknown key; did you mean 'mass_kg'?" in error_for(data)


def test_missing_key():
    data = raw_baseline()
    del data["ip"]["length_m"]
    assert error_for(data) == "cfg.yaml: ip.length_m: missing key (required)"


def test_yaml_syntax_error_names_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1, 2\nb: 3\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml: line \d+, column \d+: "):
        load_config(bad)


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="file not found"):
        load_config(tmp_path / "nope.yaml")


def test_overrides_and_hash(baseline):
    changed = load_config(None, ["gas.vertical.frequency_hz=0.04"])
    assert changed.gas.vertical.frequency_hz == 0.04
    assert config_hash(changed) != config_hash(baseline)
    assert config_hash(load_config()) == config_hash(baseline)
    with pytest.raises(ConfigError, match="no key 'gas.verticl'"):
        load_config(None, ["gas.verticl.frequency_hz=0.04"])
    with pytest.raises(ConfigError, match="unknown key; did you mean 'frequency_hz'"):
        load_config(None, ["gas.vertical.frequncy_hz=0.04"])


# --------------------------------------------------------------------------- property-based
def _paths(node, prefix=()):
    if isinstance(node, dict):
        for key, value in node.items():
            yield prefix + (key,)
            yield from _paths(value, prefix + (key,))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield prefix + (i,)
            yield from _paths(value, prefix + (i,))


BASE = raw_baseline()
PATHS = list(_paths(BASE))
JUNK = st.one_of(
    st.none(), st.booleans(), st.integers(-10**6, 10**6),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8),
    st.lists(st.floats(allow_nan=True), max_size=5), st.dictionaries(st.text(max_size=4), st.integers(), max_size=3),
)


@st.composite
def mutated_configs(draw):
    data = copy.deepcopy(BASE)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(PATHS))
        parent = data
        try:
            for key in path[:-1]:
                parent = parent[key]
            action = draw(st.sampled_from(["replace", "delete", "add_unknown"]))
            if action == "replace":
                parent[path[-1]] = draw(JUNK)
            elif action == "delete" and isinstance(parent, dict):
                del parent[path[-1]]
            elif isinstance(parent, dict):
                parent[draw(st.text(min_size=1, max_size=6))] = draw(JUNK)
        except (KeyError, IndexError, TypeError):
            pass  # an earlier mutation removed this branch
    return data


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_configs())
def test_any_malformed_config_is_a_clean_one_line_error(data):
    """Whatever is thrown at the loader: it either validates or raises ConfigError with one
    line naming the file; no other exception escapes."""
    try:
        validate(data, "fuzz.yaml")
    except ConfigError as exc:
        message = str(exc)
        assert message.startswith("fuzz.yaml: ")
        assert "\n" not in message


@settings(max_examples=100, deadline=None)
@given(st.text(max_size=200))
def test_any_text_is_a_clean_error(text):
    try:
        data = parse_yaml(text, "t.yaml")
        validate(data, "t.yaml")
    except ConfigError as exc:
        assert str(exc).startswith("t.yaml") and "\n" not in str(exc)


def test_resolved_yaml_round_trips(baseline):
    from hamsas_cli.config.parameters import to_yaml
    again = validate(yaml.safe_load(to_yaml(baseline)), "roundtrip")
    assert again == baseline
