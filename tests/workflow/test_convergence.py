"""The convergence study's arithmetic (workflow/scripts/lib/convergence.py) and its job configs
(make_convergence_config.py), on series and sections built so the answer is known."""
import json
import math
import subprocess
import sys

import numpy as np
import yaml

from conftest import REPO
from lib.convergence import (agreement_time, difference_in_se, running_means, sliding_means,
                             window_for_precision, window_mean)

SCRIPTS = REPO / "workflow" / "scripts"


def test_window_for_precision_measured_and_extrapolated():
    grid = [1.0, 2.0, 3.0, 4.0]
    running = [(1.0, 0.2), (1.0, 0.04), (1.0, 0.06), (1.0, 0.04)]
    # 0.04 <= 0.05 at T = 2 but not at 3: the error must *stay* within the target, so 4.
    measured, extrap = window_for_precision(grid, running, 0.05)
    assert measured == 4.0
    assert math.isclose(extrap, 4.0 * (0.04 / 0.05) ** 2)
    # Never reached on the grid: nan measured, the 1/sqrt(T) extrapolation beyond it.
    measured, extrap = window_for_precision(grid, [(2.0, 1.0)] * 4, 0.1)
    assert math.isnan(measured) and math.isclose(extrap, 4.0 * 25.0)


def test_agreement_time_is_where_the_preparations_stop_disagreeing():
    ends = np.arange(1.0, 9.0)            # windows (e - 1, e]
    a = [(10.0, 0.1)] * 8
    b = [(5.0, 0.1)] * 3 + [(10.1, 0.1)] * 5   # within 2 combined s.e. (0.28) from window 4
    assert agreement_time(ends, 1.0, a, b) == 3.0
    # Agreeing once in between does not count: the last disagreement decides.
    b2 = [(5.0, 0.1), (10.0, 0.1), (5.0, 0.1)] + [(10.0, 0.1)] * 5
    assert agreement_time(ends, 1.0, a, b2) == 3.0
    # Still apart in the last window: not reached.
    assert math.isnan(agreement_time(ends, 1.0, a, b[:-1] + [(5.0, 0.1)]))


def test_running_and_sliding_means_of_a_relaxing_series():
    t = np.arange(1, 40001) * 1e-3                       # 40 s sampled every ms
    rng = np.random.default_rng(7)
    y = 2.0 + 3.0 * np.exp(-t / 0.5) + 0.1 * rng.standard_normal(t.size)
    (m, e), = running_means(t, y, 10.0, [30.0])
    # After 20 relaxation times the mean is 2 within its error; white noise of 0.1 over 30000
    # samples has a standard error of 0.1 / sqrt(30000) = 5.8e-4, which the block error finds.
    assert abs(m - 2.0) < 4 * e
    assert 3e-4 < e < 1.2e-3
    early, late = sliding_means(t, y, 1.0, [1.0, 40.0])
    assert early[0] > 2.5 and abs(late[0] - 2.0) < 4 * late[1]
    assert math.isnan(window_mean(t, y, 0.0, 0.01)[1])   # 10 samples: too few for 16 blocks


def test_difference_in_standard_errors():
    assert math.isclose(difference_in_se(1.3, 0.3, 1.0, 0.4), 0.6)
    assert math.isnan(difference_in_se(1.0, 0.0, 1.0, 0.0))


def test_job_configs_carry_the_preparation_and_the_windows(tmp_path):
    sec = yaml.safe_load(open(REPO / "workflow" / "config" / "smoke.yaml"))["convergence"]
    common = [sys.executable, str(SCRIPTS / "make_convergence_config.py")]
    pack = tmp_path / "pack.yaml"
    subprocess.run(common + ["pack", str(REPO / sec["base"]), "--section", json.dumps(sec),
                             "--prep", "compacted", "--kind", "vane", "--packing",
                             str(tmp_path / "p.csv"), "--out", str(pack)], check=True, cwd=REPO)
    p = yaml.safe_load(open(pack))
    assert p["scene"]["prepare"]["pour_shake"] == sec["preparations"]["compacted"]["pour_shake"]
    assert p["scene"]["count"] == 600 and p["scene"]["vane"] is True
    assert p["output"]["observe_every"] == sec["observe_every"]
    run = tmp_path / "run.yaml"
    subprocess.run(common + ["run", str(REPO / sec["base"]), "--section", json.dumps(sec),
                             "--prep", "compacted", "--variant", "novane", "--amplitude-um", "58",
                             "--frequency", "100", "--packing", str(tmp_path / "p.csv"),
                             "--out", str(run)], check=True, cwd=REPO)
    r = yaml.safe_load(open(run))
    # Written as the decimal text "58e-6" (PyYAML reads it as text, vibro as a number).
    assert float(r["scene"]["amplitude"]) == 58e-6 and r["scene"]["vane"] is False
    assert r["time"]["transient"] == sec["time"]["transient"]
    assert r["time"]["measure"] == sec["time"]["measure"]
    assert r["scene"]["container"]["radius"] == 0.022
    bad = subprocess.run(common + ["pack", str(REPO / sec["base"]), "--section", json.dumps(sec),
                                   "--prep", "dense", "--kind", "vane", "--packing", "x.csv",
                                   "--out", str(tmp_path / "x.yaml")],
                         capture_output=True, text=True, cwd=REPO)
    assert bad.returncode != 0 and "dense" in bad.stderr
