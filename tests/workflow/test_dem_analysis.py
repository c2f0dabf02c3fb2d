"""DEM analysis helpers (workflow/scripts/lib/dem_analysis.py, lib/stats.py) on synthetic data
with known answers."""
import math

import numpy as np
import pandas as pd
import pytest

from lib.dem_analysis import eta_min_collapse, eta_min_table
from lib.stats import block_mean_stderr, mean_over_seeds, power_law_fit


def test_power_law_fit_recovers_exponent_within_its_error():
    rng = np.random.default_rng(7)
    k = np.geomspace(1e-8, 1e-5, 40)
    alpha_true = -1.75
    noise = 0.05  # 5 % scatter: the fit's error must be of the size the scatter implies
    eta = 3e-18 * k ** alpha_true * np.exp(rng.normal(0.0, noise, k.size))
    alpha, err, c, n = power_law_fit(k, eta, np.full(k.size, noise) * eta)
    assert n == 40
    # Least squares in log-log: s.e. = noise / (std(log k) sqrt(n)) ~ 0.05 / (2.0 * 6.3) = 0.004.
    assert 0.002 < err < 0.008
    assert abs(alpha - alpha_true) < 3 * err


def test_power_law_fit_needs_three_positive_points():
    alpha, err, c, n = power_law_fit([1.0, 2.0, -1.0], [1.0, 0.5, 2.0])
    assert n == 2 and math.isnan(alpha) and math.isnan(err)


def test_eta_minimum_located_between_grid_points():
    # eta a parabola in log Gamma with its minimum at Gamma = 2.7, between grid points 2 and 4.
    gamma = np.array([0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0])
    rows = []
    for a, p in [(26e-6, 92.0), (58e-6, 31.0)]:
        eta = 1e-4 * np.exp(0.3 * np.log(gamma / 2.7) ** 2) * (p / 92.0)
        rows += [dict(A_m=a, p_Pa=p, Gamma=g, eta=e) for g, e in zip(gamma, eta)]
    out = eta_min_table(pd.DataFrame(rows))
    assert len(out) == 2
    for r in out:
        assert r["Gamma_m"] == pytest.approx(2.7, rel=1e-9)
        assert not r["at_edge"]
    edge = eta_min_table(pd.DataFrame(dict(A_m=1e-5, p_Pa=92.0, Gamma=gamma, eta=1 / gamma)))
    assert edge[0]["at_edge"] and edge[0]["Gamma_m"] == gamma[-1]


def test_eta_min_collapse_prefers_the_variable_the_data_obey():
    # eta_min = f(A^2/p) exactly: the spread on A^2/p vanishes, the one on A/p does not.
    rows = []
    for p in (31.0, 92.0, 308.0):
        for a in np.geomspace(6e-6, 58e-6, 5):
            rows.append(dict(A_m=a, p_Pa=p, eta_min=1e-12 / (a * a / p), Gamma_m=2.0,
                             at_edge=False))
    spread = {r["variable"]: r["spread"] for r in eta_min_collapse(rows)}
    assert spread["A^2/p"] < 1e-12
    assert spread["A/p"] > 0.1


def test_block_stderr_of_white_noise_matches_sigma_over_sqrt_n():
    rng = np.random.default_rng(3)
    v = rng.normal(5.0, 2.0, 16000)
    mean, se = block_mean_stderr(v)
    assert mean == pytest.approx(5.0, abs=5 * 2.0 / math.sqrt(v.size))
    # 16 blocks: the error estimate itself scatters by ~1/sqrt(2 * 15) = 18 %.
    assert se == pytest.approx(2.0 / math.sqrt(v.size), rel=0.6)
    assert math.isnan(block_mean_stderr(v[:10])[1])


def test_mean_over_seeds_uses_the_spread_with_several_seeds():
    assert mean_over_seeds([1.0], [0.1]) == (1.0, 0.1)
    m, e = mean_over_seeds([1.0, 2.0, 3.0], [0.01, 0.01, 0.01])
    assert m == 2.0 and e == pytest.approx(1.0 / math.sqrt(3))
