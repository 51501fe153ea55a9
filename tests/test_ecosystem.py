"""Files and output for the ecosystem (issue 11, item 4): gwpy, astropy units, HDF5 scales, JSON.

The HDF5 contract checked here is the one measured on gwpy 4.1.0 (docs/output.md, "For other
tools"): ``FrequencySeries.read(file, path=...)`` passes *every* attribute of the dataset to
the ``FrequencySeries`` constructor, so a gwpy dataset carries ``unit``, ``xunit``,
``xindex`` (the frequencies, an attribute), ``x0`` and ``name`` and nothing else (not
``units``, not a dimension scale). gwpy is not a dependency of hamsas: the test that reads
with gwpy itself is skipped in CI and runs where gwpy is installed.
"""

from __future__ import annotations

import json
import math

import h5py
import numpy as np
import pytest
from conftest import unsaved_figures
from typer.testing import CliRunner

from hamsas_cli.cli.root import app
from hamsas_cli.io.hdf5 import GWPY_GROUP, key_unit, read_transmissibility

runner = CliRunner()
#: Figures built, saved empty (conftest.unsaved_figures): these tests are about what a run
#: writes beside them (HDF5 attributes, JSON).
pytestmark = pytest.mark.usefixtures("no_figure_pixels")

#: Every unit string hamsas writes to transmissibility.h5, noise.h5 and sweep.h5 (and the
#: config-key units of sweep.h5). astropy 8.0.3 parsed each of them with
#: ``astropy.units.Unit(s, parse_strict="raise")`` in a scratch venv (with gwpy 4.1.0,
#: h5py 3.16.0) on 2026-12-18; "dimensionless" and prose such as "m/m (translations)" fail.
ASTROPY_UNITS = frozenset({
    "", "1", "Hz", "s", "m", "rad", "kg", "N", "dB",
    "m^2/Hz", "rad^2/Hz", "m/Hz^(1/2)", "rad/Hz^(1/2)",
    "m/m", "rad/rad", "m/rad", "rad/m", "m/s", "m/s^2",
    "kg m", "kg m^2", "kg m/rad", "kg m^2/rad",
    "N/m", "N/rad", "N m/rad", "N s/m", "N s/rad", "N s", "N m s/rad",
})

#: What gwpy 4.1.0 writes on a FrequencySeries with irregular frequencies (unit, name, x0,
#: xindex) plus xunit, which its reader accepts; nothing else may be there.
GWPY_ATTRIBUTES = {"unit", "xunit", "xindex", "x0", "name"}

#: Attributes of the HDF5 dimension-scale API (fixed-length ASCII by its specification).
SCALE_ATTRIBUTES = {"CLASS", "NAME", "REFERENCE_LIST", "DIMENSION_LIST", "DIMENSION_LABELS"}

N_T, N_NOISE = 60, 80


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict[str, object]:
    out = tmp_path_factory.mktemp("eco")
    with unsaved_figures():
        return _files(out)


def _files(out) -> dict[str, object]:
    t = runner.invoke(app, ["transmissibility", "--ip-freq", "0.03", "--points", str(N_T),
                            "--out", str(out / "t")])
    assert t.exit_code == 0, t.output
    n = runner.invoke(app, ["noise", "--ip-freq", "0.03", "--out", str(out / "n"),
                            "--set", f"noise.frequency_grid.points={N_NOISE}"])
    assert n.exit_code == 0, n.output
    s = runner.invoke(app, ["sweep", "--set", "ip.frequency_hz=0.02:0.04:2",
                            "--set", "little_pendulum.length_m=0.03,0.04",
                            "--fix", "noise.frequency_grid.points=60", "--out", str(out / "s")])
    assert s.exit_code == 0, s.output
    return {"transmissibility": out / "t" / "ip30mhz" / "transmissibility.h5",
            "noise": out / "n" / "ip30mhz" / "noise.h5", "sweep": out / "s" / "sweep.h5"}


def _objects(f: h5py.File, kind: type) -> dict[str, h5py.HLObject]:
    """Every dataset or group of ``f`` by path (visititems stops at a non-None return)."""
    found: dict[str, h5py.HLObject] = {}

    def visit(name: str, obj: h5py.HLObject) -> None:
        if isinstance(obj, kind):
            found[name] = obj

    f.visititems(visit)
    return found


def _datasets(f: h5py.File) -> dict[str, h5py.Dataset]:
    return _objects(f, h5py.Dataset)


def _is_gwpy(name: str) -> bool:
    return name.split("/")[0] == GWPY_GROUP


