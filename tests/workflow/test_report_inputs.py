"""report_inputs: LaTeX escaping, number and unit formatting, and the generated tables and
macros on small synthetic CSVs; build_pdf: a failed build leaves no PDF and shows the error."""
import json
import shutil
import subprocess
import sys

import pandas as pd
import pytest

import report_inputs as ri
from conftest import REPO, SCRIPTS
from lib import latex, report


def test_escape_every_special_character():
    assert latex.escape("a_b & 50% $x$ #1 {y} ~ ^ \\") == (
        r"a\_b \& 50\% \$x\$ \#1 \{y\} \textasciitilde{} \textasciicircum{} \textbackslash{}")
    assert latex.escape("<mu> > 1") == r"\textless{}mu\textgreater{} \textgreater{} 1"
    assert latex.escape(float("nan")) == "" and latex.escape(None) == ""


def test_escape_leaves_no_unescaped_specials():
    text = "".join(latex._SPECIAL) * 3 + "plain"
    out = latex.escape(text)
    # every remaining special character belongs to an escape sequence
    stripped = out
    for seq in latex._SPECIAL.values():
        stripped = stripped.replace(seq, "")
    assert set(stripped) == set("plain")


@pytest.mark.parametrize("value, text", [
    (2600, "2600"), (0.002, "0.002"), (6.1e7, r"$6.1\times10^{7}$"), (1e-5, "$10^{-5}$"),
    (2.3e5, r"$2.3\times10^{5}$"), (92.0, "92"), (float("nan"), "--"), ("on", "on"),
    (True, "yes"), (1.23456e-15, r"$1.23\times10^{-15}$")])
def test_number(value, text):
    assert latex.number(value) == text


def test_number_or_text():
    assert latex.number_or_text("5e-06") == r"$5\times10^{-6}$"
    assert latex.number_or_text("plate_lid") == r"plate\_lid"


def test_unit():
    assert latex.unit("kg/m^3") == "kg/m$^{3}$"
    assert latex.unit("m/s^-2") == "m/s$^{-2}$"
    assert latex.unit("N m") == r"N\,m"
    assert latex.unit("-") == "--" and latex.unit("") == "--"
    assert latex.unit("standard errors") == r"standard\,errors"


def write_inputs(tmp_path, verdicts=("holds", "fails", "insufficient data"), scale="smoke"):
    claims = pd.DataFrame([dict(claim=f"c{i}", text=f"<mu> of A_{i} & 100%", measured="x = 1.5",
                                tolerance="> 1.0", verdict=v) for i, v in enumerate(verdicts)])
    claims.to_csv(tmp_path / "claims.csv", index=False)
    xc = pd.DataFrame([
        dict(case="head_on_slow", quantity="x", deviation=0.0, tolerance=1e-10, unit="relative",
             within_tolerance=True, test_passed=True, detail=""),
        dict(case="head_on_slow", quantity="v", deviation=7e-16, tolerance=1e-10, unit="relative",
             within_tolerance=True, test_passed=True, detail=""),
        dict(case="shaken_bed_500", quantity="max_abs_dx", deviation=4e-15, tolerance=1e-12,
             unit="m", within_tolerance=True, test_passed=True, detail=""),
        dict(case="shaken_bed_500", quantity="max_abs_dv", deviation=9e-10, tolerance=1e-09,
             unit="m/s", within_tolerance=True, test_passed=False, detail="")])
    xc.to_csv(tmp_path / "xc.csv", index=False)
    pd.DataFrame([dict(knob="dt", value="1e-5", cost_s=0.61, quantity="K", error=1.1e-3)]).to_csv(
        tmp_path / "speed.csv", index=False)
    (tmp_path / "fig.pdf").write_bytes(b"%PDF-1.4\n")
    (tmp_path / "fig.json").write_text(json.dumps({"scale": scale, "rule": "fig_rule"}))
    (tmp_path / "job.yaml").write_text(
        "model: {kind: two_block}\ndrive: {A: [0.03, 0.3], F_P: 0.01}\n"
        "sweep: {Gamma: {min: 0.003, max: 30.0, n: 24, log: true}}\n")
    figures = [dict(name="fig_a", active=True, caption="Caption $x$.",
                    pdf=str(tmp_path / "fig.pdf"),
                    sidecar=str(tmp_path / "fig.json")),
               dict(name="fig_dem", active=False, caption="unused", pdf="none.pdf",
                    sidecar="none.json")]
    return figures


