"""Writes the generated parts of paper/report.tex (results/<scale>/report/generated/*.tex) from
the workflow's tables, so that every number in the report comes from a file the workflow made.

    report_inputs.py --outdir results/S/report/generated --tex-dir results/S/report
        --claims CLAIMS.csv --crosscheck TABLE.csv [--speed SPEED.csv]
        --parameters reference/parameters.yaml --figures FIGURES.json --section SECTION.json
        --twoblock JOB=CONFIG.yaml ... [--runs VARIANT=RUN.h5 ...]
        [--packing-records PACKING.csv.geometry.yaml ...]
        [--seed-windows reference/seed_windows [--seed-windows-planned N]]

Writes macros.tex (\\vbdef{name}{value} lines and the \\ifvb... switches), parameters.tex,
preparation.tex, grids.tex, claims.tex, crosscheck.tex, speed.tex, cost.tex, packings.tex,
convergence.tex, seed_windows.tex (the study at the seed's windows, lib/seed_windows_report.py)
and figures.tex (\\vbfigdef{name}{...}).
The parameters of the text and of Table 1 are the ones that ran (lib/ran_parameters.py: the
study runs' /parameters and job configs, the packings' records, the two-block job configs);
reference/parameters.yaml gives each row's meaning, unit, source and the reference value shown
beside them.
Text from the tables is escaped for LaTeX; captions come from rules/paper.smk and are LaTeX.
The tables and macros are built in lib/report.py (LaTeX helpers in lib/latex.py); this script
reads the inputs and writes the files.
"""
import argparse
import json
import sys
from pathlib import Path

import pandas as pd
import yaml

from lib import parameters, ran_parameters, runfile, seed_windows_report, verdict_reasons
from lib.latex import escape, number
from lib.report import (CLAIMS_COLUMNS, CONV_ANSWER_COLUMNS, CONV_TABLE_COLUMNS,
                        CROSSCHECK_COLUMNS, SPEED_COLUMNS, check_scales, claims_tex,
                        convergence_macros, convergence_tex, cost_tex, crosscheck_summary,
                        crosscheck_tex, figures_tex, grids_tex, macros_tex, packings_table,
                        packings_tex, parameter_macros, parameters_tex, preparation_tex,
                        read_table, speed_tex, value_range)
from lib.wfio import git_describe, write_text_atomic

COST_COLUMNS = ["scale", "runs", "packings", "steps_per_run", "core_hours", "wall_hours_2_cores",
                "wall_hours_64_cores", "measured_at"]


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--outdir", required=True)
    p.add_argument("--tex-dir", default="paper", help="folder of report.tex (figure paths)")
    p.add_argument("--claims", required=True)
    p.add_argument("--crosscheck", required=True)
    p.add_argument("--speed", default=None)
    p.add_argument("--cost", default=None, help="cost of the scales (dem_cost CSV)")
    p.add_argument("--parameters", required=True)
    p.add_argument("--figures", required=True,
                   help="JSON list of {name, caption, active, pdf, sidecar}")
    p.add_argument("--section", required=True,
                   help="JSON: scale, dem, report, experiment and crosscheck_not_built {kind: "
                        "binary} (the verification binaries this build of vibro lacks)")
    p.add_argument("--packings", nargs="+", default=[], metavar="RUNS.csv",
                   help="the scale's *_runs.csv tables (the packings' solid fraction, heights)")
    p.add_argument("--convergence-table", nargs="+", default=None,
                   help="the convergence study's table.csv (one per part of a study run in parts)")
    p.add_argument("--convergence-answers", nargs="+", default=None, help="its answers.csv")
    p.add_argument("--twoblock", nargs="*", default=[], metavar="JOB=CONFIG")
    p.add_argument("--runs", nargs="*", default=[], metavar="VARIANT=RUN.h5",
                   help="the study runs (their /parameters and job configs RUN.yaml)")
    p.add_argument("--packing-records", nargs="*", default=[], metavar="PACKING.geometry.yaml",
                   help="the records of the packings the runs started from")
    p.add_argument("--seed-windows", default=None, metavar="DIR",
                   help="the committed tables of the seed-window study (reference/seed_windows); "
                        "without it the report says the study is left out")
    p.add_argument("--seed-windows-planned", type=int, default=None, metavar="N",
                   help="the study's number of distinct runs (lib.seed_windows.study_runs)")
    return p.parse_args(argv)


