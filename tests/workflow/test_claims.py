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


def test_hooke_collapse_claim(tmp_path):
    def table(hooke_a):
        return pd.DataFrame([dict(model="hooke", variable="A/F_P", spread=hooke_a)])
    write(tmp_path, "twoblock/fig8_collapse.csv", table(0.01))
    assert verdict(tmp_path, "twoblock_hooke_collapse_a_over_fp") == HOLDS
    write(tmp_path, "twoblock/fig8_collapse.csv", table(0.2))
    assert verdict(tmp_path, "twoblock_hooke_collapse_a_over_fp") == FAILS


def mu_min_table(n_true):
    """mu_min(A, F_P) = min(1, (A^n / F_P / x0)^-0.25): exactly collapsed over A^n_true / F_P."""
    rows = []
    for fp, x0 in ((0.1, 1e-7), (0.001, 1e-7)):
        for a in np.logspace(-4, 0, 17):
            rows.append(dict(A=a, F_P=fp, mu_min=min(1.0, (a ** n_true / fp / x0) ** -0.25)))
    return pd.DataFrame(rows)


def test_hertz_collapse_asks_whether_two_is_the_best_exponent(tmp_path):
    # The rule changed on purpose (issue 21.3): not "A^2 beats A^1" on fig8_collapse.csv but
    # "n = 2 lies in the best n's interval" on fig8_hertz.csv.
    write(tmp_path, "twoblock/fig8_hertz.csv", mu_min_table(2.0))
    r = evaluate([CLAIMS["twoblock_hertz_collapse_a2_over_fp"]], str(tmp_path)).iloc[0]
    assert r.verdict == HOLDS, r.explanation
    assert "best n = 2" in r.measured
    # Curves that collapse over A^1.4 / F_P (the Hertz model's n_eff): 2 is outside.
    write(tmp_path, "twoblock/fig8_hertz.csv", mu_min_table(1.4))
    r = evaluate([CLAIMS["twoblock_hertz_collapse_a2_over_fp"]], str(tmp_path)).iloc[0]
    assert r.verdict == FAILS, r.explanation
    assert "best n = 1.4" in r.measured
    # One curve only: nothing to collapse.
    write(tmp_path, "twoblock/fig8_hertz.csv", mu_min_table(2.0).query("F_P == 0.1"))
    assert verdict(tmp_path, "twoblock_hertz_collapse_a2_over_fp") == INSUFFICIENT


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


def test_K_weak_in_pressure_against_its_f_variation(tmp_path):
    # As the seed compares it (issue 21.3): K over p (Figure 5's table) against K over f
    # (Figure 1's table) at the same amplitudes; the rule changed on purpose from "p against A".
    amps = (6e-6, 26e-6, 58e-6)
    fig1 = pd.DataFrame([dict(A_m=a, f_Hz=f, p_Pa=92.0, K=1e-7 * (a / 26e-6) * (f / 100) ** -1.5)
                         for a in amps for f in (30.0, 100.0, 400.0, 1000.0)])
    write(tmp_path, "tables/fig1_K_map.csv", fig1)   # 1.5 x 1.52 = 2.28 decades over f

    def table(p_exponent):
        return pd.DataFrame([dict(A_m=a, f_Hz=400.0, p_Pa=p,
                                  K=1e-7 * (a / 26e-6) * (p / 92) ** p_exponent)
                             for a in amps for p in (31.0, 92.0, 308.0, 924.0)])
    write(tmp_path, "tables/fig5_K_pressure.csv", table(-0.1))   # 0.15 decades: ratio 0.06
    assert verdict(tmp_path, "dem_K_weak_in_pressure") == HOLDS
    write(tmp_path, "tables/fig5_K_pressure.csv", table(-0.6))   # 0.89 decades: ratio 0.39
    assert verdict(tmp_path, "dem_K_weak_in_pressure") == HOLDS
    write(tmp_path, "tables/fig5_K_pressure.csv", table(-1.0))   # 1.47 decades: ratio 0.65
    assert verdict(tmp_path, "dem_K_weak_in_pressure") == FAILS
    os.remove(tmp_path / "tables" / "fig1_K_map.csv")
    assert verdict(tmp_path, "dem_K_weak_in_pressure") == INSUFFICIENT


