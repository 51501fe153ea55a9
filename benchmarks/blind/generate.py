"""Blind test cases for ``hamsas fit``: measured-like files drawn by seed, and their truth.

Usage::

    python benchmarks/blind/generate.py --out out/blind --seed 2024 --n 48 --n-new 18

A one-file case: ``<out>/<case>.csv``; a set: ``<out>/<case>/SET.yaml`` and its files.
Beside each, ``<out>/<case>.truth.json`` (what the fitter must never read), and
``<out>/manifest.json``. The truth plant comes from the matrices of ``hamsas
transmissibility`` (with ``--ip-freq`` and ``--set``); the response, the missing effects
and the measurement chain are computed here (``blind_*.py``), sharing no code with the
fitter. See README.md.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from collections import Counter

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import blind_write as bw  # noqa: E402
from blind_case import build_case  # noqa: E402
from blind_classes import case_classes, new_case_classes  # noqa: E402

DEFAULT_HAMSAS = os.path.join(os.path.dirname(__file__), "..", "..", ".venv", "bin", "hamsas")


def file_comments(case, f):
    """Provenance lines of one file (never the truth; a mistake's file claims nothing).

    Parameters
    ----------
    case : str
        Case name.
    f : dict
        The file (an entry of ``blind_case.build_case``).

    Returns
    -------
    list of str
        Comment lines.
    """
    lines = [f"blind benchmark case {case} (benchmarks/blind/generate.py)"]
    if f["mistake"] is None and f["file"] is None:           # classic: as it always was
        lines.append("ground -> table diagonal transmissibility, e^{+i omega t}")
    elif f["mistake"] is None:
        lines.append(f"{f['dof']} transmissibility: ground {f['input']} -> table {f['dof']}"
                     f", sensor {f['channel']}, e^{{+i omega t}}")
    elif f.get("header_names_dof"):
        lines.append(f"{f['dof']} transmissibility")
    lines.append(f"averages: {f['noise']['averages']}")
    return lines


def write_case(out, case, truth, files):
    """Write a case's files, its ``SET.yaml`` for a set, and its truth.

    Parameters
    ----------
    out : str
        Output folder.
    case : str
        Case name.
    truth : dict
        Truth record (``case`` filled in here).
    files : list of dict
        From ``blind_case.build_case``.

    Returns
    -------
    dict
        The manifest entry: ``case``, ``dof`` (the label the fitter is given; ``set``
        for a set), ``truth_class``, ``path`` (relative to ``out``: the CSV or the
        ``SET.yaml``).
    """
    truth["case"] = case
    if truth["is_set"]:
        folder = os.path.join(out, case)
        os.makedirs(folder, exist_ok=True)
        for f in files:
            bw.write_csv(os.path.join(folder, f["file"]), f["frequency_hz"], f["measured"],
                         f["coherence"], file_comments(case, f), f["mistake"])
        bw.write_set(os.path.join(folder, "SET.yaml"),
                     [{"file": f["file"], "dof": f["label_dof"], "input": f["input"],
                       **({"channel": f["channel"]} if f["channel"] != f["dof"] else {})}
                      for f in files],
                     [f"blind benchmark case {case} (benchmarks/blind/generate.py): "
                      "one isolator"])
        path, dof = f"{case}/SET.yaml", "set"
    else:
        f = files[0]
        path, dof = f"{case}.csv", f["label_dof"]
        bw.write_csv(os.path.join(out, path), f["frequency_hz"], f["measured"],
                     f["coherence"], file_comments(case, f), f["mistake"])
    truth["path"] = path
    bw.write_json(os.path.join(out, f"{case}.truth.json"), truth)
    return {"case": case, "dof": dof, "truth_class": truth["truth_class"], "path": path}


def all_classes(seed, n, n_new):
    """The case list of a master seed: the classic ones, then issue 17's.

    The classic list and its seeds come from ``default_rng(seed)`` exactly as before the
    new families existed; the new ones from ``default_rng([seed, 17])``.

    Parameters
    ----------
    seed : int
        Master seed.
    n, n_new : int
        Numbers of classic and of new-family cases.

    Returns
    -------
    list of tuple
        (truth class, case seed).
    """
    master = np.random.default_rng(seed)
    classes = case_classes(n, master) if n else []
    seeds = [int(s) for s in master.integers(0, 2 ** 31 - 1, size=len(classes))]
    other = np.random.default_rng([seed, 17])
    new = new_case_classes(n_new, other) if n_new else []
    seeds += [int(s) for s in other.integers(0, 2 ** 31 - 1, size=len(new))]
    return list(zip(classes + new, seeds, strict=True))


def _summary_line(case, truth, t0):
    """The line printed per case."""
    sc = truth["solver_check"]
    def size(v):
        new = sum(bool(f.get("new_path")) for f in (v.get("files") or {}).values())
        return (f"chi2 {v['chi2']:.0f}"
                + (f" / {v['max_abs_db']:.1f} dB" if v.get("max_abs_db") is not None else "")
                + (f" (a path the declared model lacks in {new} file{'s' * (new > 1)})"
                   if new else " (a path the declared model lacks)" if v.get("new_path")
                   else ""))

    sizes = ", ".join(f"{k} {size(v)}" for k, v in truth["effect_size"].items())
    files = len(truth["measurements"])
    what = f"{files} files" if truth["is_set"] else truth["dof"]
    return (f"{case} {what:>7} {truth['truth_class']:<48} solver check "
            f"{sc['diagonal_max_rel']:.1e} (T_dd), {sc['matrix_max_rel']:.1e} (T)  {sizes}  "
            f"[{time.perf_counter() - t0:.1f} s]")


def main(argv=None):
    """Command line: draw the case list from the master seed and write every case.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv``).

    Returns
    -------
    int
        Exit code.
    """
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="output folder (not inside the repository)")
    ap.add_argument("--seed", type=int, default=2024, help="master seed")
    ap.add_argument("--n", type=int, default=48,
                    help="classic cases: control, candidate, outside, two (quotas need >= 36)")
    ap.add_argument("--n-new", type=int, default=18,
                    help="cases of issue 17's families: shape, mistake, set (quotas need 18)")
    ap.add_argument("--hamsas", default=os.path.normpath(DEFAULT_HAMSAS),
                    help="hamsas executable")
    ap.add_argument("--resume", action="store_true",
                    help="keep cases already written (each case depends on its seed only)")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    manifest = []
    worst_check = 0.0
    with tempfile.TemporaryDirectory(prefix="blind_hamsas_") as work:
        for i, (cls, seed) in enumerate(all_classes(args.seed, args.n, args.n_new)):
            t0 = time.perf_counter()
            case = f"b{args.seed}_{i:03d}"
            truth_path = os.path.join(args.out, f"{case}.truth.json")
            if args.resume and os.path.exists(truth_path):
                with open(truth_path, encoding="utf-8") as f:
                    truth = json.load(f)
                if truth.get("seed") == seed and os.path.exists(
                        os.path.join(args.out, truth.get("path", f"{case}.csv"))):
                    manifest.append({"case": case, "dof": "set" if truth.get("is_set")
                                     else truth["dof"], "truth_class": cls,
                                     "path": truth.get("path", f"{case}.csv")})
                    print(f"{case} kept (--resume)", flush=True)
                    continue
            truth, files = build_case(i, seed, cls, args.hamsas, work)
            truth["master_seed"] = args.seed
            manifest.append(write_case(args.out, case, truth, files))
            worst_check = max(worst_check, truth["solver_check"]["diagonal_max_rel"])
            print(_summary_line(case, truth, t0), flush=True)
    present = Counter()
    for entry in manifest:
        with open(os.path.join(args.out, f"{entry['case']}.truth.json"), encoding="utf-8") as f:
            t = json.load(f)
        present.update(f"{k}={v}" for k, v in t["readings"].items())
        present.update(f"{k}={v}" for k, v in t["hamsas_settings"].items()
                       if k.endswith("damping.type"))
    print("readings and damping forms among the cases: "
          + ", ".join(f"{k} x{v}" for k, v in sorted(present.items())))
    bw.write_json(os.path.join(args.out, "manifest.json"),
                  {"master_seed": args.seed, "classic_cases": args.n, "new_cases": args.n_new,
                   "cases": manifest})
    print(f"wrote {len(manifest)} cases to {args.out}; own solver vs hamsas's transmissibility: "
          f"max relative difference {worst_check:.2e} on the diagonal")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
