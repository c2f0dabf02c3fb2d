"""The cost model (issue 25, item 5): scripts/cost_measure.py fits it from a finished run's
benchmark files, result files, configs and Snakemake's job records; lib/plan.py costs every job
from it (DEM runs per step, packings per step of their preparation, other jobs per job of their
rule) and schedules them on the cores with their dependencies."""
import base64
import json
import shutil
import subprocess

import pandas as pd
import pytest
import yaml

import cost_measure
from conftest import REPO, SNAKEMAKE, private_config
from lib import plan


def bench(path, s, cpu):
    path.parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame({"s": [s], "h:m:s": ["0:00:01"], "cpu_time": [cpu]}).to_csv(
        path, sep="\t", index=False)


def h5(path, **attrs):
    import h5py
    with h5py.File(path, "w") as f:
        g = f.create_group("summary")
        for k, v in attrs.items():
            g.attrs[k] = v


def record(meta, output, rule, start, end, job_hash):
    name = base64.urlsafe_b64encode(str(output).encode()).decode()
    meta.mkdir(parents=True, exist_ok=True)
    (meta / name).write_text(json.dumps({"rule": rule, "starttime": start, "endtime": end,
                                         "job_hash": job_hash, "incomplete": False}))


def results_tree(tmp_path):
    res = tmp_path / "results/smoke"
    runs = res / "dem/runs"
    # two vane runs of 7000 steps: CPU (vibro's record) 1.4 and 2.8 s, wall 3 and 5 s of which
    # the step loop 2.5 and 4.5 s (0.5 s each to start and write out); 0.6 of a core
    for name, cpu, wall in (("A14um_f50Hz", 1.4, 3.0), ("A58um_f50Hz", 2.8, 5.0)):
        bench(runs / f"vane/p92_s1/{name}.benchmark.tsv", wall, 0.5)
        h5(runs / f"vane/p92_s1/{name}.h5", steps=7000.0, loop_cpu_time_s=cpu - 0.1,
           prepare_cpu_time_s=0.1, loop_wall_time_s=wall - 0.5)
    # a wall-power run without a result file: steps from its config, CPU from the benchmark
    bench(runs / "wallpower/p92_s1/A26um_f50Hz.benchmark.tsv", 2.0, 0.7)
    (runs / "wallpower/p92_s1/A26um_f50Hz.yaml").write_text(
        yaml.safe_dump({"time": {"dt": 1e-5, "transient": 0.02, "measure": 0.05}}))
    # a speed run of 4000 steps
    bench(res / "speed/runs/dt1e-05_skin0.001_spheres.benchmark.tsv", 4.0, 0.1)
    h5(res / "speed/runs/dt1e-05_skin0.001_spheres.h5", steps=4000.0, loop_cpu_time_s=1.0,
       prepare_cpu_time_s=0.0)
    # a packing: settle 0.3 + shake 0.5 + taper 1 + compact 0.2 + rest 0.1 + lid 0.15 s = 2.25 s
    pack = res / "dem/packings"
    bench(pack / "vane_p92_s1.benchmark.tsv", 90.0, 45.0)
    (pack / "vane_p92_s1.yaml").write_text(yaml.safe_dump({
        "scene": {"prepare": {"settle_time": 0.3, "compact": {"time": 0.2}, "rest_time": 0.1,
                              "lid_settle_time": 0.15,
                              "pour_shake": {"duration": 0.5, "taper": 1.0}}},
        "time": {"dt": 1e-5}}))
    meta = tmp_path / "metadata"
    # fig1 (one job, two outputs: 10 s), two configs (2 s and 4 s), another tree's job, a DEM job
    record(meta, f"{res}/figures/fig1.png", "fig1_K_map", 100.0, 109.0, 7)
    record(meta, f"{res}/figures/fig1.json", "fig1_K_map", 100.0, 110.0, 7)
    record(meta, f"{res}/dem/runs/vane/a.yaml", "dem_run_config", 0.0, 2.0, 8)
    record(meta, f"{res}/dem/runs/vane/b.yaml", "dem_run_config", 0.0, 4.0, 9)
    record(meta, f"{tmp_path}/results/quick/figures/fig1.png", "fig1_K_map", 0.0, 500.0, 10)
    record(meta, f"{res}/dem/runs/vane/p92_s1/A14um_f50Hz.h5", "dem_run", 0.0, 3.0, 11)
    return res, meta


