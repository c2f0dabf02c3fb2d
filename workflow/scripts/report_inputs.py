"""Writes the generated parts of paper/report.tex (results/<scale>/report/generated/*.tex) from the workflow's
tables, so that every number in the report comes from a file the workflow made.

    report_inputs.py --outdir results/S/report/generated --tex-dir results/S/report --claims CLAIMS.csv
        --crosscheck TABLE.csv [--speed SPEED.csv] --parameters reference/parameters.yaml
        --figures FIGURES.json --section SECTION.json --twoblock JOB=CONFIG.yaml ...

Writes macros.tex (\\vbdef{name}{value} lines and the \\ifvb... switches), parameters.tex,
grids.tex, claims.tex, crosscheck.tex, speed.tex, cost.tex, packings.tex, convergence.tex and
figures.tex (\\vbfigdef{name}{...}).
Text from the tables is escaped for LaTeX; captions come from rules/paper.smk and are LaTeX.
"""
import argparse
import json
import math
import os
import re
import sys
from pathlib import Path

import pandas as pd
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import parameters  # noqa: E402
from wfio import git_describe, write_text_atomic  # noqa: E402

CLAIMS_COLUMNS = ["claim", "text", "measured", "tolerance", "verdict"]
CROSSCHECK_COLUMNS = ["case", "quantity", "deviation", "tolerance", "unit", "within_tolerance",
                      "test_passed"]
SPEED_COLUMNS = ["knob", "value", "cost_s", "quantity", "error"]

_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
            "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
            "^": r"\textasciicircum{}", "<": r"\textless{}", ">": r"\textgreater{}",
            "|": r"\textbar{}"}


def escape(text):
    """Plain text -> LaTeX text: every character LaTeX treats specially is written out."""
    if text is None or (isinstance(text, float) and math.isnan(text)):
        return ""
    return "".join(_SPECIAL.get(ch, ch) for ch in str(text))


def number(value, digits=3):
    """A number for LaTeX: 2600 -> 2600, 0.002 -> 0.002, 6.1e7 -> $6.1\\times10^{7}$ (math)."""
    if isinstance(value, str):
        return escape(value)
    if isinstance(value, bool):
        return "yes" if value else "no"
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "--"
    if isinstance(value, int) or (isinstance(value, float) and value.is_integer()
                                  and abs(value) < 1e4):
        return str(int(value))
    text = f"{value:.{digits}g}"
    m = re.fullmatch(r"(-?[\d.]+)e([+-])0*(\d+)", text)
    if not m:
        return text
    mant, sign, exp = m.groups()
    exp = ("-" if sign == "-" else "") + exp
    return f"$10^{{{exp}}}$" if mant == "1" else f"${mant}\\times10^{{{exp}}}$"


def number_or_text(value):
    """A table cell that may be a number written as text ('5e-06') or a word ('plate')."""
    try:
        return number(float(value))
    except (TypeError, ValueError):
        return escape(value)


def unit(text):
    """Plain unit text -> LaTeX: 'kg/m^3' -> 'kg/m$^{3}$', 'N m' -> 'N\\,m', '-' -> '--'."""
    text = str(text).strip()
    if text in ("", "-"):
        return "--"
    out, pos = [], 0
    for m in re.finditer(r"\^(-?\d+)", text):
        out.append(escape(text[pos:m.start()]))
        out.append(f"$^{{{m.group(1)}}}$")
        pos = m.end()
    out.append(escape(text[pos:]))
    return "".join(out).replace(" ", r"\,")


def read_table(path, columns, what):
    df = pd.read_csv(path)
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise SystemExit(f"report_inputs: {path} ({what}) lacks column(s) {', '.join(missing)}; "
                         f"has {', '.join(df.columns)}")
    return df


def tabular(spec, header, rows):
    lines = [f"\\begin{{tabular}}{{{spec}}}", "\\toprule", " & ".join(header) + r" \\",
             "\\midrule"]
    lines += [" & ".join(r) + r" \\" for r in rows]
    lines += ["\\bottomrule", "\\end{tabular}"]
    return "\n".join(lines) + "\n"


