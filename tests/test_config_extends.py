"""``extends:`` (a config carrying only its changes), ``hamsas config show|diff``, and IP
variant names that follow their frequency."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import (
    MAX_EXTENDS,
    baseline_path,
    config_hash,
    load_config,
    parse_yaml,
    to_yaml,
)
from hamsas_cli.errors import ConfigError

REPO = Path(__file__).resolve().parents[1]
EXAMPLE = REPO / "configs" / "examples" / "hysteretic_gas.yaml"
HAMSAS = Path(sys.executable).parent / "hamsas"
runner = CliRunner()


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def refused(path: Path, overrides: tuple[str, ...] = ()) -> str:
    with pytest.raises(ConfigError) as info:
        load_config(path, overrides)
    message = str(info.value)
    assert "\n" not in message
    return message


# --------------------------------------------------------------------------- extends
def test_a_child_is_the_baseline_with_its_change_as_a_set(tmp_path, baseline):
    child = write(tmp_path / "soft.yaml", "extends: baseline\nname: soft\n"
                  "gas:\n  vertical:\n    frequency_hz: 0.025\n")
    params = load_config(child)
    assert params.gas.vertical.frequency_hz == 0.025
    assert params.gas.vertical.notch_frequency_hz == 20.0  # the rest of gas.vertical kept
    assert params.name == "soft"
    same = load_config(None, ["gas.vertical.frequency_hz=0.025", "name=soft"])
    assert config_hash(params) == config_hash(same)
    assert config_hash(params) != config_hash(load_config(None, ["name=soft"]))
    assert "extends" not in to_yaml(params)


def test_a_relative_base_is_found_from_the_file_that_names_it(tmp_path, baseline):
    write(tmp_path / "bases" / "base.yaml", baseline_path().read_text())
    child = write(tmp_path / "runs" / "child.yaml",
                  "extends: ../bases/base.yaml\nname: child\nip:\n  length_m: 0.7\n")
    assert load_config(child) == load_config(None, ["name=child", "ip.length_m=0.7"])


def test_a_symlinked_file_finds_its_base_next_to_the_real_file(tmp_path):
    write(tmp_path / "real" / "base.yaml", "extends: baseline\nname: base\nip: {length_m: 0.7}\n")
    write(tmp_path / "real" / "child.yaml", "extends: base.yaml\nname: child\n")
    (tmp_path / "links").mkdir()
    (tmp_path / "links" / "child.yaml").symlink_to(tmp_path / "real" / "child.yaml")
    assert load_config(tmp_path / "links" / "child.yaml").ip.length_m == 0.7
    (tmp_path / "real" / "loop.yaml").symlink_to(tmp_path / "real" / "loop.yaml")
    write(tmp_path / "real" / "child.yaml", "extends: loop.yaml\nname: child\n")
    assert "loop.yaml: cannot read (Too many levels of symbolic links)" in refused(
        tmp_path / "links" / "child.yaml")


def test_a_chain_merges_mappings_and_replaces_lists(tmp_path, baseline):
    write(tmp_path / "b.yaml", "extends: baseline\nname: b\n"
          "gas:\n  spacing_x_m: 1.2\n  vertical: {damping: {quality_factor: 5.0}}\n"
          "ip_variants:\n- {name: ip30mhz, frequency_hz: 0.03}\n")
    a = write(tmp_path / "a.yaml", "extends: b.yaml\nname: a\n"
              "gas:\n  vertical: {damping: {type: hysteretic}}\n"
              "  stiffness_scale: {vertical: [1.0, 1.1, 1.0, 1.0]}\n")
    params = load_config(a)
    assert params.name == "a"
    assert params.gas.spacing_x_m == 1.2                       # from b
    assert params.gas.vertical.damping.quality_factor == 5.0   # from b, merged with a's type
    assert params.gas.vertical.damping.type == "hysteretic"    # from a
    assert params.gas.vertical.frequency_hz == 0.03            # from the baseline
    assert params.gas.stiffness_scale.vertical == [1.0, 1.1, 1.0, 1.0]
    assert [v.name for v in params.ip_variants] == ["ip30mhz"]  # b's list replaced the base's
    assert params.gas.horizontal == baseline.gas.horizontal


def test_a_cycle_is_refused_in_one_line_naming_the_chain(tmp_path):
    a, b = tmp_path / "a.yaml", tmp_path / "b.yaml"
    write(a, "extends: b.yaml\nname: a\n")
    write(b, "extends: a.yaml\nname: b\n")
    assert refused(a) == (f"{b}: extends = 'a.yaml': a cycle {a} -> {b} -> {a}: expected a "
                          "chain ending at a file without extends")
    itself = write(tmp_path / "self.yaml", "extends: ./self.yaml\nname: s\n")
    assert "a cycle" in refused(itself)


def test_the_chain_is_at_most_max_extends_deep(tmp_path):
    def chain(n: int) -> Path:  # f0 extends f1 ... extends f<n-1> extends baseline
        for i in range(n):
            base = f"f{i + 1}.yaml" if i + 1 < n else "baseline"
            write(tmp_path / str(n) / f"f{i}.yaml", f"extends: {base}\nname: f{i}\n")
        return tmp_path / str(n) / "f0.yaml"

    assert load_config(chain(MAX_EXTENDS)).name == "f0"  # MAX_EXTENDS bases, baseline last
    assert f"more than {MAX_EXTENDS} bases" in refused(chain(MAX_EXTENDS + 1))


def test_errors_name_the_file_that_sets_the_key(tmp_path):
    child = write(tmp_path / "child.yaml", "extends: baseline\nname: c\n"
                  "gas:\n  vertical:\n    dampng: {type: hysteretic}\n")
    assert refused(child).startswith(f"{child}: gas.vertical.dampng: unknown key; did you "
                                     "mean 'damping'?")
    write(child, "extends: baseline\nname: c\nip:\n  length_m: -1.0\n")
    assert refused(child).startswith(f"{child}: ip.length_m = -1.0: ")
    with_set = refused(child, ("gas.spacing_x_m=1.2",))
    assert with_set.startswith(f"{child} with --set gas.spacing_x_m=1.2: ip.length_m = -1.0")
    # a bad value the base sets, the child does not touch: the base's line
    base = write(tmp_path / "base.yaml", "extends: baseline\nname: base\n"
                 "optical_table: {mass_kg: heavy}\n")
    write(child, "extends: base.yaml\nname: c\nip:\n  length_m: 0.7\n")
    assert refused(child).startswith(f"{base}: optical_table.mass_kg = 'heavy': ")


@pytest.mark.parametrize(("text", "expected"), [
    ("extends: baseline\ngas: {spacing_x_m: 1.2}\n",
     "c.yaml: name: missing key (required in a file that extends another"),
    ("extends: [baseline]\nname: c\n",
     "c.yaml: extends = ['baseline']: expected 'baseline' or the path of a parameter file"),
    ("extends: ''\nname: c\n", "c.yaml: extends = '': expected 'baseline' or the path"),
    ('extends: "a\\0b"\nname: c\n', "c.yaml: extends = 'a\\x00b': expected 'baseline'"),
    ("extends: nowhere.yaml\nname: c\n",
     "c.yaml: extends = 'nowhere.yaml': {dir}/nowhere.yaml: file not found"),
])
def test_a_bad_extends_is_one_line(tmp_path, text, expected):
    message = refused(write(tmp_path / "c.yaml", text))
    assert message.startswith(str(tmp_path / expected.format(dir=tmp_path))), message


def test_every_file_of_the_chain_keeps_the_loader_limits(tmp_path):
    child = write(tmp_path / "c.yaml", "extends: b.yaml\nname: c\n")
    write(tmp_path / "b.yaml", "extends: baseline\nname: b\nname: again\n")
    assert refused(child).endswith(f"{tmp_path / 'b.yaml'}: name given twice (lines 2 and "
                                   "3): expected each key once")
    (tmp_path / "b.yaml").unlink()
    os.mkfifo(tmp_path / "b.yaml")
    assert "is a FIFO (named pipe), not a regular file" in refused(child)


# --------------------------------------------------------------------------- config show|diff
def test_config_show_loads_again_to_the_same_hash(tmp_path):
    sets = ["--set", "ip.length_m=0.7", "--set", "ip_variants.1.frequency_hz=0.025"]
    result = runner.invoke(app, ["config", "show", str(EXAMPLE), *sets])
    assert result.exit_code == 0, result.output
    shown = write(tmp_path / "shown.yaml", result.stdout)
    expected = load_config(EXAMPLE, ["ip.length_m=0.7", "ip_variants.1.frequency_hz=0.025"])
    assert config_hash(load_config(shown)) == config_hash(expected)
    data = parse_yaml(result.stdout)
    assert "extends" not in data
    assert data["gas"]["vertical"]["damping"]["type"] == "hysteretic"
    assert data["ip_variants"][1] == {"name": "ip25mhz", "frequency_hz": 0.025}


def test_config_diff_lists_exactly_the_changed_keys():
    base = str(REPO / "configs" / "baseline.yaml")
    result = runner.invoke(app, ["config", "diff", base, str(EXAMPLE)])
    assert result.exit_code == 1, result.output
    assert result.stdout.splitlines() == [
        "name: baseline -> hysteretic_gas",
        "description: T060037-00 (Boschi, Sannibale, De Salvo, Feb 2006) parameter table -> "
        "T060037-00 baseline, GAS vertical loss hysteretic (structural) instead of viscous",
        "gas.vertical.damping.type: viscous -> hysteretic",
    ]
    same_names = ["--set", "name=x", "--set", "description=y"]  # the --set applies to both
    result = runner.invoke(app, ["config", "diff", base, str(EXAMPLE), *same_names])
    assert result.stdout == "gas.vertical.damping.type: viscous -> hysteretic\n"
    result = runner.invoke(app, ["config", "diff", base, base])
    assert (result.exit_code, result.stdout) == (0, "")


def test_config_diff_marks_added_and_removed_keys(tmp_path):
    one = write(tmp_path / "one.yaml", "extends: baseline\nname: baseline\n"
                "ip_variants: [{name: ip30mhz, frequency_hz: 0.03}]\n"
                "effects: {}\n")
    base = str(REPO / "configs" / "baseline.yaml")
    result = runner.invoke(app, ["config", "diff", base, str(one)])
    lines = result.stdout.splitlines()
    assert "- ip_variants.1.name: ip20mhz" in lines
    assert "- ip_variants.1.frequency_hz: 0.02" in lines
    assert "- effects: null" in lines
    assert all(line.startswith(("- ip_variants.1.", "- effects", "+ effects."))
               for line in lines), lines
    back = runner.invoke(app, ["config", "diff", str(one), base]).stdout.splitlines()
    assert "+ ip_variants.1.frequency_hz: 0.02" in back


def test_config_errors_are_one_line_and_exit_2(tmp_path):
    bad = write(tmp_path / "bad.yaml", "extends: baseline\nname: b\nip: {length_m: -1.0}\n")
    for args in (["config", "show", str(bad)],
                 ["config", "diff", str(bad), str(EXAMPLE)],
                 ["config", "show", "--set", "ip.length_m=abc"]):
        result = runner.invoke(app, args)
        assert result.exit_code == 2, args
        assert result.stderr.count("\n") == 1 and result.stderr.startswith("hamsas: error: ")
    assert f"{bad}: ip.length_m = -1.0" in runner.invoke(app, ["config", "show", str(bad)]).stderr


def test_the_installed_script_exits_like_diff():
    base = str(REPO / "configs" / "baseline.yaml")
    codes = [subprocess.run([str(HAMSAS), "config", "diff", base, other],
                            capture_output=True, text=True, check=False).returncode
             for other in (base, str(EXAMPLE))]
    assert codes == [0, 1]  # 2 for an error: test_config_errors_are_one_line_and_exit_2


# --------------------------------------------------------------------------- variant names
def test_a_set_frequency_renames_a_derived_variant_name(baseline):
    params = load_config(None, ["ip_variants.0.frequency_hz=0.04"])
    assert [(v.name, v.frequency_hz) for v in params.ip_variants] == [
        ("ip40mhz", 0.04), ("ip20mhz", 0.02)]
    assert load_config(None, ["ip_variants.1.frequency_hz=0.0125"]).ip_variants[1].name == \
        "ip12p5mhz"
    edited = with_values(baseline, {"ip_variants.0.frequency_hz": 0.05})
    assert edited.ip_variants[0].name == "ip50mhz"


def test_a_free_variant_name_is_kept(tmp_path):
    params = load_config(None, ["ip_variants.0.name=soft", "ip_variants.0.frequency_hz=0.04"])
    assert params.ip_variants[0].name == "soft"
    child = write(tmp_path / "c.yaml", "extends: baseline\nname: c\n"
                  "ip_variants: [{name: remedy, frequency_hz: 0.02}]\n")
    assert load_config(child, ["ip_variants.0.frequency_hz=0.015"]).ip_variants[0].name == \
        "remedy"


def test_a_variant_name_that_lies_is_refused(tmp_path):
    child = write(tmp_path / "c.yaml", "extends: baseline\nname: c\n"
                  "ip_variants: [{name: ip30mhz, frequency_hz: 0.04}]\n")
    assert refused(child) == (f"{child}: ip_variants.0.frequency_hz = 0.04: expected the "
                              "frequency its name ip30mhz says, or the name ip40mhz (or one "
                              "not of the form ip<N>mhz)")
    assert refused(None, ("ip_variants.1.name=ip25mhz",)).endswith(
        "ip_variants.1.frequency_hz = 0.02: expected the frequency its name ip25mhz says, or "
        "the name ip20mhz (or one not of the form ip<N>mhz)")


def test_the_cli_runs_a_set_frequency_under_its_name():
    result = runner.invoke(app, ["config", "show", "--set", "ip_variants.0.frequency_hz=0.04"])
    assert "- name: ip40mhz\n  frequency_hz: 0.04\n" in result.stdout
    assert "ip30mhz" not in result.stdout
