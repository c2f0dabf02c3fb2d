"""The report's generated parts (results/<scale>/report/generated/*.tex, report_inputs.py):
its tables and macros from the workflow's tables. Text from the tables is escaped for LaTeX;
captions come from rules/paper.smk and are LaTeX already."""
import json
import math
import os
from pathlib import Path

import pandas as pd

from .latex import RAGGED, escape, longtable, number, number_or_text, tabular, tabularx, unit

CLAIMS_COLUMNS = ["claim", "text", "measured", "tolerance", "verdict"]
CROSSCHECK_COLUMNS = ["case", "quantity", "deviation", "tolerance", "unit", "within_tolerance",
                      "test_passed"]
SPEED_COLUMNS = ["knob", "value", "cost_s", "quantity", "error"]


def read_table(path, columns, what):
    df = pd.read_csv(path)
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise SystemExit(f"report_inputs: {path} ({what}) lacks column(s) {', '.join(missing)}; "
                         f"has {', '.join(df.columns)}")
    return df


def parameters_tex(rows, ran):
    """Table 1: per row of reference/parameters.yaml the value that ran (lib/ran_parameters:
    the runs' /parameters, the packings' records, the two-block job configs; bold where it is
    not the reference value, -- where no job of this build has the row) beside the reference
    value (the seed's, or our choice, marked assumed)."""
    body = []
    group = None
    for r in rows:
        g = escape(r["group"]) if r["group"] != group else ""
        group = r["group"]
        src = r"\textit{assumed}" if r["source"] == "assumed" else "seed"
        key = r"\texttt{" + escape(r["key"]).replace(".", r".\allowbreak{}").replace(
            r"\_", r"\_\allowbreak{}") + "}"
        got = ran[r["key"]]
        cell = got["text"] or "--"
        if got["differs"]:
            cell = r"\textbf{" + cell + "}"
        body.append([g, key, cell, number(r["value"]), unit(r["unit"]), escape(r["meaning"]), src])
    return longtable(f"l{RAGGED}p{{0.17\\linewidth}}{RAGGED}p{{0.18\\linewidth}}l"
                     f"l{RAGGED}p{{0.17\\linewidth}}l",
                     ["group", "key", "this build ran", "reference", "unit", "meaning", "source"],
                     body, r"\vbcaptionparameters", "tab:parameters")


def parameter_macros(rows, ran):
    """\\vb{par:KEY}: the value that ran, with its unit (the reference value where no job of
    this build has the row: a build without DEM runs); \\vb{ref:KEY}: the reference value."""
    out = []
    for r in rows:
        u = unit(r["unit"])
        tail = "" if u == "--" else "~" + u
        ref = number(r["value"]) + tail
        got = ran[r["key"]]["text"]
        out.append((f"par:{r['key']}", got + tail if got else ref))
        out.append((f"ref:{r['key']}", ref))
    return out


def _mm(metres):
    return f"{number(float(metres) * 1e3)}~mm"


def _s(seconds):
    return f"{number(float(seconds))}~s"


def _hz(hz):
    return f"{number(float(hz))}~Hz"


def preparation_sentence(prep):
    """The preparation one packing record (`prepared_with`, flat keys) says its bed was made
    with, as one LaTeX sentence (the phases of docs/packing.md)."""
    g = prep.get
    if g("insertion.kind", "random") == "lattice":
        start = ("The grains are placed on the nodes of a simple cubic lattice (spacing "
                 f"{_mm(g('insertion.spacing'))}) above the funnel and fall")
    else:
        start = "The grains are placed at random without overlap above the funnel and fall"
    amp, dur, taper = (float(g(f"pour_shake.{k}", 0) or 0)
                       for k in ("amplitude", "duration", "taper"))
    if amp > 0 and (dur > 0 or taper > 0):
        how = [f"at full amplitude for {_s(dur)}"] if dur > 0 else []
        if taper > 0:
            how.append(f"then with an amplitude stepping down to zero over {_s(taper)}")
        start += (", while the container is shaken vertically (the shaken pour: amplitude "
                  f"{_mm(amp)}, {_hz(g('pour_shake.frequency'))}) " + ", ".join(how))
    parts = [start + ";", f"they settle for {_s(g('settle_time', 0))} with the walls at rest,"]
    c_amp, c_time = float(g("compact.amplitude", 0) or 0), float(g("compact.time", 0) or 0)
    if c_amp > 0 and c_time > 0:
        parts.append(f"are compacted by a strong shaking (amplitude {_mm(c_amp)}, "
                     f"{_hz(g('compact.frequency'))}, for {_s(c_time)}, a whole number of "
                     "periods),")
    else:
        parts.append("are not shaken again after the pour (no compaction phase),")
    parts.append(f"rest for {_s(g('rest_time', 0))} and receive the lid, which settles for "
                 f"{_s(g('lid_settle_time', 0))}.")
    return " ".join(parts)


_PREP_SKIP = ("pressure",)


def _prep_key(pk):
    return tuple(sorted((k, str(v)) for k, v in pk["prepared"].items() if k not in _PREP_SKIP))


