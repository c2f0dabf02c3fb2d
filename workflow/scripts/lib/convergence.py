"""Convergence of the DEM observables with the window (rules/convergence.smk,
convergence_analysis.py; tests/workflow/test_convergence.py): pure functions on series, and the
study's tables from its runs (study_tables, answers_table).

A run's scalar series (granular temperature K(t), vane angular velocity Omega(t), lid height)
are sampled every `observe_every` steps from t = 0 (the drive switched on) to t0 + T. Errors come
from each window's autocorrelation (stats.autocorrelated_mean, pymbar's statistical
inefficiency; docs/statistics.md), so correlated samples are not counted as independent; the
engine's 16-block errors (stats.block_mean_stderr) were 2-6 times too small on these series."""
import math

import numpy as np

from . import run_errors
from .runfile import read_parameters, read_summary
from .stats import autocorrelated_mean

# quantity -> (observable series, target key in the section's `targets`, which variants have it)
QUANTITIES = {
    "K": ("granular_temperature", "K", ("vane", "novane")),
    "omega_deg_s": ("vane_omega", "omega", ("vane",)),
    "lid_z": ("lid_z", "lid_z", ("vane", "novane")),
}


MIN_WINDOW_SAMPLES = 32   # fewer samples: no error (as the 16-block error needed 2 per block)


def window_mean(t, y, lo, hi):
    """Mean and standard error (from the autocorrelation) of y over lo < t <= hi; nan error
    below MIN_WINDOW_SAMPLES samples."""
    sel = (t > lo) & (t <= hi + 1e-12)
    v = y[sel]
    m = autocorrelated_mean(v, equilibration=False)
    return m.mean, (m.stderr if v.size >= MIN_WINDOW_SAMPLES else math.nan)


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


def read_series(path, name):
    """Time and value of a run's series NAME as the engine averages it (its interval means,
    /observables/NAME_interval_mean, where the run has them; else its samples), as floats."""
    got = run_errors.read_series(path, name)
    if got is None:
        raise KeyError(f"{path}: no series {name} or {name}{run_errors.INTERVAL_SUFFIX}")
    t, y = got
    return np.asarray(t, dtype=float), np.asarray(y, dtype=float)


def read_numbers(path):
    """The run's /summary with every number as a float (text left as it is)."""
    return {k: (float(v) if np.isscalar(v) and not isinstance(v, (bytes, str)) else v)
            for k, v in read_summary(path).items()}


def read_torque(path):
    """The vane's applied torque [N m] from the run's /parameters (nan without a vane)."""
    p = read_parameters(path)
    return float(p["scene.torque"]) if "scene.torque" in p else math.nan


class Windows:
    """The study's windows from its config section: the seed window (t0, t0 + T], the compared
    (quick-scale) window, the sliding window's width, the running-mean grid and the sliding
    windows' ends."""

    def __init__(self, sec):
        self.t0, self.T = float(sec["time"]["transient"]), float(sec["time"]["measure"])
        self.q0 = float(sec["compare_window"]["transient"])
        self.qT = float(sec["compare_window"]["measure"])
        self.width = float(sec["window_s"])
        n_grid = int(sec.get("grid_points", 60))
        self.grid_T = np.linspace(self.T / n_grid, self.T, n_grid)
        self.ends = np.arange(self.width, self.t0 + self.T + 1e-12, self.width)


def quantity_rows(key, t, y, w, target):
    """One run's quantity: its series rows (running and sliding means), its table row (without
    the run's packing and torque) and its sliding-window means."""
    run = running_means(t, y, w.t0, w.grid_T)
    win = sliding_means(t, y, w.width, w.ends)
    series = [dict(key, kind="running", t_s=tt, mean=m, se=e)
              for tt, (m, e) in zip(w.t0 + w.grid_T, run)]
    series += [dict(key, kind="window", t_s=tt, mean=m, se=e) for tt, (m, e) in zip(w.ends, win)]
    vq, eq = window_mean(t, y, w.q0, w.q0 + w.qT)
    vs, es = window_mean(t, y, w.t0, w.t0 + w.T)
    meas, extrap = window_for_precision(w.grid_T, run, target) if np.isfinite(target) \
        else (math.nan, math.nan)
    row = dict(compare_t0_s=w.q0, compare_T_s=w.qT, value_compare=vq, se_compare=eq,
               t0_s=w.t0, T_s=w.T, value_seed=vs, se_seed=es,
               diff_in_se=difference_in_se(vq, eq, vs, es),
               rel_diff=(vq - vs) / vs if vs else math.nan,
               rel_se_seed=abs(es / vs) if vs else math.nan, target_rel_se=target,
               T_for_target_measured_s=meas, T_for_target_extrapolated_s=extrap)
    return series, row, win


def study_tables(runs, sec):
    """The series rows, the table rows and the sliding windows {(prep, variant, A, f, quantity):
    [(mean, se), ...]} of the study's runs, each run (prep, variant, A_um text, f text, path)."""
    w = Windows(sec)
    series_rows, table_rows, windows = [], [], {}
    for prep, variant, amp, f, path in runs:
        s = read_numbers(path)
        torque = read_torque(path) if variant == "vane" else math.nan
        for q, (obs, tkey, variants) in QUANTITIES.items():
            if variant not in variants:
                continue
            t, y = read_series(path, obs)
            key = dict(prep=prep, variant=variant, A_um=float(amp), f_Hz=float(f), quantity=q)
            target = float(sec["targets"].get(tkey, math.nan))
            series, row, win = quantity_rows(key, t, y, w, target)
            series_rows += series
            windows[(prep, variant, float(amp), float(f), q)] = win
            table_rows.append(dict(key, solid_fraction=s.get("packing_solid_fraction", math.nan),
                                   bed_height_m=s.get("packing_bed_height_m", math.nan),
                                   torque_N_m=torque, **row))
    return series_rows, table_rows, windows


def answers_table(table, windows, sec):
    """Per point, variant and quantity: when the two preparations agree, the T each target needs
    (the larger of the preparations) and each preparation's bias (rows of ANSWERS.csv)."""
    w = Windows(sec)
    preps = list(sec["preparations"])
    answers = []
    if table.empty:
        return answers
    for (variant, amp, f, q), g in table.groupby(["variant", "A_um", "f_Hz", "quantity"]):
        r = dict(variant=variant, A_um=amp, f_Hz=f, quantity=q, window_s=w.width)
        have = [p for p in preps if (p, variant, amp, f, q) in windows]
        if len(have) >= 2:
            r["agree_after_s"] = agreement_time(w.ends, w.width,
                                                windows[(have[0], variant, amp, f, q)],
                                                windows[(have[1], variant, amp, f, q)])
            r["preparations_compared"] = f"{have[0]} vs {have[1]}"
        else:
            r["agree_after_s"] = math.nan
            r["preparations_compared"] = "+".join(have)
        r["T_for_target_measured_s"] = float(g["T_for_target_measured_s"].max(skipna=False))
        r["T_for_target_extrapolated_s"] = float(g["T_for_target_extrapolated_s"].max())
        r["target_rel_se"] = float(g["target_rel_se"].iloc[0])
        for row in g.itertuples():
            r[f"bias_{row.prep}_rel"] = row.rel_diff
            r[f"bias_{row.prep}_in_se"] = row.diff_in_se
            r[f"solid_fraction_{row.prep}"] = row.solid_fraction
        answers.append(r)
    return answers
