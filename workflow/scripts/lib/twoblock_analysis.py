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


def decreasing_branch(a, mu, level=0.99):
    """The part of one mu_min(A) curve from the last point before it first drops below `level`
    (the plateau mu_min = 1 collapses on any variable; docs/twoblock.md, decreasing branch).
    The whole curve when it never drops."""
    a = np.asarray(a, dtype=float)
    mu = np.asarray(mu, dtype=float)
    order = np.argsort(a)
    a, mu = a[order], mu[order]
    below = np.flatnonzero(mu < level)
    start = max(int(below[0]) - 1, 0) if below.size else 0
    return a[start:], mu[start:]


def _spread_at(curves, n):
    return collapse_spread([(a ** n / fp, mu) for a, fp, mu in curves])[0]


def _jackknife_spread(curves, n):
    """Delete-one jackknife standard error of the spread at exponent n: each point of each curve
    left out in turn (a curve keeps at least two points)."""
    values = []
    for k, (a, fp, mu) in enumerate(curves):
        if a.size <= 2:
            continue
        for i in range(a.size):
            keep = np.arange(a.size) != i
            rest = curves[:k] + [(a[keep], fp, mu[keep])] + curves[k + 1:]
            values.append(_spread_at(rest, n))
    v = np.array([x for x in values if math.isfinite(x)])
    if v.size < 2:
        return math.nan
    return float(math.sqrt((v.size - 1) / v.size * np.sum((v - v.mean()) ** 2)))


def collapse_exponent_scan(df, n_grid=None, level=0.99):
    """Which n collapses the mu_min(A) curves (one per F_P) best over A^n / F_P.

    The spread (collapse_spread) of the curves' decreasing branches is computed on a grid of n;
    the best n is the grid minimum, its uncertainty the interval of n, around it, where the
    spread stays within one jackknife standard error of the minimum spread (where the spread
    rises by its own error). Returns a dict: n_best, n_lo, n_hi, spread_min, spread_err,
    spread_at (function of n) and n_curves; n_best nan with fewer than two curves or no overlap.
    """
    ns = np.round(np.arange(0.5, 3.0001, 0.01), 2) if n_grid is None else np.asarray(n_grid)
    curves = []
    for fp, g in df.groupby("F_P", sort=True):
        a, mu = decreasing_branch(g["A"], g["mu_min"], level)
        curves.append((a, float(fp), mu))
    spreads = np.array([_spread_at(curves, n) for n in ns]) if len(curves) >= 2 \
        else np.full(len(ns), math.nan)
    out = {"n_curves": len(curves), "spread_at": lambda n: _spread_at(curves, n)}
    if not np.any(np.isfinite(spreads)):
        return dict(out, n_best=math.nan, n_lo=math.nan, n_hi=math.nan, spread_min=math.nan,
                    spread_err=math.nan)
    i = int(np.nanargmin(spreads))
    err = _jackknife_spread(curves, ns[i])
    limit = spreads[i] + (err if math.isfinite(err) else 0.0)
    lo = hi = i
    while lo > 0 and spreads[lo - 1] <= limit:
        lo -= 1
    while hi < len(ns) - 1 and spreads[hi + 1] <= limit:
        hi += 1
    return dict(out, n_best=float(ns[i]), n_lo=float(ns[lo]), n_hi=float(ns[hi]),
                spread_min=float(spreads[i]), spread_err=err)
