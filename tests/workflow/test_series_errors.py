"""Standard errors from a series' autocorrelation (lib/stats.autocorrelated_mean, pymbar), the
run-file reader of the windowed series (lib/run_errors.py), and seeds combined with their in-run
errors (stats.combine_seeds, seed_spread_rms); docs/statistics.md."""
import math
import subprocess
import sys

import h5py
import numpy as np
import pandas as pd
import pytest
from scipy.signal import lfilter

from conftest import REPO
from lib.run_errors import series_means, window_mask
from lib.stats import autocorrelated_mean, block_mean_stderr, combine_seeds, seed_spread_rms

REPLICAS = 2000
# Binomial tolerance: at the nominal 2 s.e. coverage 0.9545 the replicas' coverage has standard
# deviation sqrt(0.9545 * 0.0455 / 2000) = 0.0047, so the band [0.93, 0.97] the issue asks for
# lies 5.2 sd below and 3.3 sd above the nominal value: an estimator that is right fails it by
# chance with probability below 1e-3 per case (the seeds are fixed, so the outcome is too).
COVER_LO, COVER_HI = 0.93, 0.97


def ar1(phi, n, replicas, seed):
    """`replicas` stationary AR(1) series x_t = phi x_{t-1} + e_t, e ~ N(0, 1), mean 0: variance
    1 / (1 - phi^2), statistical inefficiency (1 + phi) / (1 - phi)."""
    rng = np.random.default_rng(seed)
    e = rng.normal(size=(replicas, n))
    e[:, 0] /= math.sqrt(1 - phi ** 2)     # the first sample from the stationary law
    return lfilter([1.0], [1.0, -phi], e, axis=1)


def coverage(series, estimator):
    hits = 0
    for x in series:
        mean, se = estimator(x)
        hits += abs(mean) < 2 * se     # the true mean is 0
    return hits / len(series)


def acf_estimator(x):
    m = autocorrelated_mean(x, equilibration=False)
    return m.mean, m.stderr


CASES = [(0.6, 1000, 1), (0.75, 2000, 2), (0.9, 1000, 3), (0.9, 2000, 4), (0.9, 4000, 5)]


@pytest.mark.parametrize("phi,n,seed", CASES)
def test_two_se_intervals_cover_the_true_mean(phi, n, seed):
    x = ar1(phi, n, REPLICAS, seed)
    cover = coverage(x, acf_estimator)
    assert COVER_LO <= cover <= COVER_HI, cover
    # and g itself is near (1 + phi) / (1 - phi) on average
    g = np.mean([autocorrelated_mean(s, equilibration=False).g for s in x[:200]])
    assert abs(g / ((1 + phi) / (1 - phi)) - 1) < 0.15, g


def test_block_stderr_under_covers_on_the_same_series():
    # The engine's 16-block error on the series of the (0.9, 1000) case: blocks of 62 samples
    # against g = 19 (and 15 degrees of freedom) make its 2 s.e. intervals too short, while the
    # autocorrelation error covers within the band: the comparison can fail.
    x = ar1(0.9, 1000, REPLICAS, 3)
    block = coverage(x, block_mean_stderr)
    acf = coverage(x, acf_estimator)
    assert block < COVER_LO <= acf, (block, acf)


def test_constant_short_and_long_series():
    m = autocorrelated_mean(np.full(100, 2.5))
    assert (m.mean, m.stderr, m.g) == (2.5, 0.0, 1.0)
    assert math.isnan(autocorrelated_mean([1.0, 2.0]).stderr)
    assert math.isnan(autocorrelated_mean([]).mean)
    # A series longer than MAX_ACF_POINTS is averaged in groups first; its mean is unchanged
    # and the error still matches the AR(1)'s sigma sqrt(g / N).
    x = ar1(0.9, 60000, 1, 9)[0]
    m = autocorrelated_mean(x, equilibration=False)
    assert m.mean == pytest.approx(x.mean(), abs=1e-12)
    true_se = math.sqrt(1 / (1 - 0.81) * 19 / 60000)
    assert abs(m.stderr / true_se - 1) < 0.25, (m.stderr, true_se)


