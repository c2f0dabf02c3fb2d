"""The report's part "At the seed's windows" (generated/seed_windows.tex, written by
report_inputs.py; paper/report.tex gives the words around it) from the committed tables of the
seed-window study (reference/seed_windows/README.md: runs.csv, points.csv, seeds_vs_stderr.csv,
fits.csv, claims.csv) and the judged reasons of its failing verdicts (reasons.yaml there,
lib/verdict_reasons.py).

It states how many of the study's runs the tables hold, both exponents alpha of eta ~ x^alpha
(weighted and unweighted, fits.csv), eta's and K's change with p (points.csv), the seeds'
spread against their in-run errors (seeds_vs_stderr.csv, rows `rms`, against the band
lib.seed_windows.SPREAD_RANGE), and every claim of claims.csv with its measured value, the
criterion it was judged by, the verdict and, for a failing one, its reason.

Partial tables (the study's runs arrive over many sessions) are the normal case: empty fits,
claims with "insufficient data" and points with one seed are stated as such. A folder that is
missing, or lacks one of the tables, gives one sentence naming what is missing; a table that
lacks a column read here is an error naming the file and the column, and so is a reasons.yaml
that breaks lib/verdict_reasons.py's rules."""
import math
from pathlib import Path

import numpy as np
import pandas as pd

from . import verdict_reasons
from .latex import RAGGED, escape, longtable, number, tabular, tabularx
from .seed_windows import SPREAD_RANGE

# The tables read, with the columns read from each (the target seed_windows writes more).
TABLES = {
    "runs": ["point", "variant", "seed"],
    "points": ["point", "A_um", "f_Hz", "p_Pa", "variant", "quantity", "value", "stderr",
               "n_seeds"],
    "seeds_vs_stderr": ["row", "quantity", "p_Pa", "rms", "dof", "n_points", "n_runs",
                        "rms_scatter"],
    "fits": ["variable", "alpha", "alpha_err", "alpha_unweighted", "alpha_unweighted_err",
             "n_points"],
    "claims": ["claim", "text", "measured", "tolerance", "verdict", "explanation"],
}
REASONS_FILE = "reasons.yaml"
# Every file of the folder the part reads: the inputs of the rule report_inputs.
FILES = [f"{name}.csv" for name in TABLES] + [REASONS_FILE]

FIT_LABEL = {
    "Kbar": r"$\eta \sim \bar K^{\alpha}$ (Fig.~4(d): the branch $\Gamma \geq \Gamma_m$ of each "
            r"$(A, p)$, $\bar K$ of the vane runs; the claim's fit)",
    "K_novane": r"$\eta \sim K^{\alpha}$ (Fig.~3(d)'s pairing: $\eta$ with the vane, $K$ of the "
                r"no-vane twin; every vane point of the set)",
    "K_branch": r"$\eta \sim K^{\alpha}$ on the same branch, $K$ of the vane runs",
    "Kbar_novane_branch": r"$\eta \sim \bar K^{\alpha}$ on the same branch, $\bar K$ of the "
                          r"no-vane twins",
}
QUANTITY_LABEL = {"omega_deg_s": r"$\langle\Omega\rangle$", "K": "$K$", "Kbar": r"$\bar K$",
                  "eta": r"$\eta$", "lid_z": "lid height", "w_drive": r"$w_{\mathrm{drive}}$",
                  "w_d": "$w_d$", "K_container": r"$K_{\mathrm{container}}$",
                  "all": "all (pooled)"}
NOT_REQUESTED = ("% the seed-window study is not requested (config report.seed_windows: null)\n"
                 "The study at the seed's windows is left out of this build (config key "
                 "\\texttt{report.seed\\_windows} is \\texttt{null}).\n")


def _read(path, columns):
    try:
        df = pd.read_csv(path)
    except pd.errors.EmptyDataError:   # a 0-byte file: a table without rows
        return pd.DataFrame(columns=columns)
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise SystemExit(f"report_inputs: {path} (seed-window study) lacks column(s) "
                         f"{', '.join(missing)}; has {', '.join(df.columns)}")
    return df


