"""`all` without the cross-check binaries (issue 25, item 10).

A build configured with -DVIBRO_TESTS=OFF still offers the two verification binaries the
workflow's LAMMPS cross-check runs (target vibro_crosscheck, option VIBRO_CROSSCHECK, default ON,
when GoogleTest is found). Where they are missing all the same (-DVIBRO_CROSSCHECK=OFF, no
GoogleTest), the cross-check marks them "not built": `all` plans and runs, the table holds the
binaries that are there (its header only with none), the figure is made only when one is, the
report names the missing ones and the plan says so (rules/crosscheck_report.smk)."""
import json
import shutil
import subprocess
import sys

import pytest
import yaml

import report_inputs as ri
from conftest import REPO, SCRIPTS, SNAKEMAKE, private_config

needs_snakemake = pytest.mark.skipif(not shutil.which(SNAKEMAKE),
                                     reason="Snakemake 7 not installed")
HEADER = "case,quantity,deviation,tolerance,unit,within_tolerance,test_passed,detail"
TWO_BODY = REPO / "build/tests/lammps_two_body_test"


def config_with_binaries(tmp_path, two_body, shaken_bed, name="smoke.yaml"):
    return private_config(tmp_path, "smoke", name=name,
                          crosscheck={"tests": {"two_body": str(two_body),
                                                "shaken_bed": str(shaken_bed)}})


def planned(r):
    """{rule: count} of a dry run's job stats."""
    counts, on = {}, False
    for line in r.stdout.splitlines():
        if line.startswith("job "):
            on = True
            continue
        if on:
            parts = line.split()
            if not parts:
                if counts:
                    break
                continue
            if len(parts) >= 2 and parts[1].isdigit():
                counts[parts[0]] = int(parts[1])
    return counts


@needs_snakemake
def test_all_plans_without_the_cross_check_binaries(tmp_path):
    absent = tmp_path / "nobuild/tests"
    cfg = config_with_binaries(tmp_path, absent / "lammps_two_body_test",
                               absent / "lammps_shaken_bed_test")
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "-p", "--nolock",
                        "--configfile", str(cfg)], cwd=REPO, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    jobs = planned(r)
    assert jobs.get("crosscheck_table") == 1 and jobs.get("paper") == 1, jobs
    assert "crosscheck_test" not in jobs and "crosscheck_figure" not in jobs, jobs
    # the plan says what is missing and what to do, before anything runs
    assert (f"crosscheck: not built, left out of the LAMMPS cross-check (table, figure, report): "
            f"{absent}/lammps_shaken_bed_test, {absent}/lammps_two_body_test; configure with "
            "-DVIBRO_CROSSCHECK=ON") in r.stderr
    # the table's header only, and the report told which binaries are missing
    assert f"echo {HEADER} > " in r.stdout
    cmd = next(ln for ln in r.stdout.splitlines() if "report_inputs.py" in ln and "--outdir" in ln)
    assert '"crosscheck_not_built": {"shaken_bed": ' in cmd
    assert '"active": false, "caption": "vibro against LAMMPS' in cmd


@needs_snakemake
def test_with_the_binaries_the_plan_is_unchanged(tmp_path):
    built = tmp_path / "build/tests"
    built.mkdir(parents=True)
    for name in ("lammps_two_body_test", "lammps_shaken_bed_test"):
        (built / name).write_text("")
    cfg = config_with_binaries(tmp_path, built / "lammps_two_body_test",
                               built / "lammps_shaken_bed_test")
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "--nolock",
                        "--configfile", str(cfg)], cwd=REPO, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = planned(r)
    assert jobs.get("crosscheck_test") == 2 and jobs.get("crosscheck_figure") == 1, jobs
    assert "crosscheck: not built" not in r.stderr


@needs_snakemake
@pytest.mark.skipif(not TWO_BODY.is_file(), reason="build/tests/lammps_two_body_test not built")
def test_one_binary_missing_the_table_and_figure_hold_the_other(tmp_path):
    """Runs the cross-check for real in a copy of the checkout (its .snakemake/ and results/
    stay out of the repository): the two-body binary of build/, the shaken bed's absent."""
    work = tmp_path / "work"
    subprocess.run(["bash", "-c", f'source "{REPO}/tests/checkout_copy.sh" && '
                    f'checkout_copy "{REPO}" "{work}" "{REPO}/build"'], check=True)
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["crosscheck"]["tests"]["shaken_bed"] = "nobuild/tests/lammps_shaken_bed_test"
    (work / "xc.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    res = work / "results/smoke"
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "-c1", "--nolock",
                        "results/smoke/crosscheck/table.csv",
                        "results/smoke/figures/crosscheck_lammps.png",
                        "--configfile", "xc.yaml"], cwd=work, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    table = (res / "crosscheck/table.csv").read_text().splitlines()
    assert table[0] == HEADER and len(table) > 10
    assert all(not row.startswith(("shaken_bed", "energy")) for row in table[1:])
    assert (res / "figures/crosscheck_lammps.png").stat().st_size > 0
    assert "crosscheck: not built" in (res / "logs/crosscheck/table.log").read_text()
    assert not (res / "crosscheck/shaken_bed.json").exists()


