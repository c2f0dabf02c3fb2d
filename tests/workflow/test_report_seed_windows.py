"""The report's part "At the seed's windows" (lib/seed_windows_report.py, lib/verdict_reasons.py,
report_inputs.py --seed-windows): synthetic partial and complete tables of the seed-window study
in tmp_path, the reasons of failing verdicts (reasons.yaml), a missing folder, the committed
reference/seed_windows, a LaTeX build of the part, and the rule's inputs in a dry run."""
import json
import shutil
import subprocess
import sys

import pandas as pd
import pytest
import yaml

import report_inputs as ri
from conftest import REPO, SCRIPTS, SNAKEMAKE, private_config
from lib import seed_windows_report as swr
from lib.seed_windows import study_runs

PAPER_SECTION = yaml.safe_load((REPO / "workflow/config/paper.yaml").read_text())["seed_windows"]
NAN = float("nan")


def claim(cid, verdict, measured="-", tolerance="-", explanation=""):
    return dict(claim=cid, text=f"text of {cid}", measured=measured, tolerance=tolerance,
                verdict=verdict, explanation=explanation)


def point(a, f, p, variant, q, value, stderr, n=3):
    return dict(point=f"A{a}um_f{f}Hz_p{p}Pa", A_um=a, f_Hz=f, p_Pa=p, variant=variant,
                quantity=q, value=value, stderr=stderr, n_seeds=n)


def rms_row(q, rms, dof, n_points, n_runs, p_Pa=None):
    return dict(row="rms" if p_Pa is None else "rms_pressure", quantity=q,
                p_Pa=NAN if p_Pa is None else p_Pa, rms=rms, dof=dof, n_points=n_points,
                n_runs=n_runs, rms_scatter=(2 * dof) ** -0.5 if dof else NAN)


def runs_rows(runs):
    """runs.csv rows: two quantities per run, so a count of rows would count each run twice."""
    return [dict(point=p, variant=v, seed=s, quantity=q, value=1.0, stderr=0.1)
            for p, v, s in runs for q in ("K", "lid_z")]


def write_study(folder, runs, points, spread, fits, claims, reasons=None):
    folder.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(runs_rows(runs)).to_csv(folder / "runs.csv", index=False)
    pd.DataFrame(points).to_csv(folder / "points.csv", index=False)
    pd.DataFrame(spread, columns=swr.TABLES["seeds_vs_stderr"]).to_csv(
        folder / "seeds_vs_stderr.csv", index=False)
    pd.DataFrame(fits, columns=swr.TABLES["fits"] + ["selection"]).to_csv(
        folder / "fits.csv", index=False)
    pd.DataFrame(claims).to_csv(folder / "claims.csv", index=False)
    if reasons is not None:
        (folder / "reasons.yaml").write_text(yaml.safe_dump(reasons))
    return folder


def partial_study(folder):
    """3 runs of a study of 12: one point, no vane with 2 seeds and the vane with 1; fits.csv
    with no rows; every claim the set decides reads insufficient data."""
    p = "A26um_f1000Hz_p31Pa"
    points = [point(26, 1000, 31, "novane", "K", 1.8e-8, 1e-10, 2),
              point(26, 1000, 31, "vane", "eta", 4.6e-4, 3e-5, 1)]
    claims = [claim("dem_eta_rises_with_pressure", "insufficient data",
                    "1 group(s), none resolved beyond 2 s.e.", "increasing",
                    "1 group(s), none resolved beyond 2 s.e.: the errors cover the whole change"),
              claim("dem_eta_power_law_in_Kbar", "insufficient data", "fits on 1 points",
                    "[-2.0, -1.5] within 2 s.e., weighted and unweighted",
                    "fits on 1 points (needs 4 points)"),
              claim("dem_wall_power_decreasing_at_large_f",
                    "not computable from the seed-window set",
                    explanation="the wall-power runs (no lid, no vane) are not in the set")]
    return write_study(folder, [(p, "novane", 1), (p, "novane", 2), (p, "vane", 1)], points,
                       [rms_row("K", 1.2, 1, 1, 2), rms_row("all", 1.25, 2, 2, 4)], [], claims)


