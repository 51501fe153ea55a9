"""Run ``hamsas fit`` on the blind cases and score its verdicts against the truth.

Usage::

    python benchmarks/blind/run.py out/blind --out out/blind-run
    python benchmarks/blind/run.py out/blind --out out/blind-run --cases 12
    python benchmarks/blind/run.py out/blind --out out/blind-run --only candidate:tilt

The fitter gets the CSV and the DOF only (``hamsas fit CASE.csv --dof D``: the shipped
baseline config, no ``--set``, nothing from the truth). Writes ``<out>/confusion.md`` and
``<out>/summary.json``, and each fit into ``<out>/<case>/``. Exit code 0 whatever the rates.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor

DEFAULT_HAMSAS = os.path.join(os.path.dirname(__file__), "..", "..", ".venv", "bin", "hamsas")
VERDICTS = ("no_missing_effect", "effect_found", "unexplained_residual")


def answer_of(fit):
    """The fitter's verdict and answer key from a ``fit.json``.

    Parameters
    ----------
    fit : dict
        Parsed ``fit.json``.

    Returns
    -------
    verdict : str
        ``no_missing_effect``, ``effect_found`` or ``unexplained_residual``.
    derived : bool
        True when ``fit.json`` had no ``verdict`` and it was derived from ``effect`` and
        ``consistent_with_noise``.
    key : str
        ``no_missing_effect``, ``unexplained_residual`` or
        ``effect_found:<identifiers sorted, joined by +>``.
    effects : list of str
        Effects the fitter added, in its order.
    """
    effects = [str(e) for e in (fit.get("effects") or [])]
    if not effects and fit.get("effect"):
        effects = [str(fit["effect"])]
    verdict = fit.get("verdict")
    derived = verdict is None
    if derived:
        consistent = bool(fit.get("consistent_with_noise"))
        if not consistent:
            verdict = "unexplained_residual"
        elif fit.get("effect") is None:
            verdict = "no_missing_effect"
        else:
            verdict = "effect_found"
    if verdict == "effect_found":
        key = "effect_found:" + "+".join(sorted(set(effects)))
    else:
        key = str(verdict)
    return str(verdict), derived, key, effects


def first_error_line(text):
    """The line that says what went wrong in a failed run's output.

    Parameters
    ----------
    text : str
        stderr (or stdout) of the run.

    Returns
    -------
    str
        The last non-empty line (a traceback's exception) and, for a traceback, its
        innermost frame; else ``""``.
    """
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    if not lines:
        return ""
    frames = [ln for ln in lines if ln.startswith("File ")]
    where = ""
    if frames:   # 'File ".../fitter.py", line 757, in _fit' -> 'fitter.py:757 _fit'
        parts = [p.strip() for p in frames[-1].split(",")]
        path = parts[0].removeprefix("File ").strip('"')
        line = parts[1].removeprefix("line ") if len(parts) > 1 else "?"
        func = parts[2].removeprefix("in ") if len(parts) > 2 else ""
        where = f" ({os.path.basename(path)}:{line} {func})".rstrip()
    return lines[-1] + where


def run_case(case, cases_dir, out_dir, hamsas, timeout_s):
    """Fit one case and score it.

    Parameters
    ----------
    case : dict
        Manifest entry (``case``, ``dof``, ``truth_class``).
    cases_dir : str
        Folder with ``<case>.csv`` and ``<case>.truth.json``.
    out_dir : str
        Run folder; the fit goes to ``<out_dir>/<case>``.
    hamsas : str
        hamsas executable.
    timeout_s : float
        Time-out per fit.

    Returns
    -------
    dict
        Per-case record.
    """
    name = case["case"]
    with open(os.path.join(cases_dir, f"{name}.truth.json"), encoding="utf-8") as f:
        truth = json.load(f)
    csv = os.path.join(cases_dir, f"{name}.csv")
    fit_dir = os.path.join(out_dir, name)
    cmd = [hamsas, "fit", csv, "--dof", truth["dof"], "--out", fit_dir]
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
           "MPLBACKEND": "Agg"}
    rec = {"case": name, "dof": truth["dof"], "truth_class": truth["truth_class"],
           "family": truth["family"], "expected_verdict": truth["expected_verdict"],
           "correct_answers": truth["correct"], "honest_answers": truth["honest"],
           "true_model_error_db": truth.get("true_model_error_db"),
           "true_model_reduced_chi2_kish": truth.get("true_model_reduced_chi2_kish_points"),
           "true_model_reduced_chi2_all": truth.get("true_model_reduced_chi2_all_points"),
           "command": " ".join(cmd)}
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s,
                              env=env, check=False)
    except subprocess.TimeoutExpired as exc:
        rec.update(status="timeout", answer="timeout", verdict=None, effects=[],
                   time_s=time.perf_counter() - t0, error=f"time-out after {exc.timeout} s")
        return _score(rec)
    rec["time_s"] = time.perf_counter() - t0
    with open(os.path.join(out_dir, f"{name}.log"), "w", encoding="utf-8") as f:
        f.write(f"$ {' '.join(cmd)}\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}")
    fit_json = os.path.join(fit_dir, "fit.json")
    if proc.returncode != 0 or not os.path.exists(fit_json):
        err = first_error_line(proc.stderr) or first_error_line(proc.stdout)
        rec.update(status="crash", answer="crash", verdict=None, effects=[],
                   returncode=proc.returncode, error=err)
        return _score(rec)
    with open(fit_json, encoding="utf-8") as f:
        fit = json.load(f)
    verdict, derived, key, effects = answer_of(fit)
    rec.update(status="ok", verdict=verdict, verdict_derived=derived, answer=key,
               effects=effects, effect_labels=fit.get("effect_labels", []),
               baseline_error_db=fit.get("baseline_error_db"),
               final_error_db=fit.get("final_error_db"),
               consistent_with_noise=fit.get("consistent_with_noise"),
               final_reduced_chi2=(fit.get("final") or {}).get("reduced_chi2"),
               forms_changed=[f"{m.get('dimension')}={m.get('value')}"
                              for m in (fit.get("model_forms") or [])
                              if m.get("chosen") and not m.get("declared")],
               reason=fit.get("reason"))
    return _score(rec)


def tool_state(hamsas):
    """Which hamsas was run: the git commit of its repository and whether it was edited.

    Parameters
    ----------
    hamsas : str
        hamsas executable (``<repo>/.venv/bin/hamsas``).

    Returns
    -------
    dict
        ``commit`` and ``modified_files`` (None when not a git checkout).
    """
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(hamsas))))

    def git(*args):
        proc = subprocess.run(["git", "-C", repo, *args], capture_output=True, text=True,
                              check=False)
        return proc.stdout.strip() if proc.returncode == 0 else None

    status = git("status", "--porcelain", "--untracked-files=no")
    return {"repository": repo, "commit": git("rev-parse", "HEAD"),
            "modified_files": None if status is None else len(status.splitlines()),
            "started": time.strftime("%Y-%m-%d %H:%M:%S")}


def _score(rec):
    """Add ``correct``, ``honest``, ``false_claim`` and ``at_noise`` to a record."""
    final, true = rec.get("final_error_db"), rec.get("true_model_error_db")
    rec["at_noise"] = final is not None and true is not None and final <= 1.1 * true
    answer = rec["answer"]
    rec["correct"] = answer in rec["correct_answers"]
    rec["honest"] = answer in rec["honest_answers"]
    rec["false_claim"] = rec.get("verdict") == "effect_found" and not rec["honest"]
    return rec


def percent(num, den):
    """Percentage, or None for an empty set.

    Parameters
    ----------
    num, den : int
        Counts.

    Returns
    -------
    float or None
        100 num / den, rounded to 0.1.
    """
    return round(100.0 * num / den, 1) if den else None


def summarise(records):
    """Rates over all records and per family.

    Parameters
    ----------
    records : list of dict
        From :func:`run_case`.

    Returns
    -------
    dict
        The content of ``summary.json``.
    """
    n = len(records)
    controls = [r for r in records if r["family"] == "control"]
    by_family = {}
    for fam in ("control", "candidate", "outside", "two"):
        rs = [r for r in records if r["family"] == fam]
        by_family[fam] = {"cases": len(rs),
                          "correct_percent": percent(sum(r["correct"] for r in rs), len(rs)),
                          "honest_percent": percent(sum(r["honest"] for r in rs), len(rs))}
    times = [r["time_s"] for r in records if r.get("time_s") is not None]
    return {
        "cases": n,
        "correct_percent": percent(sum(r["correct"] for r in records), n),
        "honest_percent": percent(sum(r["honest"] for r in records), n),
        "false_claims_on_controls_percent": percent(
            sum(r.get("verdict") == "effect_found" for r in controls), len(controls)),
        "controls": len(controls),
        "false_claims_percent": percent(sum(r["false_claim"] for r in records), n),
        "fits_at_noise_percent": percent(sum(r["at_noise"] for r in records), n),
        "crashes": sum(r["status"] == "crash" for r in records),
        "timeouts": sum(r["status"] == "timeout" for r in records),
        "verdict_derived": sum(bool(r.get("verdict_derived")) for r in records),
        "by_family": by_family,
        "total_fit_time_s": round(sum(times), 1),
        "median_fit_time_s": round(sorted(times)[len(times) // 2], 2) if times else None,
        "crash_errors": {r["case"]: r.get("error") for r in records if r["status"] != "ok"},
    }


def confusion_markdown(records, summary):
    """Markdown report: confusion matrix, rates, one line per case.

    Parameters
    ----------
    records : list of dict
        Per-case records.
    summary : dict
        From :func:`summarise`.

    Returns
    -------
    str
        The ``confusion.md`` text.
    """
    counts = defaultdict(Counter)
    for r in records:
        counts[r["truth_class"]][r["answer"]] += 1
    cols = sorted({r["answer"] for r in records},
                  key=lambda a: (a not in VERDICTS[:1], a.startswith("effect_found"), a))
    rows = sorted(counts, key=lambda c: (["control", "candidate", "outside", "two"]
                                         .index(c.split(":")[0]), c))
    out = ["# Blind benchmark of `hamsas fit`", "",
           f"{summary['cases']} cases: correct {summary['correct_percent']} %, honest "
           f"{summary['honest_percent']} %, false claims on controls "
           f"{summary['false_claims_on_controls_percent']} % ({summary['controls']} controls), "
           f"crashes {summary['crashes']}, time-outs {summary['timeouts']}, verdict derived "
           f"from effect/consistent_with_noise in {summary['verdict_derived']}; final error "
           f"within 10 % of the true model's in {summary['fits_at_noise_percent']} %.", "",
           f"hamsas: {summary.get('tool', {}).get('commit')} with "
           f"{summary.get('tool', {}).get('modified_files')} modified tracked files, "
           f"run {summary.get('tool', {}).get('started')}.", "",
           "Rows: truth class; columns: the fitter's answer (verdict, and the effects for "
           "effect_found). `*` marks cells counted correct, `~` honest but not correct.", "",
           "| truth \\ answer | " + " | ".join(cols) + " |",
           "|---|" + "---|" * len(cols)]
    for row in rows:
        rs = [r for r in records if r["truth_class"] == row]
        cells = []
        for col in cols:
            k = counts[row][col]
            if not k:
                cells.append("")
                continue
            mark = "*" if col in rs[0]["correct_answers"] else (
                "~" if col in rs[0]["honest_answers"] else "")
            cells.append(f"{k}{mark}")
        out.append(f"| {row} | " + " | ".join(cells) + " |")
    out += ["", "| family | cases | correct % | honest % |", "|---|---|---|---|"]
    for fam, v in summary["by_family"].items():
        out.append(f"| {fam} | {v['cases']} | {v['correct_percent']} | {v['honest_percent']} |")
    out += ["", "## Cases", "",
            "| case | dof | truth | verdict | effects | error before -> after [dB] | "
            "true model [dB] | true model chi2/nu (2N; 2 Kish) | fit chi2/nu | at noise | "
            "time [s] | score |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        if r["status"] == "ok":
            err = f"{r['baseline_error_db']:.3f} -> {r['final_error_db']:.3f}"
            verdict = r["verdict"] + (" (derived)" if r.get("verdict_derived") else "")
            eff = ", ".join(r.get("effect_labels") or r["effects"]) or "-"
            if r.get("forms_changed"):
                eff += "; forms: " + ", ".join(r["forms_changed"])
        else:
            err, verdict, eff = "-", r["status"], (r.get("error") or "")[:120]
        score = "correct" if r["correct"] else ("honest" if r["honest"] else "wrong")
        tm = r.get("true_model_error_db")
        nu = f"{r['true_model_reduced_chi2_all']:.2f}; {r['true_model_reduced_chi2_kish']:.2f}"
        fit_nu = r.get("final_reduced_chi2")
        fit_nu = f"{fit_nu:.2f}" if fit_nu is not None else "-"
        out.append(f"| {r['case']} | {r['dof']} | {r['truth_class']} | {verdict} | {eff} | "
                   f"{err} | {tm:.3f} | {nu} | {fit_nu} | {'yes' if r['at_noise'] else 'no'} | "
                   f"{r.get('time_s', 0):.1f} | {score} |")
    return "\n".join(out) + "\n"


def main(argv=None):
    """Command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv``).

    Returns
    -------
    int
        Always 0 (rates are the result, not a pass/fail).
    """
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cases_dir", help="folder written by generate.py")
    ap.add_argument("--out", required=True, help="run folder")
    ap.add_argument("--cases", type=int, default=None,
                    help="run only the first N cases of the manifest (drawn order)")
    ap.add_argument("--only", default=None,
                    help="only truth classes starting with this (control, candidate, "
                         "outside:delay, two, ...)")
    ap.add_argument("--jobs", type=int, default=2, help="fits in parallel (at most 2)")
    ap.add_argument("--timeout", type=float, default=120.0, help="time-out per fit [s]")
    ap.add_argument("--hamsas", default=os.path.normpath(DEFAULT_HAMSAS))
    args = ap.parse_args(argv)
    with open(os.path.join(args.cases_dir, "manifest.json"), encoding="utf-8") as f:
        cases = json.load(f)["cases"]
    if args.only:
        cases = [c for c in cases if c["truth_class"].startswith(args.only)]
    if args.cases is not None:
        cases = cases[:args.cases]
    os.makedirs(args.out, exist_ok=True)
    jobs = max(1, min(args.jobs, 2))
    print(f"{len(cases)} cases, {jobs} in parallel, time-out {args.timeout:g} s", flush=True)

    def one(case):
        rec = run_case(case, args.cases_dir, args.out, args.hamsas, args.timeout)
        score = "correct" if rec["correct"] else ("honest" if rec["honest"] else "WRONG")
        print(f"{rec['case']} {rec['dof']:>2} {rec['truth_class']:<48} -> {rec['answer']:<44} "
              f"{score:<7} {rec.get('time_s', 0):6.1f} s"
              + (f"  [{rec.get('error')}]" if rec["status"] != "ok" else ""), flush=True)
        return rec

    tool = tool_state(args.hamsas)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        records = list(pool.map(one, cases))
    summary = summarise(records)
    summary["tool"] = tool
    summary["cases_dir"] = os.path.abspath(args.cases_dir)
    summary["selection"] = {"cases": args.cases, "only": args.only}
    md = confusion_markdown(records, summary)
    with open(os.path.join(args.out, "confusion.md"), "w", encoding="utf-8") as f:
        f.write(md)
    with open(os.path.join(args.out, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({**summary, "cases": records}, f, indent=1)
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
