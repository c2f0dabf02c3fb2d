"""The README's two commands in order (issue 25, item 1): after `tools/run.sh` has filled the
checkout's results/, the dry-run tests still hold, because each plans into a private results
folder (conftest.private_config). Shown in a copy of the checkout (tests/checkout_copy.sh) whose
results/smoke/ holds every output of the smoke scale's `all`, marked up to date."""
import json
import os
import shutil
import subprocess
import sys
import time

import pytest

from conftest import REPO, SNAKEMAKE

pytestmark = pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")


def smk(work, *args):
    return subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", *args, "--nolock",
                           "--configfile", "workflow/config/smoke.yaml"], cwd=work,
                          capture_output=True, text=True, timeout=300)


def test_dry_run_tests_ignore_a_finished_results_tree(tmp_path):
    work = tmp_path / "work"
    subprocess.run(["bash", "-c", f'source "{REPO}/tests/checkout_copy.sh" && '
                    f'checkout_copy "{REPO}" "{work}" "{REPO}/build"'], check=True)
    # A finished smoke run in the copy's results/: every output of `all`, made up to date.
    r = smk(work, "all", "-n")
    assert r.returncode == 0, r.stderr[-2000:]
    outputs = [p.strip() for ln in r.stdout.splitlines() if ln.strip().startswith("output:")
               for p in ln.split(":", 1)[1].split(",")]
    assert outputs and all(p.startswith("results/smoke/") for p in outputs)
    for p in outputs:
        (work / p).parent.mkdir(parents=True, exist_ok=True)
        (work / p).write_text("")
    # The two files the workflow reads while it plans: the thread choice, the measured cost.
    (work / "results/smoke/cost/scales.csv").write_text(
        "scale,measured_at,cpu_ms_per_step_vane,cpu_s_per_packing\nsmoke,smoke,0.2,8\n")
    (work / "results/smoke/dem/thread_choice.json").write_text(
        json.dumps({"threads": 1, "threads_alone": 1}))
    # One mtime for every output, newer than every input of the checkout: nothing is older
    # than what it is made from, so every job is finished.
    when = time.time() + 60
    for p in (work / "results").rglob("*"):
        os.utime(p, (when, when))
    r = smk(work, "all", "-n")
    assert "rule dem_run:" not in r.stdout, "the copy's results/smoke/ should look finished"
    # The tests that used to dry-run the checkout's own results/ (issue 25), run in the copy.
    env = {k: v for k, v in os.environ.items() if not k.startswith("VIBRO_SLURM_")}
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        "tests/workflow/test_dem_points.py::"
                        "test_cost_table_counts_what_the_dry_run_makes[smoke]",
                        "tests/workflow/test_slurm_profile.py::"
                        "test_account_and_partition_are_required_and_named",
                        "tests/workflow/test_dry_run.py::test_dry_run_succeeds[smoke]"],
                       cwd=work, capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-2000:]
    assert "3 passed" in r.stdout
