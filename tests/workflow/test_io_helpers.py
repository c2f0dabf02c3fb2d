"""Atomic outputs, config merging and sidecars."""
import json
import os
import subprocess
import sys

import pytest

from conftest import REPO, SCRIPTS
from lib import wfio
from lib.jobconfig import twoblock_merge


def test_atomic_output_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "out.csv"
    with pytest.raises(RuntimeError):
        with wfio.atomic_output(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []
    with wfio.atomic_output(target) as tmp:
        tmp.write_text("whole")
    assert target.read_text() == "whole" and list(tmp_path.iterdir()) == [target]


def test_merge_rules():
    base = {"model": {"beta": 1.5, "k1": 1}, "drive": {"A": [0.1], "F_P": 0.01},
            "sweep": {"Gamma": {"min": 0.1, "max": 1, "n": 3}}, "tolerance": 1e-9}
    out = twoblock_merge(base, {"model": {"k1": 2}, "drive": {"A": [0.3]},
                                "sweep": {"f": [0.2]}})
    assert out["model"] == {"beta": 1.5, "k1": 2}
    assert out["drive"] == {"A": [0.3], "F_P": 0.01}
    assert out["sweep"] == {"f": [0.2]}          # replaced whole, never both f and Gamma
    assert base["model"]["k1"] == 1              # base untouched


def test_figure_writes_png_pdf_and_sidecar(tmp_path):
    data = tmp_path / "in.csv"
    data.write_text("A,F_P\n1,2\n")
    script = tmp_path / "tiny_fig.py"
    script.write_text(
        "import matplotlib.pyplot as plt\n"
        "from lib import figlib\n"
        "p = figlib.figure_parser('t'); p.add_argument('--data'); a = p.parse_args()\n"
        "fig, ax = plt.subplots(); ax.plot([1, 2], [3, 4])\n"
        "figlib.finish(fig, a, [a.data])\n")
    stem = tmp_path / "figX_test"
    cmd = [sys.executable, str(script), "--data", str(data), "--out", str(stem), "--scale",
           "smoke", "--section", json.dumps({"k": 1})]
    # A figure script outside workflow/scripts finds the package through PYTHONPATH.
    env = dict(os.environ, PYTHONPATH=str(SCRIPTS))
    subprocess.run(cmd, check=True, cwd=REPO, env=env)
    first = (tmp_path / "figX_test.pdf").read_bytes()
    side = json.loads((tmp_path / "figX_test.json").read_text())
    assert side["scale"] == "smoke" and side["config"] == {"k": 1}
    assert side["inputs"][0]["sha256"] == wfio.sha256_of(data)
    assert side["git_commit"]
    assert set(side["outputs_sha256"]) == {"figX_test.png", "figX_test.pdf"}
    assert not [p for p in tmp_path.iterdir() if ".partial" in p.name]
    subprocess.run(cmd, check=True, cwd=REPO, env=env)
    assert (tmp_path / "figX_test.pdf").read_bytes() == first    # byte-reproducible PDF


def test_error_bars_that_are_all_nan_are_left_out(tmp_path):
    # A window too short for block errors leaves every error NaN; matplotlib 3.6's errorbar
    # stops with StopIteration on such bars, so figlib.bars drops them and the figure is made
    # (Figure 6 of a fast-mode smoke run did stop there).
    import math

    import numpy as np
    import pandas as pd

    from lib import figlib
    assert figlib.bars(None) is None
    assert figlib.bars(pd.Series([math.nan, math.nan])) is None
    partial = pd.Series([math.nan, 0.1])
    assert figlib.bars(partial) is partial
    two_sided = np.vstack([[0.1, math.nan], [0.2, math.nan]])
    assert figlib.bars(two_sided) is two_sided
    table = tmp_path / "fig6.csv"
    pd.DataFrame(dict(A_um=[26, 26], f_Hz=[50, 150], Gamma=[0.26, 2.35], w_d=[2.6e-7, 3.1e-5],
                      w_d_err=[math.nan, math.nan], K=[7.8e-9, 5.4e-8],
                      w_d_over_K=[32.8, 572.0], w_d_over_K_err=[math.nan, math.nan])).to_csv(
        table, index=False)
    out = subprocess.run([sys.executable, str(SCRIPTS / "fig6_wall_power.py"), "--table",
                          str(table), "--out", str(tmp_path / "fig6"), "--scale", "test"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "fig6.png").stat().st_size > 0