def complete_points():
    pts = []
    for f, k31 in ((400, 2e-8), (700, 1e-8)):
        for p, scale in ((31, 1.0), (924, 4.0)):
            pts.append(point(26, f, p, "novane", "K", k31 * scale, 1e-10 * scale))
            pts.append(point(26, f, p, "vane", "eta", 1e-3 * (1 + 2 * (p == 924)),
                             1e-4 * (1 + 2 * (p == 924))))
    return pts


def complete_study(folder, reasons=None):
    """The 24 runs of a study of 24 (2 frequencies x 2 pressures x 2 variants x 3 seeds) with
    finite alphas, one claim that holds, two that fail (one with a reason, one without)."""
    runs = [(f"A26um_f{f}Hz_p{p}Pa", v, s) for f in (400, 700) for p in (31, 924)
            for v in ("vane", "novane") for s in (1, 2, 3)]
    fits = [dict(variable="Kbar", alpha=-1.7, alpha_err=0.1, alpha_unweighted=-1.9,
                 alpha_unweighted_err=0.2, n_points=8, selection="branch"),
            dict(variable="K_novane", alpha=-2.6, alpha_err=0.3, alpha_unweighted=-2.4,
                 alpha_unweighted_err=0.25, n_points=8, selection="every vane point")]
    claims = [claim("dem_eta_power_law_in_Kbar", "holds", "alpha -1.7 +- 0.1 (8 points)",
                    "[-2.0, -1.5] within 2 s.e., weighted and unweighted", "both fits reach"),
              claim("dem_eta_rises_with_pressure", "fails", "1 of 2 resolved groups increasing",
                    "increasing, >= 0.8 of groups, 2 s.e.", "50% of the resolved groups"),
              claim("dem_eta_branch_spans_decades", "fails", "0 of 2 branches span >= 2 decades",
                    ">= 2 decades in >= 75% of the branches", "narrowest at A = 2.6e-05 m"),
              claim("dem_wall_power_decreasing_at_large_f", "holds", "1 of 1 resolved groups "
                    "decreasing in f_Hz", "decreasing, >= 1 of groups, 2 s.e.", "100%")]
    spread = [rms_row("K", 1.1, 16, 8, 24), rms_row("lid_z", 3.2, 16, 8, 24),
              rms_row("all", 2.05, 32, 16, 48), rms_row("all", 1.05, 16, 8, 24, p_Pa=31),
              rms_row("all", 2.7, 16, 8, 24, p_Pa=924), rms_row("K", 3.0, 8, 4, 12, p_Pa=924)]
    if reasons is None:
        reasons = {"dem_eta_branch_spans_decades": {
            "reason": "window", "note": "eta's error at 924 Pa is 40 % of eta over 33 s"}}
    return write_study(folder, runs, complete_points(), spread, fits, claims, reasons)


def section(folder, planned):
    return swr.section_tex(swr.read(folder, planned))


def claim_row(tex, cid):
    """The claims table's row of one claim (its id as claim_id writes it)."""
    key = swr.claim_id(cid) + ":"
    rows = [ln for ln in tex.splitlines() if ln.startswith(key)]
    assert len(rows) == 1, (cid, tex)
    return [cell.strip() for cell in rows[0].removesuffix(r" \\").split(" & ")]


def test_partial_tables_say_insufficient_data_and_no_fit(tmp_path):
    tex = section(partial_study(tmp_path / "sw"), planned=12)
    # three distinct runs (six rows of runs.csv), of the twelve planned
    assert r"\textbf{3 of 12 runs}" in tex and "The study is partial" in tex
    assert "2 point--variant pairs, 1 of them with two seeds or more" in tex
    assert r"\texttt{fits.csv} has no fit rows yet." in tex and "tab:sw-alpha}" not in tex
    assert "No $(A, f)$ of these runs has $\\eta$ or $K$ at two pressures yet." in tex
    assert "-- over $p$ (no $(A, f)$ with two pressures yet)" in tex
    # the pooled rms 1.25 is inside 0.6--1.6
    assert "the rms is 1.25 with 2 degrees of freedom: inside the band 0.6--1.6" in tex
    assert r"all (pooled) & 1.25 & 2 & 2 & 4 & 0.5 & yes \\" in tex
    assert "Per pressure" not in tex            # tables without the rows say nothing of them
    row = claim_row(tex, "dem_eta_rises_with_pressure")
    assert row[1:] == ["1 group(s), none resolved beyond 2 s.e.: the errors cover the whole "
                       "change", "increasing", "insufficient data", ""]
    assert ("The Figure~6 inset, the seed's $w_d$ decreasing at large $f$ "
            f"({swr.claim_id('dem_wall_power_decreasing_at_large_f')}): "
            r"\textbf{not computable from the seed-window set}; the wall-power runs (no lid, no "
            "vane) are not in the set.") in tex
    assert "the set's tables can test 2: 0 hold, 0 fail and 2 lack data so far; the other 1" in tex


