"""Shared fixtures of the workflow tests: the repository root, and workflow/scripts on sys.path.

The one path setting of the tests: with workflow/scripts first on sys.path a test imports the
shared package as the entry scripts do (`from lib import claims`, `from lib.points import ...`)
and an entry script by its name (`import report_inputs`)."""
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPTS = REPO / "workflow" / "scripts"
SNAKEMAKE = "/usr/bin/snakemake"
sys.path.insert(0, str(SCRIPTS))


@pytest.fixture
def repo():
    return REPO


def private_config(tmp_path, scale="smoke", name=None, **changes):
    """A copy of workflow/config/<scale>.yaml whose results folder is tmp_path/results (plus
    `changes`, top-level keys), written to tmp_path: a dry run of it plans from an empty
    results tree, whatever the checkout's own results/<scale>/ holds (a finished or an
    interrupted `tools/run.sh`), and writes nothing there. Returns the file's path."""
    import yaml
    cfg = yaml.safe_load((REPO / f"workflow/config/{scale}.yaml").read_text())
    cfg["results"] = str(tmp_path / "results")
    cfg.update(changes)
    path = tmp_path / (name or f"{scale}.yaml")
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path