def run(tmp_path, figures, speed=True, section=None):
    section = section or {"scale": "smoke", "dem": {
        "enabled": False, "time": {"dt": 1e-5, "transient": 0.02, "measure": 0.05}}}
    argv = ["--outdir", str(tmp_path / "gen"), "--tex-dir", str(tmp_path),
            "--claims", str(tmp_path / "claims.csv"), "--crosscheck", str(tmp_path / "xc.csv"),
            "--parameters", str(REPO / "reference/parameters.yaml"),
            "--figures", json.dumps(figures), "--section", json.dumps(section),
            "--twoblock", f"fig7={tmp_path / 'job.yaml'}"]
    if speed:
        argv += ["--speed", str(tmp_path / "speed.csv")]
    assert ri.main(argv) == 0
    return {p.name: p.read_text() for p in (tmp_path / "gen").iterdir()}


def test_generated_tables_and_macros(tmp_path):
    out = run(tmp_path, write_inputs(tmp_path))
    m = out["macros.tex"]
    assert r"\vbdef{claims:total}{3}" in m and r"\vbdef{claims:holds}{1}" in m
    assert r"\vbdef{claims:fails}{1}" in m and r"\vbdef{claims:insufficient}{1}" in m
    assert r"\vbdef{xc:cases}{2}" in m and r"\vbdef{xc:passed}{1}" in m   # one test failed
    assert r"\vbdef{xc:within}{4}" in m
    assert r"\vbdef{par:scene.torque}{0.006~N\,m}" in m, m
    assert r"\vbdef{dem:transient}{0.02}" in m
    assert r"\vbdemfalse" in m and r"\vbspeedtrue" in m
    # claims: text escaped, one row per claim
    c = out["claims.tex"]
    assert r"\textless{}mu\textgreater{} of A\_0 \& 100\%" in c and c.count(r" \\") >= 4
    # cross-check: one row per case, the quantity closest to its tolerance
    x = out["crosscheck.tex"]
    rows = [ln for ln in x.splitlines() if ln.startswith(("head", "shaken"))]
    assert len(rows) == 2
    assert rows[1].startswith(r"shaken\_bed\_500 & 2 & max\_abs\_dv")
    assert rows[1].rstrip(" \\").endswith(r"& yes & \textbf{no}")
    assert r"dt & $10^{-5}$ & 0.61 & K & 0.0011" in out["speed.tex"]
    assert r"fig7 & $A$: 0.03, 0.3; $F_P$: 0.01" in out["grids.tex"]
    assert r"$\Gamma$: 24 log-spaced from 0.003 to 30" in out["grids.tex"]
    f = out["figures.tex"]
    assert r"\vbfigdef{fig_a}{\begin{figure}" in f and "{fig.pdf}" in f
    assert r"\vbfigdef{fig_dem}{}" in f


def test_parameter_table_marks_assumed_rows(tmp_path):
    out = run(tmp_path, write_inputs(tmp_path))
    p = out["parameters.tex"]
    line = next(ln for ln in p.splitlines() if "center" in ln)
    assert line.rstrip(" \\").endswith(r"\textit{assumed}")
    line = next(ln for ln in p.splitlines() if "torque}" in ln)
    assert line.rstrip(" \\").endswith("seed")


def test_no_speed_table_without_the_csv(tmp_path):
    out = run(tmp_path, write_inputs(tmp_path), speed=False)
    assert r"\vbspeedfalse" in out["macros.tex"] and "tabular" not in out["speed.tex"]


def test_figure_of_another_scale_is_refused(tmp_path):
    figures = write_inputs(tmp_path, scale="paper")
    with pytest.raises(SystemExit, match="made at scale 'paper'"):
        run(tmp_path, figures)


