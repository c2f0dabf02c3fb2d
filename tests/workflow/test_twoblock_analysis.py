"""Figure-side analysis helpers on synthetic data with known answers."""
import math

import numpy as np
import pandas as pd
import pytest

from lib.stats import curve_extremum
from lib.twoblock_analysis import collapse_spread, collapse_table, mu_min_from_sweep


def test_extremum_of_parabola_in_log_x_is_exact():
    x = np.logspace(-2, 1, 13)                   # grid does not contain the minimum
    x0 = 0.37
    y = 0.2 + 0.3 * (np.log(x) - math.log(x0)) ** 2
    xm, ym, edge = curve_extremum(x, y, kind="min")
    assert not edge
    assert xm == pytest.approx(x0, rel=1e-10)
    assert ym == pytest.approx(0.2, abs=1e-12)


def test_maximum_and_unsorted_input():
    x = np.array([3.0, 1.0, 2.0, 5.0, 4.0])
    y = -(x - 3.2) ** 2
    xm, ym, edge = curve_extremum(x, y, kind="max", log_x=False)
    assert xm == pytest.approx(3.2) and ym == pytest.approx(0.0, abs=1e-12) and not edge


def test_extremum_at_edge_is_flagged():
    x = np.logspace(0, 1, 5)
    xm, ym, edge = curve_extremum(x, 1 / x, kind="min")
    assert edge and xm == pytest.approx(10.0) and ym == pytest.approx(0.1)


def test_mu_min_from_sweep():
    gam = np.logspace(-2, 1, 31)
    rows = []
    for a, fp, g0, depth in [(0.1, 0.01, 0.3, 0.6), (0.3, 0.1, 0.05, 0.2)]:
        mu = 1 - depth * np.exp(-0.5 * ((np.log(gam) - math.log(g0)) / 0.8) ** 2)
        rows += [{"A": a, "F_P": fp, "Gamma": g, "mu": m, "regime": "periodic-1"}
                 for g, m in zip(gam, mu)]
    df = pd.DataFrame(rows).sample(frac=1.0, random_state=1)   # order must not matter
    res = {(r["A"], r["F_P"]): r for r in mu_min_from_sweep(df)}
    assert res[(0.1, 0.01)]["Gamma_min"] == pytest.approx(0.3, rel=0.02)
    assert res[(0.1, 0.01)]["mu_min"] == pytest.approx(0.4, abs=2e-3)
    assert res[(0.3, 0.1)]["Gamma_min"] == pytest.approx(0.05, rel=0.02)
    assert res[(0.3, 0.1)]["mu_min"] == pytest.approx(0.8, abs=2e-3)


def test_mu_min_irregular_point_not_refined():
    df = pd.DataFrame({"A": 0.1, "F_P": 0.01, "Gamma": [0.1, 0.2, 0.4, 0.8],
                       "mu": [0.9, 0.5, 0.3, 0.7],
                       "regime": ["contact", "irregular", "irregular", "periodic-1"]})
    (r,) = mu_min_from_sweep(df)
    assert r["Gamma_min"] == 0.4 and r["mu_min"] == 0.3 and r["irregular"]


def test_collapse_spread_perfect_and_offset():
    # Linear in log x, so the interpolation between samples is exact: one master curve sampled
    # on two shifted grids must give spread 0.
    x = np.logspace(-2, 2, 9)

    def g(u):
        return 1 - 0.1 * np.log(u)

    spread, lo, hi = collapse_spread([(x, g(x)), (x * 3, g(x * 3))])
    assert spread == pytest.approx(0.0, abs=1e-12)
    assert lo == pytest.approx(3 * 1e-2) and hi == pytest.approx(1e2)
    spread, _, _ = collapse_spread([(x, g(x)), (x, g(x) + 0.1), (x, g(x) - 0.05)])
    assert spread == pytest.approx(0.15)


def test_collapse_spread_undefined_cases():
    assert math.isnan(collapse_spread([(np.array([1.0, 2.0]), np.array([1.0, 1.0]))])[0])
    disjoint = [(np.array([1.0, 2.0]), np.array([1.0, 1.0])),
                (np.array([3.0, 4.0]), np.array([1.0, 1.0]))]
    assert math.isnan(collapse_spread(disjoint)[0])


def test_collapse_table_picks_the_right_variable():
    # Synthetic Hooke-like data: mu_min depends on A/F_P only -> spread 0 for A/F_P only.
    amps = np.logspace(-3, 0, 10)
    rows = [{"A": a, "F_P": fp, "mu_min": 1 / (1 + (a / fp) ** 2)}
            for fp in (0.1, 0.01) for a in amps]
    table = {r["variable"]: r["spread"] for r in collapse_table(pd.DataFrame(rows), "hooke")}
    assert table["A/F_P"] == pytest.approx(0.0, abs=1e-12)
    assert table["A^2/F_P"] > 0.05 and table["A^1.5/F_P"] > 0.05