@pytest.mark.parametrize("kind", ["transmissibility", "noise", "sweep"])
def test_every_unit_attribute_is_an_astropy_unit(files, kind):
    with h5py.File(files[kind], "r") as f:
        seen = set()
        for name, ds in _datasets(f).items():
            key = "unit" if _is_gwpy(name) else "units"
            assert key in ds.attrs, f"{name}: no {key!r}"
            units = {str(u) for u in np.ravel(ds.attrs[key])}
            if _is_gwpy(name):
                units.add(ds.attrs["xunit"])
            assert units <= ASTROPY_UNITS, f"{name}: {units - ASTROPY_UNITS}"
            seen |= units
        for g in _objects(f, h5py.Group).values():
            if "rms_units" in g.attrs:
                assert g.attrs["rms_units"] in ASTROPY_UNITS
    assert seen - {""}  # not vacuous


def test_mixed_units_are_per_entry(files):
    with h5py.File(files["transmissibility"], "r") as f:
        t = f["transmissibility"]
        units = t.attrs["units"]
        assert units.shape == t.shape[1:]
        assert units[0, 0] == "m/m" and units[3, 3] == "rad/rad"
        assert units[0, 4] == "m/rad" and units[4, 0] == "rad/m"
        assert "translations" in t.attrs["description"]
        coords = list(f["model/coordinates"].asstr()[()])
        mass = f["model/mass_matrix"].attrs["units"]
        x, rx = coords.index("table.x"), coords.index("table.rx")
        assert (mass[x, x], mass[rx, rx], mass[rx, x]) == ("kg", "kg m^2/rad", "kg m")
        assert f["model/stiffness_matrix"].attrs["units"][rx, rx] == "N m/rad"
    with h5py.File(files["noise"], "r") as f:
        assert list(f["budget/x/bands"].attrs["units"]) == ["Hz", "Hz", "", "Hz"]
        assert f["budget/x/margin"].attrs["units"] == ""
        assert "requirement ASD" in f["budget/x/margin"].attrs["description"]
    with h5py.File(files["sweep"], "r") as f:
        assert list(f["points"].attrs["units"]) == ["Hz", "m"]
        assert list(f["features/rms_m_or_rad"].attrs["units"]) == ["m"] * 3 + ["rad"] * 3
        assert f["features/t_x_10hz_db"].attrs["units"] == "dB"


def test_config_key_units_come_from_the_key_names():
    for key, unit in (("ip.frequency_hz", "Hz"), ("ip_frequency_hz", "Hz"),
                      ("optical_table.mass_kg", "kg"), ("optical_table.inertia_kg_m2", "kg m^2"),
                      ("gravity_m_s2", "m/s^2"), ("feedback.gain_n_s_m", "N s/m"),
                      ("noise.ground.asd_at_1hz_m_per_rthz", "m/Hz^(1/2)"),
                      ("little_pendulum.length_m", "m"), ("gas.stiffness_scale", ""),
                      ("noise.frequency_grid.points", "")):
        assert key_unit(key) == unit and unit in ASTROPY_UNITS


@pytest.mark.parametrize("kind", ["transmissibility", "noise"])
def test_gwpy_datasets_carry_gwpys_attributes_and_nothing_else(files, kind):
    with h5py.File(files[kind], "r") as f:
        grid = f["frequency_hz"][()]
        series = {n: ds for n, ds in _datasets(f).items() if _is_gwpy(n)}
        assert len(series) == (6 if kind == "transmissibility" else 18)
        for name, ds in series.items():
            assert set(ds.attrs) == GWPY_ATTRIBUTES, name
            assert ds.ndim == 1 and ds.shape == grid.shape, name
            assert ds.attrs["xunit"] == "Hz"
            assert ds.attrs["xindex"].dtype == np.float64
            np.testing.assert_array_equal(ds.attrs["xindex"], grid)
            assert ds.attrs["x0"] == grid[0]
            assert isinstance(ds.attrs["name"], str) and ds.attrs["name"]
        if kind == "transmissibility":
            assert f["gwpy/x"].attrs["unit"] == "m/m" and f["gwpy/rz"].attrs["unit"] == "rad/rad"
            np.testing.assert_array_equal(f["gwpy/ry"][()], f["transmissibility"][:, 4, 4])
        else:
            assert f["gwpy/asd/x"].attrs["unit"] == "m/Hz^(1/2)"
            assert f["gwpy/asd/rx"].attrs["unit"] == "rad/Hz^(1/2)"
            for dof in ("x", "rz"):
                np.testing.assert_allclose(f[f"gwpy/asd/{dof}"][()] ** 2,
                                           f[f"budget/{dof}/total"][()], rtol=1e-12)
                np.testing.assert_allclose(f[f"gwpy/requirement_asd/{dof}"][()] ** 2,
                                           f[f"budget/{dof}/requirement"][()], rtol=1e-12)
                np.testing.assert_allclose(f[f"gwpy/ground_asd/{dof}"][()] ** 2,
                                           f[f"ground/{dof}"][()], rtol=1e-12)


