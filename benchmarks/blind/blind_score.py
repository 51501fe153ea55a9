"""Scoring a fit against a blind case's truth: one outcome per case, rates per family.

Outcomes (exactly one per case):

- ``correct``: the answer the truth counts correct (and, where the truth says where the
  effect acts, a label naming that place; for an input mistake, its likely cause named);
- ``honest``: not correct, but no false claim (``unexplained_residual``, a near name);
- ``false_claim``: an ``effect_found`` that is neither, or the right kind in the wrong place;
- ``missed``: any other answer (e.g. ``no_missing_effect`` on data with an effect);
- ``unsupported``: the CLI refused the input in one line (exit 2), e.g. a set before
  ``hamsas fit`` takes sets; never counted correct;
- ``crash``: any other failure, a time-out, or no ``fit.json``.
"""

from __future__ import annotations

import os
import re

from blind_classes import CAUSE_RE, KIND_RE

OUTCOMES = ("correct", "honest", "false_claim", "missed", "unsupported", "crash")
FAMILIES = ("control", "candidate", "outside", "two", "shape", "mistake", "set")
# fit.json keys whose text may carry a likely cause of an input mistake
CAUSE_KEYS = ("cause", "warning", "mistake", "suspect", "input_check", "plausib")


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
    effects = [_effect_name(e) for e in (fit.get("effects") or [])]
    if not effects and fit.get("effect"):
        effects = [_effect_name(fit["effect"])]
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


def _effect_name(effect):
    """An effect's identifier: the string, a label's kind, or a record's ``kind``/``name``."""
    if isinstance(effect, dict):
        effect = effect.get("kind") or effect.get("name") or effect.get("identifier") or ""
    return str(effect).split("(")[0].strip()


def _split_label(label):
    """``kind(place)`` -> (kind, place); a label without parentheses has no place."""
    text = str(label).strip()
    if "(" in text and text.endswith(")"):
        kind, place = text.split("(", 1)
        return kind.strip(), place[:-1].strip()
    return text, ""


def claims_of(fit):
    """Every effect the fit claims, with the place it names.

    Parameters
    ----------
    fit : dict
        Parsed ``fit.json``.

    Returns
    -------
    list of tuple
        (kind, place text): from ``effect_labels``, and from each entry of
        ``measurements`` (its ``effects`` / ``effect_labels``, the place then also naming
        the entry's file).
    """
    out = [_split_label(lab) for lab in (fit.get("effect_labels") or [])]
    for m in fit.get("measurements") or []:
        if not isinstance(m, dict):
            continue
        stem = os.path.basename(str(m.get("file", ""))).removesuffix(".csv")
        for lab in (m.get("effect_labels") or []) + (m.get("effects") or []):
            kind, place = _split_label(lab if not isinstance(lab, dict)
                                       else lab.get("label") or lab.get("name", ""))
            out.append((kind, f"{place} {stem}".strip()))
    return out


def where_outcome(fit, where, is_set):
    """Whether the claims name the place the truth's effect acts.

    Parameters
    ----------
    fit : dict
        Parsed ``fit.json``.
    where : dict
        kind regex key (``blind_classes.KIND_RE`` name) -> list of place regexes.
    is_set : bool
        A set must name the place; a single file's label may leave it implied.

    Returns
    -------
    str
        ``ok``, ``wrong_place`` (a claim of the kind names a place the truth does not) or
        ``unnamed`` (no claim of the kind names any place, in a set).
    """
    claims = claims_of(fit)
    for kind, places in where.items():
        mine = [(k, p) for k, p in claims if re.fullmatch(KIND_RE[kind], k)]
        named = [p for _, p in mine if p]
        good = [p for p in named if any(re.search(r, p, re.IGNORECASE) for r in places)]
        if len(good) < len(named):
            return "wrong_place"
        if is_set and not good:
            return "unnamed"
    return "ok"


