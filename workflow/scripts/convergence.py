"""Convergence of the DEM observables with the window (pure functions; rules/convergence.smk,
convergence_analysis.py; tests/workflow/test_convergence.py).

A run's scalar series (granular temperature K(t), vane angular velocity Omega(t), lid height)
are sampled every `observe_every` steps from t = 0 (the drive switched on) to t0 + T. Errors are
block standard errors: 16 contiguous blocks (dem_analysis.block_mean_stderr, the estimator vibro
uses for its /summary), so correlated samples are not counted as independent."""
import math

import numpy as np

from dem_analysis import block_mean_stderr


def window_mean(t, y, lo, hi):
    """Mean and block standard error of y over lo < t <= hi."""
    sel = (t > lo) & (t <= hi + 1e-12)
    return block_mean_stderr(y[sel])


def running_means(t, y, t0, grid):
    """Running mean from t0: for each T in grid, the mean over (t0, t0 + T] and its error."""
    return [window_mean(t, y, t0, t0 + T) for T in grid]


def sliding_means(t, y, width, ends):
    """Window means over (e - width, e] for each end e: the transient as it happens."""
    return [window_mean(t, y, e - width, e) for e in ends]


def agreement_time(ends, width, a, b, n_sigma=2.0):
    """The earliest window start (end - width) from which every later window mean of the two
    preparations, a and b (lists of (mean, se) on the same ends), agrees within n_sigma
    combined standard errors. nan when the last window already disagrees (not reached) or a
    window's error is unknown."""
    ok = []
    for (ma, ea), (mb, eb) in zip(a, b):
        comb = math.hypot(ea, eb)
        ok.append(bool(np.isfinite(comb) and abs(ma - mb) <= n_sigma * comb))
    if not ok or not ok[-1]:
        return math.nan
    k = len(ok) - 1
    while k > 0 and ok[k - 1]:
        k -= 1
    return max(0.0, float(ends[k]) - width)


def window_for_precision(grid, running, target):
    """Measured: the shortest T in grid from which the relative error |se / mean| stays at or
    below target for every longer T in grid (nan when the full window does not reach it).
    Extrapolated: T_full (rel(T_full) / target)^2, the 1/sqrt(T) law of a stationary series
    from the full window's error. Returns (measured, extrapolated)."""
    rel = [abs(e / m) if m else math.inf for m, e in running]
    rel = [r if np.isfinite(r) else math.inf for r in rel]
    measured = math.nan
    if rel and rel[-1] <= target:
        k = len(rel) - 1
        while k > 0 and rel[k - 1] <= target:
            k -= 1
        measured = float(grid[k])
    extrap = float(grid[-1]) * (rel[-1] / target) ** 2 if rel and np.isfinite(rel[-1]) else math.nan
    return measured, extrap


def difference_in_se(a, ea, b, eb):
    """(a - b) in combined standard errors (nan when the errors are unknown or zero)."""
    comb = math.hypot(ea, eb)
    return (a - b) / comb if comb > 0 and np.isfinite(comb) else math.nan
