"""The DEM runs a config asks for (dem_points) and the cost of the scales (scale_cost.py)."""
import shutil
import subprocess
import sys

import pytest

import pandas as pd
import yaml

from conftest import REPO, SNAKEMAKE, private_config
from lib.points import all_points, dem_num, packing_kind, packings

DEM = {"studies": {
    "a": {"variant": "vane", "amplitudes_m": [58e-6, 26e-6], "frequencies_Hz": [100, 200],
          "pressures_Pa": [92]},
    "b": {"variant": "vane", "amplitudes_m": [5.8e-05], "frequencies_Hz": [100.0],
          "pressures_Pa": [92, 308], "seeds": 2},
    "c": {"variant": "wallpower", "amplitudes_m": [26e-6], "frequencies_Hz": [100],
          "pressures_Pa": [92]}}}


def test_file_names_carry_round_numbers():
    assert dem_num(58e-6 * 1e6) == "58" and dem_num(100.0) == "100" and dem_num(0.5) == "0.5"


def test_shared_runs_are_made_once():
    pts = all_points(DEM)
    keys = {(p["variant"], p["A"], p["f"], p["p"], p["seed"]) for p in pts}
    assert len(keys) == len(pts)
    # a: 4 runs; b: 2 p x 2 seeds = 4, of which (58, 100, 92, seed 1) is a's; c: 1.
    assert len(pts) == 4 + 3 + 1


def test_packings_follow_the_variant():
    assert packing_kind("wallpower") == "novane" and packing_kind("plate") == "plate"
    assert packings(DEM) == [("novane", "92", 1), ("vane", "308", 1), ("vane", "308", 2),
                             ("vane", "92", 1), ("vane", "92", 2)]