def test_cost_measure_fits_every_kind(tmp_path):
    res, meta = results_tree(tmp_path)
    out = tmp_path / "measured.yaml"
    cfg = REPO / "workflow/config/smoke.yaml"
    assert cost_measure.main(["--results", str(res), "--config", str(cfg), "--metadata",
                              str(meta), "--out", str(out), "--note", "loaded by tests"]) == 0
    m = yaml.safe_load(out.read_text())
    assert m["cpu_ms_per_step"]["vane"] == pytest.approx(1e3 * 4.2 / 14000, rel=1e-3)
    assert m["wall_ms_per_step"]["vane"] == pytest.approx(0.5, rel=1e-3)   # 7 s / 14000
    assert m["wall_s_per_run_start"] == pytest.approx(0.5, rel=1e-3)
    assert m["dem_cpu_share"] == pytest.approx(0.6, rel=1e-3)
    assert m["cpu_ms_per_step"]["wallpower"] == pytest.approx(0.1, rel=1e-3)   # 0.7 s / 7000
    assert m["cpu_ms_per_step"]["speed"] == pytest.approx(0.25, rel=1e-3)      # 1 s / 4000
    # the packing's CPU: its 90 s of wall time at 0.6 of a core (the benchmark sampled 45 s)
    assert m["cpu_ms_per_packing_step"] == pytest.approx(0.24, rel=1e-3)  # 54 s / 225000
    assert m["sampled_cpu_s_per_packing"] == pytest.approx(45.0, rel=1e-3)
    assert m["wall_ms_per_packing_step"] == pytest.approx(0.4, rel=1e-3)
    assert m["wall_s_per_job"] == {"dem_run_config": 3.0, "fig1_K_map": 10.0}  # 4 digits kept
    assert m["wall_s_other_job"] == pytest.approx(16.0 / 3, rel=1e-3)
    assert m["jobs_measured"] == {"dem_run": 3, "speed_run": 1, "dem_pack": 1, "other": 3}
    assert "smoke scale" in m["measured_at"] and "loaded by tests" in m["measured_at"]
    assert m["machine"]["cores"] >= 1 and m["date"] != "unknown"
    assert str(res) in m["source"]
    # ... and the plan reads it back: a quick-scale packing (925000 preparation steps) costs
    # 222 s of CPU and 370 s of wall time, a run of 7000 steps as measured, a figure 10 s.
    costs = plan.load_costs(tmp_path / "none", measured=out)
    quick = yaml.safe_load((REPO / "workflow/config/quick.yaml").read_text())
    assert plan.job_cpu_s("dem_pack", {}, quick, costs) == pytest.approx(222.0, rel=1e-3)
    assert plan.job_wall_s("dem_pack", {}, quick, costs) == pytest.approx(370.0, rel=1e-3)
    smoke = yaml.safe_load(cfg.read_text())
    assert plan.job_wall_s("dem_run", {"variant": "vane"}, smoke, costs) == \
        pytest.approx(4.0, rel=1e-3)
    assert plan.job_wall_s("fig1_K_map", {}, smoke, costs) == pytest.approx(10.0, rel=1e-3)
    assert plan.job_wall_s("never_measured", {}, smoke, costs) == \
        pytest.approx(16.0 / 3, rel=1e-3)


def test_cost_measure_refuses_an_empty_tree(tmp_path, capsys):
    cfg = REPO / "workflow/config/smoke.yaml"
    assert cost_measure.main(["--results", str(tmp_path), "--config", str(cfg),
                              "--out", str(tmp_path / "m.yaml")]) == 1
    assert "no DEM run" in capsys.readouterr().err and not (tmp_path / "m.yaml").exists()


