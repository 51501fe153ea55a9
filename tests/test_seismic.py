"""Ground and requirement models against values anyone can recompute by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hamsas_cli.errors import DataError
from hamsas_cli.noise.ground import (
    PetersonModel,
    ground_asd_per_dof,
    love_yaw_asd,
    rayleigh_tilt_asd,
    reference_ground_asd,
    requirement_asd,
    shipped_data_dir,
    site_spectra,
)
from hamsas_cli.tables import read_table

SEISMIC = shipped_data_dir() / "seismic"


@pytest.fixture(scope="module")
def nlnm() -> PetersonModel:
    return PetersonModel.from_table(read_table(SEISMIC / "peterson_nlnm.csv"))


@pytest.fixture(scope="module")
def nhnm() -> PetersonModel:
    return PetersonModel.from_table(read_table(SEISMIC / "peterson_nhnm.csv"))


def test_peterson_end_points_are_the_published_ones(nlnm, nhnm):
    # Peterson (1993): the NLNM starts at -168.0 dB (0.1 s) and ends at -103.1 dB (1e5 s);
    # the NHNM at -91.5 dB and -48.5 dB. Rounded to 0.01 dB as the table's coefficients are.
    assert nlnm.acceleration_psd_db(0.1) == pytest.approx(-168.00, abs=0.01)
    assert nlnm.acceleration_psd_db(1e5) == pytest.approx(-103.13, abs=0.01)
    assert nhnm.acceleration_psd_db(0.1) == pytest.approx(-91.50, abs=0.01)
    assert nhnm.acceleration_psd_db(1e5) == pytest.approx(-48.51, abs=0.01)
    # outside 0.1 s .. 1e5 s the model is undefined
    assert np.isnan(nlnm.acceleration_psd_db(0.05))
    assert np.isnan(nlnm.acceleration_psd_db(2e5))


def test_nlnm_minimum_is_the_flat_segment_at_45_to_70_s(nlnm):
    periods = np.geomspace(0.1, 1e5, 20001)
    db = nlnm.acceleration_psd_db(periods)
    # -187.5 dB from 45 to 70 s; the next segment starts 0.0004 dB lower at 70 s
    # (-216.47 + 15.70 log10 70: the published coefficients are rounded to 0.01 dB).
    assert db.min() == pytest.approx(-187.5, abs=1e-3)
    assert 45 <= periods[np.argmin(db)] <= 70.1
    assert np.all(db[(periods >= 45) & (periods < 70)] == -187.5)


def test_peterson_is_linear_in_log_period_not_in_period(nlnm):
    # Segment 4.3-5 s is flat (B = 0) and 5-6 s has A = -71.36, B = -99.77. At the
    # geometric mean of 5 and 6 s, linear-in-log10(T) is the mean of the end dB values;
    # linear in T would be evaluated at the arithmetic mean and differ.
    t_mid = math.sqrt(5 * 6)
    ends = nlnm.acceleration_psd_db(np.array([5.0, 6.0 - 1e-12]))
    assert nlnm.acceleration_psd_db(t_mid) == pytest.approx(ends.mean(), abs=1e-9)


def test_displacement_conversion_by_hand(nlnm):
    # At T = 1 s (segment 0.8-1.24 s: A = -166.40, B = 28.90, log10 1 = 0): -166.40 dB,
    # acceleration ASD 10^(-166.4/20) = 4.786e-9 m/s^2/rtHz, displacement / (2 pi)^2.
    expected = 10 ** (-166.40 / 20) / (2 * math.pi) ** 2
    assert nlnm.displacement_asd(1.0) == pytest.approx(expected, rel=1e-12)
    assert expected == pytest.approx(1.2123e-10, rel=1e-4)


def test_tilt_and_yaw_by_hand():
    # 1 Hz, |z| = 1e-8 m/rtHz, c = 600 m/s: k = 2 pi / 600 = 1.0472e-2 rad/m,
    # tilt = k |z| = 1.0472e-10 rad/rtHz; Love-wave yaw is half of it.
    assert rayleigh_tilt_asd(1.0, 1e-8, 600.0) == pytest.approx(1.0472e-10, rel=1e-4)
    assert love_yaw_asd(1.0, 1e-8, 600.0) == pytest.approx(0.5236e-10, rel=1e-4)
    assert rayleigh_tilt_asd(1.0, 1e-8, 600.0, scale=3) == pytest.approx(3.1416e-10, rel=1e-4)


def test_ground_inputs_zero_tilt_outside_band_and_yaw_choice():
    f = np.array([0.005, 0.5, 50.0])
    x = np.full(3, 1e-8)
    c = np.full(3, 1000.0)
    g = ground_asd_per_dof(f, x, c, (0.01, 40.0), 1.0, "love")
    assert np.all(g[:, :3] == 1e-8)
    assert g[0, 3] == 0 and g[2, 3] == 0 and g[1, 3] == g[1, 4] > 0
    assert g[1, 5] == pytest.approx(g[1, 3] / 2)
    assert np.all(ground_asd_per_dof(f, x, c, (0.01, 40.0), 1.0, "zero")[:, 5] == 0)


def test_reference_is_continuous_at_join_with_nlnm_shape_below(nlnm):
    spectra = site_spectra(read_table(SEISMIC / "llo_ground_y_percentiles_2025-02.csv"))
    f = np.geomspace(0.01, 40, 801)
    join = 0.1
    ref = reference_ground_asd(f, spectra, nlnm, join)
    below = f < join
    shape = ref[below] / nlnm.displacement_asd(f[below])
    np.testing.assert_allclose(shape, shape[0], rtol=1e-12)  # the NLNM shape, one scale
    # continuity: the scaled NLNM reaches the envelope's value at the join itself
    at_join = reference_ground_asd(np.array([join * (1 - 1e-9), join]), spectra, nlnm, join)
    assert at_join[0] == pytest.approx(at_join[1], rel=1e-6)
    # above the join: the envelope, i.e. the 90th percentile of that file
    p90 = spectra[-1]
    assert p90.name.endswith("asd_p90_m_per_rthz")
    k = np.searchsorted(p90.frequency_hz, 1.0)
    f1 = p90.frequency_hz[k]
    assert reference_ground_asd(np.array([f1]), spectra, nlnm, join)[0] == \
        pytest.approx(p90.asd[k], rel=1e-12)


def test_requirement_breakpoints_and_header_check_values():
    table = read_table(SEISMIC / "ham_requirement.csv")
    breakpoints = np.array([0.002, 0.2, 0.6, 30.0, 1000.0])
    np.testing.assert_allclose(
        requirement_asd(breakpoints, table, "ham_req_m_per_rthz"),
        [2e-5, 2e-7, 6.67e-10, 1.33e-11, 1.33e-11], rtol=1e-12)
    # The file header's check values (HAM_req.m's own spec text): 4e-7 at 0.1 Hz, 4e-10 at
    # 1 Hz, 4e-11 at 10 Hz. 0.5 %: the table's 6.67e-10 at 0.6 Hz is rounded (4e-10 x 0.6^-1
    # = 6.667e-10), which moves the 1/f line by 0.05 %; 10 Hz sits 0.2 % off that line.
    check = requirement_asd(np.array([0.1, 1.0, 10.0, 100.0]), table, "ham_req_m_per_rthz")
    np.testing.assert_allclose(check, [4e-7, 4e-10, 4e-11, 1.33e-11], rtol=5e-3)
    with pytest.raises(DataError, match="defined for 0.002-1000 Hz"):
        requirement_asd(np.array([1e-3, 1.0]), table, "ham_req_m_per_rthz")


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("frequency_hz,x_m_per_rthz\n1,1e-9\n1,2e-9\n", "strictly increasing"),
        ("frequency_hz,x_m_per_rthz\n2,1e-9\n1,2e-9\n", "strictly increasing"),
        ("frequency_hz,x_m_per_rthz\n0,1e-9\n1,2e-9\n", "frequencies > 0"),
        ("frequency_hz,x_m_per_rthz\n1,-1e-9\n2,2e-9\n", "an ASD > 0"),
        ("frequency_hz,x_m_per_rthz\n1,nan\n2,2e-9\n", "finite number"),
        ("frequency_hz,x_m_per_rthz\n1,abc\n2,2e-9\n", "finite number"),
        ("frequency_hz,x_m_per_rthz\n1,1e-9,3\n", "3 values: expected 2"),
        ("frequency_hz,asd\n1,1e-9\n2,2e-9\n", "named \\*_m_per_rthz"),
        ("f,x_m_per_rthz\n1,1e-9\n", "no column 'frequency_hz'"),
        ("# only comments\n", "no data rows"),
    ],
)
def test_bad_spectrum_files_are_one_line_errors(tmp_path, content, message):
    path = tmp_path / "site.csv"
    path.write_text(content)
    with pytest.raises(DataError, match=message) as info:
        site_spectra(read_table(path))
    assert "\n" not in str(info.value) and str(path) in str(info.value)