def _base_differences(pk, runs):
    """(key, recorded, base) where the packing's record differs from the scene.prepare the runs
    that started from it carry in their /parameters (the base config's preparation, which a run
    from a packing does not use)."""
    mine = [r for r in runs if r["packing"] is not None and r["packing"]["path"] == pk["path"]]
    if not mine:
        return []
    params = mine[0]["params"]
    out = []
    for k, v in sorted(pk["prepared"].items()):
        base = params.get(f"scene.prepare.{k}")
        if k in _PREP_SKIP or base is None:
            continue
        try:
            same = f"{float(v):.12g}" == f"{float(base):.12g}"
        except (TypeError, ValueError):
            same = str(v) == str(base)
        if not same:
            out.append((k, v, base))
    return out


def preparation_tex(ran, pack_overrides):
    """The report's paragraph on the preparation of the bed, from the packings' records: one
    sentence per distinct preparation (with the kinds of packing that had it), then where the
    records differ from the base config's preparation and which keys the scale's
    dem.pack_overrides set."""
    packs = ran["packings"]
    if not packs:
        return ("% no DEM runs\nA packing is prepared before each measurement (no DEM job ran in "
                "this build; docs/packing.md describes the phases).\n")
    groups = {}
    for pk in packs:
        groups.setdefault(_prep_key(pk), []).append(pk)
    lines = ["% generated by workflow/scripts/report_inputs.py from the packings' records"
             " (PACKING.csv.geometry.yaml, prepared_with); do not edit",
             f"A packing is prepared before each measurement. The {len(packs)} packings the runs "
             "of this build started from record how they were made (their "
             r"\texttt{.geometry.yaml} sidecars, section \texttt{prepared\_with}):"]
    for members in groups.values():
        kinds = sorted({pk["kind"] for pk in members})
        pressures = sorted({float(pk["prepared"]["pressure"]) for pk in members
                            if pk["prepared"].get("pressure") is not None}
                           | {float(pk["pressure"]) for pk in members
                              if pk.get("pressure") is not None})
        if len(groups) > 1:
            lines.append(f"Packings of kind {escape(', '.join(kinds))} ({len(members)}):")
        lines.append(preparation_sentence(members[0]["prepared"]))
        if pressures:
            lines.append("Each packing's lid weighs what the pressure of its runs asks ("
                         + ", ".join(number(p) for p in pressures) + "~Pa).")
    diffs = {}
    for pk in packs:
        for k, v, base in _base_differences(pk, ran["runs"]):
            diffs.setdefault(k, (v, base))
    over = sorted((pack_overrides or {}).keys())
    if over:
        lines.append(r"This is the scale's own preparation: its config sets \texttt{dem.pack\_"
                     r"overrides} (" + ", ".join(r"\texttt{" + escape(k) + "}" for k in over)
                     + ") in every packing's job, over the base configuration.")
    if diffs:
        lines.append("Where the records differ from the base configuration's preparation (which "
                     r"the runs' own \texttt{/parameters} carry, unused by a run that starts "
                     "from a packing): " + "; ".join(
                         rf"\texttt{{{escape(k)}}} {number(v)} (base {number(b)})"
                         for k, (v, b) in sorted(diffs.items())) + ".")
    elif not over:
        lines.append(r"They are the base configuration's preparation (the scale sets no "
                     r"\texttt{dem.pack\_overrides}).")
    return "\n".join(lines) + "\n"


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
    if df.empty:   # no verification binary was built (see crosscheck_tex)
        return pd.DataFrame(columns=["case", "n", "quantity", "deviation", "tolerance", "unit",
                                     "within", "passed"])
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


def _yes(flag):
    return "yes" if flag else r"\textbf{no}"


def crosscheck_tex(summary, not_built=()):
    """One row per case; then one per verification binary this build of vibro lacks
    (`not_built`: (kind, path); rules/crosscheck_report.smk leaves them out of the table)."""
    rows = [[escape(r.case), str(r.n), escape(r.quantity), number(float(r.deviation), 2),
             number(float(r.tolerance), 2), unit(r.unit), _yes(r.within), _yes(r.passed)]
            for r in summary.itertuples()]
    rows += [[escape(kind), r"\multicolumn{7}{l}{\textbf{not built}: \texttt{"
              + escape(path) + "} (configure with \\texttt{-DVIBRO\\_CROSSCHECK=ON}; "
              "docs/install.md)}"] for kind, path in not_built]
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
    rows = [[escape(r.scale), str(int(r.runs)), str(int(r.packings)),
             number(float(r.steps_per_run)), number(float(r.core_hours)),
             number(float(r.wall_hours_2_cores)), number(float(r.wall_hours_64_cores))]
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
                     f"{number(100 * float(r.rel_diff), 2)}\\,\\% "
                     f"({number(float(r.diff_in_se), 2)})",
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
    return tabularx(r"l>{\raggedright\arraybackslash}X"
                    r">{\raggedright\arraybackslash}p{0.32\linewidth}",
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
