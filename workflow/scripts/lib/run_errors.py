"""Time means of a run file's series over its measuring window, with standard errors from each
series' autocorrelation (stats.autocorrelated_mean, pymbar.timeseries; docs/statistics.md).

The run is read through runfile.py's public readers only (read_parameters, read_summary,
read_observable): the window is [t0, t0 + T] with t0 = /parameters time.transient and
T = time.measure, the values the engine's /summary averages; an adaptive run's is
[adaptive_t0_s, adaptive_stop_time_s] of its /summary.

  table column    series (/observables/NAME)         scale
  omega_deg_s     vane_omega                         1
  K               granular_temperature               1
  K_container     granular_temperature_container     1
  Kbar            granular_temperature               1 / Kp (Kp = p pi r^3, /summary Kp)
  lid_z           lid_z                              1
  w_drive         wall_power (the drive's input F . v_wall)         1 / particles (per grain)
  w_d             wall_power_grains (the seed's sum F_wall . v_grain; runs of vibro 0.2)
                                                                    1 / particles (per grain)
  eta             torque / |<Omega>|, its error by first-order propagation from <Omega>'s

Each series is read as its interval means, NAME_interval_mean (the mean over every step since
the previous sample, which the engine averages), where the run has them: the samples whose
interval lies inside the window (t0 < t <= t0 + T). A run of a vibro that wrote no interval
means is read from its samples of NAME (t0 <= t <= t0 + T); where their spacing sees a periodic
drive at fewer than 5 phases (1000 Hz sampled every 1 ms: one phase), the mean is not the time
average, and a warning on stderr names the run (docs/statistics.md, "Interval means").

Each column gets `_se_acf` (standard error), `_g` (statistical inefficiency, in samples),
`_n_eff` (effective samples) and `_t_eq_s` (the detected end of equilibration after t0, s).
A series the run lacks (no vane, no lid) gives nan.
"""
import math
import sys
from fractions import Fraction

import numpy as np

from .runfile import read_observable, read_parameters, read_summary
from .stats import SeriesMean, autocorrelated_mean

# (table column, observable, scale: "1", "Kp" or "particles", required by every run)
SERIES = [("omega_deg_s", "vane_omega", "1"), ("K", "granular_temperature", "1"),
          ("K_container", "granular_temperature_container", "1"),
          ("Kbar", "granular_temperature", "Kp"), ("lid_z", "lid_z", "1"),
          ("w_drive", "wall_power", "particles"), ("w_d", "wall_power_grains", "particles")]
SUFFIXES = ("_se_acf", "_g", "_n_eff", "_t_eq_s")
NAN_MEAN = SeriesMean(math.nan, math.nan, math.nan, 0.0, 0)


def measuring_window(parameters, summary=None):
    """(t0, t1) of a run from its /parameters: time.transient and time.transient +
    time.measure; nan where the run does not record them. An adaptive run's (time.adaptive,
    /summary adaptive_window) is its /summary's [adaptive_t0_s, adaptive_stop_time_s]."""
    if summary is not None and "adaptive_window" in summary:
        return float(summary["adaptive_t0_s"]), float(summary["adaptive_stop_time_s"])
    t0 = float(parameters.get("time.transient", math.nan))
    return t0, t0 + float(parameters.get("time.measure", math.nan))


def window_mask(t, t0, t1):
    """Samples with t0 <= t <= t1, with a tolerance of 1e-9 of the sample spacing for the
    round-off of t = step dt (a missing bound is open)."""
    t = np.asarray(t, dtype=float)
    eps = 1e-9 * (float(np.median(np.diff(t))) if t.size > 1 else 1.0)
    lo = t >= t0 - eps if math.isfinite(t0) else np.ones(t.shape, bool)
    hi = t <= t1 + eps if math.isfinite(t1) else np.ones(t.shape, bool)
    return lo & hi


INTERVAL_SUFFIX = "_interval_mean"
MIN_PHASES = 5   # 200-700 Hz every 1 ms (5-10 phases): K and <Omega> within 1 % of the time mean


def drive_phases(frequency_hz, spacing_s):
    """How many distinct phases of a drive of `frequency_hz` samples `spacing_s` apart see: the
    denominator of f * spacing as a fraction (1000 Hz every 1 ms: 1; 400 Hz: 5; 30 Hz: 100)."""
    if not (math.isfinite(frequency_hz) and math.isfinite(spacing_s)) or frequency_hz <= 0:
        return math.inf
    return Fraction(frequency_hz * spacing_s).limit_denominator(1000).denominator