def tabularx(spec, header, rows):
    return tabular(spec, header, rows).replace(
        f"\\begin{{tabular}}{{{spec}}}", f"\\begin{{tabularx}}{{\\linewidth}}{{{spec}}}").replace(
        "\\end{tabular}", "\\end{tabularx}")


def longtable(spec, header, rows, caption_macro, label):
    """A longtable (breaks across pages) whose caption is a macro that report.tex defines."""
    head = " & ".join(header) + r" \\"
    lines = [f"\\begin{{longtable}}{{{spec}}}",
             f"\\caption{{{caption_macro}}}\\label{{{label}}}\\\\", "\\toprule", head,
             "\\midrule", "\\endfirsthead", "\\toprule", head, "\\midrule", "\\endhead",
             "\\bottomrule", "\\endfoot"]
    lines += [" & ".join(r) + r" \\" for r in rows]
    lines += ["\\end{longtable}"]
    return "\n".join(lines) + "\n"


RAGGED = r">{\raggedright\arraybackslash}"


def parameters_tex(rows):
    body = []
    group = None
    for r in rows:
        g = escape(r["group"]) if r["group"] != group else ""
        group = r["group"]
        src = r"\textit{assumed}" if r["source"] == "assumed" else "seed"
        key = r"\texttt{" + escape(r["key"]).replace(".", r".\allowbreak{}") + "}"
        body.append([g, key, number(r["value"]), unit(r["unit"]), escape(r["meaning"]), src])
    return longtable(f"l{RAGGED}p{{0.25\\linewidth}}ll{RAGGED}p{{0.30\\linewidth}}l",
                     ["group", "key", "value", "unit", "meaning", "source"], body,
                     r"\vbcaptionparameters", "tab:parameters")


def parameter_macros(rows):
    out = []
    for r in rows:
        u = unit(r["unit"])
        val = number(r["value"]) + ("" if u == "--" else "~" + u)
        out.append((f"par:{r['key']}", val))
    return out


def claims_tex(df):
    verdict = {"holds": r"\textbf{holds}", "fails": r"\textbf{fails}"}
    # The explanation column (claims.py) says from the data why each verdict is what it is.
    why = df["explanation"] if "explanation" in df else [""] * len(df)
    rows = [[escape(r.text), escape(r.measured), escape(w), escape(r.tolerance),
             verdict.get(r.verdict, escape(r.verdict))] for r, w in zip(df.itertuples(), why)]
    return longtable(f"{RAGGED}p{{0.22\\linewidth}}{RAGGED}p{{0.22\\linewidth}}"
                     f"{RAGGED}p{{0.27\\linewidth}}{RAGGED}p{{0.11\\linewidth}}"
                     f"{RAGGED}p{{0.08\\linewidth}}",
                     ["claim", "measured", "why (from the data)", "criterion", "verdict"], rows,
                     r"\vbcaptionclaims", "tab:claims")


def crosscheck_summary(df):
    """One row per case: the quantity with the largest deviation relative to its tolerance."""
    df = df.copy()
    df["ratio"] = df["deviation"].abs() / df["tolerance"]
    out = []
    for case, g in df.groupby("case", sort=False):
        w = g.loc[g["ratio"].idxmax()]
        out.append(dict(case=case, n=len(g), quantity=w["quantity"], deviation=w["deviation"],
                        tolerance=w["tolerance"], unit=w["unit"],
                        within=bool(g["within_tolerance"].astype(str).eq("True").all()),
                        passed=bool(g["test_passed"].astype(str).eq("True").all())))
    return pd.DataFrame(out)


def crosscheck_tex(summary):
    yes = lambda b: "yes" if b else r"\textbf{no}"  # noqa: E731
    rows = [[escape(r.case), str(r.n), escape(r.quantity), number(float(r.deviation), 2),
             number(float(r.tolerance), 2), unit(r.unit), yes(r.within), yes(r.passed)]
            for r in summary.itertuples()]
    return tabular("lrlrrlcc", ["case", "n", "closest to tolerance", "deviation",
                                "tolerance", "unit", "within", "passed"], rows)


