"""Figure-side analysis of `vibro twoblock` output (pure functions; tests/workflow tests them).

Nothing here integrates the model: it reads the CSV columns documented in docs/twoblock.md.
"""
import math

import numpy as np

from .stats import curve_extremum, usable_curves


def mu_min_from_sweep(df):
    """Per (A, F_P) curve of a sweep-mode table: the minimum of <mu> over Gamma.

    Returns a list of dicts with A, F_P, Gamma_min, mu_min, at_edge. A curve whose minimum is
    an irregular point is not refined (its neighbours carry statistical noise).
    """
    rows = []
    for (a, fp), g in df.groupby(["A", "F_P"], sort=True):
        g = g.sort_values("Gamma")
        i = int(np.argmin(g["mu"].to_numpy()))
        irregular = str(g["regime"].iloc[i]) == "irregular" if "regime" in g else False
        if irregular:
            gm, mm = float(g["Gamma"].iloc[i]), float(g["mu"].iloc[i])
            edge = i in (0, len(g) - 1)
        else:
            gm, mm, edge = curve_extremum(g["Gamma"], g["mu"], kind="min")
        rows.append({"A": float(a), "F_P": float(fp), "Gamma_min": gm, "mu_min": mm,
                     "at_edge": bool(edge), "irregular": bool(irregular)})
    return rows


def collapse_spread(curves, n_grid=200):
    """How well several curves y_k(x) fall on one: the mean, over a log-spaced grid on the
    range all curves share, of (max_k y_k - min_k y_k), each curve linearly interpolated in
    log x. 0 means a perfect collapse. Returns (spread, x_lo, x_hi); spread is nan when fewer
    than two curves have data or when their x ranges do not overlap.
    """
    usable = usable_curves(curves)
    if len(usable) < 2:
        return math.nan, math.nan, math.nan
    lo = max(c[0][0] for c in usable)
    hi = min(c[0][-1] for c in usable)
    if not hi > lo:
        return math.nan, lo, hi
    grid = np.linspace(math.log(lo), math.log(hi), n_grid)
    values = np.array([np.interp(grid, np.log(x), y) for x, y in usable])
    return float(np.mean(values.max(axis=0) - values.min(axis=0))), float(lo), float(hi)


# Collapse variables for mu_min(A, F_P): name -> (label for plots, function of A and F_P).
COLLAPSE_VARIABLES = {
    "A/F_P": (r"$A/F_P$", lambda a, fp: a / fp),
    "A^1.5/F_P": (r"$A^{3/2}/F_P$", lambda a, fp: a ** 1.5 / fp),
    "A^2/F_P": (r"$A^2/F_P$", lambda a, fp: a ** 2 / fp),
}


def collapse_table(df, model):
    """Spread of mu_min(A) curves (one per F_P) against each collapse variable."""
    rows = []
    for name, (_, fn) in COLLAPSE_VARIABLES.items():
        curves = [(fn(g["A"].to_numpy(), fp), g["mu_min"].to_numpy())
                  for fp, g in df.groupby("F_P", sort=True)]
        spread, lo, hi = collapse_spread(curves)
        rows.append({"model": model, "variable": name, "spread": spread, "x_lo": lo,
                     "x_hi": hi, "n_curves": len(curves)})
    return rows