def test_missing_column_is_named(tmp_path):
    figures = write_inputs(tmp_path)
    pd.DataFrame([dict(claim="c", text="t", verdict="holds")]).to_csv(tmp_path / "claims.csv",
                                                                      index=False)
    with pytest.raises(SystemExit,
                       match=r"claims.csv \(claims\) lacks column\(s\) measured, tolerance"):
        run(tmp_path, figures)


needs_tex = pytest.mark.skipif(not shutil.which("pdflatex"), reason="pdflatex not installed")


def build(tmp_path, body):
    tex = tmp_path / "doc.tex"
    tex.write_text("\\documentclass{article}\\begin{document}" + body + "\\end{document}\n")
    out = tmp_path / "doc.pdf"
    cmd = [sys.executable, str(SCRIPTS / "build_pdf.py"), str(tex), "--out", str(out), "--log",
           str(tmp_path / "doc.log")]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120), out


@needs_tex
def test_build_pdf_success_and_failure(tmp_path):
    res, out = build(tmp_path, "Hello, see page~\\pageref{x}.\\label{x}")
    assert res.returncode == 0, res.stderr
    assert out.read_bytes().startswith(b"%PDF")
    first = out.read_bytes()
    res, _ = build(tmp_path, "Hello, see page~\\pageref{x}.\\label{x}")
    assert out.read_bytes() == first                       # same bytes (SOURCE_DATE_EPOCH)
    out.unlink()
    res, out = build(tmp_path, "\\undefinedmacro")
    assert res.returncode != 0 and not out.exists()
    assert "Undefined control sequence" in res.stderr and "doc.log" in res.stderr
    assert not [p for p in tmp_path.iterdir() if ".build." in p.name]   # temp folder removed
    res, out = build(tmp_path, "see \\ref{nowhere}")
    assert res.returncode != 0 and not out.exists() and "nowhere" in res.stderr


def write_runs(tmp_path):
    """Two kinds of run; the vane runs come from two packings, one of them shared by two runs."""
    rows = [dict(variant="vane", p_Pa=92.0, seed=1, A_um=26.0, packing_solid_fraction=0.541,
                 packing_bed_height_m=0.0339, packing_lid_z_m=0.0355),
            dict(variant="vane", p_Pa=92.0, seed=1, A_um=58.0, packing_solid_fraction=0.541,
                 packing_bed_height_m=0.0339, packing_lid_z_m=0.0355),
            dict(variant="vane", p_Pa=368.0, seed=1, A_um=26.0, packing_solid_fraction=0.562,
                 packing_bed_height_m=0.0330, packing_lid_z_m=0.0346),
            dict(variant="novane", p_Pa=92.0, seed=1, A_um=26.0,
                 packing_solid_fraction=float("nan"),
                 packing_bed_height_m=float("nan"), packing_lid_z_m=float("nan"))]
    pd.DataFrame(rows).to_csv(tmp_path / "study_runs.csv", index=False)
    return [str(tmp_path / "study_runs.csv")]


def run_with(tmp_path, extra):
    figures = write_inputs(tmp_path)
    argv = ["--outdir", str(tmp_path / "gen"), "--tex-dir", str(tmp_path),
            "--claims", str(tmp_path / "claims.csv"), "--crosscheck", str(tmp_path / "xc.csv"),
            "--parameters", str(REPO / "reference/parameters.yaml"),
            "--figures", json.dumps(figures),
            "--section", json.dumps({"scale": "smoke", "dem": {"enabled": True}})] + extra
    assert ri.main(argv) == 0
    return {p.name: p.read_text() for p in (tmp_path / "gen").iterdir()}