def speed_tex(df):
    """The speed-against-error rows; a `study` column, when the CSV has one, comes first, and an
    `error_err` column (standard error of the error) is shown as +- when positive."""
    study = "study" in df.columns

    def err(r):
        e = number(float(r.error), 2)
        se = float(getattr(r, "error_err", 0.0) or 0.0)
        return e + (f" $\\pm$ {number(se, 2)}" if se > 0 else "")

    rows = [([escape(r.study)] if study else [])
            + [escape(r.knob), number_or_text(r.value), number(float(r.cost_s)), escape(r.quantity),
               err(r)] for r in df.itertuples()]
    return tabular(("l" if study else "") + "llrlr",
                   (["study"] if study else []) + ["knob", "value", "cost [s]", "quantity",
                                                   "relative error"], rows)


def cost_tex(df):
    """Cost of the scales (dem_cost): runs, steps and core-hours from the measured CPU time;
    with the fast mode's columns (core_hours_fast), its core-hours and hours on 2 cores too."""
    fast = "core_hours_fast" in df.columns
    rows = [[escape(r.scale), str(int(r.runs)), str(int(r.packings)), number(float(r.steps_per_run)),
             number(float(r.core_hours)), number(float(r.wall_hours_2_cores)),
             number(float(r.wall_hours_64_cores))]
            + ([number(float(r.core_hours_fast)), number(float(r.wall_hours_2_cores_fast))]
               if fast else []) for r in df.itertuples()]
    return tabular("lrrrrrr" + ("rr" if fast else ""),
                   ["scale", "runs", "packings", "steps per run", "core-hours",
                    "hours on 2 cores", "hours on 64 cores"]
                   + (["core-hours, fast", "hours on 2 cores, fast"] if fast else []), rows)


PACKING_COLUMNS = ["variant", "p_Pa", "seed", "packing_solid_fraction", "packing_bed_height_m",
                   "packing_lid_z_m"]


def packings_table(run_tables):
    """One row per packing the runs started from (variant, pressure, seed): its solid fraction,
    bed height and lid height, as the runs' /summary recorded them."""
    runs = pd.concat([read_table(t, PACKING_COLUMNS, "DEM runs") for t in run_tables])
    return runs.drop_duplicates(["variant", "p_Pa", "seed"])[PACKING_COLUMNS]


def value_range(series, scale=1.0, digits=3):
    """'min--max' of the finite values ('--' when none; one value when all agree)."""
    v = series.dropna() * scale
    if v.empty:
        return "--"
    lo, hi = number(float(v.min()), digits), number(float(v.max()), digits)
    return lo if lo == hi else f"{lo}--{hi}"


def packings_tex(packs):
    rows = [[escape(variant), str(len(g)), value_range(g["packing_solid_fraction"]),
             value_range(g["packing_bed_height_m"], 1e3), value_range(g["packing_lid_z_m"], 1e3)]
            for variant, g in packs.groupby("variant", sort=True)]
    return tabular("lrccc", ["runs of", "packings", "solid fraction", "bed height [mm]",
                             "lid height [mm]"], rows)


CONV_QUANTITY = {"K": "$K$ [J]", "omega_deg_s": r"$\langle\Omega\rangle$ [deg/s]",
                 "lid_z": "lid $z$ [m]"}
CONV_TABLE_COLUMNS = ["prep", "variant", "A_um", "f_Hz", "quantity", "solid_fraction",
                      "compare_t0_s", "compare_T_s", "value_compare", "se_compare", "t0_s", "T_s",
                      "value_seed", "se_seed", "diff_in_se", "rel_diff", "target_rel_se",
                      "T_for_target_measured_s", "T_for_target_extrapolated_s"]
CONV_ANSWER_COLUMNS = ["variant", "A_um", "f_Hz", "quantity", "agree_after_s"]


def value_pm(value, se):
    return f"{number(float(value))} $\\pm$ {number(float(se), 2)}"