def read(folder, planned=None):
    """The study as the part needs it: {folder, planned, missing (the absent tables), tables
    {name: DataFrame}, reasons (per claims row: None or {reason, note}), stale (reasons.yaml's
    entries for claims that do not fail: (claim, verdict))}. Raises verdict_reasons.ReasonError
    on a bad reasons.yaml and SystemExit on a table without a column read here."""
    d = Path(folder)
    study = {"folder": str(folder), "planned": planned, "tables": {}, "reasons": [], "stale": [],
             "missing": [f"{n}.csv" for n in TABLES if not (d / f"{n}.csv").is_file()]}
    if study["missing"]:
        return study
    study["tables"] = {n: _read(d / f"{n}.csv", cols) for n, cols in TABLES.items()}
    entries = verdict_reasons.load(d / REASONS_FILE)
    study["reasons"], study["stale"] = verdict_reasons.attach(
        study["tables"]["claims"], entries, str(d / REASONS_FILE))
    return study


def _finite(x):
    try:
        return math.isfinite(float(x))
    except (TypeError, ValueError):
        return False


def pm(value, err):
    """value +- err for the tables; '--' without a value, the value alone without an error."""
    if not _finite(value):
        return "--"
    if not _finite(err):
        return f"{number(float(value))} (no s.e.)"
    return f"{number(float(value))} $\\pm$ {number(float(err), 2)}"


def runs_sentence(study):
    runs = study["tables"]["runs"].drop_duplicates(["point", "variant", "seed"])
    n, planned = len(runs), study["planned"]
    pairs = runs.drop_duplicates(["point", "variant"])
    if planned:
        held = f"all {n} runs" if planned == n else f"{n} of {planned} runs"
    else:
        held = f"{n} runs"
    text = (f"The tables hold \\textbf{{{held}}} of the study, at {runs['point'].nunique()} "
            f"point(s) ({len(pairs)} point--variant pairs, "
            f"{int((runs.groupby(['point', 'variant']).size() >= 2).sum())} of them with two "
            f"seeds or more).")
    if planned and n < planned:
        text += (" The study is partial: every number below is of these runs only, and a claim "
                 "whose rule needs points not made yet reads ``insufficient data''.")
    return text + "\n"


def fits_tex(fits):
    """Table: alpha of eta ~ x^alpha per row of fits.csv, weighted and unweighted."""
    if fits.empty:
        return "\\texttt{fits.csv} has no fit rows yet.\n"
    rows = [[FIT_LABEL.get(str(r.variable), escape(r.variable)),
             number(float(r.n_points)) if _finite(r.n_points) else "--",
             pm(r.alpha, r.alpha_err), pm(r.alpha_unweighted, r.alpha_unweighted_err)]
            for r in fits.itertuples()]
    header = ["fit", "points", r"$\alpha$ weighted", r"$\alpha$ unweighted"]
    table = tabularx(f"{RAGGED}Xrll", header, rows)
    most = pd.to_numeric(fits["n_points"], errors="coerce").max()
    none = "" if any(_finite(a) for a in fits["alpha"]) else (
        " No row has a finite $\\alpha$ yet: none has enough points for a fit with an error"
        f" (the most any row has: {number(float(most)) if _finite(most) else 0}).")
    return ("\\begin{table}[tbp]\n\\centering\\small\n\\caption{The exponents $\\alpha$ of "
            "$\\eta \\sim x^{\\alpha}$ at the seed's windows (\\texttt{fits.csv}): weighted by "
            "$\\eta$'s relative errors and unweighted, each error scaled by its own residuals."
            f"{none}}}\n\\label{{tab:sw-alpha}}\n{table}\\end{{table}}\n"
            "Table~\\ref{tab:sw-alpha} gives the exponents of the power laws.\n")


