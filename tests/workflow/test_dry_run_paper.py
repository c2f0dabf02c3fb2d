"""`snakemake -n` of the report and the deposit for every scale, and the paper rule's inputs
follow report.speed_table."""
import shutil
import subprocess

import pytest
import yaml

from conftest import REPO, SNAKEMAKE, private_config
from test_dry_run import dry_run

pytestmark = pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")


@pytest.mark.parametrize("scale", ["smoke", "quick", "paper"])
def test_paper_and_deposit_dry_run(scale, tmp_path):
    out = dry_run(private_config(tmp_path, scale), "paper", "deposit")
    assert out.returncode == 0, out.stdout + out.stderr


def report_inputs_job(configfile):
    """The input line of the report_inputs job in a verbose dry run (or the error text)."""
    cmd = [SNAKEMAKE, "-s", "workflow/Snakefile", "paper", "-n", "--nolock", "--configfile",
           str(configfile)]
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=120)
    text = out.stdout + out.stderr
    block = text.split("rule report_inputs:", 1)
    if out.returncode != 0 or len(block) < 2:
        return out.returncode, text
    return 0, block[1].split("\n    output:", 1)[0]


def test_speed_table_becomes_an_input(tmp_path):
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["dem"]["enabled"] = False                       # the switch is independent of the DEM rules
    cfg["results"] = str(tmp_path / "results")          # nothing there: every job is planned
    f = tmp_path / "speed.yaml"
    for on in (True, False):
        cfg["report"] = {"speed_table": on}
        f.write_text(yaml.safe_dump(cfg))
        rc, text = report_inputs_job(f)
        # on: an input of report_inputs (or reported missing); off: not needed at all
        assert ("speed/speed_vs_error.csv" in text) == on, text
        if not on:
            assert rc == 0, text


def test_unknown_report_key_is_refused(tmp_path):
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["report"] = {"speed_tabel": True}
    cfg["results"] = str(tmp_path / "results")
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(cfg))
    out = dry_run(f, "paper")
    assert out.returncode != 0 and "speed_tabel" in out.stdout + out.stderr