def convergence_tex(table, answers):
    """Per drive point, variant, quantity and preparation: the seed-window value, the compared
    (quick) window's relative bias and its size in combined standard errors, the T the target
    error needs, and when the two preparations' windows agree."""
    agree = {(r.variant, r.A_um, r.f_Hz, r.quantity): r.agree_after_s for r in answers.itertuples()}
    rows = []
    order = {q: i for i, q in enumerate(CONV_QUANTITY)}
    table = table.assign(_q=table["quantity"].map(order)).sort_values(
        ["A_um", "f_Hz", "variant", "_q", "prep"], ascending=[True, False, False, True, True])
    for r in table.itertuples():
        T = r.T_for_target_measured_s
        T = T if isinstance(T, float) and math.isfinite(T) else r.T_for_target_extrapolated_s
        after = agree.get((r.variant, r.A_um, r.f_Hz, r.quantity), math.nan)
        rows.append([f"{number(float(r.A_um))}~\\textmu m, {number(float(r.f_Hz))}~Hz",
                     "vane" if r.variant == "vane" else "no vane",
                     CONV_QUANTITY.get(r.quantity, escape(r.quantity)), escape(r.prep),
                     number(float(r.solid_fraction)), value_pm(r.value_seed, r.se_seed),
                     f"{number(100 * float(r.rel_diff), 2)}\\,\\% ({number(float(r.diff_in_se), 2)})",
                     number(float(T), 2) if isinstance(T, float) and math.isfinite(T) else "--",
                     number(float(after), 2) if math.isfinite(float(after)) else "not reached"])
    return longtable("llllrlrrr", ["point", "variant", "quantity", "preparation", r"$\phi$",
                                   "seed window", "quick window: bias (s.e.)", "$T$ for target [s]",
                                   "agree after [s]"], rows,
                     r"\vbcaptionconvergence", "tab:convergence")


def convergence_macros(table):
    """The windows of the study and the largest quick-window bias per quantity (percent)."""
    out = [("conv:t0", number(float(table["t0_s"].iloc[0]))),
           ("conv:T", number(float(table["T_s"].iloc[0]))),
           ("conv:compare:t0", number(float(table["compare_t0_s"].iloc[0]))),
           ("conv:compare:T", number(float(table["compare_T_s"].iloc[0]))),
           ("conv:runs", str(len(table.drop_duplicates(["prep", "variant", "A_um", "f_Hz"])))),
           ("conv:points", ", ".join(f"({number(float(a))}~\\textmu m, {number(float(f))}~Hz)"
                                     for a, f in table[["A_um", "f_Hz"]].drop_duplicates()
                                     .itertuples(index=False)))]
    for q, name in (("K", "K"), ("omega_deg_s", "omega"), ("lid_z", "lid")):
        g = table[(table["quantity"] == q) & table["rel_diff"].notna()]
        worst = g.loc[g["rel_diff"].abs().idxmax()] if len(g) else None
        target = g["target_rel_se"].dropna()
        out.append((f"conv:target:{name}", number(100 * float(target.iloc[0]), 2)
                    if len(target) else "--"))
        out.append((f"conv:bias:{name}:max", "--" if worst is None
                    else number(100 * abs(float(worst.rel_diff)), 2)))
        out.append((f"conv:bias:{name}:se", "--" if worst is None
                    else number(abs(float(worst.diff_in_se)), 2)))
    return out


def grid_text(g, scale=1.0, digits=3):
    """A vibro grid (number, list or {min, max, n, log}) as short text."""
    if isinstance(g, dict):
        kind = "log-spaced" if g.get("log") else "evenly spaced"
        return (f"{g['n']} {kind} from {number(g['min'] * scale, digits)} "
                f"to {number(g['max'] * scale, digits)}")
    values = g if isinstance(g, list) else [g]
    return ", ".join(number(v * scale, digits) for v in values)


SWEEP_SYMBOL = {"Gamma": r"$\Gamma$", "f": "$f$"}


def grids_tex(twoblock, dem):
    rows = []
    for job, cfg in twoblock.items():
        sweep_var, sweep = next(iter(cfg["sweep"].items()))
        amp = grid_text(cfg["drive"]["A"])
        fp = grid_text(cfg["drive"]["F_P"]) if "F_P" in cfg["drive"] else "--"
        extra = ""
        if cfg.get("model", {}).get("kind") == "one_particle":
            extra = r"; $\gamma_0$: " + grid_text(cfg["model"]["gamma0"])
        rows.append([escape(job), f"$A$: {amp}; $F_P$: {fp}{extra}",
                     f"{SWEEP_SYMBOL.get(sweep_var, escape(sweep_var))}: {grid_text(sweep)}"])
    for study, s in (dem or {}).items():
        rows.append([escape(study) + f" ({escape(s['variant'])})",
                     r"$A$ [\textmu m]: " + grid_text(s["amplitudes_m"], 1e6)
                     + "; $p$ [Pa]: " + grid_text(s["pressures_Pa"])
                     + f"; seeds: {s.get('seeds', 1)}",
                     "$f$ [Hz]: " + grid_text(s["frequencies_Hz"])])
    return tabularx(r"l>{\raggedright\arraybackslash}X>{\raggedright\arraybackslash}p{0.32\linewidth}",
                    ["job", "drive grid", "swept"], rows)