def pressure_ratios(points):
    """Per (A, f) with the quantity at two pressures or more: its value at the highest p over
    that at the lowest, the error from the relative errors in quadrature; eta of the vane runs
    and K of the no-vane runs."""
    rows = []
    for variant, q in (("vane", "eta"), ("novane", "K")):
        sel = points[(points["variant"] == variant) & (points["quantity"] == q)]
        for (a, f), g in sel.groupby(["A_um", "f_Hz"], sort=True):
            if g["p_Pa"].nunique() < 2:
                continue
            lo, hi = g.loc[g["p_Pa"].idxmin()], g.loc[g["p_Pa"].idxmax()]
            if not (float(lo["value"]) > 0 and float(hi["value"]) > 0):
                continue   # a ratio of a zero or negative mean says nothing here
            ratio = float(hi["value"]) / float(lo["value"])
            err = abs(ratio) * math.hypot(float(hi["stderr"]) / float(hi["value"]),
                                          float(lo["stderr"]) / float(lo["value"]))
            rows.append(dict(A_um=a, f_Hz=f, variant=variant, quantity=q, p_lo=lo["p_Pa"],
                             p_hi=hi["p_Pa"], ratio=ratio, err=err, n_lo=lo["n_seeds"],
                             n_hi=hi["n_seeds"]))
    return pd.DataFrame(rows, columns=["A_um", "f_Hz", "variant", "quantity", "p_lo", "p_hi",
                                       "ratio", "err", "n_lo", "n_hi"])


def _mean_decades(df, vary, fixed):
    spans = [float(np.log10(g["value"].max() / g["value"].min()))
             for _, g in df.groupby(fixed) if g[vary].nunique() >= 2 and (g["value"] > 0).all()]
    return (float(np.mean(spans)) if spans else math.nan), len(spans)


def k_decades_sentence(points):
    """K without the vane: the decades it spans over p at fixed (A, f) and over f at fixed (A, p),
    each the mean over the curves of the set."""
    k = points[(points["variant"] == "novane") & (points["quantity"] == "K")]
    over_p, n_p = _mean_decades(k, "p_Pa", ["A_um", "f_Hz"])
    over_f, n_f = _mean_decades(k, "f_Hz", ["A_um", "p_Pa"])
    p_text = (f"{number(over_p, 2)} decades over $p$ (mean over {n_p} $(A, f)$)" if n_p
              else "-- over $p$ (no $(A, f)$ with two pressures yet)")
    f_text = (f"{number(over_f, 2)} decades over $f$ (mean over {n_f} $(A, p)$)" if n_f
              else "-- over $f$ (no $(A, p)$ with two frequencies yet)")
    ratio = (f"; their ratio is {number(over_p / over_f, 2)}" if n_p and n_f and over_f > 0
             else "")
    return (f"Within the set, $K$ without the vane spans {p_text} and {f_text}{ratio}. This "
            "compares the set's own points; the claim's rule takes the variation over $f$ from "
            "Figure~1's grid at 92~Pa.\n")


def pressure_tex(points):
    ratios = pressure_ratios(points)
    if ratios.empty:
        text = "No $(A, f)$ of these runs has $\\eta$ or $K$ at two pressures yet.\n"
    else:
        rows = [[f"{number(float(r.A_um))}~\\textmu m, {number(float(r.f_Hz))}~Hz",
                 r"$\eta$ (vane)" if r.quantity == "eta" else "$K$ (no vane)",
                 f"{number(float(r.p_hi))} / {number(float(r.p_lo))}~Pa", pm(r.ratio, r.err),
                 f"{number(float(r.n_hi))} / {number(float(r.n_lo))}"]
                for r in ratios.itertuples()]
        table = tabular("lllll", ["point", "quantity", "pressures", "ratio",
                                  "seeds (high / low $p$)"], rows)
        text = ("\\begin{table}[tbp]\n\\centering\\small\n\\caption{The change with the lid "
                "pressure at the seed's windows (\\texttt{points.csv}): the value at the highest "
                "pressure of a point over that at the lowest, with the seeds of each.}\n"
                f"\\label{{tab:sw-pressure}}\n{table}\\end{{table}}\n"
                "Table~\\ref{tab:sw-pressure} gives the change with $p$.\n")
    return text + k_decades_sentence(points)


def claim_sentence(claims, claim, label):
    """One claim's verdict and data, as a sentence; says so when the table lacks the claim."""
    row = claims[claims["claim"] == claim]
    if row.empty:
        return f"{label}: the claims table has no claim \\texttt{{{escape(claim)}}}.\n"
    r = row.iloc[0]
    return (f"{label} ({claim_id(claim)}): \\textbf{{{escape(r.verdict)}}}; "
            f"{escape(_detail(r))}.\n")