def test_eta_power_law_exponent_range(tmp_path):
    # One rule (issue 21.3): both the weighted and the unweighted fit must reach [-2, -1.5]
    # within 2 of their own s.e.
    def fit(alpha, err, alpha_u=None, err_u=None, n=10):
        u = {} if alpha_u is False else dict(
            alpha_unweighted=alpha if alpha_u is None else alpha_u,
            alpha_unweighted_err=err if err_u is None else err_u)
        return pd.DataFrame([dict(variable=v, alpha=alpha, alpha_err=err, n_points=n, **u)
                             for v in ("K", "Kbar")])
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.7, 0.05))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == HOLDS
    assert verdict(tmp_path, "dem_eta_power_law_in_Kbar") == HOLDS
    write(tmp_path, "tables/eta_K_fit.csv", fit(-0.8, 0.05))
    assert verdict(tmp_path, "dem_eta_power_law_in_Kbar") == FAILS
    # The committed quick-scale Figure 3(d) case: weighted -1.10 +- 0.14 (2.9 s.e. above -1.5),
    # unweighted -1.34 +- 0.11 (inside 2 s.e.): the weighting must not decide, so it fails.
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.10, 0.14, -1.34, 0.11))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == FAILS
    # and the other way round
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.6, 0.05, -0.9, 0.1))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == FAILS
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.7, 0.05, n=2))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == INSUFFICIENT
    # A table from before the unweighted fit: insufficient, not judged on one weighting.
    write(tmp_path, "tables/eta_K_fit.csv", fit(-1.7, 0.05, alpha_u=False))
    assert verdict(tmp_path, "dem_eta_power_law_in_K") == INSUFFICIENT


def test_angular_reading_counts_only_curves_that_dip(tmp_path):
    gamma = np.logspace(-3, 2, 51)
    dipping = pd.DataFrame(dict(A=0.03, F_P=0.01, Gamma=gamma,
                                mu=1 - 0.5 * np.exp(-np.log(gamma / 0.1) ** 2)))
    # A flat curve: mu = 1 to round-off, its "minimum" at a small Gamma.
    flat = pd.DataFrame(dict(A=0.03, F_P=0.1, Gamma=gamma,
                             mu=1 + 1e-15 * np.cos(7 * np.arange(gamma.size))))
    write(tmp_path, "twoblock/fig7.csv", pd.concat([dipping, flat]))
    r = evaluate([CLAIMS["twoblock_mu_minimum_beyond_gamma_1_angular"]], str(tmp_path)).iloc[0]
    assert r.verdict == HOLDS, r.explanation
    assert "1 curve(s) that do not dip below 0.99 not counted" in r.explanation
    # Without the rule the flat curve's round-off minimum would fail the claim.
    rule = {k: v for k, v in CLAIMS["twoblock_mu_minimum_beyond_gamma_1_angular"].items()
            if k != "dip_below"}
    assert evaluate([rule], str(tmp_path))["verdict"].iloc[0] == FAILS
    # A dipping curve with its minimum below 1 in the angular reading still fails it.
    low = dipping.assign(mu=1 - 0.5 * np.exp(-np.log(gamma / 0.01) ** 2))
    write(tmp_path, "twoblock/fig7.csv", pd.concat([low, flat]))
    assert verdict(tmp_path, "twoblock_mu_minimum_beyond_gamma_1_angular") == FAILS
    write(tmp_path, "twoblock/fig7.csv", flat)
    assert verdict(tmp_path, "twoblock_mu_minimum_beyond_gamma_1_angular") == INSUFFICIENT


