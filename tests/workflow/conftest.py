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
