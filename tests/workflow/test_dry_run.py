"""`snakemake -n` builds the whole DAG for every scale, and refuses a config the schema rejects."""
import shutil
import subprocess

import pytest
import yaml

from conftest import REPO, SNAKEMAKE, private_config

pytestmark = pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")


def dry_run(configfile, *targets):
    # Targets before --configfile: it takes several values and would swallow them.
    cmd = [SNAKEMAKE, "-s", "workflow/Snakefile", *targets, "-n", "-q", "--nolock",
           "--configfile", str(configfile)]
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("scale", ["smoke", "quick", "paper"])
def test_dry_run_succeeds(scale, tmp_path):
    out = dry_run(private_config(tmp_path, scale), "all")
    assert out.returncode == 0, out.stdout + out.stderr


def test_bad_config_is_refused(tmp_path):
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["dem"]["studies"]["fig3_eta_gamma"]["amplitudes_m"] = [-26e-6]
    cfg["results"] = str(tmp_path / "results")
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    out = dry_run(bad, "all")
    assert out.returncode != 0
    assert "amplitudes_m" in out.stdout + out.stderr or "-2.6e-05" in out.stdout + out.stderr