def wall_power_table(trend_at_large_f, recorded=True, column=True):
    """A Fig. 6 table; `recorded` False: runs without /observables/wall_power_grains (w_d nan),
    `column` False: a table from before the seed's w_d (no column at all)."""
    f = np.array([30.0, 50.0, 100.0, 200.0, 400.0, 700.0, 1000.0])
    w = np.where(f <= 400, f, 400 * (f / 400) ** trend_at_large_f) * 1e-6
    if not recorded:
        w = np.full_like(f, np.nan)
    df = pd.DataFrame(dict(A_m=26e-6, f_Hz=f, Gamma=f, w_d_over_K=f, w_d_over_K_err=0.1))
    if column:
        df["w_d"] = w
        df["w_d_err"] = 0.01 * w
    return df


def test_wall_power_inset_decreasing_at_large_f(tmp_path):
    write(tmp_path, "tables/fig6_wall_power.csv", wall_power_table(-1.0))
    assert verdict(tmp_path, "dem_wall_power_decreasing_at_large_f") == HOLDS
    write(tmp_path, "tables/fig6_wall_power.csv", wall_power_table(+1.0))
    assert verdict(tmp_path, "dem_wall_power_decreasing_at_large_f") == FAILS
    # Runs that do not record the seed's w_d, and tables from before it: "no data".
    for table in (wall_power_table(-1.0, recorded=False), wall_power_table(-1.0, column=False)):
        write(tmp_path, "tables/fig6_wall_power.csv", table)
        r = evaluate([CLAIMS["dem_wall_power_decreasing_at_large_f"]], str(tmp_path)).iloc[0]
        assert r.verdict == INSUFFICIENT and "no data" in r.measured


def branch_table(decades, err=0.05):
    """eta(Gamma) per (A, p) falling to a minimum at the second frequency, then rising by
    `decades` decades to the last (six branch points)."""
    rows = []
    f = np.array([30.0, 50.0, 100.0, 200.0, 400.0, 700.0, 1000.0])
    for a in (14e-6, 58e-6):
        for p in (31.0, 924.0):
            gamma = (2 * np.pi * f) ** 2 * a / 9.81
            u = np.log10(gamma / gamma[1])
            eta = 1e-5 * 10 ** np.where(u < 0, -3 * u, decades * u / u[-1])
            rows += [dict(A_m=a, p_Pa=p, f_Hz=ff, Gamma=g, eta=e, eta_err=err * e)
                     for ff, g, e in zip(f, gamma, eta)]
    return pd.DataFrame(rows)


def test_eta_spans_orders_of_magnitude_on_the_branch(tmp_path):
    write(tmp_path, "tables/fig4_eta_pressure.csv", branch_table(3.0))
    assert verdict(tmp_path, "dem_eta_branch_spans_decades") == HOLDS
    write(tmp_path, "tables/fig4_eta_pressure.csv", branch_table(0.5))
    assert verdict(tmp_path, "dem_eta_branch_spans_decades") == FAILS
    # 2.2 decades raw, but errors of 100 % eat the span: not resolved, fails.
    write(tmp_path, "tables/fig4_eta_pressure.csv", branch_table(2.2, err=1.0))
    assert verdict(tmp_path, "dem_eta_branch_spans_decades") == FAILS


def test_wall_power_grows_with_gamma(tmp_path):
    gamma = np.array([0.2, 1.0, 5.0, 25.0])
    good = pd.DataFrame(dict(A_m=26e-6, Gamma=gamma, w_d_over_K=10 * gamma, w_d_over_K_err=0.1))
    write(tmp_path, "tables/fig6_wall_power.csv", good)
    assert verdict(tmp_path, "dem_wall_power_over_K_grows_with_gamma") == HOLDS
    bad = good.assign(w_d_over_K=[1.0, 50.0, 20.0, 80.0])
    write(tmp_path, "tables/fig6_wall_power.csv", bad)
    assert verdict(tmp_path, "dem_wall_power_over_K_grows_with_gamma") == FAILS
