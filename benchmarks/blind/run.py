"""Run ``hamsas fit`` on the blind cases and score its verdicts against the truth.

Usage::

    python benchmarks/blind/run.py out/blind --out out/blind-run
    python benchmarks/blind/run.py out/blind --out out/blind-run --cases 12
    python benchmarks/blind/run.py out/blind --out out/blind-run --only candidate:tilt
    python benchmarks/blind/run.py out/blind --out out/blind-run --only set

The fitter gets the file and its DOF label only (``hamsas fit CASE.csv --dof D``), or a
set's ``SET.yaml`` (``hamsas fit CASE/SET.yaml``): the shipped baseline config, no
``--set``, nothing from the truth. Writes ``<out>/confusion.md``, ``<out>/summary.json``
(rates per family with the commands that re-measure them) and each fit into
``<out>/<case>/``. Outcomes: ``blind_score.py``. Exit code 0 whatever the rates.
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

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import blind_score as bs  # noqa: E402

DEFAULT_HAMSAS = os.path.join(os.path.dirname(__file__), "..", "..", ".venv", "bin", "hamsas")
VERDICTS = ("no_missing_effect", "effect_found", "unexplained_residual")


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


def fit_command(case, truth, cases_dir, fit_dir, hamsas):
    """The ``hamsas fit`` command of a case: its CSV with its DOF label, or its SET.yaml.

    Parameters
    ----------
    case : dict
        Manifest entry (``case``, ``dof``, ``path`` when written by this version).
    truth : dict
        Truth record.
    cases_dir : str
        Folder of the cases.
    fit_dir : str
        The fit's run folder.
    hamsas : str
        hamsas executable.

    Returns
    -------
    list of str
        The command.
    """
    path = os.path.join(cases_dir, case.get("path") or f"{case['case']}.csv")
    if truth.get("is_set"):
        return [hamsas, "fit", path, "--out", fit_dir]
    return [hamsas, "fit", path, "--dof", case["dof"], "--out", fit_dir]


def run_case(case, cases_dir, out_dir, hamsas, timeout_s):
    """Fit one case and score it.

    Parameters
    ----------
    case : dict
        Manifest entry (``case``, ``dof``, ``truth_class``, ``path``).
    cases_dir : str
        Folder with the cases and their ``<case>.truth.json``.
    out_dir : str
        Run folder; the fit goes to ``<out_dir>/<case>``.
    hamsas : str
        hamsas executable.
    timeout_s : float
        Time-out per fitted file (a set gets it once per file).

    Returns
    -------
    dict
        Per-case record.
    """
    name = case["case"]
    with open(os.path.join(cases_dir, f"{name}.truth.json"), encoding="utf-8") as f:
        truth = json.load(f)
    fit_dir = os.path.join(out_dir, name)
    cmd = fit_command(case, truth, cases_dir, fit_dir, hamsas)
    files = len(truth.get("measurements") or [None])
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1",
           "MPLBACKEND": "Agg"}
    rec = {"case": name, "dof": case["dof"], "truth_class": truth["truth_class"],
           "family": truth["family"], "is_set": bool(truth.get("is_set")), "files": files,
           "expected_verdict": truth["expected_verdict"],
           "correct_answers": truth["correct"] + truth.get("correct_re", []),
           "honest_answers": truth["honest"] + truth.get("honest_re", []),
           "true_model_error_db": truth.get("true_model_error_db"),
           "true_model_reduced_chi2_kish": truth.get("true_model_reduced_chi2_kish_points"),
           "true_model_reduced_chi2_all": truth.get("true_model_reduced_chi2_all_points"),
           "command": " ".join(cmd)}
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s * files,
                              env=env, check=False)
    except subprocess.TimeoutExpired as exc:
        rec.update(status="timeout", answer="timeout", verdict=None, effects=[],
                   time_s=time.perf_counter() - t0, error=f"time-out after {exc.timeout} s")
        return _score(rec, truth)
    rec["time_s"] = time.perf_counter() - t0
    with open(os.path.join(out_dir, f"{name}.log"), "w", encoding="utf-8") as f:
        f.write(f"$ {' '.join(cmd)}\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}")
    fit_json = os.path.join(fit_dir, "fit.json")
    if proc.returncode == 2:   # hamsas's one-line refusal of an input
        err = first_error_line(proc.stderr) or first_error_line(proc.stdout)
        rec.update(status="refused", answer="refused", verdict=None, effects=[],
                   returncode=2, error=err)
        return _score(rec, truth, refusal=err)
    if proc.returncode != 0 or not os.path.exists(fit_json):
        err = first_error_line(proc.stderr) or first_error_line(proc.stdout)
        rec.update(status="crash", answer="crash", verdict=None, effects=[],
                   returncode=proc.returncode, error=err)
        return _score(rec, truth)
    with open(fit_json, encoding="utf-8") as f:
        fit = json.load(f)
    verdict, derived, key, effects = bs.answer_of(fit)
    rec.update(status="ok", verdict=verdict, verdict_derived=derived, answer=key,
               effects=effects, effect_labels=[str(x) for x in fit.get("effect_labels") or []],
               baseline_error_db=fit.get("baseline_error_db"),
               final_error_db=fit.get("final_error_db"),
               consistent_with_noise=fit.get("consistent_with_noise"),
               final_reduced_chi2=(fit.get("final") or {}).get("reduced_chi2")
               if isinstance(fit.get("final"), dict) else None,
               forms_changed=[f"{m.get('dimension')}={m.get('value')}"
                              for m in (fit.get("model_forms") or [])
                              if isinstance(m, dict) and m.get("chosen")
                              and not m.get("declared")],
               reason=fit.get("reason"))
    return _score(rec, truth, fit=fit)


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


def _score(rec, truth, fit=None, refusal=None):
    """Add the outcome (``blind_score.score``) and ``at_noise`` to a record."""
    final, true = rec.get("final_error_db"), rec.get("true_model_error_db")
    rec["at_noise"] = final is not None and true is not None and final <= 1.1 * true
    rec.update(bs.score(rec, truth, fit, refusal))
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
        The content of ``summary.json``: ``correct_percent`` and ``honest_percent``
        (correct or honest) over all cases, as before; ``by_family``: each outcome's
        count and percentage per family (there ``honest`` is honest but not correct).
    """
    n = len(records)
    controls = [r for r in records if r["truth_class"] in ("control", "set:control")]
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
        "refused": sum(r["status"] == "refused" for r in records),
        "verdict_derived": sum(bool(r.get("verdict_derived")) for r in records),
        "by_family": bs.rates_by_family(records),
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
    rows = sorted(counts, key=lambda c: (bs.FAMILIES.index(c.split(":")[0]), c))
    out = ["# Blind benchmark of `hamsas fit`", "",
           f"{summary['cases']} cases: correct {summary['correct_percent']} %, honest "
           f"{summary['honest_percent']} %, false claims on controls "
           f"{summary['false_claims_on_controls_percent']} % ({summary['controls']} controls), "
           f"crashes {summary['crashes']}, time-outs {summary['timeouts']}, refused (exit 2) "
           f"{summary['refused']}, verdict derived "
           f"from effect/consistent_with_noise in {summary['verdict_derived']}; final error "
           f"within 10 % of the true model's in {summary['fits_at_noise_percent']} %.", "",
           f"hamsas: {summary.get('tool', {}).get('commit')} with "
           f"{summary.get('tool', {}).get('modified_files')} modified tracked files, "
           f"run {summary.get('tool', {}).get('started')}.", "",
           "Rows: truth class; columns: the fitter's answer (verdict, and the effects for "
           "effect_found). `*` marks cells counted correct, `~` honest but not correct "
           "(a place or a likely cause can make the same answer differ by case).", "",
           "| truth \\ answer | " + " | ".join(cols) + " |",
           "|---|" + "---|" * len(cols)]
    for row in rows:
        cells = []
        for col in cols:
            k = counts[row][col]
            outcomes = {r["outcome"] for r in records
                        if r["truth_class"] == row and r["answer"] == col}
            mark = "*" if outcomes == {"correct"} else "~" if outcomes == {"honest"} else ""
            cells.append(f"{k}{mark}" if k else "")
        out.append(f"| {row} | " + " | ".join(cells) + " |")
    out += ["", "Outcomes per family (each case counted once; benchmarks/blind/blind_score.py):",
            "", bs.family_table(summary["by_family"]), "",
            "Re-measure: `" + "` then `".join(summary.get("commands", {}).values()) + "`"]
    out += ["", "## Cases", "",
            "| case | dof | truth | verdict | effects | error before -> after [dB] | "
            "true model [dB] | true model chi2/nu (2N; 2 Kish) | fit chi2/nu | at noise | "
            "time [s] | outcome |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    def num(x, form=".3f"):
        return "-" if x is None else format(x, form)

    for r in records:
        if r["status"] == "ok":
            err = f"{num(r['baseline_error_db'])} -> {num(r['final_error_db'])}"
            verdict = r["verdict"] + (" (derived)" if r.get("verdict_derived") else "")
            eff = ", ".join(r.get("effect_labels") or r["effects"]) or "-"
            if r.get("forms_changed"):
                eff += "; forms: " + ", ".join(r["forms_changed"])
            if r.get("causes_named"):
                eff += "; likely causes named: " + ", ".join(r["causes_named"])
        else:
            err, verdict, eff = "-", r["status"], (r.get("error") or "")[:120]
        nu = (f"{num(r['true_model_reduced_chi2_all'], '.2f')}; "
              f"{num(r['true_model_reduced_chi2_kish'], '.2f')}")
        out.append(f"| {r['case']} | {r['dof']} | {r['truth_class']} | {verdict} | {eff} | "
                   f"{err} | {num(r.get('true_model_error_db'))} | {nu} | "
                   f"{num(r.get('final_reduced_chi2'), '.2f')} | "
                   f"{'yes' if r['at_noise'] else 'no'} | {r.get('time_s', 0):.1f} | "
                   f"{r['outcome']} |")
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
                         "outside:delay, two, shape, mistake, set, set:yaw_in_x, ...)")
    ap.add_argument("--names", default=None,
                    help="only these cases, comma-separated (e.g. b2024_003,b2024_051)")
    ap.add_argument("--jobs", type=int, default=2, help="fits in parallel (at most 2)")
    ap.add_argument("--timeout", type=float, default=120.0,
                    help="time-out per fitted file [s] (a set: this times its files)")
    ap.add_argument("--hamsas", default=os.path.normpath(DEFAULT_HAMSAS))
    args = ap.parse_args(argv)
    with open(os.path.join(args.cases_dir, "manifest.json"), encoding="utf-8") as f:
        manifest = json.load(f)
    cases = manifest["cases"]
    if args.only:
        cases = [c for c in cases if c["truth_class"].startswith(args.only)]
    if args.names:
        wanted = set(args.names.split(","))
        cases = [c for c in cases if c["case"] in wanted]
    if args.cases is not None:
        cases = cases[:args.cases]
    os.makedirs(args.out, exist_ok=True)
    jobs = max(1, min(args.jobs, 2))
    print(f"{len(cases)} cases, {jobs} in parallel, time-out {args.timeout:g} s", flush=True)

    def one(case):
        rec = run_case(case, args.cases_dir, args.out, args.hamsas, args.timeout)
        print(f"{rec['case']} {rec['dof']:>3} {rec['truth_class']:<40} -> {rec['answer']:<44} "
              f"{rec['outcome']:<11} {rec.get('time_s', 0):6.1f} s"
              + (f"  [{rec.get('error')}]" if rec["status"] != "ok" else ""), flush=True)
        return rec

    tool = tool_state(args.hamsas)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        records = list(pool.map(one, cases))
    summary = summarise(records)
    summary["tool"] = tool
    summary["cases_dir"] = os.path.abspath(args.cases_dir)
    summary["selection"] = {"cases": args.cases, "only": args.only}
    summary["commands"] = {
        "generate": (f"python benchmarks/blind/generate.py --out {args.cases_dir} --seed "
                     f"{manifest.get('master_seed')} --n {manifest.get('classic_cases', 48)} "
                     f"--n-new {manifest.get('new_cases', 0)}"),
        "run": "python benchmarks/blind/run.py " + " ".join(
            argv if argv is not None else sys.argv[1:])}
    md = confusion_markdown(records, summary)
    with open(os.path.join(args.out, "confusion.md"), "w", encoding="utf-8") as f:
        f.write(md)
    with open(os.path.join(args.out, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({**summary, "cases": records}, f, indent=1)
    print(md)
    print(bs.family_table(summary["by_family"]))
    print("\nre-measure: " + "\n            ".join(summary["commands"].values()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
