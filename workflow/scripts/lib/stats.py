"""Statistics and curve analysis shared by the DEM and two-block analyses (pure functions;
tests/workflow/test_dem_analysis.py and test_twoblock_analysis.py test them).

Standard errors of correlated series from their autocorrelation (pymbar.timeseries; the engine's
16-block errors are kept for comparison), seeds combined with their in-run errors, power-law fits
in log-log, and the extremum of a sampled curve with its parabolic refinement. docs/statistics.md
says how each error is computed."""
import math
from collections import namedtuple

import numpy as np

SeriesMean = namedtuple("SeriesMean", "mean stderr g n_eff t_eq")
SeriesMean.__doc__ = """Mean of a correlated series, its standard error from the statistical
inefficiency g (stderr = s sqrt(g / N)), the number of effective samples N / g, and the index of
the first sample after the detected equilibration (0: equilibrated from the start)."""

# Longer series are averaged over consecutive groups of samples down to this many points before
# g is estimated: pymbar's direct estimator costs one pass per lag and the seed's 33 s windows
# hold 1.6e5 samples. The mean is the full series'; g is given in original samples.
MAX_ACF_POINTS = 20000
EQUILIBRATION_TRIALS = 25   # start points tried by the equilibration detection


def _pymbar():
    """pymbar.timeseries' (statistical inefficiency, equilibration detection, ParameterError),
    imported on first use so that the rest of this module needs no pymbar. pymbar 3 (Debian 12's
    python3-pymbar 3.1) names them in camelCase, pymbar 4 in snake_case."""
    try:
        import pymbar.timeseries as ts
    except ImportError as e:
        raise SystemExit(f"stats: the standard errors need pymbar (Debian: apt-get install "
                         f"python3-pymbar; docs/statistics.md): {e}")
    return (getattr(ts, "statistical_inefficiency", None) or ts.statisticalInefficiency,
            getattr(ts, "detect_equilibration", None) or ts.detectEquilibration,
            ts.ParameterError)


def _coarse(v, max_points):
    k = max(1, math.ceil(v.size / max_points))
    m = v.size // k
    return v[: m * k].reshape(m, k).mean(axis=1), k


def autocorrelated_mean(values, max_points=MAX_ACF_POINTS, equilibration=True):
    """SeriesMean of a stationary-looking series: mean over all samples; g from
    pymbar.timeseries' statistical inefficiency (the integrated autocorrelation summed up to its
    first zero crossing), stderr = s sqrt(g / N) with s the sample standard deviation; t_eq from
    pymbar's equilibration detection (the start that maximises N_eff), reported, not discarded.
    Fewer than 4 samples: nan error; a constant series: error 0, g = 1."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return SeriesMean(math.nan, math.nan, math.nan, 0.0, 0)
    mean = float(v.mean())
    if v.size < 4:
        return SeriesMean(mean, math.nan, math.nan, float(v.size), 0)
    if float(v.std()) == 0.0:
        return SeriesMean(mean, 0.0, 1.0, float(v.size), 0)
    inefficiency, detect_equilibration, parameter_error = _pymbar()
    c, k = _coarse(v, max_points)
    try:
        g = float(inefficiency(c))
    except parameter_error:    # a coarse series that came out constant
        g = 1.0
    n_eff = c.size / g
    stderr = float(c.std(ddof=1) * math.sqrt(g / c.size))
    t_eq = 0
    if equilibration:
        t_c = detect_equilibration(c, fast=True, nskip=max(1, c.size // EQUILIBRATION_TRIALS))[0]
        t_eq = int(t_c) * k
    return SeriesMean(mean, stderr, g * k, float(n_eff), t_eq)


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


def combine_seeds(values, errors):
    """One point from independent runs (seeds) with in-run standard errors: the
    inverse-variance weighted mean, its internal standard error 1 / sqrt(sum w), and the Birge
    ratio R = sqrt(sum ((x_i - mean) / e_i)^2 / (n - 1)) (1 when the in-run errors explain the
    seeds' spread). The returned error is the internal one times max(1, R) (the PDG scale
    factor), so a spread larger than the in-run errors widens it and a smaller one does not
    narrow it. Runs without a finite positive error are left out; one run: its own value and
    error, R nan. Returns (mean, stderr, stderr_internal, R, n)."""
    v = np.asarray(values, dtype=float)
    e = np.asarray(errors, dtype=float)
    ok = np.isfinite(v) & np.isfinite(e) & (e > 0)
    v, e = v[ok], e[ok]
    n = int(v.size)
    if n == 0:
        return math.nan, math.nan, math.nan, math.nan, 0
    w = 1.0 / e ** 2
    mean = float(np.sum(w * v) / np.sum(w))
    internal = float(1.0 / math.sqrt(np.sum(w)))
    if n == 1:
        return mean, internal, internal, math.nan, 1
    birge = float(math.sqrt(np.sum(((v - mean) / e) ** 2) / (n - 1)))
    return mean, internal * max(1.0, birge), internal, birge, n


def seed_spread_rms(groups):
    """The check that the in-run errors predict the spread between seeds: over every point
    (a list of (values, errors) per point, two seeds or more), the rms of the normalised
    deviations z_i = (x_i - mean_w) / e_i, with n - 1 degrees of freedom per point:
    sqrt(sum z^2 / sum (n - 1)). 1 when the errors are right; issue 21 asks for 0.6 to 1.6.
    Returns (rms, degrees of freedom); nan with no point of two seeds."""
    chi2, dof = 0.0, 0
    for values, errors in groups:
        v = np.asarray(values, dtype=float)
        e = np.asarray(errors, dtype=float)
        ok = np.isfinite(v) & np.isfinite(e) & (e > 0)
        v, e = v[ok], e[ok]
        if v.size < 2:
            continue
        w = 1.0 / e ** 2
        mean = np.sum(w * v) / np.sum(w)
        chi2 += float(np.sum(((v - mean) / e) ** 2))
        dof += v.size - 1
    return (math.sqrt(chi2 / dof) if dof else math.nan), dof


def power_law_fit(x, y, y_err=None):
    """Fit y = c x^alpha by least squares in log-log (weighted by the relative errors of y when
    given; points without a finite positive error are then left out). Returns (alpha,
    alpha_stderr, c, n). The stderr comes from the fit's covariance, scaled by the residuals (it
    does not trust the given errors' absolute size)."""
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
