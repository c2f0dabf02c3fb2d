"""Claims as the seed states them: eta ~ K^alpha over Figure 3's points (eta with the vane, K
without), eta ~ Kbar^alpha on Figure 4's branch Gamma >= Gamma_m, the two-block minimum under
both readings of Gamma, an explanation of every verdict, and the figures' fit lines and marks
for lower error bars a log axis cannot show."""
import json
import subprocess
import sys

import matplotlib
import numpy as np
import pandas as pd
import yaml

from conftest import REPO
from lib.claims import FAILS, HOLDS, INSUFFICIENT, evaluate
from lib.errorbar_marks import clipped_lower, mark_clipped

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend first: no display here)

SCRIPTS = REPO / "workflow" / "scripts"
CLAIMS = {c["id"]: c for c in yaml.safe_load(open(REPO / "reference" / "claims.yaml"))["claims"]}


def run_claim(tmp_path, claim_id):
    return evaluate([CLAIMS[claim_id]], str(tmp_path)).iloc[0]


def mu_curves(gamma_min):
    gamma = np.logspace(-3, 2, 51)
    return pd.DataFrame(dict(A=0.03, F_P=0.01, Gamma=gamma,
                             mu=1 - 0.5 * np.exp(-np.log(gamma / gamma_min) ** 2)))


def test_two_readings_of_gamma_tell_apart_minima_between_them(tmp_path):
    # A minimum at A f^2 / F_P = 0.1 is below 1 as printed but at (2 pi)^2 0.1 = 3.9 with the
    # angular frequency: only the angular reading holds, and each explanation says where.
    (tmp_path / "twoblock").mkdir()
    mu_curves(0.1).to_csv(tmp_path / "twoblock" / "fig7.csv", index=False)
    plain = run_claim(tmp_path, "twoblock_mu_minimum_beyond_gamma_1")
    angular = run_claim(tmp_path, "twoblock_mu_minimum_beyond_gamma_1_angular")
    assert plain.verdict == FAILS and angular.verdict == HOLDS
    assert "0.1" in plain.measured and "3.9" in angular.measured
    assert "0 of 1" in plain.explanation and "1 of 1" in angular.explanation
    # Beyond 1 as printed: both readings hold.
    mu_curves(3.0).to_csv(tmp_path / "twoblock" / "fig7.csv", index=False)
    assert run_claim(tmp_path, "twoblock_mu_minimum_beyond_gamma_1").verdict == HOLDS
    assert run_claim(tmp_path, "twoblock_mu_minimum_beyond_gamma_1_angular").verdict == HOLDS


def test_every_claim_gets_an_explanation(tmp_path):
    table = evaluate(list(CLAIMS.values()), str(tmp_path))
    assert list(table.columns)[-1] == "explanation"
    assert (table["verdict"] == INSUFFICIENT).all()
    assert table["explanation"].str.contains("produced no").all()


def test_monotonic_explanation_names_the_step_against_the_trend(tmp_path):
    a = np.array([14e-6, 26e-6, 58e-6])
    df = pd.DataFrame(dict(f_Hz=100.0, A_m=a, eta=[1e-4, 3e-4, 1e-5], eta_err=1e-5))
    (tmp_path / "tables").mkdir()
    df.to_csv(tmp_path / "tables" / "fig3_eta_gamma.csv", index=False)
    r = run_claim(tmp_path, "dem_eta_falls_with_amplitude")
    assert r.verdict == FAILS
    # The rise 1e-4 -> 3e-4 with errors 1e-5 each is 2e-4 / (sqrt(2) 1e-5) = 14.1 s.e.
    assert "14.1 s.e." in r.explanation, r.explanation


def fig3_tables(tmp_path, alpha):
    """Vane table whose eta follows the no-vane K with exponent alpha, while the vane runs' own
    K is scrambled: a fit that used the vane K would not find alpha."""
    rng = np.random.default_rng(3)
    rows_v, rows_n = [], []
    for a in (14.0, 26.0, 58.0):
        for f in (30.0, 50.0, 100.0, 200.0, 400.0, 700.0, 1000.0):
            gamma = (2 * np.pi * f) ** 2 * a * 1e-6 / 9.81
            k = 1e-9 * a * np.exp(-np.log(gamma / 5) ** 2 / 4)
            base = dict(study="t", A_um=a, A_m=a * 1e-6, f_Hz=f, p_Pa=92.0, Gamma=gamma,
                        n_seeds=1, Kp=2.3e-6)
            eta = 1e-6 * (k / 1e-8) ** alpha
            rows_v.append(dict(base, variant="vane", eta=eta, eta_err=0.05 * eta,
                               K=k * rng.uniform(0.1, 10), K_err=0.05 * k, Kbar=k / 2.3e-6,
                               Kbar_err=0.05 * k / 2.3e-6))
            rows_n.append(dict(base, variant="novane", K=k, K_err=0.05 * k))
    (tmp_path / "tables").mkdir(exist_ok=True)
    pd.DataFrame(rows_v).to_csv(tmp_path / "tables" / "fig3_eta_gamma.csv", index=False)
    pd.DataFrame(rows_v).to_csv(tmp_path / "tables" / "fig4_eta_pressure.csv", index=False)
    pd.DataFrame(rows_n).to_csv(tmp_path / "tables" / "fig3_K_gamma.csv", index=False)