def test_scale_cost_is_cpu_per_step_times_steps(tmp_path):
    # Two measured runs of 1000 steps at 2 CPU s each (2 ms per step) and a 10 s packing: the
    # smoke config's DEM cost follows from its own run count and steps.
    bench = []
    for i in range(2):
        f = tmp_path / f"run{i}.tsv"
        pd.DataFrame({"s": [3.0], "cpu_time": [2.0]}).to_csv(f, sep="\t", index=False)
        bench.append(f"vane:{f}")
    pack = tmp_path / "pack.tsv"
    pd.DataFrame({"s": [12.0], "cpu_time": [10.0]}).to_csv(pack, sep="\t", index=False)
    out = tmp_path / "cost.csv"
    cfg = REPO / "workflow/config/smoke.yaml"
    r = subprocess.run([sys.executable, str(REPO / "workflow/scripts/scale_cost.py"),
                        "--steps-per-run", "1000", "--runs", *bench, "--packs", str(pack),
                        "--configs", str(cfg), "--measured-scale", "test", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    row = pd.read_csv(out).iloc[0]
    dem = yaml.safe_load(cfg.read_text())["dem"]
    steps = (dem["time"]["transient"] + dem["time"]["measure"]) / dem["time"]["dt"]
    # Speed runs of the smoke config, 0.04 s each: dt 5e-6, 1e-5, 2e-5, 2.5e-5 (skin 1e-3, glued
    # lid; 8000, 4000, 2000, 1600 steps), skin 5e-4 and 2e-3 (dt 1e-5; 4000 each), the plate (dt
    # 1e-5; 4000) and the fast mode (dt 2.5e-5, plate; 1600): 8 runs; packings: the studies' 4
    # and the plate's.
    speed_steps = 8000 + 4000 + 2000 + 1600 + 4000 + 4000 + 4000 + 1600
    expect = (len(all_points(dem)) * steps * 2e-3 + speed_steps * 2e-3 + 5 * 10.0) / 3600
    assert abs(row["core_hours"] - expect) < 1e-3 * expect  # CSV keeps 4 digits
    assert row["runs"] == len(all_points(dem)) and row["speed_runs"] == 8 and row["packings"] == 5
    assert "core_hours_fast" not in row  # no --mode-runs: no fast-mode column


def test_fast_mode_cost_scales_the_study_runs_only(tmp_path):
    # Default-mode speed run 5 CPU s, fast-mode run 2 s over the same window: the study runs
    # cost 0.4 times as much in the fast mode; speed runs and packings are unchanged.
    def tsv(name, cpu):
        f = tmp_path / name
        pd.DataFrame({"s": [1.0], "cpu_time": [cpu]}).to_csv(f, sep="\t", index=False)
        return str(f)
    run, pack = tsv("run.tsv", 2.0), tsv("pack.tsv", 10.0)
    out = tmp_path / "cost.csv"
    cfg = REPO / "workflow/config/smoke.yaml"
    r = subprocess.run([sys.executable, str(REPO / "workflow/scripts/scale_cost.py"),
                        "--steps-per-run", "1000", "--runs", f"vane:{run}", "--packs", pack,
                        "--configs", str(cfg), "--measured-scale", "test",
                        "--mode-runs", tsv("default.tsv", 5.0), tsv("fast.tsv", 2.0),
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    row = pd.read_csv(out).iloc[0]
    dem = yaml.safe_load(cfg.read_text())["dem"]
    steps = (dem["time"]["transient"] + dem["time"]["measure"]) / dem["time"]["dt"]
    study_h = len(all_points(dem)) * steps * 2e-3 / 3600
    assert abs(row["fast_cost_ratio"] - 0.4) < 1e-3
    # Same total less 60 % of the study runs (4 significant digits in the CSV).
    assert (abs(row["core_hours"] - row["core_hours_fast"] - 0.6 * study_h)
            < 2e-3 * row["core_hours"])


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
@pytest.mark.parametrize("scale", ["smoke", "quick", "paper"])
def test_cost_table_counts_what_the_dry_run_makes(scale, tmp_path):
    """The packing and run counts of the cost table are the dry run's job counts (of a private
    results folder: the checkout's own results/<scale>/ cannot change them)."""
    from lib import plan
    from lib.points import all_packings
    cfg = yaml.safe_load((REPO / f"workflow/config/{scale}.yaml").read_text())
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "--nolock",
                        "--configfile", str(private_config(tmp_path, scale))], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    jobs = [rule for rule, _ in plan.parse_dry_run(r.stdout + r.stderr)]
    assert jobs.count("dem_pack") == len(all_packings(cfg))
    assert jobs.count("dem_run") == len(all_points(cfg["dem"]))


def test_scale_cost_reads_the_cpu_time_vibro_records(tmp_path):
    # A run's CPU time is /summary loop_cpu_time_s + prepare_cpu_time_s (1.5 + 0.5 s here), not
    # its benchmark file's sampled value (0.9 s, as Snakemake reads a job it last sampled early);
    # a result file without those attributes (an older vibro) falls back to its benchmark file
    # and says so.
    import h5py

    def run(name, attrs, bench_cpu):
        with h5py.File(tmp_path / f"{name}.h5", "w") as f:
            g = f.create_group("summary")
            for k, v in attrs.items():
                g.attrs[k] = v
        pd.DataFrame({"s": [1.0], "cpu_time": [bench_cpu]}).to_csv(
            tmp_path / f"{name}.benchmark.tsv", sep="\t", index=False)
        return str(tmp_path / f"{name}.h5")

    new = run("new", {"loop_cpu_time_s": 1.5, "prepare_cpu_time_s": 0.5}, 0.9)
    old = run("old", {"loop_wall_time_s": 7.0}, 2.0)
    pack = tmp_path / "pack.tsv"
    pd.DataFrame({"s": [12.0], "cpu_time": [10.0]}).to_csv(pack, sep="\t", index=False)
    out = tmp_path / "cost.csv"
    cfg = REPO / "workflow/config/smoke.yaml"
    r = subprocess.run([sys.executable, str(REPO / "workflow/scripts/scale_cost.py"),
                        "--steps-per-run", "1000", "--runs", f"vane:{new}", f"vane:{old}",
                        "--packs", str(pack), "--configs", str(cfg), "--measured-scale", "test",
                        "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "old.h5 has no loop_cpu_time_s" in r.stderr and "new.h5" not in r.stderr
    row = pd.read_csv(out).iloc[0]
    assert abs(row["cpu_ms_per_step_vane"] - 2.0) < 1e-3  # both runs 2.0 s over 1000 steps