def test_fits_with_rows_but_no_alpha_say_why(tmp_path):
    folder = partial_study(tmp_path / "sw")
    pd.DataFrame([dict(variable="Kbar", alpha=NAN, alpha_err=NAN, alpha_unweighted=NAN,
                       alpha_unweighted_err=NAN, n_points=2)]).to_csv(folder / "fits.csv",
                                                                      index=False)
    tex = section(folder, planned=12)
    assert "No row has a finite $\\alpha$ yet" in tex and "(the most any row has: 2)" in tex
    assert swr.FIT_LABEL["Kbar"] + r" & 2 & -- & -- \\" in tex


def test_complete_tables_give_alphas_ratios_and_reasons(tmp_path):
    tex = section(complete_study(tmp_path / "sw"), planned=24)
    assert r"\textbf{all 24 runs}" in tex and "partial" not in tex
    # both alphas, weighted and unweighted, with their errors
    assert swr.FIT_LABEL["Kbar"] + r" & 8 & -1.7 $\pm$ 0.1 & -1.9 $\pm$ 0.2 \\" in tex
    assert swr.FIT_LABEL["K_novane"] + r" & 8 & -2.6 $\pm$ 0.3 & -2.4 $\pm$ 0.25 \\" in tex
    assert "No row has a finite" not in tex
    # eta(924)/eta(31) = 3 with 10 % errors on each: 3 +- 0.42; K's ratio 4
    assert (r"26~\textmu m, 400~Hz & $\eta$ (vane) & 924 / 31~Pa & 3 $\pm$ 0.42 & 3 / 3 \\"
            in tex)
    assert r"26~\textmu m, 700~Hz & $K$ (no vane) & 924 / 31~Pa & 4 $\pm$ 0.057 & 3 / 3 \\" in tex
    # K spans log10(4) = 0.6 decades over p and log10(2) = 0.3 over f: ratio 2
    assert "0.6 decades over $p$ (mean over 2 $(A, f)$)" in tex
    assert "0.3 decades over $f$ (mean over 2 $(A, p)$); their ratio is 2." in tex
    assert "the rms is 2.05 with 32 degrees of freedom: outside the band 0.6--1.6" in tex
    assert r"lid height & 3.2 & 16 & 8 & 24 & 0.18 & \textbf{no} \\" in tex
    assert r"$K$ & 1.1 & 16 & 8 & 24 & 0.18 & yes \\" in tex
    # per pressure: the pooled rows only, each pressure's own band verdict; not in the table
    assert ("Per pressure, the pooled rms is 31~Pa: 1.05 over 16 degrees of freedom (inside); "
            "924~Pa: 2.7 over 16 degrees of freedom (outside)." in tex)
    assert r"$K$ & 3 &" not in tex
    # the failing claim with an entry shows its reason and note, the one without "unexplained"
    spans = claim_row(tex, "dem_eta_branch_spans_decades")
    assert spans[3:] == [r"\textbf{fails}",
                         r"\textit{window}: eta's error at 924 Pa is 40 \% of eta over 33 s"]
    rises = claim_row(tex, "dem_eta_rises_with_pressure")
    assert rises[1] == "1 of 2 resolved groups increasing; 50\\% of the resolved groups"
    assert rises[2:] == ["increasing, \\textgreater{}= 0.8 of groups, 2 s.e.",
                         r"\textbf{fails}", r"\textit{unexplained}"]
    assert claim_row(tex, "dem_eta_power_law_in_Kbar")[3:] == [r"\textbf{holds}", ""]
    assert "can test 4: 2 hold, 2 fail and 0 lack data so far; the other 0" in tex
    assert "Stale reason" not in tex