def test_eta_K_fit_uses_the_no_vane_K_of_every_figure3_point(tmp_path):
    fig3_tables(tmp_path, -1.8)
    t = tmp_path / "tables"
    subprocess.run([sys.executable, str(SCRIPTS / "dem_eta_analysis.py"), "--table",
                    str(t / "fig4_eta_pressure.csv"), "--fig3-eta", str(t / "fig3_eta_gamma.csv"),
                    "--fig3-K", str(t / "fig3_K_gamma.csv"), "--eta-min", str(t / "m.csv"),
                    "--collapse", str(t / "c.csv"), "--fit", str(t / "eta_K_fit.csv")],
                   check=True, capture_output=True, cwd=REPO)
    fit = pd.read_csv(t / "eta_K_fit.csv").set_index("variable")
    assert fit.loc["K", "n_points"] == 21
    # Exact power law: the fitted exponent is -1.8 up to round-off in the CSV (6 digits).
    assert abs(fit.loc["K", "alpha"] + 1.8) < 1e-5
    assert run_claim(tmp_path, "dem_eta_power_law_in_K").verdict == HOLDS
    fig3_tables(tmp_path, -1.0)
    subprocess.run([sys.executable, str(SCRIPTS / "dem_eta_analysis.py"), "--table",
                    str(t / "fig4_eta_pressure.csv"), "--fig3-eta", str(t / "fig3_eta_gamma.csv"),
                    "--fig3-K", str(t / "fig3_K_gamma.csv"), "--eta-min", str(t / "m.csv"),
                    "--collapse", str(t / "c.csv"), "--fit", str(t / "eta_K_fit.csv")],
                   check=True, capture_output=True, cwd=REPO)
    r = run_claim(tmp_path, "dem_eta_power_law_in_K")
    assert r.verdict == FAILS and "above -1.5" in r.explanation, r.explanation


def test_fig3_draws_the_fit_and_records_it(tmp_path):
    fig3_tables(tmp_path, -1.8)
    t = tmp_path / "tables"
    subprocess.run([sys.executable, str(SCRIPTS / "dem_eta_analysis.py"), "--table",
                    str(t / "fig4_eta_pressure.csv"), "--fig3-eta", str(t / "fig3_eta_gamma.csv"),
                    "--fig3-K", str(t / "fig3_K_gamma.csv"), "--eta-min", str(t / "m.csv"),
                    "--collapse", str(t / "c.csv"), "--fit", str(t / "fit.csv")],
                   check=True, capture_output=True, cwd=REPO)
    r = subprocess.run([sys.executable, str(SCRIPTS / "fig3_eta_gamma.py"), "--eta",
                        str(t / "fig3_eta_gamma.csv"), "--K", str(t / "fig3_K_gamma.csv"),
                        "--fit", str(t / "fit.csv"), "--experiment", str(tmp_path / "none.csv"),
                        "--out", str(tmp_path / "fig3"), "--scale", "test"],
                       capture_output=True, text=True, cwd=REPO)
    assert r.returncode == 0, r.stderr
    side = json.loads((tmp_path / "fig3.json").read_text())
    assert any("fit.csv" in str(x) for x in json.dumps(side).split('"'))


def test_lower_bars_off_a_log_axis_are_marked():
    y = np.array([1.0, 1.0, 1.0])
    err = np.array([0.5, 1.0, 2.0])   # lower ends 0.5, 0, -1
    assert list(clipped_lower(y, err, bottom=0.1)) == [False, True, True]
    assert list(clipped_lower(y, np.vstack([err, err]), bottom=0.6)) == [True, True, True]
    fig, ax = plt.subplots()
    ax.set_yscale("log")
    ax.errorbar([1, 2, 3], y, yerr=err)
    ax.set_ylim(0.1, 10)
    assert mark_clipped(ax, [([1, 2, 3], y, err, "C0")]) == 2
    assert ax.get_ylim() == (0.1, 10)  # the marks do not move the axis
    plt.close(fig)