@pytest.mark.parametrize("kind", ["transmissibility", "noise"])
def test_the_frequency_axis_is_a_dimension_scale(files, kind):
    with h5py.File(files[kind], "r") as f:
        scale = f["frequency_hz"]
        assert scale.is_scale
        on_grid = [n for n, ds in _datasets(f).items() if not _is_gwpy(n)
                   and n != "frequency_hz" and ds.ndim and ds.shape[0] == len(scale)]
        assert len(on_grid) >= (1 if kind == "transmissibility" else 60)
        for name in on_grid:
            dim = f[name].dims[0]
            assert len(dim) == 1 and dim[0] == scale, name
            assert dim.label == "frequency"
        if kind == "transmissibility":
            t = f["transmissibility"]
            assert t.dims[1][0] == f["output_dofs"] and t.dims[2][0] == f["input_dofs"]
            assert [d.label for d in t.dims] == ["frequency", "output", "input"]


def test_sweep_axes_are_dimension_scales(files):
    with h5py.File(files["sweep"], "r") as f:
        assert f["points"].dims[1][0] == f["keys"]
        assert f["features/min_margin"].dims[1][0] == f["table_dofs"]
        assert f["features/min_margin"].dims[1].label == "table_dof"


@pytest.mark.parametrize("kind", ["transmissibility", "noise", "sweep"])
def test_strings_are_utf8_and_read_back_as_str(files, kind):
    with h5py.File(files[kind], "r") as f:
        string_sets = 0
        for name, ds in _datasets(f).items():
            info = h5py.check_string_dtype(ds.dtype)
            if info is not None:
                string_sets += 1
                assert info.encoding == "utf-8", name
                assert all(isinstance(v, str) for v in ds.asstr()[()]), name
            for key in set(ds.attrs) - SCALE_ATTRIBUTES:
                info = h5py.check_string_dtype(ds.attrs.get_id(key).dtype)
                if info is not None:
                    assert info.encoding == "utf-8", f"{name}.{key}"
        assert string_sets >= {"transmissibility": 6, "noise": 0, "sweep": 2}[kind]
        for key in ("schema", "config_yaml", "source"):
            assert isinstance(f.attrs[key], str)
            assert h5py.check_string_dtype(f.attrs.get_id(key).dtype).encoding == "utf-8"


def test_the_reader_returns_str(files):
    stored = read_transmissibility(files["transmissibility"])
    assert stored.result.outputs == ("x", "y", "z", "rx", "ry", "rz")
    assert all(type(c) is str for c in stored.coordinates + stored.result.inputs)


def test_gwpy_reads_the_noise_asd_and_the_transmissibility(files):
    """Runs only where gwpy is installed (it is not a hamsas dependency: skipped in CI)."""
    gwpy_fs = pytest.importorskip("gwpy.frequencyseries")
    with h5py.File(files["noise"], "r") as f:
        grid = f["frequency_hz"][()]
        total = f["budget/x/total"][()]
    asd = gwpy_fs.FrequencySeries.read(files["noise"], path="gwpy/asd/x")
    np.testing.assert_array_equal(asd.frequencies.value, grid)
    assert str(asd.frequencies.unit) == "Hz" and asd.unit.to_string() == "m / Hz(1/2)"
    np.testing.assert_allclose(asd.value ** 2, total, rtol=1e-12)
    with h5py.File(files["transmissibility"], "r") as f:
        t_x = f["transmissibility"][:, 0, 0]
    t = gwpy_fs.FrequencySeries.read(files["transmissibility"], path="gwpy/x")
    np.testing.assert_array_equal(t.value, t_x)
    assert t.unit.physical_type == "dimensionless"


# ------------------------------------------------------------------------------- --json
def _strict(text: str) -> object:
    """json.loads refusing NaN and Infinity (not JSON)."""
    def refuse(token: str) -> None:
        raise AssertionError(f"{token} in JSON output")

    return json.loads(text, parse_constant=refuse)