def test_equilibration_detected_after_an_initial_drift():
    rng = np.random.default_rng(11)
    x = np.concatenate([np.linspace(10, 0, 300), rng.normal(size=2700)])
    t_eq = autocorrelated_mean(x).t_eq
    assert 200 <= t_eq <= 600, t_eq


def test_seeds_combined_with_their_in_run_errors():
    rng = np.random.default_rng(5)
    truth, groups, hits = 3.0, [], 0
    for _ in range(1000):
        e = rng.uniform(0.05, 0.2, size=3)
        v = truth + e * rng.normal(size=3)
        mean, se, internal, birge, n = combine_seeds(v, e)
        hits += abs(mean - truth) < 2 * internal
        assert n == 3 and se >= internal
        groups.append((v, e))
    # The internal error of the weighted mean covers the truth as a 2 s.e. interval should
    # (binomial sd 0.0066 for 1000 points).
    assert 0.93 <= hits / 1000 <= 0.975
    rms, dof = seed_spread_rms(groups)
    assert dof == 2000 and 0.95 < rms < 1.05
    assert 0.6 < rms < 1.6   # the criterion, met by errors that are right
    # Errors 3x too small (the block errors' failure): the spread check catches it.
    rms_small, _ = seed_spread_rms([(v, e / 3) for v, e in groups])
    assert rms_small > 1.6
    rms_large, _ = seed_spread_rms([(v, e * 3) for v, e in groups])
    assert rms_large < 0.6


def test_combine_seeds_weights_and_scale_factor():
    mean, se, internal, birge, n = combine_seeds([1.0, 2.0], [0.1, 0.2])
    w = np.array([100.0, 25.0])
    assert mean == pytest.approx((w * [1, 2]).sum() / w.sum())
    assert internal == pytest.approx(1 / math.sqrt(125))
    # the two seeds lie 8.9 combined s.e. apart: the Birge ratio widens the error by it
    assert birge == pytest.approx(math.sqrt(((1 - mean) / 0.1) ** 2 + ((2 - mean) / 0.2) ** 2))
    assert se == pytest.approx(internal * birge)
    # one seed: its own error; none with a finite error: nan
    assert combine_seeds([4.0], [0.5])[:2] == (4.0, 0.5)
    assert math.isnan(combine_seeds([4.0], [math.nan])[0])
    assert math.isnan(seed_spread_rms([([1.0], [0.1])])[0])


