"""Do the generator's tilt and the fitter's ``tilt_coupling`` element give the same measurement?

The generator lowers the GAS horizontal attachments on the table's side of the assembled
matrices (``blind_model.lower_gas_horizontal``); the fitter's element lowers both ends of
every GAS term inside hamsas's assembly (``effects: tilt_coupling``). Both plants are read
from ``hamsas transmissibility`` (the second from a config with the ``effects:`` section),
solved by this folder's solver and read by this folder's inertial sensor; nothing imports
``hamsas_cli``::

    python benchmarks/blind/tilt_check.py [--hamsas PATH]

Prints, for each height and settings, the largest relative difference of the x and y
readings, the matrices' largest differences (free-free block and the ground columns), and
the low-frequency gain against the closed form ``1 + g h M / K`` (``K`` the table's tilt
stiffness from the plant).
"""

from __future__ import annotations

import argparse
import glob
import os
import subprocess
import tempfile
from pathlib import Path

import blind_hamsas as bh
import blind_measure as meas
import blind_model as bm
import numpy as np

BASELINE = Path(__file__).resolve().parents[2] / "configs" / "baseline.yaml"
TABLE_MASS_KG = 906.0
CASES = [  # (height [m], --set overrides): baseline, then a soft table with both readings
    (4e-4, {}),
    (-1.5e-3, {"gas.vertical.frequency_hz": "0.021", "gas.horizontal.frequency_hz": "0.7",
               "ip.centre_of_mass_measured_from": "bottom", "ip.spacing_x_m": "1.1"}),
]


def reading(p, f, dof):
    """What this folder's inertial sensor on the table reads of a plant (diagonal)."""
    return meas.sensor_reading(bm.solve(p, f), meas.sensor_row(f, dof), dof)


def plant(hamsas, config, settings, out):
    cmd = [hamsas, "transmissibility", str(config), "--ip-freq", "0.03", "--fmin", "0.01",
           "--fmax", "100", "--points", "60", "--out", out]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    subprocess.run(cmd, check=True, capture_output=True)
    p, f, _ = bh.read_plant(glob.glob(os.path.join(out, "*", "transmissibility.h5"))[0])
    return p, f


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hamsas", default="hamsas")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for height, settings in CASES:
            cfg = Path(tmp) / f"tilt_{height:g}.yaml"
            cfg.write_text(BASELINE.read_text()
                           + f"\neffects:\n  tilt_coupling:\n    height_m: {height!r}\n")
            plain, f = plant(args.hamsas, BASELINE, settings, str(Path(tmp) / f"p{height:g}"))
            element, _ = plant(args.hamsas, cfg, settings, str(Path(tmp) / f"e{height:g}"))
            moved = bm.lower_gas_horizontal(plain, height, TABLE_MASS_KG)
            nf = plain.n_free
            print(f"h = {height:+.2e} m, settings {settings or 'baseline'}")
            for name in ("mass", "stiffness", "damping"):
                a, b = getattr(moved, name), getattr(element, name)
                scale = np.abs(b).max()
                print(f"  {name:9s} free-free max diff {np.abs(a - b)[:nf, :nf].max() / scale:.1e}"
                      f", ground columns {np.abs(a - b)[:, nf:].max() / scale:.1e} (of max |.|)")
            k_tilt = {"x": plain.stiffness[plain.index("table.ry"), plain.index("table.ry")],
                      "y": plain.stiffness[plain.index("table.rx"), plain.index("table.rx")]}
            for dof in ("x", "y"):
                gen = reading(moved, f, dof)
                fit = reading(element, f, dof)
                ref = reading(plain, f, dof)
                closed = 1 + bm.GRAVITY_M_S2 * height * TABLE_MASS_KG / k_tilt[dof]
                print(f"  {dof}: readings differ by {np.max(np.abs(gen / fit - 1)):.1e} "
                      f"(relative); |tilted/plain| at {f[0]:g} Hz = {abs(fit[0] / ref[0]):.4f}, "
                      f"closed form 1 + g h M / K = {abs(closed):.4f}")


if __name__ == "__main__":
    main()
