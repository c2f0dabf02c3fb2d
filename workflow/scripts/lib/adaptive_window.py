"""The adaptive measuring window (docs/statistics.md, "Adaptive windows"; issue 21, item 2): the
rule by which a run would stop once every target error is reached, applied to a series that is
already written (adaptive_window_check.py; tests/workflow/test_adaptive_window.py).

The rule, as src/observe/autocorrelation.{hpp,cpp} (check_adaptive_window) implements it for
the run loop: at the check times min_time, min_time + check_every, ... below cap, and at cap,
with each target quantity's series from t = 0 to the check time t_c:

  1. each quantity's transient t_eq: stats.autocorrelated_mean(series).t_eq (pymbar's
     equilibration detection on the series coarsened to MAX_ACF_POINTS, 25 start points);
     the window's start t0 is the latest of them (one window for all quantities);
  2. each quantity's mean, standard error and N_eff over [t0, t_c]
     (stats.autocorrelated_mean without the detection), and its relative error |se / mean|;
  3. stop when every quantity has relative error <= its target and N_eff >= min_n_eff, and the
     transient [0, t0) holds at most max_transient_fraction of its samples so far; at cap the
     run stops anyway ("cap").

A quantity that a run does not record (the vane's omega in a run without vane) is no target of
that run. All numbers come from lib/stats.py, i.e. from pymbar.
"""
import math
from collections import namedtuple

import numpy as np

from .stats import autocorrelated_mean

Rule = namedtuple("Rule", "min_time check_every cap min_n_eff targets max_transient_fraction",
                  defaults=(0.5,))
Rule.__doc__ = """The adaptive window's parameters: times in seconds of simulated time from the
start of the drive; `targets` a tuple of (quantity, relative error) pairs; the run stops only
while the detected transient holds at most max_transient_fraction of the samples so far."""
# The convergence study's targets (workflow/config/paper.yaml, convergence.targets) and the
# seed's window 13 + 33 s as the cap.
DEFAULT_TARGETS = (("K", 0.05), ("omega_deg_s", 0.10))
# min_n_eff 50: the 2 s.e. intervals cover the true mean 93-96 % from about 50 effective samples
# (docs/statistics.md), about 90 % with 20, less when the rule stops at the first check that an
# underestimated error passes (tests/workflow/test_adaptive_window.py).
DEFAULT_RULE = Rule(min_time=2.0, check_every=1.0, cap=46.0, min_n_eff=50.0,
                    targets=DEFAULT_TARGETS, max_transient_fraction=0.5)

Quantity = namedtuple("Quantity", "name window rel_err t_eq_s reached")
Quantity.__doc__ = """One target at one check: its SeriesMean over [t0, t_c], |se / mean| (inf
for a zero mean or no error), its own detected transient (s) and whether it is reached."""
Decision = namedtuple("Decision", "t_check stop at_cap t0_s quantities")
Decision.__doc__ = """One check: its time, whether the run stops there (every target reached,
or the cap), whether the cap stopped it with a target not reached, the window's start t0 (s)
and the Quantity of each target."""


def check_times(rule):
    """min_time, min_time + check_every, ... below cap (each as min_time + j check_every), then
    cap (as the C++ adaptive_check_times)."""
    if not (rule.min_time > 0 and rule.check_every > 0 and rule.cap >= rule.min_time):
        raise ValueError(f"adaptive window: expected 0 < min_time <= cap and check_every > 0, "
                         f"got {rule}")
    eps = 1e-9 * rule.check_every
    times = []
    j = 0
    while rule.min_time + j * rule.check_every < rule.cap - eps:
        times.append(rule.min_time + j * rule.check_every)
        j += 1
    return times + [rule.cap]


def _eps(t):
    return 1e-9 * (float(np.median(np.diff(t))) if t.size > 1 else 1.0)


def check(rule, series, t_check):
    """The rule at one check time. `series`: {quantity: (t, values)} of the rule's targets (the
    samples from t = 0; those after t_check are not used)."""
    cut, t_eq = {}, {}
    for name, _ in rule.targets:
        t, v = (np.asarray(a, dtype=float) for a in series[name])
        n = int(np.searchsorted(t, t_check + _eps(t), side="right"))
        cut[name] = (t[:n], v[:n])
        m = autocorrelated_mean(v[:n])
        t_eq[name] = float(t[m.t_eq]) if n else math.nan
    t0 = max(t_eq.values())
    quantities, reached_all = [], True
    for name, target in rule.targets:
        t, v = cut[name]
        keep = t >= t0 - _eps(t)
        w = autocorrelated_mean(v[keep], equilibration=False)
        rel = abs(w.stderr / w.mean) if w.mean else math.inf
        rel = rel if math.isfinite(rel) else math.inf
        steady = (t.size - int(keep.sum())) <= rule.max_transient_fraction * t.size
        reached = rel <= target and w.n_eff >= rule.min_n_eff and steady
        reached_all = reached_all and reached
        quantities.append(Quantity(name, w, rel, t_eq[name], reached))
    at_cap = t_check >= rule.cap - 1e-9 * rule.check_every
    return Decision(t_check, reached_all or at_cap, at_cap and not reached_all, t0, quantities)


def apply_rule(rule, series):
    """The run's decision: the first check at which the rule stops, and the list of every
    check's Decision up to it. `series` as for `check`; targets it lacks are dropped (ValueError
    if none is left)."""
    rule = rule._replace(targets=tuple((n, e) for n, e in rule.targets if n in series))
    if not rule.targets:
        raise ValueError("adaptive window: the run has none of the target quantities")
    checks = []
    for t_check in check_times(rule):
        checks.append(check(rule, series, t_check))
        if checks[-1].stop:
            break
    return checks[-1], checks


def parse_targets(items):
    """('K=0.05', 'omega_deg_s=0.1') -> (('K', 0.05), ('omega_deg_s', 0.1))."""
    out = []
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name or not float(value) > 0:
            raise ValueError(f"adaptive window: target {item!r}, expected NAME=RELATIVE_ERROR > 0")
        out.append((name, float(value)))
    return tuple(out)