def test_a_reason_outside_the_five_names_claim_value_and_allowed_set(tmp_path):
    folder = complete_study(tmp_path / "sw", reasons={"dem_eta_rises_with_pressure": {
        "reason": "statistics", "note": "the errors at 924 Pa"}})
    with pytest.raises(swr.verdict_reasons.ReasonError) as e:
        swr.read(folder, 24)
    msg = str(e.value)
    assert "claim dem_eta_rises_with_pressure" in msg and "'statistics'" in msg
    assert "window, preparation, geometry, definition, unexplained" in msg
    # through report_inputs: the same message, as the rule's error
    with pytest.raises(SystemExit, match=r"report_inputs: .*reasons.yaml: claim "
                                         r"dem_eta_rises_with_pressure: reason 'statistics'"):
        run_report_inputs(tmp_path, ["--seed-windows", str(folder)])


@pytest.mark.parametrize("entry, words", [
    ({"reason": "window"}, "note None is not one line"),
    ({"reason": "window", "note": "two\nlines"}, "is not one line"),
    ({"reason": "window", "note": "x", "why": "y"}, "unknown key(s) why"),
    ("window", "not a mapping")])
def test_a_malformed_entry_is_an_error_naming_the_claim(tmp_path, entry, words):
    folder = complete_study(tmp_path / "sw", reasons={"dem_eta_rises_with_pressure": entry})
    with pytest.raises(swr.verdict_reasons.ReasonError,
                       match=r"claim dem_eta_rises_with_pressure: .*" + words.replace("(", r"\(")
                       .replace(")", r"\)")):
        swr.read(folder, 24)


def test_a_reason_for_an_unknown_claim_is_an_error(tmp_path):
    folder = complete_study(tmp_path / "sw", reasons={"dem_eta_rises_with_presure": {
        "reason": "window", "note": "a typo of the id"}})
    with pytest.raises(swr.verdict_reasons.ReasonError,
                       match="dem_eta_rises_with_presure are not in the claims table"):
        swr.read(folder, 24)


def test_a_reason_for_a_claim_that_holds_is_a_warning_not_shown(tmp_path, capsys):
    folder = complete_study(tmp_path / "sw", reasons={"dem_eta_power_law_in_Kbar": {
        "reason": "definition", "note": "written when it failed"}})
    tex = run_report_inputs(tmp_path, ["--seed-windows", str(folder)])["seed_windows.tex"]
    assert (r"\textbf{Stale reason:} \texttt{reasons.yaml} gives a reason for "
            r"\texttt{dem\_eta\_power\_law\_in\_Kbar}, whose verdict is ``holds''") in tex
    assert "written when it failed" not in tex
    assert claim_row(tex, "dem_eta_branch_spans_decades")[4] == r"\textit{unexplained}"
    assert "warning: " in capsys.readouterr().err


def test_a_missing_folder_or_table_is_a_sentence(tmp_path):
    tex = section(tmp_path / "nowhere", 108)
    assert "No tables of the study at the seed's windows are available" in tex
    assert r"\texttt{claims.csv}" in tex and r"\texttt{runs.csv}" in tex
    folder = partial_study(tmp_path / "sw")
    (folder / "fits.csv").unlink()
    tex = run_report_inputs(tmp_path, ["--seed-windows", str(folder)])["seed_windows.tex"]
    assert r"lacks \texttt{fits.csv} (config key" in tex and r"\texttt{claims.csv}" not in tex
    # not requested at all: the part says it is left out
    tex = run_report_inputs(tmp_path, [])["seed_windows.tex"]
    assert "left out of this build" in tex and "report.seed\\_windows" in tex


def test_a_table_without_a_column_read_is_named(tmp_path):
    folder = partial_study(tmp_path / "sw")
    pd.read_csv(folder / "claims.csv").drop(columns="explanation").to_csv(
        folder / "claims.csv", index=False)
    with pytest.raises(SystemExit, match=r"claims.csv \(seed-window study\) lacks column\(s\) "
                                         "explanation"):
        swr.read(folder, 12)


def run_report_inputs(tmp_path, extra):
    """report_inputs.py with the least it needs, plus `extra`; the generated files by name."""
    pd.DataFrame([claim("c0", "holds")]).to_csv(tmp_path / "claims.csv", index=False)
    pd.DataFrame([dict(case="head_on_slow", quantity="x", deviation=0.0, tolerance=1e-10,
                       unit="relative", within_tolerance=True, test_passed=True, detail="")]
                 ).to_csv(tmp_path / "xc.csv", index=False)
    argv = ["--outdir", str(tmp_path / "gen"), "--tex-dir", str(tmp_path),
            "--claims", str(tmp_path / "claims.csv"), "--crosscheck", str(tmp_path / "xc.csv"),
            "--parameters", str(REPO / "reference/parameters.yaml"), "--figures", "[]",
            "--section", json.dumps({"scale": "smoke", "dem": {"enabled": False}})] + extra
    assert ri.main(argv) == 0
    return {p.name: p.read_text() for p in (tmp_path / "gen").iterdir()}


