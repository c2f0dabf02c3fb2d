"""Threads per DEM job from a measurement (workflow/scripts/thread_choice.py, dem.threads: auto):
the choice rule, the probe config, and the timing loop against a stand-in vibro whose time per
step depends on the thread count."""
import json
import os
import subprocess
import textwrap

import pytest
import yaml

from conftest import REPO, SNAKEMAKE
from lib.threads import choose_threads, probe_config

SCRIPT = REPO / "workflow" / "scripts" / "thread_choice.py"


def test_separate_jobs_fill_the_cores_before_threads_do():
    # Two threads twice as fast still lose to two one-thread jobs side by side.
    assert choose_threads({1: 1.0, 2: 0.5}, jobs=23, cores=2) == (1, 1)
    assert choose_threads({1: 1.0, 2: 0.5}, jobs=2, cores=2) == (1, 1)
    # One job on two cores: the second core is free, so the faster count is taken.
    assert choose_threads({1: 1.0, 2: 0.6}, jobs=1, cores=2) == (2, 2)
    # Four cores, two jobs: at most two threads each, even when four would be faster still.
    assert choose_threads({1: 1.0, 2: 0.6, 3: 0.5, 4: 0.4}, jobs=2, cores=4) == (2, 2)


def test_threads_must_beat_one_thread_by_the_engine_margin():
    # 3 % faster is within timing noise: one thread (the engine's adaptive rule, 5 %).
    assert choose_threads({1: 1.0, 2: 0.97}, jobs=1, cores=2)[0] == 1
    assert choose_threads({1: 1.0, 2: 0.94}, jobs=1, cores=2)[0] == 2
    # Slower with threads (this VM on 18 Dec 2026): one thread.
    assert choose_threads({1: 0.11, 2: 0.13}, jobs=1, cores=2)[0] == 1
    # The fastest eligible count, not merely the largest.
    assert choose_threads({1: 1.0, 2: 0.6, 3: 0.7}, jobs=1, cores=3)[0] == 2
    with pytest.raises(ValueError, match="one-thread"):
        choose_threads({2: 0.5}, jobs=1, cores=2)


def test_probe_config_is_the_run_cut_short(tmp_path):
    run = {"time": {"dt": 1e-5, "transient": 0.02, "measure": 0.05},
           "scene": {"kind": "rheometer", "packing": "../p.csv"},
           "output": {"every": 100, "snapshots": [0.07], "energy": True}}
    path = tmp_path / "run.yaml"
    path.write_text(yaml.safe_dump(run))
    cfg = probe_config(path, 600)
    assert cfg["time"] == {"dt": 1e-5, "transient": pytest.approx(300e-5),
                           "measure": pytest.approx(300e-5)}
    # Snapshots are times of the full run; everything else (the cost of a step) is kept.
    assert cfg["output"] == {"every": 100, "energy": True}
    assert cfg["scene"] == run["scene"]
    # A vane's torque is 0 in the probe (from rest a driven vane spins up and its run fails
    # the drift check); nothing else of the scene changes.
    run["scene"]["torque"] = 0.006
    path.write_text(yaml.safe_dump(run))
    cfg = probe_config(path, 600)
    assert cfg["scene"] == {**run["scene"], "torque": 0.0}


FAKE_VIBRO = textwrap.dedent("""\
    #!/usr/bin/python3
    # Stand-in for `vibro dem CONFIG --out F --threads K --fixed-threads`: writes the summary
    # attributes thread_choice.py reads; the time per step is FAKE_MS[K] plus the call's index
    # in FAKE_LOG times a drift, so a minimum over rounds is visible. FAKE_FAIL=K: exit 2.
    import json, os, sys
    import h5py, yaml
    args = sys.argv[1:]
    cfg = yaml.safe_load(open(args[1]))
    out, k = args[args.index("--out") + 1], int(args[args.index("--threads") + 1])
    assert "--fixed-threads" in args
    log = os.environ["FAKE_LOG"]
    calls = open(log).read().split() if os.path.exists(log) else []
    open(log, "a").write(f"{k} ")
    if os.environ.get("FAKE_FAIL") == str(k):
        print("vibro: error: stand-in failure", file=sys.stderr)
        sys.exit(2)
    steps = round((cfg["time"]["transient"] + cfg["time"]["measure"]) / cfg["time"]["dt"])
    ms = json.loads(os.environ["FAKE_MS"])[str(k)] + 0.01 * len(calls)
    with h5py.File(out, "w") as f:
        g = f.create_group("summary")
        g.attrs["steps"] = steps
        g.attrs["loop_wall_time_s"] = 1e-3 * ms * steps
    """)