def _detail(r):
    """The measured value of a claims row with its explanation, without saying a thing twice."""
    measured = "" if str(r.measured) in ("-", "nan") else str(r.measured)
    why = "" if str(r.explanation) == "nan" else str(r.explanation)
    if not measured or why.startswith(measured):
        return why or measured or "--"
    return f"{measured}; {why}" if why else measured


def spread_tex(spread):
    """Table: the seeds' rms normalised deviation per quantity and pooled, against the band."""
    lo, hi = SPREAD_RANGE
    band = f"{number(lo)}--{number(hi)}"
    rms = spread[spread["row"] == "rms"]
    if rms.empty:
        return f"No point of these runs has two seeds yet, so the band {band} cannot be checked.\n"
    rows = []
    for r in rms.itertuples():
        inside = _finite(r.rms) and lo <= float(r.rms) <= hi
        rows.append([QUANTITY_LABEL.get(str(r.quantity), escape(r.quantity)),
                     number(float(r.rms)) if _finite(r.rms) else "--",
                     number(float(r.dof)) if _finite(r.dof) else "--",
                     number(float(r.n_points)) if _finite(r.n_points) else "--",
                     number(float(r.n_runs)) if _finite(r.n_runs) else "--",
                     number(float(r.rms_scatter), 2) if _finite(r.rms_scatter) else "--",
                     "yes" if inside else r"\textbf{no}"])
    table = tabular("lrrrrrl", ["quantity", "rms", "dof", "points", "runs",
                                "$1/\\sqrt{2\\,\\mathrm{dof}}$", f"in {band}"], rows)
    text = ("\\begin{table}[tbp]\n\\centering\\small\n\\caption{The packing seeds against their "
            "in-run errors at the seed's windows (\\texttt{seeds\\_vs\\_stderr.csv}, rows "
            "\\texttt{rms}): the rms of the seeds' deviations from their point's weighted mean, "
            "each over its own error, pooled over the points ($\\sum z^2$ over the degrees of "
            "freedom: 1 when the errors are right, with the scatter "
            f"$1/\\sqrt{{2\\,\\mathrm{{dof}}}}$), against the band {band}.}}\n"
            f"\\label{{tab:sw-spread}}\n{table}\\end{{table}}\n")
    pooled = rms[rms["quantity"] == "all"]
    if len(pooled) and _finite(pooled["rms"].iloc[0]):
        r = pooled.iloc[0]
        where = "inside" if lo <= float(r.rms) <= hi else "outside"
        text += (f"Over all pooled quantities the rms is {number(float(r.rms))} with "
                 f"{number(float(r.dof))} degrees of freedom: {where} the band {band} "
                 "(Table~\\ref{tab:sw-spread}).\n")
    return text + spread_by_pressure_tex(spread)


def spread_by_pressure_tex(spread):
    """The pooled rms of each pressure's points alone (rows `rms_pressure`; none in tables made
    before they existed): under the heavy lid a bed keeps its packing's state, so the band is
    read per pressure."""
    lo, hi = SPREAD_RANGE
    rows = spread[(spread["row"] == "rms_pressure") & (spread["quantity"] == "all")]
    parts = []
    for r in rows.sort_values("p_Pa").itertuples():
        if not (_finite(r.rms) and _finite(r.dof) and float(r.dof) > 0):
            continue
        where = "inside" if lo <= float(r.rms) <= hi else "outside"
        parts.append(f"{number(float(r.p_Pa))}~Pa: {number(float(r.rms))} over "
                     f"{number(float(r.dof))} degrees of freedom ({where})")
    if not parts:
        return ""
    return ("Per pressure, the pooled rms is " + "; ".join(parts) + ". (Repeated from their "
            "packings, runs at 924~Pa kept their packing's lid height and $K$: under the heavy "
            "lid the seeds' spread holds the packings' differences, which no in-run error sees; "
            "\\texttt{reference/seed\\_windows/README.md}.)\n")


def _reason_cell(shown):
    if shown is None:
        return ""
    if shown["reason"] == verdict_reasons.UNEXPLAINED and not shown["note"]:
        return r"\textit{unexplained}"
    return f"\\textit{{{escape(shown['reason'])}}}: {escape(shown['note'])}"


def breakable(text):
    """Plain text escaped for a narrow column: a line may break after an underscore or a slash
    (claim ids, table names)."""
    return escape(text).replace("\\_", "\\_\\allowbreak{}").replace("/", "/\\allowbreak{}")


