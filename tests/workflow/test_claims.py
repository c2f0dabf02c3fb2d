"""The claims evaluator gives verdicts from the data: holds on data built to satisfy a claim,
fails on data built to contradict it, insufficient data when the table is missing."""
import os

import numpy as np
import pandas as pd
import yaml

from lib.claims import FAILS, HOLDS, INSUFFICIENT, evaluate

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

CLAIMS = {c["id"]: c for c in
          yaml.safe_load(open(os.path.join(ROOT, "reference", "claims.yaml")))["claims"]}


def write(tmp_path, table, df):
    path = tmp_path / table
    path.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(path, index=False)


def verdict(tmp_path, claim_id):
    return evaluate([CLAIMS[claim_id]], str(tmp_path))["verdict"].iloc[0]


def mu_curve(gamma_min):
    gamma = np.logspace(-2, 2, 41)
    return pd.DataFrame(dict(A=0.03, F_P=0.01, Gamma=gamma,
                             mu=1 - 0.5 * np.exp(-np.log(gamma / gamma_min) ** 2)))


def test_minimum_beyond_gamma_one(tmp_path):
    write(tmp_path, "twoblock/fig7.csv", mu_curve(3.0))
    assert verdict(tmp_path, "twoblock_mu_minimum_beyond_gamma_1") == HOLDS
    write(tmp_path, "twoblock/fig7.csv", mu_curve(0.3))
    assert verdict(tmp_path, "twoblock_mu_minimum_beyond_gamma_1") == FAILS


def test_threshold_grows_with_pressure(tmp_path):
    A = np.logspace(-4, 0, 17)

    def table(shift):
        rows = [dict(A=a, F_P=fp, mu_min=float(min(1.0, (thr / a) ** 0.5)))
                for fp, thr in ((0.001, 1e-3), (0.1, 1e-3 * shift)) for a in A]
        return pd.DataFrame(rows)
    write(tmp_path, "twoblock/fig8_hertz.csv", table(30.0))
    assert verdict(tmp_path, "twoblock_threshold_grows_with_pressure") == HOLDS
    write(tmp_path, "twoblock/fig8_hertz.csv", table(1 / 30.0))
    assert verdict(tmp_path, "twoblock_threshold_grows_with_pressure") == FAILS


def test_collapse_claims(tmp_path):
    def table(hooke_a, hertz_a2, hertz_a):
        return pd.DataFrame([dict(model="hooke", variable="A/F_P", spread=hooke_a),
                             dict(model="hertz", variable="A^2/F_P", spread=hertz_a2),
                             dict(model="hertz", variable="A/F_P", spread=hertz_a)])
    write(tmp_path, "twoblock/fig8_collapse.csv", table(0.01, 0.05, 0.3))
    assert verdict(tmp_path, "twoblock_hooke_collapse_a_over_fp") == HOLDS
    assert verdict(tmp_path, "twoblock_hertz_collapse_a2_over_fp") == HOLDS
    write(tmp_path, "twoblock/fig8_collapse.csv", table(0.2, 0.3, 0.1))
    assert verdict(tmp_path, "twoblock_hooke_collapse_a_over_fp") == FAILS
    assert verdict(tmp_path, "twoblock_hertz_collapse_a2_over_fp") == FAILS


def test_missing_table_is_insufficient(tmp_path):
    assert verdict(tmp_path, "one_particle_energy_interior_maximum") == INSUFFICIENT


def test_every_claim_has_a_known_check():
    from lib.claims import CHECKS
    for c in CLAIMS.values():
        assert c["check"] in CHECKS, c["id"]


def eta_table(slope_in_A):
    """eta(A, f) = c A^slope at three f, with 1 % errors."""
    rows = []
    for f in (50.0, 100.0, 200.0):
        for a in (14e-6, 26e-6, 58e-6):
            eta = 1e-4 * (a / 26e-6) ** slope_in_A * (100.0 / f)
            rows.append(dict(f_Hz=f, A_m=a, eta=eta, eta_err=0.01 * eta))
    return pd.DataFrame(rows)


def test_eta_falls_with_amplitude(tmp_path):
    write(tmp_path, "tables/fig3_eta_gamma.csv", eta_table(-2.0))
    assert verdict(tmp_path, "dem_eta_falls_with_amplitude") == HOLDS
    write(tmp_path, "tables/fig3_eta_gamma.csv", eta_table(+1.0))
    assert verdict(tmp_path, "dem_eta_falls_with_amplitude") == FAILS
    # A trend buried in the errors is not evidence either way.
    noisy = eta_table(-0.001)
    noisy["eta_err"] = noisy["eta"]
    write(tmp_path, "tables/fig3_eta_gamma.csv", noisy)
    assert verdict(tmp_path, "dem_eta_falls_with_amplitude") == INSUFFICIENT


def test_K_weak_in_pressure(tmp_path):
    def table(p_exponent):
        return pd.DataFrame([dict(A_m=a, p_Pa=p, K=1e-7 * (a / 26e-6) ** 2 * (p / 92) ** p_exponent)
                             for a in (6e-6, 26e-6, 58e-6) for p in (31.0, 92.0, 308.0, 924.0)])
    write(tmp_path, "tables/fig5_K_pressure.csv", table(-0.1))
    assert verdict(tmp_path, "dem_K_weak_in_pressure") == HOLDS
    write(tmp_path, "tables/fig5_K_pressure.csv", table(-1.5))
    assert verdict(tmp_path, "dem_K_weak_in_pressure") == FAILS


def test_eta_power_law_exponent_range(tmp_path):
    def fit(alpha, err, n=10):
        return pd.DataFrame([dict(variable="K", alpha=alpha, alpha_err=err, n_points=n),
                             dict(variable="Kbar", alpha=alpha, alpha_err=err, n_points=n)])
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.7, 0.05))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == HOLDS
    write(tmp_path, "tables/eta_K_fit.csv", fit(-0.8, 0.05))
    assert verdict(tmp_path, "dem_eta_power_law_in_Kbar") == FAILS
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.7, 0.05, n=2))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == INSUFFICIENT


def test_wall_power_grows_with_gamma(tmp_path):
    gamma = np.array([0.2, 1.0, 5.0, 25.0])
    good = pd.DataFrame(dict(A_m=26e-6, Gamma=gamma, w_d_over_K=10 * gamma, w_d_over_K_err=0.1))
    write(tmp_path, "tables/fig6_wall_power.csv", good)
    assert verdict(tmp_path, "dem_wall_power_over_K_grows_with_gamma") == HOLDS
    bad = good.assign(w_d_over_K=[1.0, 50.0, 20.0, 80.0])
    write(tmp_path, "tables/fig6_wall_power.csv", bad)
    assert verdict(tmp_path, "dem_wall_power_over_K_grows_with_gamma") == FAILS