def test_packings_table_one_row_per_kind_with_ranges(tmp_path):
    out = run_with(tmp_path, ["--packings"] + write_runs(tmp_path))
    rows = [ln for ln in out["packings.tex"].splitlines() if ln.startswith(("vane", "novane"))]
    # three distinct packings (the two 92 Pa vane runs share one); old runs without the
    # packing record show "--", not nan
    assert rows == ["novane & 1 & -- & -- & -- \\\\",
                    "vane & 2 & 0.541--0.562 & 33--33.9 & 34.6--35.5 \\\\"]
    m = out["macros.tex"]
    assert r"\vbpackingstrue" in m and r"\vbdef{packing:count}{3}" in m
    assert r"\vbdef{packing:phi:range}{0.541--0.562}" in m and r"\vbconvergencefalse" in m


REDUCED = REPO / "reference/convergence/reduced_26um_1000Hz"


def test_convergence_table_from_a_committed_study(tmp_path):
    out = run_with(tmp_path, ["--convergence-table", str(REDUCED / "table.csv"),
                              "--convergence-answers", str(REDUCED / "answers.csv")])
    table = pd.read_csv(REDUCED / "table.csv")
    m = out["macros.tex"]
    assert r"\vbconvergencetrue" in m and r"\vbdef{conv:t0}{1}" in m and r"\vbdef{conv:T}{3}" in m
    assert r"\vbdef{conv:compare:t0}{0.5}" in m and r"\vbdef{conv:runs}{2}" in m
    assert r"\vbdef{conv:points}{(26~\textmu m, 1000~Hz)}" in m
    assert r"\vbdef{conv:target:K}{5}" in m and r"\vbdef{conv:target:omega}{10}" in m
    # the largest quick-window bias on <Omega>, in percent, from the table itself
    worst = table[table.quantity == "omega_deg_s"].rel_diff.abs().max()
    assert rf"\vbdef{{conv:bias:omega:max}}{{{latex.number(100 * worst, 2)}}}" in m
    body = [ln for ln in out["convergence.tex"].splitlines() if "Hz &" in ln]
    assert len(body) == len(table)                    # one row per run and quantity
    loose_K = next(ln for ln in body if "$K$" in ln and "& loose &" in ln)
    row = table[(table.prep == "loose") & (table.quantity == "K")].iloc[0]
    assert report.value_pm(row.value_seed, row.se_seed) in loose_K
    assert "not reached" in loose_K                   # agree_after_s is empty in this study


def test_convergence_needs_both_files(tmp_path):
    with pytest.raises(SystemExit, match="go together"):
        run_with(tmp_path, ["--convergence-table", str(REDUCED / "table.csv")])


@needs_tex
def test_generated_convergence_and_packing_tables_compile(tmp_path):
    out = run_with(tmp_path, ["--packings"] + write_runs(tmp_path) + [
        "--convergence-table", str(REDUCED / "table.csv"),
        "--convergence-answers", str(REDUCED / "answers.csv")])
    tex = tmp_path / "doc.tex"
    tex.write_text("\\documentclass{article}\\usepackage{booktabs,longtable,array,textcomp}"
                   "\\newcommand{\\vbcaptionconvergence}{c}\\begin{document}"
                   + out["packings.tex"] + out["convergence.tex"] + "\\end{document}\n")
    cmd = [sys.executable, str(SCRIPTS / "build_pdf.py"), str(tex), "--out",
           str(tmp_path / "doc.pdf"), "--log", str(tmp_path / "doc.log")]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr


def test_cost_table_gains_the_fast_mode_columns_only_when_measured():
    base = dict(scale="paper", runs=2020, packings=33, steps_per_run=4600000, core_hours=245.0,
                wall_hours_2_cores=122.5, wall_hours_64_cores=3.83)
    plain = report.cost_tex(pd.DataFrame([base]))
    assert "fast" not in plain
    fast = report.cost_tex(pd.DataFrame([dict(base, core_hours_fast=98.0,
                                              wall_hours_2_cores_fast=49.0)]))
    header = next(line for line in fast.splitlines() if "core-hours, fast" in line)
    assert "hours on 2 cores, fast" in header
    # The fast columns follow the default mode's, in the same row.
    row = next(line for line in fast.splitlines() if line.startswith("paper"))
    assert row.split("&")[-2].strip() == "98" and row.split("&")[-1].strip(" \\") == "49"
