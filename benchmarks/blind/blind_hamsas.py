"""hamsas at the generator's edge: run ``hamsas transmissibility``, read the matrices it wrote.

This is the only contact the blind generator has with hamsas: its command line, and the
assembled matrices M, K, C, K'' of the declared elements in ``transmissibility.h5`` (read
with h5py). Nothing here imports ``hamsas_cli``.
"""

from __future__ import annotations

import glob
import os
import subprocess
import time

import h5py
import numpy as np
from blind_model import Plant


def run_hamsas(hamsas, out_dir, ip_frequency_hz, settings, fmin_hz, fmax_hz, points,
               retries=10, retry_wait_s=30.0):
    """Run ``hamsas transmissibility`` once and return the HDF5 file it wrote.

    Parameters
    ----------
    hamsas : str
        Path of the ``hamsas`` executable.
    out_dir : str
        Folder for this run (one IP variant inside it).
    ip_frequency_hz : float
        ``--ip-freq``.
    settings : dict
        ``--set KEY=VALUE`` overrides (values already formatted as strings).
    fmin_hz, fmax_hz : float
        Frequency range of the grid.
    points : int
        Number of log-spaced points.
    retries : int, optional
        Further attempts after a failure other than a configuration error (exit code 2).
    retry_wait_s : float, optional
        Wait between attempts [s].

    Returns
    -------
    str
        Path of ``<out_dir>/<variant>/transmissibility.h5``.
    """
    cmd = [hamsas, "transmissibility", "--ip-freq", repr(float(ip_frequency_hz)),
           "--fmin", repr(float(fmin_hz)), "--fmax", repr(float(fmax_hz)),
           "--points", str(int(points)), "--out", out_dir]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    for attempt in range(retries + 1):
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        # exit code 2 is hamsas's "bad input": a wrong key or value, never worth retrying;
        # anything else (e.g. an import error while the package is being edited) may pass.
        if proc.returncode in (0, 2) or attempt == retries:
            break
        print(f"hamsas transmissibility failed ({proc.returncode}); retrying in {retry_wait_s:g} s:"
              f" {(proc.stderr or proc.stdout).strip().splitlines()[-1:]}", flush=True)
        time.sleep(retry_wait_s)
    if proc.returncode != 0:
        raise RuntimeError(f"hamsas transmissibility failed ({proc.returncode}): "
                           f"{(proc.stderr or proc.stdout).strip()}\ncommand: {' '.join(cmd)}")
    files = glob.glob(os.path.join(out_dir, "*", "transmissibility.h5"))
    if len(files) != 1:
        raise RuntimeError(f"expected one transmissibility.h5 under {out_dir}, found {files}")
    return files[0]


def read_plant(path):
    """Read the model matrices and the reference transmissibility of a hamsas HDF5 file.

    Parameters
    ----------
    path : str
        A ``transmissibility.h5``.

    Returns
    -------
    plant : Plant
        The matrices as written.
    frequency_hz : numpy.ndarray
        (nfreq,) grid.
    transmissibility : numpy.ndarray
        (nfreq, 6, 6) hamsas's own solution, for the solver check only.
    """
    with h5py.File(path, "r") as f:
        model = f["model"]
        names = [c.decode() if isinstance(c, bytes) else str(c)
                 for c in model["coordinates"][()]]
        plant = Plant(
            coordinates=names,
            n_free=int(model.attrs["n_free"]),
            mass=np.array(model["mass_matrix"], dtype=float),
            stiffness=np.array(model["stiffness_matrix"], dtype=float),
            damping=np.array(model["damping_matrix"], dtype=float),
            loss=np.array(model["loss_stiffness_matrix"], dtype=float),
            output_map=np.array(model["output_map"], dtype=float),
        )
        frequency_hz = np.array(f["frequency_hz"], dtype=float)
        transmissibility = np.array(f["transmissibility"])
    return plant, frequency_hz, transmissibility