def _pairs(items, what):
    out = []
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key or not value:
            raise SystemExit(f"report_inputs: {what} {item!r} is not NAME=PATH")
        out.append((key, value))
    return out


def read_inputs(a, section):
    """The report's inputs as tables: {rows (parameters), claims, xc (cross-check), xs (its
    summary), speed, cost, twoblock {job: config}, packs, conv, conv_answers, sw (the
    seed-window study)}; None for the optional ones not given."""
    d = {"rows": parameters.load(a.parameters),
         "claims": read_table(a.claims, CLAIMS_COLUMNS, "claims"),
         "xc": read_table(a.crosscheck, CROSSCHECK_COLUMNS, "LAMMPS cross-check")}
    d["xs"] = crosscheck_summary(d["xc"])
    d["speed"] = read_table(a.speed, SPEED_COLUMNS, "speed against error") if a.speed else None
    d["cost"] = read_table(a.cost, COST_COLUMNS, "cost of the scales") if a.cost else None
    d["twoblock"] = {}
    for job, path in _pairs(a.twoblock, "--twoblock"):
        d["twoblock"][job] = yaml.safe_load(Path(path).read_text())
    try:
        d["ran"] = ran_parameters.read(_pairs(a.runs, "--runs"), a.packing_records, d["twoblock"])
        d["ranvals"] = ran_parameters.row_values(d["rows"], d["ran"])
    except (ran_parameters.RanError, runfile.RunFileDigestError, KeyError) as e:
        raise SystemExit(f"report_inputs: {e}")
    d["not_built"] = sorted((section.get("crosscheck_not_built") or {}).items())
    d["packs"] = packings_table(a.packings) if a.packings else None
    if (a.convergence_table is None) != (a.convergence_answers is None):
        raise SystemExit("report_inputs: --convergence-table and --convergence-answers go together")
    d["conv"] = d["conv_answers"] = None
    if a.convergence_table:
        d["conv"] = pd.concat([read_table(t, CONV_TABLE_COLUMNS, "convergence study")
                               for t in a.convergence_table], ignore_index=True)
        d["conv_answers"] = pd.concat([read_table(t, CONV_ANSWER_COLUMNS, "convergence answers")
                                       for t in a.convergence_answers], ignore_index=True)
    d["sw"] = read_seed_windows(a.seed_windows, a.seed_windows_planned)
    return d


def read_seed_windows(folder, planned):
    """The seed-window study (seed_windows_report.read), None when not requested; a reason given
    for a claim that does not fail is a warning on stderr as in the report."""
    if folder is None:
        return None
    try:
        study = seed_windows_report.read(folder, planned)
    except verdict_reasons.ReasonError as e:
        raise SystemExit(f"report_inputs: {e}")
    for claim, verdict in study["stale"]:
        print(f"report_inputs: warning: {folder}/reasons.yaml gives a reason for {claim}, whose "
              f"verdict is {verdict!r}, not 'fails'; the report does not show it", file=sys.stderr)
    if study["missing"]:
        print(f"report_inputs: {folder} lacks {', '.join(study['missing'])}; the report says so",
              file=sys.stderr)
    return study