def _median_spacing(t, default=math.nan):
    """The median spacing of sample times `t` (`default` with fewer than two)."""
    return float(np.median(np.diff(t))) if t.size > 1 else default


def read_series(path, name):
    """(t, values) of series `name` as the engine averages it: its interval means where the run
    has them, else its samples; None if the run has neither."""
    got = read_observable(path, name + INTERVAL_SUFFIX, required=False)
    return got if got is not None else read_observable(path, name, required=False)


def window_values(path, name, t0, t1, parameters=None):
    """The values of series `name` a time mean over [t0, t1] is formed from: its interval means
    inside the window where the run has them, else its samples (a warning where they see the
    drive at fewer than MIN_PHASES phases); None if the run has neither."""
    got = read_observable(path, name + INTERVAL_SUFFIX, required=False)
    if got is not None:
        t = np.asarray(got[0], dtype=float)
        spacing = _median_spacing(t, 0.0)
        # An interval (t - spacing, t] inside [t0, t1]: t0 + spacing <= t <= t1.
        return np.asarray(got[1])[window_mask(t, t0 + spacing, t1)]
    got = read_observable(path, name, required=False)
    if got is None:
        return None
    t = np.asarray(got[0], dtype=float)
    par = parameters if parameters is not None else read_parameters(path)
    spacing = _median_spacing(t)
    phases = drive_phases(float(par.get("drive.frequency", math.nan)), spacing)
    if phases < MIN_PHASES:
        print(f"warning: {path}: series {name} has no interval means (an older vibro) and its "
              f"samples, {spacing:g} s apart, see the {par.get('drive.frequency')} Hz drive at "
              f"{phases} phase(s) only: its mean is not the time average", file=sys.stderr)
    return np.asarray(got[1])[window_mask(t, t0, t1)]


def _scale(kind, summary):
    if kind == "Kp":
        return 1.0 / float(summary.get("Kp", math.nan))
    if kind == "particles":
        return 1.0 / float(summary.get("particles", math.nan))
    return 1.0


def series_means(path):
    """{column: SeriesMean} of a run file over its measuring window (SERIES, plus eta)."""
    par, summary = read_parameters(path), read_summary(path)
    t0, t1 = measuring_window(par, summary)
    out, cache = {}, {}
    for col, name, kind in SERIES:
        if name not in cache:
            values = window_values(path, name, t0, t1, par)
            cache[name] = None if values is None else autocorrelated_mean(values)
        m = cache[name]
        if m is None:
            out[col] = NAN_MEAN
            continue
        s = _scale(kind, summary)
        out[col] = m._replace(mean=m.mean * s, stderr=m.stderr * abs(s))
    out["eta"] = eta_mean(float(summary.get("torque_n_m", par.get("scene.torque", math.nan))),
                          out["omega_deg_s"])
    out["_dt_sample"] = _sample_spacing(path)
    return out


def eta_mean(torque, omega):
    """eta = torque / |<Omega>| with the relative error of <Omega> (first-order propagation,
    as the engine's eta_stderr); g, n_eff and t_eq are <Omega>'s."""
    if not math.isfinite(omega.mean) or omega.mean == 0:
        return NAN_MEAN
    eta = torque / abs(omega.mean)
    return omega._replace(mean=eta, stderr=eta * omega.stderr / abs(omega.mean))


def _sample_spacing(path):
    got = read_observable(path, "granular_temperature", fields=("time",), required=False)
    return _median_spacing(got[0] if got is not None else np.array([]))


def acf_columns(path):
    """The table columns of a run: for every quantity `<col>_se_acf`, `<col>_g`, `<col>_n_eff`,
    `<col>_t_eq_s`, and `<col>_acf_mean` (the mean over the window, which equals the /summary
    mean for the engine's quantities)."""
    means = series_means(path)
    dt = means.pop("_dt_sample")
    row = {}
    for col, m in means.items():
        row[col + "_acf_mean"] = m.mean
        row[col + "_se_acf"] = m.stderr
        row[col + "_g"] = m.g
        row[col + "_n_eff"] = m.n_eff
        row[col + "_t_eq_s"] = m.t_eq * dt if math.isfinite(m.mean) else math.nan
    return row