@needs_snakemake
def test_none_built_the_table_is_its_header_and_the_report_says_why(tmp_path):
    work = tmp_path / "work"
    subprocess.run(["bash", "-c", f'source "{REPO}/tests/checkout_copy.sh" && '
                    f'checkout_copy "{REPO}" "{work}" "{REPO}/build"'], check=True)
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["crosscheck"]["tests"] = {"two_body": "nobuild/lammps_two_body_test",
                                  "shaken_bed": "nobuild/lammps_shaken_bed_test"}
    (work / "xc.yaml").write_text(yaml.safe_dump(cfg, sort_keys=False))
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "-c1", "--nolock",
                        "crosscheck_report", "--configfile", "xc.yaml"], cwd=work,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    table = work / "results/smoke/crosscheck/table.csv"
    assert table.read_text() == HEADER + "\n"
    assert not (work / "results/smoke/figures/crosscheck_lammps.png").exists()
    # the report's part, from that table
    (tmp_path / "claims.csv").write_text("claim,text,measured,tolerance,verdict\nc,t,1,>0,holds\n")
    section = {"scale": "smoke", "dem": {"enabled": False}, "report": {}, "experiment": {},
               "crosscheck_not_built": cfg["crosscheck"]["tests"]}
    assert ri.main(["--outdir", str(tmp_path / "gen"), "--tex-dir", str(tmp_path),
                    "--claims", str(tmp_path / "claims.csv"), "--crosscheck", str(table),
                    "--parameters", str(REPO / "reference/parameters.yaml"),
                    "--figures", "[]", "--section", json.dumps(section)]) == 0
    xc = (tmp_path / "gen/crosscheck.tex").read_text()
    assert (r"two\_body & \multicolumn{7}{l}{\textbf{not built}: "
            r"\texttt{nobuild/lammps\_two\_body\_test}") in xc
    m = (tmp_path / "gen/macros.tex").read_text()
    assert r"\vbxcnotbuilttrue" in m and r"\vbxcanyfalse" in m and r"\vbxcfigurefalse" in m
    assert r"\vbdef{xc:notbuilt}{\texttt{nobuild/lammps\_shaken\_bed\_test}, " in m
    if shutil.which("pdflatex"):
        tex = tmp_path / "doc.tex"
        tex.write_text("\\documentclass{article}\\usepackage{booktabs}\\begin{document}"
                       + xc + "\\end{document}\n")
        b = subprocess.run([sys.executable, str(SCRIPTS / "build_pdf.py"), str(tex), "--out",
                            str(tmp_path / "doc.pdf"), "--log", str(tmp_path / "doc.log")],
                           capture_output=True, text=True, timeout=120)
        assert b.returncode == 0, b.stderr


def configure(tmp_path, *options):
    build = tmp_path / "build"
    r = subprocess.run(["cmake", "-S", str(REPO), "-B", str(build), *options],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    targets = subprocess.run(["cmake", "--build", str(build), "--target", "help"],
                             capture_output=True, text=True, timeout=60).stdout
    return r, {ln.split()[-1] for ln in targets.splitlines() if ln.startswith("... ")}


@pytest.mark.skipif(not shutil.which("cmake"), reason="cmake not installed")
def test_a_build_without_the_test_suite_offers_the_cross_check_binaries(tmp_path):
    _, targets = configure(tmp_path, "-DVIBRO_TESTS=OFF")
    assert {"vibro", "vibro_crosscheck", "lammps_two_body_test",
            "lammps_shaken_bed_test"} <= targets
    assert "rheometer_test" not in targets and "atomic_file_test" not in targets
    # and none where they are switched off, or without GoogleTest (a warning says so)
    _, targets = configure(tmp_path / "off", "-DVIBRO_TESTS=OFF", "-DVIBRO_CROSSCHECK=OFF")
    assert "vibro" in targets and "vibro_crosscheck" not in targets
    r, targets = configure(tmp_path / "nogtest", "-DVIBRO_TESTS=OFF",
                           "-DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON")
    assert "lammps_two_body_test" not in targets
    assert "GoogleTest not found, so the cross-check binaries" in r.stderr