def cost_macros(cost):
    values = [("cost:measured_at", escape(str(cost["measured_at"].iloc[0])))]
    for r in cost.itertuples():
        values.append((f"cost:{r.scale}:core_hours", number(float(r.core_hours))))
        if "core_hours_fast" in cost.columns:
            values.append((f"cost:{r.scale}:core_hours_fast", number(float(r.core_hours_fast))))
            values.append((f"cost:{r.scale}:wall_hours_2_cores_fast",
                           number(float(r.wall_hours_2_cores_fast))))
    if "fast_cost_ratio" in cost.columns:
        values.append(("cost:fast_ratio", number(float(cost["fast_cost_ratio"].iloc[0]), 2)))
    return values


def macro_values(d, scale, dem):
    """The \\vbdef values of macros.tex, in order."""
    claims, xc, xs = d["claims"], d["xc"], d["xs"]
    counts = claims["verdict"].value_counts()
    two_body = xc[~xc["case"].astype(str).str.startswith(("shaken_bed", "energy"))]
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
              ("xc:notbuilt", ", ".join(r"\texttt{" + escape(p) + "}"
                                        for _, p in d["not_built"]) or "--")]
    # The windows and time step of the text: those the runs ran with.
    ran, t = d["ran"], dem.get("time", {})
    values += [(f"dem:{name}", ran_parameters.window_text(ran, f"time.{name}", t.get(name)))
               for name in ("dt", "transient", "measure")]
    values += [("dem:runs", str(len(ran["runs"]))), ("packing:records", str(len(ran["packings"]))),
               ("lid:members", ran_parameters.lid_members(ran) or "--")]
    values += parameter_macros(d["rows"], d["ranvals"])
    if d["cost"] is not None:
        values += cost_macros(d["cost"])
    if d["packs"] is not None:
        values += [("packing:phi:range", value_range(d["packs"]["packing_solid_fraction"])),
                   ("packing:count", str(len(d["packs"])))]
    if d["conv"] is not None:
        values += convergence_macros(d["conv"])
    return values


def report_files(d, scale, dem, figures, tex_dir):
    """{file name: text} of the generated parts."""
    speed, cost, packs, conv = d["speed"], d["cost"], d["packs"], d["conv"]
    switches = {"dem": bool(dem.get("enabled")), "speed": speed is not None,
                "cost": cost is not None,
                "costfast": cost is not None and "core_hours_fast" in cost.columns,
                "smoke": scale == "smoke", "packings": packs is not None,
                "convergence": conv is not None, "ran": bool(d["ran"]["runs"]),
                "xcany": len(d["xc"]) > 0, "xcnotbuilt": bool(d["not_built"]),
                "xcfigure": any(f["name"] == "crosscheck_lammps" and f["active"] for f in figures)}
    return {
        "macros.tex": macros_tex(macro_values(d, scale, dem), switches),
        "parameters.tex": parameters_tex(d["rows"], d["ranvals"]),
        "preparation.tex": preparation_tex(d["ran"], dem.get("pack_overrides", {})),
        "grids.tex": grids_tex(d["twoblock"], dem.get("studies") if dem.get("enabled") else None),
        "claims.tex": claims_tex(d["claims"]),
        "crosscheck.tex": crosscheck_tex(d["xs"], d["not_built"]),
        "speed.tex": speed_tex(speed) if speed is not None else "% speed table not requested\n",
        "cost.tex": cost_tex(cost) if cost is not None else "% cost table not requested\n",
        "figures.tex": figures_tex(figures, tex_dir),
        "packings.tex": packings_tex(packs) if packs is not None else "% no DEM runs\n",
        "convergence.tex": (convergence_tex(conv, d["conv_answers"]) if conv is not None
                            else "% no convergence study\n"),
        "seed_windows.tex": seed_windows_report.section_tex(d["sw"]),
    }


def main(argv=None):
    a = parse_args(argv)
    section = json.loads(a.section)
    figures = json.loads(a.figures)
    scale = section["scale"]
    dem = section.get("dem", {})
    check_scales(figures, scale)
    files = report_files(read_inputs(a, section), scale, dem, figures, a.tex_dir)
    out = Path(a.outdir)
    for name, text in files.items():
        write_text_atomic(out / name, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
