"""Judged reasons for the verdicts that disagree with the seed (reference/seed_windows/
reasons.yaml; the report's section "At the seed's windows", lib/seed_windows_report.py).

The file maps a claim id to {reason: one of REASONS, note: "one line, what was measured"}. The
reasons are judgements, not measurements, so they are written by hand and committed; the verdicts
themselves come from claims.csv only. Rules:

  - a failing claim without an entry is "unexplained";
  - an entry whose reason is not in REASONS, or without a one-line note, is an error naming the
    claim and the value (and the allowed reasons);
  - an entry for a claim id that the claims table does not have is an error (a typo would
    otherwise leave the real claim "unexplained" without a word);
  - an entry for a claim that does not fail is a warning: the text says so and the entry is not
    shown. Verdicts change as the study's runs arrive, so a reason written for a failing claim may
    outlive its failure; the report must then still build, and say that the entry is stale.
"""
from pathlib import Path

import yaml

REASONS = ("window", "preparation", "geometry", "definition", "unexplained")
UNEXPLAINED = "unexplained"
FAILS = "fails"


class ReasonError(ValueError):
    """reasons.yaml breaks one of the module's rules; the message names the claim."""


def _check_entry(path, claim, entry):
    if not isinstance(entry, dict):
        raise ReasonError(f"{path}: claim {claim}: the entry is {entry!r}, not a mapping "
                          "{reason: ..., note: ...}")
    unknown = sorted(set(entry) - {"reason", "note"})
    if unknown:
        raise ReasonError(f"{path}: claim {claim}: unknown key(s) {', '.join(unknown)} "
                          "(allowed: reason, note)")
    reason = entry.get("reason")
    if reason not in REASONS:
        raise ReasonError(f"{path}: claim {claim}: reason {reason!r} is not one of "
                          f"{', '.join(REASONS)}")
    note = entry.get("note")
    if not isinstance(note, str) or not note.strip() or "\n" in note.strip():
        raise ReasonError(f"{path}: claim {claim}: note {note!r} is not one line of text "
                          "(the measured explanation)")
    return {"reason": reason, "note": note.strip()}


def load(path):
    """{claim id: {reason, note}} from reasons.yaml; {} when the file is absent or empty."""
    p = Path(path)
    if not p.is_file():
        return {}
    try:
        data = yaml.safe_load(p.read_text())
    except yaml.YAMLError as e:
        raise ReasonError(f"{path}: not valid YAML: {e}")
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ReasonError(f"{path}: expected a mapping claim id -> {{reason, note}}, "
                          f"got {type(data).__name__}")
    return {str(claim): _check_entry(path, claim, entry) for claim, entry in data.items()}


def attach(claims, reasons, path="reasons.yaml"):
    """Per row of the claims table (columns claim, verdict): the reason shown, and the warnings.

    Returns (shown, warnings): shown[i] is None for a claim that does not fail, else
    {reason, note} (reason UNEXPLAINED and note "" where reasons.yaml has no entry); warnings
    lists (claim, verdict) of the entries for claims that do not fail."""
    verdicts = dict(zip(claims["claim"].astype(str), claims["verdict"].astype(str)))
    missing = sorted(set(reasons) - set(verdicts))
    if missing:
        raise ReasonError(f"{path}: claim(s) {', '.join(missing)} are not in the claims table "
                          f"(its claims: {', '.join(verdicts)})")
    shown = []
    for claim, verdict in zip(claims["claim"].astype(str), claims["verdict"].astype(str)):
        if verdict != FAILS:
            shown.append(None)
        else:
            shown.append(reasons.get(claim, {"reason": UNEXPLAINED, "note": ""}))
    warnings = [(c, verdicts[c]) for c in reasons if verdicts[c] != FAILS]
    return shown, warnings
