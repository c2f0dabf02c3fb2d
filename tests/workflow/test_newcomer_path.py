"""The newcomer's path: one point by hand (make_dem_config.py), the plan printed before a target
runs (plan.py), the deposit's self-check (deposit.py --check) and the publish guard."""
import json
import subprocess
import sys

import pytest
import yaml

import plan
from conftest import REPO, SCRIPTS
from lib import deposit
from lib import plan as lib_plan

BASE = REPO / "workflow/config/dem/rheometer.yaml"


def dem_config(*args):
    return subprocess.run([sys.executable, str(SCRIPTS / "make_dem_config.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=60)


RUN = ["run", BASE, "--variant", "vane", "--amplitude-um", "26", "--frequency", "200",
       "--pressure", "92", "--seed", "1", "--transient", "0.5", "--measure", "1.5"]


def test_missing_packing_is_refused_naming_it(tmp_path):
    out = tmp_path / "point.yaml"
    r = dem_config(*RUN, "--packing", tmp_path / "nothere.csv", "--out", out)
    assert r.returncode == 2, r.stderr
    assert "nothere.csv" in r.stderr and "no such packing file" in r.stderr
    assert not out.exists()


def test_without_packing_vibro_pours_one(tmp_path):
    out = tmp_path / "point.yaml"
    r = dem_config(*RUN, "--out", out)
    assert r.returncode == 0, r.stderr
    scene = yaml.safe_load(out.read_text())["scene"]
    assert "packing" not in scene and float(scene["amplitude"]) == 26e-6  # yaml-cpp reads 26e-6


def test_packing_paths_are_relative_to_the_config(tmp_path):
    (tmp_path / "packings").mkdir()
    (tmp_path / "runs").mkdir()
    pack_yaml = tmp_path / "packings" / "pack.yaml"
    r = dem_config("pack", BASE, "--pressure", 92, "--seed", 1, "--vane", 1,
                   "--packing", tmp_path / "packings/vane.csv", "--out", pack_yaml)
    assert r.returncode == 0, r.stderr
    assert yaml.safe_load(pack_yaml.read_text())["scene"]["save_packing"] == "vane.csv"
    (tmp_path / "packings/vane.csv").write_text("id\n")
    run_yaml = tmp_path / "runs" / "point.yaml"
    r = dem_config(*RUN, "--packing", tmp_path / "packings/vane.csv", "--out", run_yaml)
    assert r.returncode == 0, r.stderr
    assert yaml.safe_load(run_yaml.read_text())["scene"]["packing"] == "../packings/vane.csv"


def test_pack_overrides_set_the_scales_preparation(tmp_path):
    # the quick and paper scales' dem.pack_overrides (the shaken pour) reach the packing config
    quick = yaml.safe_load((REPO / "workflow/config/quick.yaml").read_text())
    overrides = quick["dem"]["pack_overrides"]
    args = [a for k, v in overrides.items() for a in ("--set", f"{k}={json.dumps(v)}")]
    out = tmp_path / "pack.yaml"
    r = dem_config("pack", BASE, "--pressure", 92, "--seed", 1, "--vane", 1,
                   "--packing", tmp_path / "vane.csv", *args, "--out", out)
    assert r.returncode == 0, r.stderr
    prep = yaml.safe_load(out.read_text())["scene"]["prepare"]
    assert prep["pour_shake"] == overrides["scene.prepare.pour_shake"]
    assert prep["pour_shake"]["amplitude"] > 0          # the compacting preparation, not "off"
    # the rest of the base's preparation is kept
    base_prep = yaml.safe_load(BASE.read_text())["scene"]["prepare"]
    assert {k: v for k, v in prep.items() if k != "pour_shake"} == \
        {k: v for k, v in base_prep.items() if k != "pour_shake"}


CFG = {"scale": "smoke", "results": "results",
       "dem": {"time": {"dt": 1e-5, "transient": 0.5, "measure": 1.5}},
       "speed": {"time": {"transient": 0.01, "measure": 0.03}}}
COSTS = {"ms": {"vane": 0.2, "novane": 0.25, "wallpower": 0.1}, "s_pack": 8.0, "source": "test"}


def test_plan_costs_dem_jobs_from_per_step_costs():
    jobs = [("dem_run", {"variant": "vane"}), ("dem_run", {"variant": "wallpower"}),
            ("dem_pack", {}), ("speed_run", {"dt": "2e-05"}), ("fig1_K_map", {})]
    # 2e5 steps x (0.2 + 0.1) ms + 8 s + 2000 steps x 0.2 ms = 60 + 8 + 0.4 s.
    cpu = sum(lib_plan.job_cpu_s(r, w, CFG, COSTS) or 0 for r, w in jobs)
    assert cpu == pytest.approx(68.4, rel=1e-12)
    lines = lib_plan.summary(jobs, CFG, cores=2, costs=COSTS)
    assert "5 jobs" in lines[0] and "dem_run 2" in lines[0]
    assert "68 s of CPU" in lines[1] and "34 s of wall time on 2 cores" in lines[1]
    assert lib_plan.summary([], CFG, costs=COSTS) == ["plan: nothing to run"]


def test_plan_reads_a_dry_run_listing():
    text = """
rule dem_run:
    output: x.h5
    jobid: 3
    wildcards: variant=novane, p=92, seed=1, A=58, f=150
    resources: tmpdir=/tmp

localrule verify:
    jobid: 0
"""
    assert lib_plan.parse_dry_run(text) == [
        ("dem_run", {"variant": "novane", "p": "92", "seed": "1", "A": "58", "f": "150"}),
        ("verify", {})]


def test_plan_prefers_the_scales_own_measurement(tmp_path):
    (tmp_path / "cost").mkdir()
    (tmp_path / "cost/scales.csv").write_text(
        "scale,measured_at,cpu_ms_per_step_vane,cpu_s_per_packing\nsmoke,smoke,0.5,3\n")
    c = lib_plan.load_costs(tmp_path)
    assert c["ms"] == {"vane": 0.5} and c["s_pack"] == 3.0 and "smoke" in c["source"]
    assert lib_plan.load_costs(tmp_path / "none")["ms"]["vane"] > 0   # the committed measurement


def make_deposit(tmp_path, packing_ref="../../packings/vane.csv", extra=""):
    src = tmp_path / "src"
    (src / "runs/vane").mkdir(parents=True)
    (src / "packings").mkdir()
    (src / "packings/vane.csv").write_text("id\n")
    (src / "runs/vane/A.yaml").write_text(yaml.safe_dump({"scene": {"packing": packing_ref}}))
    (src / "log.txt").write_text("ran" + extra)
    entries = deposit.plan(globs=["dem=src/**/*.yaml", "dem/packings=src/packings/*.csv",
                                  "runs=src/*.txt"], root=tmp_path)
    return deposit.build(tmp_path / "deposit", entries)


def test_deposit_check_passes_a_sound_deposit(tmp_path):
    assert deposit.check(make_deposit(tmp_path)) == []


def test_deposit_check_finds_absolute_and_dangling_paths(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    out = make_deposit(tmp_path, packing_ref=str(tmp_path / "src/packings/vane.csv"),
                       extra=f" in {tmp_path}")
    problems = deposit.check(out)
    assert any("absolute path" in p and "runs/log.txt" in p for p in problems), problems
    assert any("scene.packing is the absolute path" in p for p in problems), problems
    out = make_deposit(tmp_path / "b", packing_ref="../../nothere.csv")
    assert any("does not resolve" in p for p in deposit.check(out))
    (out / "dem/packings/vane.csv").write_text("changed")
    (out / "stray.txt").write_text("x")
    problems = deposit.check(out)
    assert any("sha256 differs" in p for p in problems)
    assert any("stray.txt is in the deposit but not in" in p for p in problems)


def publish(*args):
    return subprocess.run([sys.executable, str(SCRIPTS / "publish.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=60)


def test_publish_refuses_other_scales_and_dirty_figures(tmp_path):
    fig = tmp_path / "res/figures"
    fig.mkdir(parents=True)
    (fig / "f.json").write_text(json.dumps({"git_commit": "abc123-dirty"}))
    r = publish("--scale", "smoke", "--to", tmp_path / "out", "--file", f"f.json={fig}/f.json")
    assert r.returncode == 2 and "only the quick scale" in r.stderr
    r = publish("--scale", "quick", "--to", tmp_path / "out", "--file", f"f.json={fig}/f.json")
    assert r.returncode == 2 and "abc123-dirty" in r.stderr and not (tmp_path / "out").exists()
    (fig / "f.json").write_text(json.dumps({"git_commit": "abc123"}))
    r = publish("--scale", "quick", "--to", tmp_path / "out", "--file", f"f.json={fig}/f.json",
                f"data/t.csv={fig}/f.json")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out/f.json").read_text() == (fig / "f.json").read_text()
    assert (tmp_path / "out/data/t.csv").is_file()


def test_citation_names_the_seed_and_no_placeholder():
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())
    zen = json.loads((REPO / ".zenodo.json").read_text())
    readme = (REPO / "README.md").read_text()
    seed = "Rheology of dense vibrated granular flows"
    assert any(r["title"].startswith(seed) for r in cff["references"])
    assert seed in readme and any(seed in r for r in zen["references"])
    for rel in zen["related_identifiers"]:
        assert rel["identifier"] in (REPO / "CITATION.cff").read_text()   # one source of DOIs
    assert all(c.get("affiliation", "").lower() not in ("vibro project", "change_me")
               for c in zen["creators"])


@pytest.mark.parametrize("target", ["all", "deposit", "verify"])
def test_targets_write_only_under_results(target, tmp_path):
    """A run leaves the checkout clean (so `git describe --dirty`, which vibro --version and
    every sidecar record, stays clean): every output of these targets' jobs is under results/,
    which git ignores. figures/ and reference/lammps/ are written only by `publish` and
    `crosscheck`."""
    import shutil
    from conftest import SNAKEMAKE
    if not shutil.which(SNAKEMAKE):
        pytest.skip("Snakemake 7 not installed")
    from conftest import private_config
    # The scale's results folder is results/ (git-ignored); the dry run plans into a private
    # one, so that what the checkout's results/ holds cannot change the job list.
    assert yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())["results"] == "results"
    res = tmp_path / "results"
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", target, "-n", "--nolock",
                        "--forceall", "--configfile", str(private_config(tmp_path))], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    outputs = [p.strip() for ln in (r.stdout + r.stderr).splitlines()
               if ln.strip().startswith("output:") for p in ln.split(":", 1)[1].split(",")]
    assert outputs or target == "verify"
    assert [p for p in outputs if not p.startswith(f"{res}/")] == []
    ignored = subprocess.run(["git", "check-ignore", "-q", "results/smoke/x"], cwd=REPO)
    assert ignored.returncode == 0


def test_verify_runs_nothing_unless_asked(capsys, tmp_path):
    import shutil
    from conftest import SNAKEMAKE
    if not shutil.which(SNAKEMAKE):
        pytest.skip("Snakemake 7 not installed")
    from conftest import private_config
    smoke = str(private_config(tmp_path))
    assert plan.main(["verify", "--configfile", smoke, "--forceall"]) == 0
    out = capsys.readouterr().out
    assert "1 jobs: verify 1" in out and "dem_run" not in out
    assert plan.main(["verify", "--configfile", smoke, "--forceall", "--config",
                      "verify_runs=true"]) == 0
    out = capsys.readouterr().out
    assert "dem_run 23" in out and "claims 1" in out
