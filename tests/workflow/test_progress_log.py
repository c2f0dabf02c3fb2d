"""The progress log (workflow/scripts/progress_log.py, Snakemake's --log-handler-script): fed
synthetic messages of the fields Snakemake 7.21 sends (job_info: jobid, name, wildcards, log;
job_finished: jobid; progress: done, total; every message a timestamp) and the plan's message
of rules/plan.smk (level vibro_plan), it prints the jobs done, the elapsed time, the time left
from the plan's costs scaled by what the jobs done took, and the running jobs with their logs;
a heartbeat repeats the running jobs during a long silence (issue 25, item 6)."""
import io
import shutil
import subprocess

import pytest

import progress_log
from conftest import REPO, SNAKEMAKE, private_config
from lib.plan import job_key, plan_message


def plan_msg(t=0.0):
    # pack (100 s) -> two runs (50 s each) -> table (10 s), on 2 cores: 100 + 50 + 10 = 160 s.
    jobs = [("dem_pack", {"kind": "vane"}), ("dem_run", {"f": "50"}), ("dem_run", {"f": "150"}),
            ("dem_summarize", {})]
    est = [100.0, 50.0, 50.0, 10.0]
    keys = [job_key(r, wc) for r, wc in jobs]
    return {"level": "vibro_plan", "timestamp": t, "cores": 2, "source": "test", "modelled": True,
            "total_s": 160.0,
            "jobs": [{"key": k, "rule": r, "jobid": i, "est_s": e, "threads": 1}
                     for i, (k, (r, _), e) in enumerate(zip(keys, jobs, est))],
            "deps": {keys[1]: [keys[0]], keys[2]: [keys[0]], keys[3]: [keys[1], keys[2]]}}


def start(jobid, name, wildcards, t, log=None):
    return {"level": "job_info", "timestamp": t, "jobid": jobid, "name": name,
            "wildcards": wildcards, "log": log or [], "msg": None, "local": False,
            "is_checkpoint": False, "input": [], "output": [], "benchmark": None}


def finish(jobid, t, done, total):
    return [{"level": "job_finished", "timestamp": t, "jobid": jobid},
            {"level": "progress", "timestamp": t, "done": done, "total": total}]


def feed(log, *msgs):
    for m in msgs:
        if isinstance(m, list):
            feed(log, *m)
        else:
            log.handle(m)


def test_eta_from_the_plan_scaled_by_the_jobs_done():
    out = io.StringIO()
    log = progress_log.ProgressLog(out=out, every=0)
    feed(log, plan_msg(0.0))
    assert "4 jobs planned, about 2 min 40 s of wall time" in out.getvalue()
    # The packing took 160 s against its 100 s: the factor is (160 + 60) / (100 + 60) = 1.375,
    # so the two runs (50 s each, in parallel) and the table (10 s) take 1.375 x 60 = 82.5 s.
    feed(log, start(0, "dem_pack", {"kind": "vane"}, 0.0,
                    ["results/smoke/logs/dem/pack_vane.log"]),
         finish(0, 160.0, 1, 4))
    first = out.getvalue().splitlines()[-1]
    assert first.startswith("progress: 1 of 4 jobs, elapsed 2 min 40 s, about 1 min 22 s left")
    assert "the plan's costs x 1.38, from the 1 jobs done" in first


def test_running_jobs_named_with_their_logs():
    out = io.StringIO()
    log = progress_log.ProgressLog(out=out, every=0)
    feed(log, plan_msg(0.0), start(0, "dem_pack", {"kind": "vane"}, 0.0), finish(0, 100.0, 1, 4),
         start(1, "dem_run", {"f": "50"}, 100.0, ["results/smoke/logs/dem/run_f50.log"]),
         start(2, "dem_run", {"f": "150"}, 100.0, ["results/smoke/logs/dem/run_f150.log"]),
         finish(1, 150.0, 2, 4))
    lines = out.getvalue().splitlines()
    # On plan: factor 1; the f=150 run has 0 s of its 50 s left (floored at a tenth, 5 s), then
    # the table: 15 s.
    assert lines[-2] == "progress: 2 of 4 jobs, elapsed 2 min 30 s, about 15 s left " \
                        "(the plan's costs x 1.00, from the 2 jobs done)"
    assert lines[-1] == ("progress:   running dem_run (f=150) for 50 s of about 50 s; "
                         "log results/smoke/logs/dem/run_f150.log (tail -f it)")


def test_the_last_line_compares_with_the_plan():
    out = io.StringIO()
    log = progress_log.ProgressLog(out=out, every=0)
    feed(log, plan_msg(0.0))
    for i, (name, wc) in enumerate([("dem_pack", {"kind": "vane"}), ("dem_run", {"f": "50"}),
                                    ("dem_run", {"f": "150"}), ("dem_summarize", {})]):
        feed(log, start(i, name, wc, 50.0 * i), finish(i, 50.0 * i + 40, i + 1, 4))
    assert out.getvalue().splitlines()[-1] == \
        "progress: 4 of 4 jobs, done in 3 min 10 s (the plan said about 2 min 40 s)"