def figures_tex(figures, tex_dir):
    lines = []
    for f in figures:
        if not f["active"]:
            lines.append(f"\\vbfigdef{{{f['name']}}}{{}}% not built at this configuration")
            continue
        side = json.loads(Path(f["sidecar"]).read_text())
        path = os.path.relpath(f["pdf"], tex_dir)
        lines.append(
            f"\\vbfigdef{{{f['name']}}}{{\\begin{{figure}}[tbp]\\centering\n"
            f"\\includegraphics[width={f.get('width', '0.9')}\\linewidth]{{{path}}}\n"
            f"\\caption{{{f['caption']} (Made at the {escape(side.get('scale', '?'))} scale by "
            f"rule \\texttt{{{escape(side.get('rule', '?'))}}}; provenance in "
            f"\\texttt{{{escape(f['sidecar'])}}}.)}}\\label{{fig:{f['name']}}}\n"
            f"\\end{{figure}}}}")
    return "\n".join(lines) + "\n"


def check_scales(figures, scale):
    for f in figures:
        if f["active"]:
            got = json.loads(Path(f["sidecar"]).read_text()).get("scale")
            if got != scale:
                rule = json.loads(Path(f["sidecar"]).read_text()).get("rule", f["name"])
                raise SystemExit(
                    f"report_inputs: {f['sidecar']} was made at scale {got!r}, this report is "
                    f"for {scale!r}; remake it with `snakemake -s workflow/Snakefile -c2 -R {rule} "
                    f"paper --configfile workflow/config/{scale}.yaml`")


