"""One's own point is the workflow's point (issue 25, items 2 and 7): `make_dem_config.py
--scale CONFIG` writes the configs the workflow's rules write for the same point; a misspelt
--set key is refused naming the keys near it; a study of one's own (a scale name of its own)
dry-runs."""
import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import REPO, SCRIPTS, SNAKEMAKE, private_config
from lib.demkeys import RHEOMETER_KEYS, leaves

needs_snakemake = pytest.mark.skipif(not shutil.which(SNAKEMAKE),
                                     reason="Snakemake 7 not installed")


def dem_config(*args):
    return subprocess.run([sys.executable, str(SCRIPTS / "make_dem_config.py"), *map(str, args)],
                          capture_output=True, text=True, timeout=60, cwd=REPO)


def normalized(path):
    """The config as parsed YAML, with its packing paths resolved from its folder."""
    cfg = yaml.safe_load(Path(path).read_text())
    for key in ("packing", "save_packing"):
        if key in cfg["scene"]:
            cfg["scene"][key] = str((Path(path).parent / cfg["scene"][key]).resolve())
    return cfg


def workflow_commands(configfile, target):
    """The make_dem_config.py commands a dry run of `target` prints (pack, then run)."""
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", target, "-n", "-p", "--nolock",
                        "--configfile", str(configfile)], cwd=REPO, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return [ln.strip() for ln in r.stdout.splitlines() if "make_dem_config.py" in ln
            and not ln.strip().startswith(("input:", "output:"))]


@needs_snakemake
@pytest.mark.parametrize("scale", ["smoke", "quick"])
def test_hand_configs_equal_the_workflows(scale, tmp_path):
    cfgfile = private_config(tmp_path, scale)
    res = tmp_path / "results" / scale
    run_yaml = res / "dem/runs/vane/p92_s1/A26um_f200Hz.yaml"
    pack_yaml = res / "dem/packings/vane_p92_s1.yaml"
    pack_csv = res / "dem/packings/vane_p92_s1.csv"
    cmds = workflow_commands(cfgfile, str(run_yaml))
    assert [" pack " in c for c in cmds] == [True, False], cmds
    # The rules' own commands, run as the rules run them.
    for c in cmds:
        Path(shlex.split(c)[-1]).parent.mkdir(parents=True, exist_ok=True)
        if " run " in c:
            pack_csv.write_text("id\n")          # the packing the run starts from
        subprocess.run(["bash", "-c", c], cwd=REPO, check=True)
    # The README's recipe with --scale, into a folder of one's own.
    hand = tmp_path / "hand"
    hand.mkdir()
    r = dem_config("pack", "--scale", f"workflow/config/{scale}.yaml", "--pressure", 92,
                   "--seed", 1, "--vane", 1, "--packing", hand / "vane_p92_s1.csv",
                   "--out", hand / "pack.yaml")
    assert r.returncode == 0, r.stderr
    (hand / "vane_p92_s1.csv").write_text("id\n")
    r = dem_config("run", "--scale", f"workflow/config/{scale}.yaml", "--variant", "vane",
                   "--amplitude-um", 26, "--frequency", 200, "--pressure", 92, "--seed", 1,
                   "--packing", hand / "vane_p92_s1.csv", "--out", hand / "point.yaml")
    assert r.returncode == 0, r.stderr
    ours_pack, theirs_pack = normalized(hand / "pack.yaml"), normalized(pack_yaml)
    ours_run, theirs_run = normalized(hand / "point.yaml"), normalized(run_yaml)
    for cfg in (ours_pack, theirs_pack):
        cfg["scene"].pop("save_packing")
    for cfg in (ours_run, theirs_run):
        cfg["scene"].pop("packing")
    assert ours_pack == theirs_pack
    assert ours_run == theirs_run
    # and the scale's preparation is in it (quick: the compacting shaken pour)
    pack_overrides = yaml.safe_load((REPO / f"workflow/config/{scale}.yaml").read_text())[
        "dem"].get("pack_overrides", {})
    if pack_overrides:
        assert ours_pack["scene"]["prepare"]["pour_shake"] == \
            pack_overrides["scene.prepare.pour_shake"]