def test_heartbeat_during_a_long_silence():
    out = io.StringIO()
    log = progress_log.ProgressLog(out=out, every=60)
    feed(log, plan_msg(0.0), start(0, "dem_pack", {"kind": "vane"}, 0.0,
                                   ["results/smoke/logs/dem/pack_vane.log"]))
    n = len(out.getvalue().splitlines())
    log.heartbeat(30.0)                       # printed 30 s ago: nothing
    assert len(out.getvalue().splitlines()) == n
    log.heartbeat(61.0)
    lines = out.getvalue().splitlines()[n:]
    # left: the packing's 100 - 61 s, the runs' 50 s, the table's 10 s
    assert lines[0] == ("progress: still running, elapsed 1 min 1 s, no job finished yet, "
                        "about 1 min 39 s left")
    assert lines[1] == ("progress:   running dem_pack (kind=vane) for 1 min 1 s of about "
                        "1 min 40 s; log results/smoke/logs/dem/pack_vane.log (tail -f it)")
    log.heartbeat(100.0)                      # 39 s after the last: nothing
    assert len(out.getvalue().splitlines()) == n + 2
    feed(log, finish(0, 110.0, 1, 4))
    quiet = progress_log.ProgressLog(out=io.StringIO(), every=0)
    feed(quiet, plan_msg(0.0), start(0, "dem_pack", {"kind": "vane"}, 0.0))
    quiet.heartbeat(1e6)                      # every=0: never
    assert "still running" not in quiet.out.getvalue()


def test_without_a_plan_the_mean_of_the_jobs_done():
    out = io.StringIO()
    log = progress_log.ProgressLog(out=out, every=0)
    feed(log, start(5, "fig1", {}, 0.0), start(6, "fig2", {}, 0.0), finish(5, 10.0, 1, 5))
    # mean 10 s x 4 jobs left over the 2 jobs seen running at once
    assert out.getvalue().splitlines()[0] == ("progress: 1 of 5 jobs, elapsed 10 s, about 20 s "
                                              "left (the mean of the 1 jobs done)")


def test_a_failing_message_never_stops_the_workflow(capsys):
    progress_log._STATE[:] = [progress_log.ProgressLog(every=0)]
    progress_log.log_handler({"level": "progress", "timestamp": 0.0})   # no done/total
    assert "the progress log failed on a progress message" in capsys.readouterr().err
    progress_log._STATE.clear()


def test_plan_message_carries_estimates_and_dependencies():
    costs = {"ms": {"vane": 0.2}, "s_pack": 8.0, "source": "test", "wall_ms": {"vane": 0.4},
             "wall_pack_ms": 0.3, "rule_s": {"dem_summarize": 4.0}, "other_s": 2.0,
             "wall_source": "test"}
    cfg = {"scale": "smoke", "results": "results",
           "dem": {"base": "workflow/config/dem/rheometer.yaml",
                   "time": {"dt": 1e-5, "transient": 0.02, "measure": 0.05}}}
    jobs = [("dem_pack", {"kind": "vane"}), ("dem_run", {"variant": "vane"}),
            ("dem_summarize", {}), ("fig1_K_map", {})]
    msg = plan_message(jobs, cfg, 2, costs, deps={1: [0], 2: [1], 3: [2]}, ids=[4, 5, 6, 7])
    est = {j["key"]: j["est_s"] for j in msg["jobs"]}
    # 75000 preparation steps x 0.3 ms, 7000 steps x 0.4 ms, the rule's 4 s, another job's 2 s
    assert est == pytest.approx({"dem_pack[kind=vane]": 22.5, "dem_run[variant=vane]": 2.8,
                                 "dem_summarize[]": 4.0, "fig1_K_map[]": 2.0})
    assert msg["deps"]["dem_summarize[]"] == ["dem_run[variant=vane]"]
    assert msg["total_s"] == pytest.approx(31.3) and msg["jobs"][0]["jobid"] == 4


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_a_dry_run_loads_the_handler_and_hands_it_the_plan(tmp_path):
    """The handler as Snakemake loads it: a dry run with --log-handler-script gets the plan's
    message (no job runs, so no progress line)."""
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "--nolock", "-c2",
                        "--configfile", str(private_config(tmp_path)),
                        "--log-handler-script", "workflow/scripts/progress_log.py"],
                       cwd=REPO, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    planned = [ln for ln in r.stderr.splitlines() if ln.startswith("progress: ")]
    assert len(planned) == 1 and " jobs planned, about " in planned[0], r.stderr[-3000:]
    assert "the progress log failed" not in r.stderr