def test_packing_steps_follow_the_preparation():
    smoke = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    quick = yaml.safe_load((REPO / "workflow/config/quick.yaml").read_text())
    # the base's 0.3 + 0.2 + 0.1 + 0.15 s; quick adds its shaken pour, 0.5 s and an 8 s taper
    assert plan.packing_steps(smoke) == pytest.approx(75000)
    assert plan.packing_steps(quick) == pytest.approx(925000)


def test_schedule_respects_cores_dependencies_and_threads():
    assert plan.schedule({1: 10, 2: 10, 3: 10}, {}, 2) == 20
    assert plan.schedule({1: 10, 2: 10, 3: 5}, {3: [1, 2]}, 2) == 15
    assert plan.schedule({1: 10, 2: 1, 3: 1, 4: 1}, {}, 2, {1: 2}) == 12
    assert plan.schedule({1: 10, 2: 10}, {2: [1]}, None) == 20      # a chain: its length
    assert plan.schedule({}, {}, 2) == 0


def test_the_plan_counts_every_job():
    costs = {"ms": {"vane": 0.2}, "s_pack": 8.0, "source": "test", "wall_ms": {"vane": 0.4},
             "rule_s": {"fig1_K_map": 30.0}, "other_s": 5.0, "wall_source": "test run",
             "cpu_share": 0.25}
    cfg = {"scale": "smoke", "results": "results",
           "dem": {"time": {"dt": 1e-5, "transient": 0.5, "measure": 1.5}}}
    jobs = [("dem_run", {"variant": "vane"})] * 2 + [("fig1_K_map", {}), ("report", {})]
    lines = plan.summary(jobs, cfg, cores=2, costs=costs, deps={2: [0, 1], 3: [2]})
    # runs of 80 s wall in parallel, then the figure (30 s) and the report (5 s); on idle cores
    # the runs take their CPU time (40 s) and the others a quarter of theirs (the share)
    assert lines[2] == ("plan: all 4 jobs on 2 cores, with their dependencies: about 115 s of "
                        "wall time at the pace of the measured run (its DEM jobs had 25 % of a "
                        "core each), about 49 s on idle cores; job time at that pace 3 min in the "
                        "2 DEM jobs, 35 s in the 2 others; wall times from test run")
    (warn,) = plan.default_scale_warning(jobs, cfg, "q.yaml", 2, costs, deps={2: [0, 1], 3: [2]})
    assert ("about 80 s of CPU in DEM jobs, 115 s of wall time on 2 cores at the pace of the "
            "measured run (49 s on idle cores)") in warn
    # a cost model without wall times (an older measured.yaml): the DEM line only
    old = {k: costs[k] for k in ("ms", "s_pack", "source")}
    assert len(plan.summary(jobs, cfg, cores=2, costs=old)) == 2


def test_the_committed_model_names_its_measurement():
    m = yaml.safe_load((REPO / "workflow/cost/measured.yaml").read_text())
    for key in ("measured_at", "source", "machine", "date", "cpu_ms_per_step",
                "wall_ms_per_step", "cpu_ms_per_packing_step", "wall_s_per_job"):
        assert key in m, key
    assert set(m["cpu_ms_per_step"]) >= {"vane", "novane", "wallpower"}


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_plan_py_schedules_the_dry_runs_dag(tmp_path, capsys):
    import plan as plan_py
    assert plan_py.main(["all", "--configfile", str(private_config(tmp_path)), "--forceall"]) == 0
    out = capsys.readouterr().out
    assert "plan: all " in out and ", with their dependencies: about " in out
    assert "dem_thread_choice 1" in out      # a checkpoint is a job too


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_cost_measure_target_dry_run(tmp_path):
    # --forcerun as documented: the committed measured.yaml may look newer than its inputs (a
    # fresh checkout, or a commit after the run), and the target is meant to be asked for.
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "cost_measure", "-n", "--nolock",
                        "--forcerun", "cost_measure",
                        "-c1", "--configfile", str(private_config(tmp_path))], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "cost_measure" in r.stdout + r.stderr