def claim_id(claim):
    """A claim id in typewriter type, breakable (see breakable)."""
    return "\\texttt{" + breakable(claim) + "}"


def claims_tex(claims, reasons):
    verdict = {"holds": r"\textbf{holds}", "fails": r"\textbf{fails}"}
    rows = [[f"{claim_id(r.claim)}: {breakable(r.text)}", breakable(_detail(r)),
             breakable(r.tolerance) if str(r.tolerance) not in ("-", "nan") else "--",
             verdict.get(r.verdict, escape(r.verdict)), _reason_cell(shown)]
            for r, shown in zip(claims.itertuples(), reasons)]
    caption = ("The seed's claims at the seed's windows (\\texttt{claims.csv}; the rules of "
               "\\texttt{reference/claims.yaml}, unchanged): the measured value and why, the "
               "criterion it was judged by, the verdict and, where it fails, the reason "
               "(\\texttt{reasons.yaml}: window, preparation, geometry, definition or "
               "unexplained).")
    return "{\\footnotesize\n" + longtable(
        f"{RAGGED}p{{0.22\\linewidth}}{RAGGED}p{{0.25\\linewidth}}"
        f"{RAGGED}p{{0.13\\linewidth}}{RAGGED}p{{0.11\\linewidth}}{RAGGED}p{{0.14\\linewidth}}",
        ["claim", "measured (why)", "criterion", "verdict", "reason"], rows, caption,
        "tab:sw-claims") + "}\n"


def verdicts_sentence(claims, stale):
    counts = claims["verdict"].astype(str).value_counts()
    decided = {"holds", "fails", "insufficient data"}
    judged = int(sum(counts.get(v, 0) for v in decided))
    text = (f"Of the {len(claims)} claims, the set's tables can test {judged}: "
            f"{int(counts.get('holds', 0))} hold, {int(counts.get('fails', 0))} fail and "
            f"{int(counts.get('insufficient data', 0))} lack data so far; the other "
            f"{len(claims) - judged} are not computable from the set "
            "(Table~\\ref{tab:sw-claims} says why).")
    for claim, v in stale:
        text += (f" \\textbf{{Stale reason:}} \\texttt{{reasons.yaml}} gives a reason for "
                 f"\\texttt{{{escape(claim)}}}, whose verdict is ``{escape(v)}'', not "
                 "``fails''; it is not shown.")
    return text + "\n"


def missing_tex(study):
    return (f"% the seed-window study's folder lacks {', '.join(study['missing'])}\n"
            "No tables of the study at the seed's windows are available to this build: "
            f"\\texttt{{{escape(study['folder'])}}} lacks "
            f"{', '.join(chr(92) + 'texttt{' + escape(m) + '}' for m in study['missing'])} "
            "(config key \\texttt{report.seed\\_windows}; the target \\texttt{seed\\_windows} "
            "makes them, and \\texttt{reference/seed\\_windows/README.md} says how they are "
            "committed).\n")


def section_tex(study):
    """generated/seed_windows.tex: the part's text and tables; NOT_REQUESTED without a study,
    one sentence when the folder lacks a table."""
    if study is None:
        return NOT_REQUESTED
    if study["missing"]:
        return missing_tex(study)
    t = study["tables"]
    claims = t["claims"]
    parts = [f"% generated by workflow/scripts/report_inputs.py from "
             f"{study['folder']}; do not edit\n",
             runs_sentence(study), "\n",
             fits_tex(t["fits"]), "\n", pressure_tex(t["points"]),
             claim_sentence(claims, "dem_eta_rises_with_pressure", "The claim that $\\eta$ "
                            "rises with $p$"),
             claim_sentence(claims, "dem_K_weak_in_pressure", "The claim that $K$ depends on "
                            "$p$ much less than on $f$"), "\n",
             claim_sentence(claims, "dem_wall_power_decreasing_at_large_f", "The Figure~6 "
                            "inset, the seed's $w_d$ decreasing at large $f$"), "\n",
             spread_tex(t["seeds_vs_stderr"]), "\n",
             verdicts_sentence(claims, study["stale"]),
             claims_tex(claims, study["reasons"])]
    return "".join(parts)
