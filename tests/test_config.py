"""Tier 5: every user-facing config error is one clear line; the loader never crashes."""

from __future__ import annotations

import copy
import math
import os
import re
import tracemalloc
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
    with_ip_variants,
)
from hamsas_cli.config.yaml_text import MAX_ALIASES, MAX_DEPTH, MAX_NODES, format_value
from hamsas_cli.errors import ConfigError, DataError
from hamsas_cli.montecarlo.tolerances import load_tolerances
from hamsas_cli.tables import read_text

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


# --------------------------------------------------------------------------- issue 12
def refused(text: str) -> str:
    with pytest.raises(ConfigError) as info:
        parse_yaml(text, "h.yaml")
    message = str(info.value)
    assert message.startswith("h.yaml:") and "\n" not in message and len(message) < 400
    return message


def test_nesting_up_to_the_limit_and_not_beyond():
    lists = MAX_DEPTH - 1  # the top-level mapping is the first level
    assert parse_yaml("a: " + "[" * lists + "]" * lists)["a"] is not None
    assert f"nesting deeper than {MAX_DEPTH} levels" in refused(
        "a: " + "[" * (lists + 1) + "]" * (lists + 1))
    assert "nesting deeper" in refused("a: " + "[" * 900)  # unclosed, too: still one line


def test_alias_budget_and_expansion_budget():
    ok = "a: &x [1, 2]\nb: [" + ", ".join(["*x"] * MAX_ALIASES) + "]\n"
    assert len(parse_yaml(ok)["b"]) == MAX_ALIASES
    assert f"more than {MAX_ALIASES} alias uses" in refused(
        "a: &x 1\nb: [" + ", ".join(["*x"] * (MAX_ALIASES + 1)) + "]\n")
    bomb = ["l0: &l0 [a, a, a, a, a, a, a, a, a, a]"]
    bomb += [f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]" for i in range(1, 7)]
    # refused while read, not after building it: 10^7 leaves would take >= 80 MB of list
    # slots; the read stays far below (allocations traced, not time: the machine may be busy)
    tracemalloc.start()
    try:
        assert f"expands to more than {MAX_NODES} values" in refused("\n".join(bomb))
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 20e6, peak
    assert "used inside its own anchor" in refused("a: &x [1, *x]")


def test_duplicate_keys_are_refused_with_both_lines():
    assert refused("schema_version: 1\ngravity_m_s2: 9.81\nname: a\ngravity_m_s2: 1.62\n") == (
        "h.yaml: gravity_m_s2 given twice (lines 2 and 4): expected each key once")
    nested = "gas:\n  vertical:\n    frequency_hz: 0.03\n    frequency_hz: 0.04\n"
    assert "gas.vertical.frequency_hz given twice (lines 3 and 4)" in refused(nested)
    assert "ip_variants.1.name given twice on line 3" in refused(
        "ip_variants:\n- {name: a}\n- {name: b, name: c}\n")
    # a merge key is no duplicate: the explicit key overrides the merged one, as YAML says
    assert parse_yaml("b: &b {x: 1, y: 2}\nc:\n  <<: *b\n  x: 3\n")["c"] == {"x": 3, "y": 2}


@pytest.mark.parametrize(("text", "expected"), [
    ("a: !!float abc", "could not convert string to float: 'abc' (expected valid YAML)"),
    ("a: !!timestamp 2020-13-45", "month must be in 1..12"),
    ("a: !!python/object:os.system x", "could not determine a constructor"),
    ("a: \x1f", "unacceptable character #x001f"),
    ("{[1]: 2}", "found unhashable key"),
])
def test_constructor_errors_are_one_line(text, expected):
    assert expected in refused(text)


def test_error_lines_never_repr_a_huge_value():
    shared: list = ["lol"] * 10
    for _ in range(8):
        shared = [shared] * 10  # 10^9 leaves, a few hundred objects
    # a repr of 10^9 leaves would allocate gigabytes: the shown value is built from a few
    # hundred objects at most (allocations traced, not time)
    tracemalloc.start()
    try:
        shown = format_value(shared)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert len(shown) <= 80 and peak < 1e6, (shown, peak)
    data = raw_baseline()
    data["optical_table"]["mass_kg"] = shared
    message = error_for(data)
    assert len(message) < 300


def test_read_text_takes_regular_files_within_the_size_limit(tmp_path):
    small = tmp_path / "small.txt"
    small.write_text("é\n")
    assert read_text(small, "a text") == "é\n"
    big = tmp_path / "big.txt"
    big.write_bytes(b"#" * 101)
    with pytest.raises(DataError, match=r"big\.txt: 101 bytes: expected a text of at most "
                                        r"100 bytes"):
        read_text(big, "a text", max_bytes=100)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(ConfigError, match=r"pipe: is a FIFO \(named pipe\), not a regular file"):
        read_text(fifo, "a YAML file", ConfigError)
    with pytest.raises(DataError, match="is a directory, not a regular file"):
        read_text(tmp_path, "a text")
    with pytest.raises(DataError, match="is a character device"):
        read_text("/dev/zero", "a text")
    bad = tmp_path / "latin1.txt"
    bad.write_bytes(b"\xe9\n")
    with pytest.raises(DataError, match=r"cannot read as a text file \(UnicodeDecodeError"):
        read_text(bad, "a text")


