"""Shared fixtures of the workflow tests: the repository root and workflow/scripts on sys.path."""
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
