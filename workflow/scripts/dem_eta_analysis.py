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

import pandas as pd

from lib.dem_analysis import eta_min_collapse, eta_min_table, fig3_pairs, fit_row, fluid_branch
from lib.wfio import write_csv_atomic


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
