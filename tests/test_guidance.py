"""A first user's mistakes meet a guide, and the tables say what they show (issue 19).

Through typer's CliRunner (exit code and the one line), except where the line is printed by
the entry point itself (``hamsas:`` once per line), which runs as the ``hamsas`` script.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hamsas_cli import cli
from hamsas_cli.cli.app import app
from hamsas_cli.config.parameters import load_config, with_ip_variants
from hamsas_cli.errors import ConfigError

runner = CliRunner()
SLIP = "did you mean 0.030 (30 mHz)?"


def one_line(args: list[str]) -> str:
    """Exit 2 and one line, no traceback: that line."""
    result = runner.invoke(app, args)
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert result.exit_code == 2 and len(lines) == 1, result.output
    assert "Traceback" not in result.output
    return lines[0]


@pytest.mark.parametrize("args", [
    ["modes", "--ip-freq", "30"],
    ["modes", "--set", "ip_variants.0.frequency_hz=30"],
    ["modes", "--set", "ip.frequency_hz=30"],
    ["synth", "--ip-freq", "30", "-o", "never.csv"],
    ["sweep", "--set", "ip.frequency_hz=0.02,30"],
], ids=lambda a: " ".join(a))
def test_an_ip_frequency_in_mhz_typed_as_hz_is_refused_with_the_guess(args, tmp_path,
                                                                     monkeypatch):
    monkeypatch.chdir(tmp_path)
    line = one_line(args)
    assert "= 30" in line and "from 0.0001 to 1 (" in line and line.endswith(SLIP), line
    assert not any(tmp_path.iterdir())


def test_an_ip_frequency_in_a_file_is_refused_with_the_guess(tmp_path):
    cfg = tmp_path / "ip.yaml"
    cfg.write_text("extends: baseline\nname: typo\nip_variants:\n"
                   "  - {name: soft, frequency_hz: 30}\n")
    with pytest.raises(ConfigError, match=r"ip_variants\.0\.frequency_hz = 30: .*"
                                          r"did you mean 0\.030 \(30 mHz\)\?$"):
        load_config(cfg)


def test_the_guess_is_only_given_where_mhz_is_likely(baseline):
    """1.5 Hz is no IP frequency, but 1.5 mHz is no likely one either: no guess."""
    with pytest.raises(ConfigError) as exc:
        with_ip_variants(baseline, [1.5])
    assert "did you mean" not in str(exc.value)
    assert with_ip_variants(baseline, [1.0]).ip_variants[0].frequency_hz == 1.0


def test_set_ip_frequency_is_the_ip_frequency_everywhere(baseline):
    """``--set ip.frequency_hz=F`` is ``--ip-freq F``: one variant, named for F."""
    assert load_config(None, ["ip.frequency_hz=0.02"]) == with_ip_variants(baseline, [0.02])
    line = one_line(["modes", "--set", "ip.frequency_hz=soft"])
    assert line.endswith("--set ip.frequency_hz = 'soft': expected a number [Hz]"), line


@pytest.mark.parametrize("command", ["modes", "sweep"])
def test_set_with_a_space_says_use_key_equals_value(command):
    line = one_line([command, "--set", "gas.vertical.frequency_hz", "0.04"])
    assert line.endswith("--set gas.vertical.frequency_hz: expected KEY=VALUE; use "
                         "--set gas.vertical.frequency_hz=0.04 (no space)"), line


@pytest.mark.parametrize("words", [
    ["--set", "gas.vertical.frequency_hz", "0.04", "configs/baseline.yaml"],
    ["configs/baseline.yaml", "--set", "gas.vertical.frequency_hz", "0.04"],
], ids=["set-first", "config-first"])
def test_set_with_a_space_and_a_config_says_use_key_equals_value(words, monkeypatch, capsys):
    """With a CONFIG argument too, the VALUE taken for CONFIG makes one word an "extra
    argument" for click, a usage error before the command runs: the entry point's line
    must still say to join KEY and VALUE (run as the ``hamsas`` script runs it)."""
    monkeypatch.setattr(sys, "argv", ["hamsas", "modes", *words])
    assert cli._run() == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1, err
    assert err == ("hamsas: error: modes: --set gas.vertical.frequency_hz: expected KEY=VALUE; "
                   "use --set gas.vertical.frequency_hz=0.04 (no space)\n"), err


def test_a_partial_config_without_extends_is_told_to_add_it(tmp_path):
    cfg = tmp_path / "partial.yaml"
    cfg.write_text("name: soft\ngas:\n  vertical:\n    frequency_hz: 0.04\n")
    line = one_line(["modes", str(cfg)])
    assert line.startswith(f"hamsas: error: {cfg}: neither extends: nor schema_version")
    assert "`extends: baseline`" in line


@pytest.mark.parametrize("text", ["", "\n\n", "# nothing but a comment\n"])
def test_an_empty_file_is_called_empty(tmp_path, text):
    cfg = tmp_path / "empty.yaml"
    cfg.write_text(text)
    assert one_line(["modes", str(cfg)]).startswith(f"hamsas: error: {cfg}: the file is empty")


@pytest.mark.parametrize(("args", "expected"), [
    (["transmisibility"], "hamsas: error: No such command 'transmisibility'."),
    (["modes", "--bogus"], "hamsas: error: modes: No such option: --bogus"),
])
def test_hamsas_is_named_once_per_line(args, expected):
    script = Path(sys.executable).with_name("hamsas")
    done = subprocess.run([str(script), *args], capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.startswith(expected), done.stderr
    assert all(line.count("hamsas:") == 1 for line in done.stderr.splitlines()), done.stderr


@pytest.mark.parametrize(("args", "words"), [
    (["modes", "--ip-freq", "0.03"], ["# frequency_hz: undamped natural frequency [Hz]",
                                      "little pendulum", "ip.*: the IP leg tops"]),
    (["noise", "--ip-freq", "0.03"], ["# rms: the table's RMS motion over the noise grid, "
                                      "0.01-40 Hz", "below 1 a violation"]),
    (["sweep", "--set", "ip.frequency_hz=0.03"], ["# mode_hz:", "Tx10Hz_dB",
                                                  "coupl_dB: the largest"]),
])
def test_a_table_has_a_legend(args, words, tmp_path, no_figure_pixels):
    result = runner.invoke(app, [*args, "--out", str(tmp_path / "run")]
                           if args[0] != "modes" else args)
    assert result.exit_code == 0, result.output
    for word in words:
        assert word in result.output, (word, result.output)
    lines = result.output.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("# ") and any(
        w.startswith("# ") and w in line for w in words))
    legend = [line for line in lines[start:] if line.startswith("# ")]
    assert max(len(line) for line in legend) <= 100, legend


def test_seed_notes_is_text_in_a_terminal_and_markdown_on_request():
    text = runner.invoke(app, ["seed-notes"])
    assert text.exit_code == 0 and text.output.startswith("IP FREQUENCY\n")
    assert max(len(line) for line in text.output.splitlines()) <= 88
    assert "<- chosen" in text.output and not any(line.startswith("|") for line in text.output.splitlines())
    md = runner.invoke(app, ["seed-notes", "--format", "md"])
    assert md.exit_code == 0 and md.output.startswith("| topic | quantity |")


def test_ground_file_column_takes_one_column(tmp_path):
    """``--ground FILE:COLUMN``: that column alone (by its name or the part before
    ``_asd_m_per_rthz``); a plain FILE: the envelope of all; an unknown column: one line."""
    from hamsas_cli.noise.ground import site_spectra
    from hamsas_cli.tables import read_table, split_column

    csv = tmp_path / "site.csv"
    csv.write_text("frequency_hz,x_asd_m_per_rthz,z_asd_m_per_rthz\n0.1,1e-6,2e-7\n1,1e-8,3e-9\n")
    path, column = split_column(f"{csv}:z")
    assert (path, column) == (csv, "z")
    assert split_column(csv) == (csv, None)
    (one,) = site_spectra(read_table(path), column)
    assert one.name == "site.csv:z_asd_m_per_rthz" and one.asd.tolist() == [2e-7, 3e-9]
    assert len(site_spectra(read_table(csv))) == 2
    line = one_line(["noise", "--ground", f"{csv}:q", "--out", str(tmp_path / "run")])
    assert f"{csv}: no column 'q'" in line and not (tmp_path / "run").exists()
