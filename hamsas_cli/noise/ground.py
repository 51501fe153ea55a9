"""Ground motion and requirement models (T060037 sec. 4): pure functions of arrays.

- Peterson's (1993) NLNM/NHNM, evaluated exactly as defined: acceleration PSD in dB
  ``A + B log10(T)`` on each period segment, i.e. linear in log10 *period*.
- The reference ground translation, built the note's way: the envelope of the site
  spectra above a join frequency, the NLNM shape (scaled to be continuous) below it;
  horizontal = vertical.
- Ground tilt from plane Rayleigh waves, ``|theta| = 2 pi f |z| / c_R(f)``, and yaw from
  plane Love waves, ``|theta_z| = pi f |x| / c(f)`` (or zero).
- The requirement, log-log interpolated between its breakpoints.

Every spectrum is an amplitude spectral density (ASD): m/sqrt(Hz) or rad/sqrt(Hz).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from hamsas_cli.config.parameters import Noise
from hamsas_cli.config.types import ASD
from hamsas_cli.errors import DataError
from hamsas_cli.tables import (
    Table,
    check_frequency_axis,
    check_positive,
    read_table,
    shown_columns,
    split_column,
)


def loglog_interp(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """Straight lines in log10(x)-log10(f) between the points ``(xp, fp)`` (all > 0).

    Outside ``[xp[0], xp[-1]]`` the result is NaN: the caller decides what that means.
    """
    x = np.asarray(x, dtype=float)
    out = 10 ** np.interp(np.log10(x), np.log10(xp), np.log10(fp))
    return np.where((x >= xp[0]) & (x <= xp[-1]), out, np.nan)


def check_asd_range(table: Table, name: str, what: str = "an ASD") -> np.ndarray:
    """A column of ASDs [m/sqrt(Hz)] checked > 0 and inside the config's ASD range
    (:data:`hamsas_cli.config.types.ASD`, 1e-30 to 1 m/sqrt(Hz)): squared into PSDs and
    integrated, a larger one overflows (1e200 gives an infinite budget)."""
    values = check_positive(table, name, what)
    bad = np.flatnonzero((values < ASD.low) | (values > ASD.high))
    if bad.size:
        raise DataError(f"{table.path}: {name} = {values[bad[0]]:g} (row {bad[0] + 1}): "
                        f"expected {what} from {ASD.low:g} to {ASD.high:g} m/sqrt(Hz)")
    return values


# --------------------------------------------------------------------------- Peterson
@dataclass(frozen=True)
class PetersonModel:
    """Peterson's piecewise model: ``PSD_acc [dB re 1 (m/s^2)^2/Hz] = A + B log10(T)``.

    Attributes
    ----------
    period_s, period_end_s, a_db, b_db : (nseg,) float ndarray
        Segment ``k`` holds for ``period_s[k] <= T < period_end_s[k]`` (the last one up to
        and including its end).
    """

    period_s: np.ndarray
    period_end_s: np.ndarray
    a_db: np.ndarray
    b_db: np.ndarray

    @classmethod
    def from_table(cls, table: Table) -> PetersonModel:
        cols = [table.column(c) for c in ("period_s", "period_end_s", "A_db", "B_db")]
        start, end = cols[0], cols[1]
        if np.any(start <= 0) or np.any(end <= start) or np.any(start[1:] != end[:-1]):
            raise DataError(f"{table.path}: period_s/period_end_s: expected contiguous "
                            "segments of increasing period > 0 s")
        return cls(*cols)

    def acceleration_psd_db(self, period_s: np.ndarray) -> np.ndarray:
        """Acceleration PSD [dB re 1 (m/s^2)^2/Hz] at each period; NaN outside the model."""
        t = np.asarray(period_s, dtype=float)
        k = np.clip(np.searchsorted(self.period_s, t, side="right") - 1, 0,
                    len(self.period_s) - 1)
        db = self.a_db[k] + self.b_db[k] * np.log10(t)
        inside = (t >= self.period_s[0]) & (t <= self.period_end_s[-1])
        return np.where(inside, db, np.nan)

    def displacement_asd(self, frequency_hz: np.ndarray) -> np.ndarray:
        """Displacement ASD [m/sqrt(Hz)] = 10^(dB/20) / (2 pi f)^2; NaN outside the model."""
        f = np.asarray(frequency_hz, dtype=float)
        return 10 ** (self.acceleration_psd_db(1 / f) / 20) / (2 * np.pi * f) ** 2

    @property
    def frequency_range_hz(self) -> tuple[float, float]:
        return 1 / self.period_end_s[-1], 1 / self.period_s[0]


# --------------------------------------------------------------------------- site spectra
@dataclass(frozen=True)
class Spectrum:
    """One measured ground ASD [m/sqrt(Hz)] on its own frequency axis, with its name."""

    name: str
    frequency_hz: np.ndarray
    asd: np.ndarray


ASD_SUFFIX = "_m_per_rthz"


def site_spectra(table: Table, column: str | None = None) -> list[Spectrum]:
    """Every ``*_m_per_rthz`` column of a site-spectrum table (``frequency_hz`` first), or
    the one ``column`` names (its full name, or the part before ``_asd_m_per_rthz``: ``z``)."""
    f = check_frequency_axis(table)
    names = [n for n in table.names if n != "frequency_hz"]
    wrong = [n for n in names if not n.endswith(ASD_SUFFIX)]
    if not names or wrong:
        raise DataError(f"{table.path}: columns {shown_columns(table.names)}: expected "
                        f"frequency_hz and displacement ASD columns named *{ASD_SUFFIX}")
    if column is not None:
        chosen = [n for n in names if column in (n, n.removesuffix(ASD_SUFFIX),
                                                 n.removesuffix("_asd" + ASD_SUFFIX))]
        if not chosen:
            raise DataError(f"{table.path}: no column {column!r} (after the ':'): expected one "
                            f"of {', '.join(names)} (or the part before _asd{ASD_SUFFIX})")
        names = chosen
    return [Spectrum(f"{table.path.name}:{n}", f, check_asd_range(table, n)) for n in names]


def envelope(frequency_hz: np.ndarray, spectra: Sequence[Spectrum]) -> np.ndarray:
    """Point-wise maximum of the spectra, each log-log interpolated onto ``frequency_hz``.

    Raises
    ------
    DataError
        If some frequency is covered by none of the spectra.
    """
    stack = np.stack([loglog_interp(frequency_hz, s.frequency_hz, s.asd) for s in spectra])
    covered = np.any(np.isfinite(stack), axis=0)
    if not np.all(covered):
        f = np.asarray(frequency_hz)[~covered]
        ranges = ", ".join(f"{s.name} {s.frequency_hz[0]:g}-{s.frequency_hz[-1]:g} Hz"
                           for s in spectra)
        raise DataError(f"site spectra cover {ranges}: expected them to cover "
                        f"{f.min():g}-{f.max():g} Hz as well (above the NLNM join)")
    return np.nanmax(stack, axis=0)


def reference_ground_asd(
    frequency_hz: np.ndarray,
    spectra: Sequence[Spectrum],
    low_noise_model: PetersonModel,
    join_frequency_hz: float,
) -> np.ndarray:
    """The note's reference ground translation ASD [m/sqrt(Hz)] (horizontal = vertical).

    Above ``join_frequency_hz``: the envelope of the site spectra. Below: the low-noise
    model's displacement ASD scaled by ``envelope(f_join) / model(f_join)``, so the
    reference is continuous at the join and has the model's shape below it.
    """
    f = np.asarray(frequency_hz, dtype=float)
    above = f >= join_frequency_hz
    asd = np.empty_like(f)
    if np.any(above):
        asd[above] = envelope(f[above], spectra)
    if np.any(~above):
        lo, hi = low_noise_model.frequency_range_hz
        below = f[~above]
        if below.min() < lo or join_frequency_hz > hi:
            raise DataError(f"the low-noise model is defined for {lo:g}-{hi:g} Hz: expected "
                            f"the grid ({below.min():g} Hz) and the join "
                            f"({join_frequency_hz:g} Hz) inside it")
        scale = (envelope(np.array([join_frequency_hz]), spectra)[0]
                 / low_noise_model.displacement_asd(join_frequency_hz))
        asd[~above] = scale * low_noise_model.displacement_asd(below)
    return asd


# --------------------------------------------------------------------------- tilt
def rayleigh_tilt_asd(
    frequency_hz: np.ndarray,
    vertical_asd: np.ndarray,
    phase_velocity_m_s: np.ndarray,
    scale: float = 1.0,
) -> np.ndarray:
    """Ground tilt ASD [rad/sqrt(Hz)] of plane Rayleigh waves: ``scale 2 pi f |z| / c_R``.

    A plane wave ``z = Z exp(i(omega t - k x))`` tilts the ground by ``dz/dx = -i k z``,
    ``|k| = 2 pi f / c_R``. Applied to roll and pitch alike (an isotropic wave field
    would give each component 1/sqrt(2) of it: ``scale`` covers that and the note's
    warning that the model underestimates the sites' tilt).
    """
    f = np.asarray(frequency_hz, dtype=float)
    return scale * 2 * np.pi * f * np.asarray(vertical_asd) / np.asarray(phase_velocity_m_s)


def love_yaw_asd(
    frequency_hz: np.ndarray,
    horizontal_asd: np.ndarray,
    phase_velocity_m_s: np.ndarray,
    scale: float = 1.0,
) -> np.ndarray:
    """Ground yaw ASD [rad/sqrt(Hz)] of plane Love (SH) waves: ``scale pi f |x| / c``.

    The rotation about the vertical is half the curl of the horizontal displacement:
    ``theta_z = (1/2) du_y/dx = -(i k / 2) u_y`` for a wave along x.
    """
    f = np.asarray(frequency_hz, dtype=float)
    return scale * np.pi * f * np.asarray(horizontal_asd) / np.asarray(phase_velocity_m_s)


def phase_velocity(frequency_hz: np.ndarray, table: Table) -> np.ndarray:
    """Surface-wave phase velocity [m/s] from a ``frequency_hz, phase_velocity_m_s`` table.

    Log-log interpolation; NaN outside the table (a tilt band wider than the table is
    an error the caller reports).
    """
    f = check_frequency_axis(table)
    c = check_positive(table, "phase_velocity_m_s", "a phase velocity")
    return loglog_interp(frequency_hz, f, c)


# --------------------------------------------------------------------------- requirement
def requirement_asd(frequency_hz: np.ndarray, table: Table, column: str) -> np.ndarray:
    """The requirement ASD, straight lines between its breakpoints in log-log (as HAM_req.m).

    Raises
    ------
    DataError
        If the grid reaches outside the requirement's defined range.
    """
    f_req = check_frequency_axis(table)
    values = check_asd_range(table, column, "a requirement ASD")
    out = loglog_interp(frequency_hz, f_req, values)
    if not np.all(np.isfinite(out)):
        raise DataError(f"{table.path}: the requirement is defined for {f_req[0]:g}-"
                        f"{f_req[-1]:g} Hz: expected it to cover the budget's grid "
                        f"{np.min(frequency_hz):g}-{np.max(frequency_hz):g} Hz")
    return out


# --------------------------------------------------------------------------- assembling
def ground_asd_per_dof(
    frequency_hz: np.ndarray,
    translation_asd: np.ndarray,
    phase_velocity_m_s: np.ndarray,
    tilt_band_hz: Sequence[float],
    tilt_scale: float,
    yaw: str,
) -> np.ndarray:
    """The six ground ASDs ``(nfreq, 6)`` in DOF order ``x y z rx ry rz``.

    x, y, z: the reference translation (horizontal = vertical, as the note). rx, ry:
    Rayleigh tilt of that vertical motion inside ``tilt_band_hz``, zero outside (the
    note generated tilt only in its band). rz: Love-wave yaw in the same band, or zero.
    """
    f = np.asarray(frequency_hz, dtype=float)
    in_band = (f >= tilt_band_hz[0]) & (f <= tilt_band_hz[1])
    c = np.where(in_band, phase_velocity_m_s, 1.0)
    tilt = np.where(in_band, rayleigh_tilt_asd(f, translation_asd, c, tilt_scale), 0.0)
    yaw_asd = (np.where(in_band, love_yaw_asd(f, translation_asd, c, tilt_scale), 0.0)
               if yaw == "love" else np.zeros_like(f))
    return np.stack([translation_asd, translation_asd, translation_asd, tilt, tilt, yaw_asd],
                    axis=-1)


# --------------------------------------------------------------------------- files (the edge)
def shipped_data_dir() -> Path:
    """The data folder installed with hamsas (``seismic/`` inside it is ``data/seismic/``)."""
    return Path(str(resources.files("hamsas_cli") / "data"))


def resolve_data_file(name: str, config_path: Path, key: str) -> Path:
    """A data file named in the config: relative to the config's folder, else shipped.

    The config's folder is that of the real file (symlinks resolved), so the shipped
    baseline and its ``configs/baseline.yaml`` link find the same files.
    """
    path = Path(name).expanduser()
    if path.is_absolute():
        candidates = [path]
    else:
        candidates = [config_path.resolve().parent / path, shipped_data_dir() / path]
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    folders = dict.fromkeys(str(c.parent) for c in candidates)  # ordered, no repeats
    raise DataError(f"{config_path}: {key} = {name!r}: file not found (looked in "
                    f"{', '.join(folders)})")


@dataclass(frozen=True)
class NoiseInputs:
    """Everything ``hamsas noise`` feeds the budget, on one grid, with where it came from.

    Attributes
    ----------
    frequency_hz : (nfreq,) float ndarray
    ground_asd : (nfreq, 6) float ndarray
        Ground ASD per DOF ``x y z rx ry rz`` [m/sqrt(Hz), rad/sqrt(Hz)].
    requirement_asd : (nfreq,) float ndarray
        Translation requirement [m/sqrt(Hz)].
    phase_velocity_m_s : (nfreq,) float ndarray
        Surface-wave phase velocity used for tilt and yaw (NaN outside its table).
    sources : dict of str to str
        Role -> file path (site spectra joined with ``; ``).
    """

    frequency_hz: np.ndarray
    ground_asd: np.ndarray
    requirement_asd: np.ndarray
    phase_velocity_m_s: np.ndarray
    sources: dict[str, str]


def load_noise_inputs(
    settings: Noise,
    config_path: Path,
    frequency_hz: np.ndarray,
    ground_files: Sequence[Path] = (),
    requirement_file: Path | None = None,
) -> NoiseInputs:
    """Read the files the config (or the command line) names and build the inputs.

    ``ground_files`` and ``requirement_file``, when given, replace the config's site
    spectra and requirement file (paths as given, relative to the working folder); a
    ground file ``FILE:COLUMN`` takes that one column (:func:`site_spectra`), not the
    envelope of all.
    """
    if ground_files:
        sites = [split_column(p) for p in ground_files]
    else:
        sites = [(resolve_data_file(n, config_path, f"noise.ground.site_spectra.{i}"), None)
                 for i, n in enumerate(settings.ground.site_spectra)]
    spectra = [s for p, column in sites for s in site_spectra(read_table(p), column)]
    site_paths = [p if column is None else f"{p}:{column}" for p, column in sites]
    nlnm_path = resolve_data_file(settings.ground.low_noise_model, config_path,
                                  "noise.ground.low_noise_model")
    nlnm = PetersonModel.from_table(read_table(nlnm_path))
    translation = reference_ground_asd(frequency_hz, spectra, nlnm,
                                       settings.ground.join_frequency_hz)

    tilt = settings.tilt
    c_path = resolve_data_file(tilt.phase_velocity, config_path, "noise.tilt.phase_velocity")
    c_table = read_table(c_path, ["frequency_hz", "phase_velocity_m_s"])
    c = phase_velocity(frequency_hz, c_table)
    f = np.asarray(frequency_hz)
    in_band = (f >= tilt.band_hz[0]) & (f <= tilt.band_hz[1])
    if np.any(in_band & ~np.isfinite(c)):
        fc = c_table.column("frequency_hz")
        raise DataError(f"{c_path}: the phase velocity is tabulated for {fc[0]:g}-{fc[-1]:g} "
                        f"Hz: expected it to cover noise.tilt.band_hz = {tilt.band_hz} within "
                        "the grid")
    ground = ground_asd_per_dof(f, translation, c, tilt.band_hz, tilt.scale, tilt.yaw)

    req_path = (Path(requirement_file) if requirement_file is not None else
                resolve_data_file(settings.requirement.file, config_path,
                                  "noise.requirement.file"))
    req_table = read_table(req_path, ["frequency_hz"])
    column = settings.requirement.column
    if column not in req_table:
        others = [n for n in req_table.names if n != "frequency_hz"]
        if requirement_file is None or len(others) != 1:
            raise DataError(f"{req_path}: no column {column!r} (noise.requirement.column): "
                            f"the columns are {shown_columns(req_table.names)}")
        column = others[0]  # a user's two-column file: its one requirement column
    requirement = requirement_asd(f, req_table, column)
    return NoiseInputs(
        frequency_hz=f, ground_asd=ground, requirement_asd=requirement,
        phase_velocity_m_s=c,
        sources={"site_spectra": "; ".join(map(str, site_paths)),
                 "low_noise_model": str(nlnm_path), "phase_velocity": str(c_path),
                 "requirement": f"{req_path} [{column}]"},
    )