def _run(*args: str) -> tuple[object, str]:
    """(the --json document, the table) of one command."""
    doc = runner.invoke(app, [*args, "--json"])
    assert doc.exit_code == 0, doc.output
    table = runner.invoke(app, list(args))
    assert table.exit_code == 0, table.output
    return _strict(doc.stdout), table.stdout


def test_modes_json_and_null_for_an_infinite_q():
    doc, table = _run("modes", "--ip-freq", "0.03")
    modes = doc["variants"]["ip30mhz"]["modes"]
    assert doc["units"]["frequency_hz"] == "Hz" and len(modes) == 12
    first = next(line for line in table.splitlines() if line.split()[:1] == ["1"]).split()
    assert f"{modes[0]['frequency_hz']:.5g}" == first[1]
    assert f"{modes[0]['quality_factor']:.3g}" == first[2] and modes[0]["dominant_dof"] == first[3]
    lossless = [f"--set={k}.damping.quality_factor=.inf"
                for k in ("gas.vertical", "gas.horizontal", "ip", "little_pendulum")]
    doc, table = _run("modes", "--ip-freq", "0.03", *lossless)
    assert " inf " in table
    assert doc["variants"]["ip30mhz"]["modes"][0]["quality_factor"] is None


def test_derived_json():
    doc, table = _run("derived", "--ip-freq", "0.03")
    q = doc["variants"]["ip30mhz"]["quantities"]["gas.vertical.stiffness_per_filter"]
    line = next(x for x in table.splitlines() if x.startswith("gas.vertical.stiffness_per_"))
    assert f"{q['value']:.5g}" == line.split()[1] and q["unit"] == line.split()[2] == "N/m"


def test_coupling_json():
    doc, table = _run("coupling", "--ip-freq", "0.03", "--points", "200",
                      "--set", "optical_table.centre_of_mass_offset_m=[0.0, 0.0, 0.01]")
    v = doc["variants"]["ip30mhz"]
    assert doc["units"]["coupling_db"] == "dB" and len(v["coupling_db"]) == 6
    rows = {x.split()[0]: x.split()[1:] for x in table.splitlines()
            if x.split()[:1] and x.split()[0] in ("x", "y", "z", "rx", "ry", "rz")}
    # the table says "<-180" where a coupling is round-off (units.ROUND_OFF_COUPLING_DB)
    assert [f"{c:.1f}" if c >= -180 else "<-180" for c in v["coupling_db"][0]] == rows["x"]
    assert f"largest cross-coupling {v['largest_cross_coupling_db']:.1f} dB" in table


def test_noise_json(tmp_path):
    doc, table = _run("noise", "--ip-freq", "0.03", "--out", str(tmp_path),
                      "--set", "noise.frequency_grid.points=80")
    x = doc["variants"]["ip30mhz"]["dofs"]["x"]
    line = next(s for s in table.splitlines() if s.startswith("x    ip30mhz")).split()
    assert f"{x['rms']:.3g}" == line[2] and x["unit"] == line[3] == "m"
    assert x["met"] == ("met" in line[4:5])
    assert doc["variants"]["ip30mhz"]["file"].endswith("noise.h5")
    with h5py.File(doc["variants"]["ip30mhz"]["file"], "r") as f:
        assert f["budget/x"].attrs["rms"] == pytest.approx(x["rms"], rel=1e-15)


def test_sweep_json_has_null_for_nan(tmp_path):
    # a grid ending at 5 Hz has no 10 Hz point: t_x_10hz_db is NaN in sweep.h5, null here
    doc, table = _run("sweep", "--set", "ip.frequency_hz=0.02:0.04:2",
                      "--fix", "noise.frequency_grid.points=60",
                      "--fix", "noise.frequency_grid.fmax_hz=5", "--out", str(tmp_path))
    assert doc["units"]["values"] == {"ip.frequency_hz": "Hz"}
    assert doc["units"]["rms_m_or_rad"]["rx"] == "rad"
    first = doc["points"][0]
    assert first["values"]["ip.frequency_hz"] == 0.02 and first["t_x_10hz_db"] is None
    row = next(s for s in table.splitlines() if s.split()[:1] == ["0.02"]).split()
    assert f"{first['coupled_mode_hz']:.4f}" == row[1] and row[2] == "nan"
    assert f"{first['min_margin']['x']:.3g}" == row[3]
    with h5py.File(tmp_path / "sweep.h5", "r") as f:
        assert math.isnan(f["features/t_x_10hz_db"][0])
