"""The SLURM profiles: the Snakemake 7 one and its Snakemake 8 twin say the same, hold no site
details, and a SLURM run without an account and partition stops with an error naming them."""
import os
import shutil
import subprocess

import pytest
import yaml

from conftest import REPO, SNAKEMAKE, private_config

PROFILE = REPO / "workflow/profiles/slurm"


def load(name):
    return yaml.safe_load((PROFILE / name).read_text())


def test_the_twin_profiles_agree():
    v7, v8 = load("config.yaml"), load("config.v8+.yaml")
    assert v7.pop("slurm") is True and v8.pop("executor") == "slurm"
    r7 = dict(item.split("=", 1) for item in v7.pop("default-resources"))
    r8 = {k: str(v) for k, v in v8.pop("default-resources").items()}
    assert r7 == r8
    assert v7 == v8


def test_no_site_details_in_the_profiles():
    for name in ("config.yaml", "config.v8+.yaml"):
        text = (PROFILE / name).read_text()
        assert "CHANGE_ME" not in text and "slurm_account" not in yaml.safe_dump(load(name)), name


def _slurm_dry_run(env, extra=(), quiet=True, configfile="workflow/config/smoke.yaml"):
    cmd = [SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", *(["-q"] if quiet else []),
           "--nolock", "--profile", str(PROFILE), "--configfile", str(configfile), *extra]
    clean = {k: v for k, v in os.environ.items() if not k.startswith("VIBRO_SLURM_")}
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=300,
                          env={**clean, **env})


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_account_and_partition_are_required_and_named(tmp_path):
    # A private results folder: the checkout's results/smoke/ (made by `tools/run.sh smoke`)
    # would leave no job to show the slurm_account of.
    cfgfile = private_config(tmp_path)

    def slurm_dry_run(env, extra=(), quiet=True):
        return _slurm_dry_run(env, extra, quiet, cfgfile)

    r = slurm_dry_run({})
    assert r.returncode != 0
    assert "VIBRO_SLURM_ACCOUNT and VIBRO_SLURM_PARTITION not set" in r.stdout + r.stderr
    r = slurm_dry_run({"VIBRO_SLURM_ACCOUNT": "acct"})
    assert r.returncode != 0 and "VIBRO_SLURM_PARTITION not set" in r.stdout + r.stderr
    r = slurm_dry_run({"VIBRO_SLURM_ACCOUNT": "acct", "VIBRO_SLURM_PARTITION": "part"})
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    # The config's `slurm` section stands in for the environment, and one value may come from
    # each; the environment wins over the config.
    r = slurm_dry_run({}, ["--config", "slurm={account: acct, partition: part}"])
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    r = slurm_dry_run({"VIBRO_SLURM_PARTITION": "part"}, ["--config", "slurm={account: acct}"])
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    r = slurm_dry_run({"VIBRO_SLURM_ACCOUNT": "envacct"},
                      ["--config", "slurm={account: cfgacct, partition: part}"], quiet=False)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "slurm_account=envacct" in r.stdout and "cfgacct" not in r.stdout
    r = slurm_dry_run({}, ["--config", "slurm={partition: part}"])
    assert r.returncode != 0
    assert "VIBRO_SLURM_ACCOUNT not set" in r.stdout + r.stderr
