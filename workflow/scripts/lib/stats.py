"""Statistics and curve analysis shared by the DEM and two-block analyses (pure functions;
tests/workflow/test_dem_analysis.py and test_twoblock_analysis.py test them).

Block standard errors of correlated series, means over independent seeds, power-law fits in
log-log, and the extremum of a sampled curve with its parabolic refinement."""
import math

import numpy as np


def block_mean_stderr(values, blocks=16):
    """Mean and standard error of a correlated series from `blocks` contiguous block means (the
    same estimator vibro uses for its /summary). Fewer than 2 * blocks samples: nan error."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return math.nan, math.nan
    mean = float(v.mean())
    if v.size < 2 * blocks:
        return mean, math.nan
    means = np.array([b.mean() for b in np.array_split(v, blocks)])
    return mean, float(means.std(ddof=1) / math.sqrt(blocks))


def mean_over_seeds(values, errors):
    """Mean of one quantity over independent runs and its uncertainty: the standard error of
    the runs' spread with two runs or more, the single run's own error otherwise."""
    v = np.asarray(values, dtype=float)
    e = np.asarray(errors, dtype=float)
    if v.size == 0:
        return math.nan, math.nan
    if v.size == 1:
        return float(v[0]), float(e[0])
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(v.size))


def power_law_fit(x, y, y_err=None):
    """Fit y = c x^alpha by least squares in log-log (weighted by the relative errors of y when
    given). Returns (alpha, alpha_stderr, c, n). The stderr comes from the fit's covariance,
    scaled by the residuals (it does not trust the given errors' absolute size)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    w = None
    if y_err is not None:
        rel = np.asarray(y_err, dtype=float) / np.where(y > 0, y, np.nan)
        ok &= np.isfinite(rel) & (rel > 0)
        w = 1.0 / rel[ok]
    n = int(ok.sum())
    if n < 3:
        return math.nan, math.nan, math.nan, n
    coef, cov = np.polyfit(np.log(x[ok]), np.log(y[ok]), 1, w=w, cov=True)
    return float(coef[0]), float(math.sqrt(cov[0, 0])), float(math.exp(coef[1])), n


def curve_extremum(x, y, kind="min", log_x=True):
    """Location and value of the extremum of a sampled curve y(x).

    The grid extremum is refined with the parabola through it and its two neighbours (in log x
    when `log_x`), so a curve that is a parabola in log x near its extremum is located exactly.
    At the first or last grid point no refinement is done. Returns (x_ext, y_ext, at_edge).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if x.size == 0:
        return math.nan, math.nan, True
    order = np.argsort(x)
    x, y = x[order], y[order]
    sign = 1.0 if kind == "min" else -1.0
    i = int(np.argmin(sign * y))
    if i == 0 or i == x.size - 1:
        return float(x[i]), float(y[i]), True
    u = np.log(x[i - 1:i + 2]) if log_x else x[i - 1:i + 2]
    v = y[i - 1:i + 2]
    a, b, c = np.polyfit(u, v, 2)
    if sign * a <= 0:  # flat or wrong curvature (e.g. a plateau at mu = 1): keep the grid point
        return float(x[i]), float(y[i]), False
    u0 = -b / (2 * a)
    u0 = min(max(u0, u[0]), u[2])
    y0 = float(np.polyval([a, b, c], u0))
    return float(math.exp(u0) if log_x else u0), y0, False


def usable_curves(curves):
    """The curves (x, y) with at least two finite points at x > 0, each sorted by x."""
    usable = []
    for x, y in curves:
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        ok = np.isfinite(x) & np.isfinite(y) & (x > 0)
        if ok.sum() >= 2:
            order = np.argsort(x[ok])
            usable.append((x[ok][order], y[ok][order]))
    return usable


def truncated_block_stats(x, blocks):
    """Mean and block standard error of a series cut to a whole number of equal blocks (the
    last len(x) % blocks samples dropped from the blocks, not from the mean); the estimator of
    rheometer_crosscheck.py's committed results, which differs from block_mean_stderr's
    np.array_split blocks and so is kept apart."""
    x = np.asarray(x, float)
    n = len(x) // blocks
    means = x[: n * blocks].reshape(blocks, n).mean(axis=1)
    return float(x.mean()), float(means.std(ddof=1) / math.sqrt(blocks))