@pytest.mark.parametrize(("key", "low", "high"), [
    ("feedback.highpass_hz", 1e-4, 1e4),
    ("ip_variants.0.frequency_hz", 1e-4, 1.0),
    ("spring_box.mass_kg", 1e-6, 1e6),
    ("ip.spacing_x_m", 1e-6, 1e3),
    ("gas.spacing_y_m", 1e-6, 1e3),
    ("little_pendulum.length_m", 1e-6, 1e3),
    ("optical_table.inertia_kg_m2.xx", 1e-12, 1e12),
    ("gravity_m_s2", 1e-3, 1e3),
    ("gas.stiffness_scale.vertical.0", 1e-3, 1e3),
    ("ip.counterweight.position_m", -1e3, 1e3),
    ("ip.damping.quality_factor", 1e-3, math.inf),
])
def test_ranges_accept_their_bounds_and_refuse_beyond(key, low, high):
    for value, ok in ((low, True), (low * (1 - 1e-9) if low > 0 else low * (1 + 1e-9), False),
                      (high, True), (None if math.isinf(high) else high * (1 + 1e-9), False)):
        if value is None:
            continue
        item = f"{key}={'.inf' if value == math.inf else repr(value)}"
        if ok:
            load_config(None, [item])
        else:
            with pytest.raises(ConfigError, match=rf"^--set {re.escape(key)} = .*: expected a "
                               r"number .*from .* \("):
                load_config(None, [item])


def test_set_errors_blame_the_set_or_name_the_file_with_it():
    with pytest.raises(ConfigError) as info:
        load_config(None, ["gas.vertical.frequency_hz=abc"])
    assert str(info.value) == ("--set gas.vertical.frequency_hz = 'abc': input should be a "
                               "valid number; expected a number [Hz] from 0.0001 to 10000")
    with pytest.raises(ConfigError, match=r"^--set gas\.vertical\.frequency_hz=\[1: column 3: "):
        load_config(None, ["gas.vertical.frequency_hz=[1"])
    with pytest.raises(ConfigError, match=r"baseline\.yaml with --set ip\.length_m=0\.1: "
                                          r"ip\.centre_of_mass_m = 0\.534: expected a distance"):
        load_config(None, ["ip.length_m=0.1"])
    with pytest.raises(ConfigError, match=r"^--set 'x': expected KEY\.PATH=VALUE \(use KEY=VALUE, no space\)$"):
        load_config(None, ["x"])


def test_a_wand_without_physical_size_is_refused():
    with pytest.raises(ConfigError, match=r"gas\.vertical: a notch at 10000 Hz over the 0\.03 Hz "
                                          r"resonance.* needs a wand payload arm b/r = "):
        load_config(None, ["gas.vertical.notch_frequency_hz=1e4"])
    with pytest.raises(ConfigError, match=r"expected a notch above frequency_hz = 0\.03"):
        load_config(None, ["gas.vertical.notch_frequency_hz=0.0300000000001"])


def test_ip_freq_words_the_range(baseline):
    with pytest.raises(ConfigError, match=r"^--ip-freq = 1e\+20: expected a number \[Hz\] from "
                                          r"0\.0001 to 1 \(an inverted pendulum is tuned"):
        with_ip_variants(baseline, [1e20])
    assert with_ip_variants(baseline, [1.0]).ip_variants[0].name == "ip1000mhz"


def test_shipped_baseline_and_tolerances_are_within_the_ranges(baseline):
    for path in (baseline_path(), REPO / "configs" / "baseline.yaml"):
        assert load_config(path) == baseline
    for path in (None, REPO / "configs" / "tolerances.yaml"):
        assert load_tolerances(path, baseline).keys


@pytest.mark.parametrize("entry, key, expected", [
    ("tilt_coupling: {height_m: 5.0}", "effects.tilt_coupling.height_m = 5",
     "from -1 to 1"),
    ("time_delay: [{dof: x, delay_s: -1.0e-3}]", "effects.time_delay.0.delay_s", "from 0 to 1"),
    ("internal_resonance: [{body: table, dof: x, frequency_hz: 1.0e-9, quality_factor: 10.0,"
     " modal_mass_fraction: 0.1}]", "effects.internal_resonance.0.frequency_hz",
     "from 0.0001 to 10000"),
    ("anti_alias: [{dof: x, order: 2, corner_hz: .inf}]", "effects.anti_alias.0.corner_hz",
     "a finite number"),
    ("little_pendulum_vertical: {frequency_hz: 15.0, damping: {quality_factor: 1.0e-6}}",
     "effects.little_pendulum_vertical.damping.quality_factor", "from 0.001 to inf"),
])
def test_effects_have_physical_ranges(tmp_path, entry, key, expected):
    """An effect's value outside its physical range is one line naming file, key, range."""
    path = tmp_path / "effects.yaml"
    path.write_text(f"extends: baseline\nname: effects\neffects:\n  {entry}\n")
    with pytest.raises(ConfigError) as info:
        load_config(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message
    assert key in message and expected in message
