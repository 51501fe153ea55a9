"""Files the blind generator writes: the CSV the fitter reads (as given, or as a user's
mistake would give it), the ``SET.yaml`` of a set, and the truth beside them.

Columns and set keys as ``docs/fitting.md`` and issue 17 give them: ``frequency_hz`` with
``real,imag`` or ``magnitude_db,phase_deg`` (degrees, e^{+i omega t}), then ``coherence``.
Every file is written to a temporary name in its folder and renamed into place.
"""

from __future__ import annotations

import json
import os
import tempfile

import numpy as np

# The input mistakes a user makes, and what the column under the right name then holds.
MISTAKES = {
    "rad_per_s": "angular frequency [rad/s] under frequency_hz",
    "linear_db": "the linear magnitude |H| under magnitude_db",
    "phase_rad": "the phase in radians under phase_deg",
    "conjugate": "the opposite time convention (e^{-i omega t}: H conjugated)",
    "wrong_dof": "another DOF's data, labelled (--dof, set dof) as this one",
}
_FORMATS = ("%.10g", "%.10e", "%.10e", "%.6f")


def _atomic_write(path, text):
    """Write ``text`` to ``path`` through a temporary file renamed into place."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp_", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def csv_columns(frequency_hz, response, coherence, mistake=None):
    """The CSV's header and columns, as given or with a user's mistake in them.

    Parameters
    ----------
    frequency_hz : numpy.ndarray
        (nfreq,) grid [Hz].
    response : numpy.ndarray
        (nfreq,) complex measured transmissibility, e^{+i omega t}.
    coherence : numpy.ndarray
        (nfreq,) gamma^2.
    mistake : str, optional
        A key of ``MISTAKES`` (``wrong_dof`` changes the label, not the columns).

    Returns
    -------
    header : str
        The column line.
    table : numpy.ndarray
        (nfreq, 4) float columns.
    """
    f = np.asarray(frequency_hz, dtype=float)
    h = np.asarray(response, dtype=complex)
    if mistake not in (None, "wrong_dof", *MISTAKES):
        raise ValueError(f"unknown mistake {mistake!r}; expected one of {sorted(MISTAKES)}")
    if mistake == "rad_per_s":
        f = 2 * np.pi * f
    if mistake == "conjugate":
        h = np.conj(h)
    if mistake in ("linear_db", "phase_rad"):
        magnitude = np.abs(h) if mistake == "linear_db" else 20 * np.log10(np.abs(h))
        phase = np.angle(h) if mistake == "phase_rad" else np.degrees(np.angle(h))
        table = np.column_stack([f, magnitude, phase, coherence])
        return "frequency_hz,magnitude_db,phase_deg,coherence", table
    table = np.column_stack([f, h.real, h.imag, coherence])
    return "frequency_hz,real,imag,coherence", table


def write_csv(path, frequency_hz, response, coherence, comments, mistake=None):
    """Write a measurement CSV: ``#`` comments, one header line, one row per frequency.

    Parameters
    ----------
    path : str
        Output file.
    frequency_hz, response, coherence : numpy.ndarray
        Columns (see :func:`csv_columns`).
    comments : list of str
        Comment lines (provenance only, never the truth).
    mistake : str, optional
        A key of ``MISTAKES``.
    """
    header, table = csv_columns(frequency_hz, response, coherence, mistake)
    lines = np.char.mod(_FORMATS[0], table[:, 0])
    for k in range(1, 4):   # four columns, each formatted over the whole frequency axis
        lines = np.char.add(np.char.add(lines, ","), np.char.mod(_FORMATS[k], table[:, k]))
    text = "".join(f"# {c}\n" for c in comments) + header + "\n" + "\n".join(lines) + "\n"
    _atomic_write(path, text)


def set_yaml_text(entries, comments=()):
    """The text of a ``SET.yaml`` (issue 17's format; paths relative to the set file).

    Parameters
    ----------
    entries : list of dict
        ``file``, ``dof`` and optionally ``input`` (written only when it differs from
        ``dof``), ``output_channel``, ``input_channel``, ``averages``, ``channel`` (the
        sensor that read it, written as ``sensor:`` only when it is not ``dof``: a DOF
        read by one sensor needs no name).
    comments : sequence of str, optional
        ``#`` lines at the top (provenance only).

    Returns
    -------
    str
        YAML text.
    """
    out = [f"# {c}" for c in comments] + ["measurements:"]
    for e in entries:
        out.append(f"  - file: {e['file']}")
        out.append(f"    dof: {e['dof']}")
        if e.get("input", e["dof"]) != e["dof"]:
            out.append(f"    input: {e['input']}")
        for key in ("input_channel", "output_channel", "averages"):
            if e.get(key) is not None:
                out.append(f"    {key}: {e[key]}")
        if e.get("channel", e["dof"]) != e["dof"]:
            out.append(f"    sensor: {e['channel']}")
    return "\n".join(out) + "\n"


def write_set(path, entries, comments=()):
    """Write a ``SET.yaml``.

    Parameters
    ----------
    path : str
        Output file.
    entries : list of dict
        See :func:`set_yaml_text`.
    comments : sequence of str, optional
        Provenance lines.
    """
    _atomic_write(path, set_yaml_text(entries, comments))


def write_json(path, record):
    """Write a JSON record (a truth file, a manifest).

    Parameters
    ----------
    path : str
        Output file.
    record : dict
        JSON-serialisable content.
    """
    _atomic_write(path, json.dumps(record, indent=1) + "\n")
