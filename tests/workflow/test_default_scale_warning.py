"""Without --configfile the workflow runs the default (quick) scale: the plan then starts with a
warning naming the scale, its job count and its cost, in a dry run too (issue 25, item 4)."""
import shutil
import subprocess

import pytest

from conftest import REPO, SNAKEMAKE, private_config
from lib import plan

COSTS = {"ms": {"vane": 0.2}, "s_pack": 8.0, "source": "test"}
CFG = {"scale": "quick", "results": "results",
       "dem": {"time": {"dt": 1e-5, "transient": 0.5, "measure": 1.5}}}


def test_warning_names_scale_jobs_and_cost():
    jobs = [("dem_run", {"variant": "vane"})] * 3 + [("fig1_K_map", {})]
    (line,) = plan.default_scale_warning(jobs, CFG, "workflow/config/quick.yaml", 2, COSTS)
    assert "no --configfile" in line and "default scale quick (workflow/config/quick.yaml)" in line
    assert "4 jobs, 3 of them DEM jobs" in line and "2 min of CPU" in line
    assert "on 2 cores" in line and "--configfile workflow/config/smoke.yaml" in line


def test_no_warning_without_dem_jobs():
    assert plan.default_scale_warning([("verify", {})], CFG, "q.yaml", 2, COSTS) == []


def dry_run(*args):
    return subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "-c2", *args, "-n", "-q",
                           "--nolock"], cwd=REPO, capture_output=True, text=True, timeout=300)


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_the_readme_deposit_line_warns_in_a_dry_run(tmp_path):
    # The README's `snakemake -s workflow/Snakefile -c2 deposit` with no --configfile (only the
    # results folder moved to an empty private one, through --config, not a configfile).
    r = dry_run("deposit", "--config", f"results={tmp_path / 'results'}")
    assert r.returncode == 0, r.stderr[-3000:]
    warn = [ln for ln in r.stderr.splitlines() if ln.startswith("plan: WARNING")]
    assert len(warn) == 1, r.stderr[-3000:]
    assert "default scale quick (workflow/config/quick.yaml)" in warn[0]
    assert " jobs, " in warn[0] and "DEM jobs" in warn[0] and "of CPU" in warn[0]
    assert "wall time on 2 cores" in warn[0]
    # ... and printed before the plan's own lines
    lines = r.stderr.splitlines()
    assert lines.index(warn[0]) < min(i for i, ln in enumerate(lines)
                                      if ln.startswith("plan: scale quick"))
    # With a --configfile (any scale) there is no warning; the plan is still printed.
    r = dry_run("deposit", "--configfile", str(private_config(tmp_path)))
    assert r.returncode == 0, r.stderr[-3000:]
    assert "plan: WARNING" not in r.stderr and "plan: scale smoke" in r.stderr


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_no_warning_when_no_dem_job_would_run(tmp_path):
    r = dry_run("twoblock_figures", "--config", f"results={tmp_path / 'results'}")
    assert r.returncode == 0, r.stderr[-3000:]
    assert "plan: WARNING" not in r.stderr and "plan: no DEM job" in r.stderr