def test_the_committed_tables(tmp_path):
    folder = REPO / "reference/seed_windows"
    planned = len(study_runs(PAPER_SECTION))
    runs = pd.read_csv(folder / "runs.csv").drop_duplicates(["point", "variant", "seed"])
    claims = pd.read_csv(folder / "claims.csv")
    tex = run_report_inputs(tmp_path, ["--seed-windows", str(folder),
                                       "--seed-windows-planned", str(planned)])["seed_windows.tex"]
    assert f"\\textbf{{{len(runs)} of {planned} runs}}" in tex
    for cid, verdict in zip(claims["claim"], claims["verdict"]):
        row = claim_row(tex, cid)
        assert row[3] in (verdict, f"\\textbf{{{verdict}}}")
        assert (row[4] == "") == (verdict != "fails")   # a reason exactly where it fails
    rms = pd.read_csv(folder / "seeds_vs_stderr.csv").query("row == 'rms'")
    pooled = rms[rms["quantity"] == "all"].iloc[0]
    if pooled.dof > 0:
        assert f"the rms is {swr.number(float(pooled.rms))} with {int(pooled.dof)} degrees" in tex
    else:   # one seed per point so far: no pooled rms to state
        assert "Over all pooled quantities the rms is" not in tex


needs_tex = pytest.mark.skipif(not shutil.which("pdflatex"), reason="pdflatex not installed")


@needs_tex
def test_the_part_compiles(tmp_path):
    parts = [section(complete_study(tmp_path / "complete"), 24),
             section(partial_study(tmp_path / "partial"), 12).replace("tab:sw-", "tab:p-"),
             section(REPO / "reference/seed_windows", 108).replace("tab:sw-", "tab:r-")]
    tex = tmp_path / "doc.tex"
    tex.write_text("\\documentclass[11pt,a4paper]{article}\\usepackage[T1]{fontenc}"
                   "\\usepackage[margin=2.3cm]{geometry}"
                   "\\usepackage{amsmath,booktabs,tabularx,array,longtable,textcomp}"
                   "\\begin{document}" + "\n\\clearpage\n".join(parts) + "\\end{document}\n")
    cmd = [sys.executable, str(SCRIPTS / "build_pdf.py"), str(tex), "--out",
           str(tmp_path / "doc.pdf"), "--log", str(tmp_path / "doc.log")]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    log = (tmp_path / "doc.log").read_text(errors="replace")
    assert "Overfull \\hbox" not in log, log[-3000:]


def dry_run(tmp_path, **changes):
    """The command and the input list of report_inputs in a dry run of the smoke scale."""
    vibro = tmp_path / "vibro"   # the dry run needs the binary's file, never runs it
    vibro.write_text("#!/bin/sh\nexit 1\n")
    cfg = private_config(tmp_path, "smoke", vibro=str(vibro), **changes)
    gen = f"{tmp_path}/results/smoke/report/generated/seed_windows.tex"
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", gen, "-n", "-p", "--nolock",
                        "--configfile", str(cfg)], cwd=REPO, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    cmd = next(ln for ln in r.stdout.splitlines() if "report_inputs.py" in ln and "--outdir" in ln)
    block = r.stdout[r.stdout.index("rule report_inputs:"):]
    return cmd, block[:block.index("\n    output:")]


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_the_rule_reads_the_committed_study(tmp_path):
    cmd, inputs = dry_run(tmp_path)
    planned = len(study_runs(PAPER_SECTION))
    assert f" --seed-windows reference/seed_windows --seed-windows-planned {planned} " in cmd
    for name in swr.FILES:   # a recommitted table or a new reason reruns report_inputs
        assert f"reference/seed_windows/{name}" in inputs
    # a folder without the tables: no missing input, the part says what is missing
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    empty = tmp_path / "empty_sw"
    empty.mkdir()
    cmd, inputs = dry_run(tmp_path, report=dict(cfg["report"], seed_windows=str(empty)))
    assert f" --seed-windows {empty} " in cmd and str(empty) not in inputs