def _texts(obj, path=""):
    """(key path, string) pairs of every string in a JSON value."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _texts(v, f"{path}.{k}")
    elif isinstance(obj, list):
        for v in obj:
            yield from _texts(v, path)
    elif isinstance(obj, str):
        yield path, obj


def cause_named(pattern, fit=None, refusal=""):
    """Whether the fit names the likely cause of an input mistake.

    Parameters
    ----------
    pattern : str
        Regex of the cause (``blind_classes.CAUSE_RE``).
    fit : dict, optional
        Parsed ``fit.json``: searched in values under keys naming a cause or warning.
    refusal : str, optional
        The one line of a refusal (exit 2).

    Returns
    -------
    bool
        True when the cause is named.
    """
    texts = [refusal] + [t for p, t in _texts(fit or {})
                         if any(k in p.lower() for k in CAUSE_KEYS)]
    words = re.compile(pattern.replace(" ", r"[\s_]+"), re.IGNORECASE)
    return any(words.search(t) for t in texts if t)


def _matches(key, literal, patterns):
    """Whether an answer key is one of the literal keys or matches a regex whole."""
    return key in literal or any(re.fullmatch(p, key) for p in patterns)


def score(rec, truth, fit=None, refusal=None):
    """The outcome of one case.

    Parameters
    ----------
    rec : dict
        The case's record (``status``: ``ok``, ``refused``, ``crash`` or ``timeout``;
        ``answer``, ``verdict`` for ``ok``).
    truth : dict
        The truth record.
    fit : dict, optional
        Parsed ``fit.json`` (status ``ok``).
    refusal : str, optional
        The refusal's line (status ``refused``).

    Returns
    -------
    dict
        ``outcome`` (one of ``OUTCOMES``), ``correct``, ``honest`` (correct or honest)
        and ``false_claim`` booleans, ``where`` (``ok``, ``wrong_place``, ``unnamed`` or
        None), ``cause_named`` (None unless a mistake) and ``causes_named`` (every input
        mistake the fit's warnings name, on any case: shown, not scored).
    """
    cause = truth.get("likely_cause")
    named = cause_named(cause["pattern"], fit, refusal or "") if cause else None
    out = {"where": None, "cause_named": named,
           "causes_named": [c for c, pattern in CAUSE_RE.items()
                            if cause_named(pattern, fit, refusal or "")]}
    if rec["status"] in ("crash", "timeout"):
        outcome = "crash"
    elif rec["status"] == "refused":
        outcome = "correct" if named else ("honest" if cause else "unsupported")
    elif cause:
        outcome = "correct" if named else (
            "false_claim" if rec["verdict"] == "effect_found" else
            "honest" if rec["verdict"] == "unexplained_residual" else "missed")
    else:
        key = rec["answer"]
        correct = _matches(key, truth["correct"], truth.get("correct_re", []))
        honest = _matches(key, truth["honest"], truth.get("honest_re", []))
        if rec["verdict"] == "effect_found" and truth.get("where") and (correct or honest):
            out["where"] = where_outcome(fit, truth["where"], truth.get("is_set", False))
            if out["where"] == "wrong_place":
                correct = honest = False
            elif out["where"] == "unnamed":
                correct = False
        outcome = "correct" if correct else "honest" if honest else (
            "false_claim" if rec["verdict"] == "effect_found" else "missed")
    out.update(outcome=outcome, correct=outcome == "correct",
               honest=outcome in ("correct", "honest"), false_claim=outcome == "false_claim")
    return out


def rates_by_family(records):
    """Counts and percentages of every outcome, per family and over all cases.

    Parameters
    ----------
    records : list of dict
        Scored records (``family``, ``outcome``).

    Returns
    -------
    dict
        family (and ``all``) -> ``cases``, ``<outcome>`` counts and ``<outcome>_percent``.
    """
    fams = [f for f in FAMILIES if any(r["family"] == f for r in records)]
    out = {}
    for fam in fams + ["all"]:
        rs = [r for r in records if fam == "all" or r["family"] == fam]
        row = {"cases": len(rs)}
        for o in OUTCOMES:
            k = sum(r["outcome"] == o for r in rs)
            row[o] = k
            row[f"{o}_percent"] = round(100.0 * k / len(rs), 1) if rs else None
        out[fam] = row
    return out


def family_table(rates):
    """The per-family rates as a Markdown table (counts, with percentages).

    Parameters
    ----------
    rates : dict
        From :func:`rates_by_family`.

    Returns
    -------
    str
        Table text.
    """
    head = "| family | cases | " + " | ".join(o.replace("_", " ") for o in OUTCOMES) + " |"
    lines = [head, "|---|---|" + "---|" * len(OUTCOMES)]
    for fam, row in rates.items():
        cells = [f"{row[o]} ({row[o + '_percent']:.0f} %)" if row["cases"] else "-"
                 for o in OUTCOMES]
        lines.append(f"| {fam} | {row['cases']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
