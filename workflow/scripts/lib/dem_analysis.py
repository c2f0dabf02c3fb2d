"""Analysis of the DEM tables (pure functions; tests/workflow/test_dem_analysis.py tests them).

Nothing here simulates: the inputs are the `/summary` attributes and `/observables` series that
`vibro dem` writes (docs/rheometer.md), collected into tables by dem_summarize.py.
"""
import math

import numpy as np

from .stats import curve_extremum, power_law_fit, usable_curves


def eta_minimum(gamma, eta):
    """Gamma_m and eta_min of one eta(Gamma) curve: the parabola in (log Gamma, log eta) through
    the grid minimum and its neighbours (eta spans decades, so its logarithm is the smooth
    variable). Returns (Gamma_m, eta_min, at_edge)."""
    eta = np.asarray(eta, dtype=float)
    log_eta = np.log(np.where(eta > 0, eta, np.nan))
    gm, lm, edge = curve_extremum(gamma, log_eta, kind="min", log_x=True)
    return gm, float(math.exp(lm)) if math.isfinite(lm) else math.nan, edge


def eta_min_table(df, group=("A_m", "p_Pa")):
    """Per (A, p) curve of a mean table: Gamma_m, eta_min and whether it lies on the grid edge."""
    rows = []
    for (a, p), g in df.groupby(list(group), sort=True):
        gm, em, edge = eta_minimum(g["Gamma"], g["eta"])
        rows.append({"A_m": float(a), "p_Pa": float(p), "Gamma_m": gm, "eta_min": em,
                     "at_edge": bool(edge), "A2_over_p": float(a) ** 2 / float(p),
                     "A_over_p": float(a) / float(p), "n_points": len(g)})
    return rows


# Collapse variables of eta_min(A, p): name -> function of A [m] and p [Pa].
ETA_COLLAPSE_VARIABLES = {
    "A/p": lambda a, p: a / p,
    "A^2/p": lambda a, p: a ** 2 / p,
}


def pairwise_spread(curves, n_grid=100):
    """How far apart curves y_k(x) lie where they overlap: for every pair of curves whose x
    ranges overlap, the mean |y_i - y_j| on a log-spaced grid of the overlap (linear
    interpolation in log x), averaged over those pairs. Unlike a spread over the range all
    curves share, it works when the extreme curves do not overlap at all (A/p over p = 31 and
    924 Pa). Returns (spread, number of overlapping pairs, x_lo, x_hi of the union)."""
    usable = [(np.log(x), y) for x, y in usable_curves(curves)]
    diffs = []
    for i in range(len(usable)):
        for j in range(i + 1, len(usable)):
            (xi, yi), (xj, yj) = usable[i], usable[j]
            lo, hi = max(xi[0], xj[0]), min(xi[-1], xj[-1])
            if hi > lo:
                g = np.linspace(lo, hi, n_grid)
                diffs.append(float(np.mean(np.abs(np.interp(g, xi, yi) - np.interp(g, xj, yj)))))
    if not usable:
        return math.nan, 0, math.nan, math.nan
    x_lo = math.exp(min(u[0][0] for u in usable))
    x_hi = math.exp(max(u[0][-1] for u in usable))
    return (float(np.mean(diffs)) if diffs else math.nan), len(diffs), x_lo, x_hi


def eta_min_collapse(rows):
    """Spread of the log10 eta_min(A) curves, one per p, against each collapse variable
    (pairwise_spread, in decades of eta_min)."""
    out = []
    ps = sorted({r["p_Pa"] for r in rows})
    for name, fn in ETA_COLLAPSE_VARIABLES.items():
        curves = []
        for p in ps:
            rr = [r for r in rows if r["p_Pa"] == p and r["eta_min"] > 0]
            curves.append((np.array([fn(r["A_m"], p) for r in rr]),
                           np.log10([r["eta_min"] for r in rr])))
        spread, pairs, lo, hi = pairwise_spread(curves)
        out.append({"model": "dem", "variable": name, "spread": spread, "x_lo": lo, "x_hi": hi,
                    "n_curves": len(curves), "overlapping_pairs": pairs})
    return out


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
    """One row of eta_K_fit.csv: y = c x^alpha fitted weighted by the relative errors of y
    (alpha, alpha_err, prefactor: what the figures draw) and with equal weights
    (alpha_unweighted, alpha_unweighted_err, prefactor_unweighted), each error scaled by its
    own residuals; claims.power_law_both_fits judges the seed's range against both."""
    x = np.asarray(x, dtype=float)
    if len(np.unique(x[np.isfinite(x) & (x > 0)])) < 2:
        # One x value (or none): no slope to fit.
        alpha, err, c, n = np.nan, np.nan, np.nan, int(np.sum(np.isfinite(x) & (x > 0)))
        alpha_u, err_u, c_u = np.nan, np.nan, np.nan
    else:
        alpha, err, c, n = power_law_fit(x, y, y_err)
        alpha_u, err_u, c_u, _ = power_law_fit(x, y)
    return {"variable": variable, "alpha": alpha, "alpha_err": err, "prefactor": c,
            "n_points": n, "x_min": float(np.nanmin(x)) if len(x) else np.nan,
            "x_max": float(np.nanmax(x)) if len(x) else np.nan, "selection": selection,
            "alpha_unweighted": alpha_u, "alpha_unweighted_err": err_u,
            "prefactor_unweighted": c_u}
