"""Analysis of the Figure 3 and 4 tables: eta_min and Gamma_m per (A, p), how eta_min collapses
on A/p and A^2/p, and the exponents alpha of the seed's power laws, each as the seed states it:

  variable K      eta ~ K^alpha over every (A, f) point of Figure 3, eta from the vane runs
                  (fig3_eta_gamma) and K from the runs without the vane (fig3_K_gamma) at the
                  same (A, f, p) (Fig. 3(d): "the decreasing trend ... we measured K in
                  simulations without the rotating blade");
  variable Kbar   eta ~ Kbar^alpha on the branch Gamma >= Gamma_m of every (A, p) curve of
                  Figure 4 (Fig. 4(d)), Kbar = K / (p pi r^3) from the same vane runs;
  variable K_branch  for comparison: eta ~ K^alpha on that branch (the same vane runs).

  dem_eta_analysis.py --table fig4_eta_pressure.csv [--fig3-eta fig3_eta_gamma.csv
      --fig3-K fig3_K_gamma.csv] --eta-min OUT1.csv --collapse OUT2.csv --fit OUT3.csv

Without the Figure 3 tables the K row is a fit over no points (insufficient data).
"""
import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from dem_analysis import eta_min_collapse, eta_min_table, power_law_fit  # noqa: E402
from wfio import write_csv_atomic  # noqa: E402


def fluid_branch(df, minima):
    """Rows of df with Gamma >= Gamma_m of their own (A, p) curve."""
    gm = {(r["A_m"], r["p_Pa"]): r["Gamma_m"] for r in minima}
    keep = [row.Gamma >= gm.get((row.A_m, row.p_Pa), np.inf) for row in df.itertuples()]
    return df[np.array(keep, dtype=bool)]


def fig3_pairs(eta_table, k_table):
    """eta of the vane runs beside K of the no-vane runs at the same (A, f, p)."""
    key = ["A_m", "f_Hz", "p_Pa"]
    eta = eta_table[key + ["Gamma", "eta", "eta_err"]]
    k = k_table[key + ["K", "K_err"]]
    return eta.merge(k, on=key, how="inner").sort_values(key).reset_index(drop=True)


def fit_row(variable, x, y, y_err, selection):
    x = np.asarray(x, dtype=float)
    if len(np.unique(x[np.isfinite(x) & (x > 0)])) < 2:
        # One x value (or none): no slope to fit.
        alpha, err, c, n = np.nan, np.nan, np.nan, int(np.sum(np.isfinite(x) & (x > 0)))
    else:
        alpha, err, c, n = power_law_fit(x, y, y_err)
    return {"variable": variable, "alpha": alpha, "alpha_err": err, "prefactor": c,
            "n_points": n, "x_min": float(np.nanmin(x)) if len(x) else np.nan,
            "x_max": float(np.nanmax(x)) if len(x) else np.nan, "selection": selection}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--table", required=True)
    ap.add_argument("--eta-min", required=True)
    ap.add_argument("--collapse", required=True)
    ap.add_argument("--fit", required=True)
    ap.add_argument("--fig3-eta", help="fig3_eta_gamma.csv (vane runs)")
    ap.add_argument("--fig3-K", help="fig3_K_gamma.csv (no-vane runs)")
    a = ap.parse_args()
    df = pd.read_csv(a.table)
    minima = eta_min_table(df)
    write_csv_atomic(pd.DataFrame(minima), a.eta_min, float_format="%.8g")
    write_csv_atomic(pd.DataFrame(eta_min_collapse(minima)), a.collapse, float_format="%.6g")
    branch = fluid_branch(df, minima)
    if a.fig3_eta and a.fig3_K:
        pairs = fig3_pairs(pd.read_csv(a.fig3_eta), pd.read_csv(a.fig3_K))
    else:
        pairs = pd.DataFrame(columns=["K", "eta", "eta_err"], dtype=float)
    rows = [fit_row("K", pairs["K"], pairs["eta"], pairs["eta_err"],
                    "Figure 3: every (A, f); eta with vane, K without"),
            fit_row("Kbar", branch["Kbar"], branch["eta"], branch["eta_err"],
                    "Figure 4: Gamma >= Gamma_m of each (A, p)"),
            fit_row("K_branch", branch["K"], branch["eta"], branch["eta_err"],
                    "Figure 4: Gamma >= Gamma_m of each (A, p); K with vane")]
    fit = pd.DataFrame(rows)
    write_csv_atomic(fit, a.fit, float_format="%.6g")
    print(fit.to_string(index=False))


if __name__ == "__main__":
    main()