def test_without_scale_the_base_is_taken_as_it_is(tmp_path):
    base = REPO / "workflow/config/dem/rheometer.yaml"
    r = dem_config("pack", base, "--pressure", 92, "--seed", 1, "--vane", 1,
                   "--packing", tmp_path / "v.csv", "--out", tmp_path / "p.yaml")
    assert r.returncode == 0, r.stderr
    assert "pour_shake" not in yaml.safe_load((tmp_path / "p.yaml").read_text())["scene"]["prepare"]
    r = dem_config("pack", "--pressure", 92, "--seed", 1, "--vane", 1,
                   "--packing", tmp_path / "v.csv", "--out", tmp_path / "q.yaml")
    assert r.returncode == 2 and "--scale CONFIG" in r.stderr


def test_misspelt_set_key_is_refused_naming_the_keys_near_it(tmp_path):
    out = tmp_path / "point.yaml"
    r = dem_config("run", "--scale", "workflow/config/quick.yaml", "--variant", "vane",
                   "--amplitude-um", 26, "--frequency", 200, "--pressure", 92, "--seed", 1,
                   "--set", "output.evry=500", "--out", out)
    assert r.returncode == 2
    assert "--set output.evry: vibro knows no key 'evry' under output" in r.stderr
    assert "did you mean 'output.every'" in r.stderr and "observe_every" in r.stderr
    assert not out.exists()
    r = dem_config("run", "--scale", "workflow/config/quick.yaml", "--variant", "vane",
                   "--amplitude-um", 26, "--frequency", 200, "--pressure", 92, "--seed", 1,
                   "--set", "output.every=500", "--set", "gravity=[0, 0, -1]", "--out", out)
    assert r.returncode == 0, r.stderr
    assert yaml.safe_load(out.read_text())["output"]["every"] == 500


def test_every_key_the_workflow_sets_is_known():
    known = set(leaves())
    for scale in ("smoke", "quick", "paper"):
        dem = yaml.safe_load((REPO / f"workflow/config/{scale}.yaml").read_text())["dem"]
        for key in list(dem.get("pack_overrides", {})) + list(dem.get("overrides", {})):
            assert key in known, (scale, key)
    assert {"time.dt", "neighbor.skin", "output.every"} <= known   # speed and viewing rules
    base = yaml.safe_load((REPO / "workflow/config/dem/rheometer.yaml").read_text())

    def walk(node, prefix=""):
        for k, v in node.items():
            assert prefix + k in known, prefix + k
            if isinstance(v, dict):
                walk(v, prefix + k + ".")
    walk(base)


VIBRO = REPO / "build/vibro"


@pytest.mark.skipif(not os.access(VIBRO, os.X_OK), reason="build/vibro not built")
def test_the_key_table_is_vibros(tmp_path):
    """Each key of the table is one vibro reads: set to a value of the wrong kind, vibro
    complains about its value, not that the key is unknown; a made-up key is unknown."""
    base = yaml.safe_load((REPO / "workflow/config/dem/rheometer.yaml").read_text())

    def refusal(dotted, value):
        cfg = yaml.safe_load(yaml.safe_dump(base))
        node = cfg
        *head, last = dotted.split(".")
        for k in head:
            node = node.setdefault(k, {})
            if not isinstance(node, dict):
                return ""
        node[last] = value
        f = tmp_path / "c.yaml"
        f.write_text(yaml.safe_dump(cfg))
        r = subprocess.run([str(VIBRO), "dem", str(f), "--out", str(tmp_path / "o.h5")],
                           capture_output=True, text=True, timeout=60)
        assert r.returncode != 0, dotted
        return r.stderr

    def values(tree, prefix=""):
        for k, v in tree.items():
            if isinstance(v, dict):
                yield from values(v, prefix + k + ".")
            else:
                yield prefix + k
    for dotted in values(RHEOMETER_KEYS):
        if dotted == "scene.kind":
            continue
        text = refusal(dotted, {"not_a_value": 1})
        assert "is not a known key here" not in text or f"'{dotted}.not_a_value'" in text, \
            (dotted, text)
    assert "is not a known key here" in refusal("output.evry", 500)


@needs_snakemake
def test_a_study_of_ones_own_dry_runs(tmp_path):
    cfg = yaml.safe_load((REPO / "workflow/config/examples/mystudy.yaml").read_text())
    assert cfg["scale"] == "mystudy"
    cfg["results"] = str(tmp_path / "results")
    f = tmp_path / "mystudy.yaml"
    f.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "--nolock",
                        "--configfile", str(f)], cwd=REPO, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr[-3000:]
    assert f"{tmp_path}/results/mystudy/dem/runs/" in r.stdout
    assert "plan: scale mystudy" in r.stderr