@pytest.fixture
def fake_run(tmp_path):
    vibro = tmp_path / "vibro"
    vibro.write_text(FAKE_VIBRO)
    vibro.chmod(0o755)
    (tmp_path / "runs").mkdir()
    config = tmp_path / "runs" / "run.yaml"
    config.write_text(yaml.safe_dump({"time": {"dt": 1e-5, "transient": 0.1, "measure": 0.1}}))

    def run(ms, jobs, cores, fail=None, rounds=3):
        env = dict(os.environ, FAKE_LOG=str(tmp_path / "calls"), FAKE_MS=json.dumps(ms))
        if fail is not None:
            env["FAKE_FAIL"] = str(fail)
        out = tmp_path / "choice.json"
        res = subprocess.run(["/usr/bin/python3", str(SCRIPT), "--vibro", str(vibro),
                              "--config", str(config), "--max-threads", str(len(ms)),
                              "--jobs", str(jobs), "--cores", str(cores), "--steps", "100",
                              "--rounds", str(rounds), "--out", str(out)],
                             capture_output=True, text=True, env=env)
        calls = (tmp_path / "calls").read_text().split()
        return res, out, calls
    return run


def test_timings_interleave_keep_the_minimum_and_record_the_choice(fake_run, tmp_path):
    res, out, calls = fake_run({"1": 1.0, "2": 0.5}, jobs=1, cores=2)
    assert res.returncode == 0, res.stderr
    assert calls == ["1", "2"] * 3  # A B A B A B
    rec = json.loads(out.read_text())
    # Each count's first timing is its fastest (the stand-in drifts by 0.01 ms a call).
    assert rec["ms_per_step"] == {"1": 1.0, "2": pytest.approx(0.51)}
    assert rec["all_timings_ms_per_step"]["2"] == pytest.approx([0.51, 0.53, 0.55])
    assert (rec["threads"], rec["threads_alone"]) == (2, 2)
    assert rec["speedup_vs_one_thread"]["2"] == pytest.approx(1 / 0.51, abs=1e-3)
    assert "2 thread(s) per job of the sweep" in res.stderr
    # The probe config beside the run config is gone afterwards, and so are the timing runs.
    assert not list((tmp_path / "runs").glob(".thread_probe_*"))
    assert not list(tmp_path.glob(".thread_choice_*"))


def test_a_sweep_keeps_one_thread_per_job_but_a_lone_job_may_take_more(fake_run):
    res, out, _ = fake_run({"1": 1.0, "2": 0.5}, jobs=23, cores=2)
    assert res.returncode == 0, res.stderr
    rec = json.loads(out.read_text())
    assert (rec["threads"], rec["threads_alone"]) == (1, 2)
    assert rec["jobs"] == 23 and rec["cores"] == 2


def test_a_failed_timing_run_fails_the_job_without_a_record(fake_run):
    res, out, calls = fake_run({"1": 1.0, "2": 0.5}, jobs=1, cores=2, fail=2)
    assert res.returncode != 0
    assert "--threads 2 --fixed-threads` failed (exit 2)" in res.stderr
    assert "stand-in failure" in res.stderr
    assert not out.exists()


def dry_run_jobs(tmp_path, threads):
    """(rule, threads) of every job of a smoke-scale dry run with dem.threads = `threads`."""
    import re
    import shutil
    if not shutil.which(SNAKEMAKE):
        pytest.skip("Snakemake 7 not installed")
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["dem"]["threads"] = threads
    cfg["results"] = str(tmp_path / "results")  # nothing made yet: every job is planned
    path = tmp_path / "threads.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "-c2", "--nolock",
                          "--configfile", str(path)], cwd=REPO, capture_output=True, text=True,
                         timeout=300)
    jobs, cur = [], None
    for ln in (out.stdout + out.stderr).splitlines():
        if m := re.match(r"(?:local)?(?:rule|checkpoint) (\w+):$", ln):
            cur = [m[1], 1]
            jobs.append(cur)
        elif cur is not None and (m := re.match(r"\s+threads: (\d+)$", ln)):
            cur[1] = int(m[1])
    return out, jobs


def test_a_fixed_count_needs_no_measurement(tmp_path):
    out, jobs = dry_run_jobs(tmp_path, 2)
    assert out.returncode == 0, out.stderr[-2000:]
    rules = {rule for rule, _ in jobs}
    assert "dem_thread_choice" not in rules
    assert {t for rule, t in jobs if rule in ("dem_run", "dem_pack")} == {2}


def test_auto_plans_the_measurement_first_and_packs_on_one_thread(tmp_path):
    out, jobs = dry_run_jobs(tmp_path, "auto")
    assert out.returncode == 0, out.stderr[-2000:]
    assert [rule for rule, _ in jobs].count("dem_thread_choice") == 1
    assert {t for rule, t in jobs if rule == "dem_pack"} == {1}
    # The timing takes every core it may use (-c2 here), so nothing runs beside it.
    assert [t for rule, t in jobs if rule == "dem_thread_choice"] == [min(2, os.cpu_count())]


def test_a_thread_count_that_is_neither_a_number_nor_auto_is_refused(tmp_path):
    out, _ = dry_run_jobs(tmp_path, "many")
    assert out.returncode != 0
    text = out.stdout + out.stderr
    # The schema names the value, the key and what it may be.
    assert "'many' is not valid" in text and "['dem']['threads']" in text and "auto" in text