def write_run(path, omega=True, t0=0.1, measure=0.4, seed=0):
    """A run file in runfile.py's layout: series at 1 ms from 0 to 0.6 s (past the window)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0, 601) * 1e-3
    series = {"granular_temperature": 1e-7 * (1 + 0.1 * ar1(0.8, t.size, 1, seed)[0]),
              "granular_temperature_container": 2e-7 + 0 * t,
              "lid_z": 0.035 + 1e-5 * rng.normal(size=t.size),
              "wall_power": 0.2 + 0.01 * rng.normal(size=t.size)}
    if omega:
        series["vane_omega"] = 50 + 5 * ar1(0.9, t.size, 1, seed + 1)[0]
    with h5py.File(path, "w") as f:
        f.create_group("parameters").attrs.update({"time.transient": t0, "time.measure": measure,
                                                  "scene.torque": 0.006})
        f.create_group("summary").attrs.update({"Kp": 2.3e-6, "particles": 2000,
                                               "torque_n_m": 0.006})
        for name, v in series.items():
            g = f.create_group(f"observables/{name}")
            g["time"], g["value"], g["step"] = t, v, np.arange(t.size) * 10
    return t, series


def test_run_file_series_over_the_window(tmp_path):
    t, s = write_run(tmp_path / "run.h5")
    sel = window_mask(t, 0.1, 0.5)
    assert sel.sum() == 401 and t[sel][0] == pytest.approx(0.1) and t[sel][-1] == pytest.approx(0.5)
    m = series_means(tmp_path / "run.h5")
    k = s["granular_temperature"][sel]
    assert m["K"].mean == pytest.approx(k.mean())
    assert m["Kbar"].mean == pytest.approx(k.mean() / 2.3e-6)
    assert m["Kbar"].stderr == pytest.approx(m["K"].stderr / 2.3e-6)
    assert m["w_drive"].mean == pytest.approx(s["wall_power"][sel].mean() / 2000)
    om = m["omega_deg_s"]
    assert om.mean == pytest.approx(s["vane_omega"][sel].mean())
    assert m["eta"].mean == pytest.approx(0.006 / om.mean)
    assert m["eta"].stderr == pytest.approx(m["eta"].mean * om.stderr / om.mean)
    assert m["K_container"].stderr == 0.0
    assert math.isnan(m["w_d"].mean)     # the seed's w_d: not recorded by this run
    write_run(tmp_path / "novane.h5", omega=False)
    m = series_means(tmp_path / "novane.h5")
    assert math.isnan(m["omega_deg_s"].mean) and math.isnan(m["eta"].mean)


def test_adaptive_run_window_from_its_summary(tmp_path):
    """A run with time.adaptive has no time.transient / time.measure: its window is /summary's
    [adaptive_t0_s, adaptive_stop_time_s]."""
    t, s = write_run(tmp_path / "run.h5")
    with h5py.File(tmp_path / "run.h5", "a") as f:
        for key in ("time.transient", "time.measure"):
            del f["parameters"].attrs[key]
        f["summary"].attrs.update({"adaptive_window": 1.0, "adaptive_t0_s": 0.05,
                                   "adaptive_stop_time_s": 0.3})
    m = series_means(tmp_path / "run.h5")
    k = s["granular_temperature"][window_mask(t, 0.05, 0.3)]
    assert k.size == 251
    assert m["K"].mean == pytest.approx(k.mean(), rel=1e-12)


def test_dem_summarize_uses_the_series_errors_and_weights_the_seeds(tmp_path):
    runs = []
    for seed in (1, 2, 3):
        path = tmp_path / f"s{seed}.h5"
        write_run(path, seed=seed)
        m = series_means(path)    # the engine's /summary means are the window's means
        with h5py.File(path, "a") as f:
            f["summary"].attrs.update({"gamma": 2.3, "loop_wall_time_s": 1.0, "steps": 6000,
                                       "K": m["K"].mean, "K_stderr": 1e-10,
                                       "mean_omega_deg_s": m["omega_deg_s"].mean,
                                       "eta": m["eta"].mean})
        runs.append(f"vane:26:100:92:{seed}:{path}")
    out, runs_out = tmp_path / "mean.csv", tmp_path / "runs.csv"
    r = subprocess.run([sys.executable, str(REPO / "workflow/scripts/dem_summarize.py"),
                        "--study", "t", "--runs-out", str(runs_out), "--out", str(out)] + runs,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    per_run = pd.read_csv(runs_out)
    # the engine's block error is kept beside the autocorrelation error the workflow uses
    assert (per_run["K_err_block"] == 1e-10).all()
    assert (per_run["K_err"] > 1e-10).all() and (per_run["K_g"] > 1).all()
    point = pd.read_csv(out).iloc[0]
    mean, se, internal, birge, _ = combine_seeds(per_run["omega_deg_s"],
                                                 per_run["omega_deg_s_err"])
    assert point["omega_deg_s"] == pytest.approx(mean)
    assert point["omega_deg_s_err"] == pytest.approx(se)
    assert point["omega_deg_s_birge"] == pytest.approx(birge)
    assert point["eta"] == pytest.approx(0.006 / mean)