def macros_tex(values, switches):
    lines = ["% generated by workflow/scripts/report_inputs.py; do not edit"]
    lines += [f"\\vb{name}{'true' if on else 'false'}" for name, on in switches.items()]
    lines += [f"\\vbdef{{{k}}}{{{v}}}" for k, v in values]
    return "\n".join(lines) + "\n"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--outdir", required=True)
    p.add_argument("--tex-dir", default="paper", help="folder of report.tex (figure paths)")
    p.add_argument("--claims", required=True)
    p.add_argument("--crosscheck", required=True)
    p.add_argument("--speed", default=None)
    p.add_argument("--cost", default=None, help="cost of the scales (dem_cost CSV)")
    p.add_argument("--parameters", required=True)
    p.add_argument("--figures", required=True, help="JSON list of {name, caption, active, pdf, sidecar}")
    p.add_argument("--section", required=True, help="JSON: scale, dem, report, experiment")
    p.add_argument("--packings", nargs="+", default=[], metavar="RUNS.csv",
                   help="the scale's *_runs.csv tables (the packings' solid fraction, heights)")
    p.add_argument("--convergence-table", nargs="+", default=None,
                   help="the convergence study's table.csv (one per part of a study run in parts)")
    p.add_argument("--convergence-answers", nargs="+", default=None, help="its answers.csv")
    p.add_argument("--twoblock", nargs="*", default=[], metavar="JOB=CONFIG")
    a = p.parse_args(argv)

    section = json.loads(a.section)
    figures = json.loads(a.figures)
    scale = section["scale"]
    dem = section.get("dem", {})
    check_scales(figures, scale)

    rows = parameters.load(a.parameters)
    claims = read_table(a.claims, CLAIMS_COLUMNS, "claims")
    xc = read_table(a.crosscheck, CROSSCHECK_COLUMNS, "LAMMPS cross-check")
    xs = crosscheck_summary(xc)
    speed = read_table(a.speed, SPEED_COLUMNS, "speed against error") if a.speed else None
    cost = read_table(a.cost, ["scale", "runs", "packings", "steps_per_run", "core_hours",
                               "wall_hours_2_cores", "wall_hours_64_cores", "measured_at"],
                      "cost of the scales") if a.cost else None
    twoblock = {}
    for item in a.twoblock:
        job, _, path = item.partition("=")
        twoblock[job] = yaml.safe_load(Path(path).read_text())

    counts = claims["verdict"].value_counts()
    two_body = xc[~xc["case"].str.startswith(("shaken_bed", "energy"))]
    values = [("scale", escape(scale)), ("git", escape(git_describe())),
              ("claims:total", str(len(claims))),
              ("claims:holds", str(int(counts.get("holds", 0)))),
              ("claims:fails", str(int(counts.get("fails", 0)))),
              ("claims:insufficient", str(int(counts.get("insufficient data", 0)))),
              ("xc:rows", str(len(xc))), ("xc:cases", str(len(xs))),
              ("xc:within", str(int(xc["within_tolerance"].astype(str).eq("True").sum()))),
              ("xc:passed", str(int(xs["passed"].sum()))),
              ("xc:twobody:max", number(float(two_body["deviation"].max()), 2)
               if len(two_body) else "--"),
              ("dem:dt", number(dem.get("time", {}).get("dt", float("nan")))),
              ("dem:transient", number(dem.get("time", {}).get("transient", float("nan")))),
              ("dem:measure", number(dem.get("time", {}).get("measure", float("nan"))))]
    values += parameter_macros(rows)
    if cost is not None:
        values.append(("cost:measured_at", escape(str(cost["measured_at"].iloc[0]))))
        for r in cost.itertuples():
            values.append((f"cost:{r.scale}:core_hours", number(float(r.core_hours))))
            if "core_hours_fast" in cost.columns:
                values.append((f"cost:{r.scale}:core_hours_fast", number(float(r.core_hours_fast))))
                values.append((f"cost:{r.scale}:wall_hours_2_cores_fast",
                               number(float(r.wall_hours_2_cores_fast))))
        if "fast_cost_ratio" in cost.columns:
            values.append(("cost:fast_ratio", number(float(cost["fast_cost_ratio"].iloc[0]), 2)))
    packs = packings_table(a.packings) if a.packings else None
    if packs is not None:
        values += [("packing:phi:range", value_range(packs["packing_solid_fraction"])),
                   ("packing:count", str(len(packs)))]
    if (a.convergence_table is None) != (a.convergence_answers is None):
        raise SystemExit("report_inputs: --convergence-table and --convergence-answers go together")
    conv = conv_answers = None
    if a.convergence_table:
        conv = pd.concat([read_table(t, CONV_TABLE_COLUMNS, "convergence study")
                          for t in a.convergence_table], ignore_index=True)
        conv_answers = pd.concat([read_table(t, CONV_ANSWER_COLUMNS, "convergence answers")
                                  for t in a.convergence_answers], ignore_index=True)
        values += convergence_macros(conv)
    switches = {"dem": bool(dem.get("enabled")), "speed": speed is not None, "cost": cost is not None,
                "costfast": cost is not None and "core_hours_fast" in cost.columns,
                "smoke": scale == "smoke", "packings": packs is not None,
                "convergence": conv is not None}

    out = Path(a.outdir)
    files = {
        "macros.tex": macros_tex(values, switches),
        "parameters.tex": parameters_tex(rows),
        "grids.tex": grids_tex(twoblock, dem.get("studies") if dem.get("enabled") else None),
        "claims.tex": claims_tex(claims),
        "crosscheck.tex": crosscheck_tex(xs),
        "speed.tex": speed_tex(speed) if speed is not None else "% speed table not requested\n",
        "cost.tex": cost_tex(cost) if cost is not None else "% cost table not requested\n",
        "figures.tex": figures_tex(figures, a.tex_dir),
        "packings.tex": packings_tex(packs) if packs is not None else "% no DEM runs\n",
        "convergence.tex": (convergence_tex(conv, conv_answers) if conv is not None
                            else "% no convergence study\n"),
    }
    for name, text in files.items():
        write_text_atomic(out / name, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
