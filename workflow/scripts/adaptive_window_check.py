"""The adaptive window's rule applied to finished runs (issue 21, item 2; docs/statistics.md,
"Adaptive windows"; lib/adaptive_window.py): where would each run have stopped, and does that
answer agree with the full window's?

  adaptive_window_check.py [--target K=0.05 --target omega_deg_s=0.10] [--min-time 2]
      [--check-every 1] [--cap S] [--min-n-eff 50] [--max-transient-fraction 0.5]
      [--n-sigma 2] [--complete-only]
      [--out CSV] RUN.h5 ...

Each run is read through lib.runfile (its digest checked) and lib.run_errors: the targets'
series from t = 0 (their /observables interval means, as the engine averages them; a run
without them: the samples), and the full window [t0, t0 + T] of /parameters with
its autocorrelation errors (run_errors.series_means, the tables' numbers). The rule is applied
to the series' first parts as the run loop applies it to a run with time.adaptive; the cap is
the run's own t0 + T unless --cap is given (and never later). One row per run:

  run, stopped_by (targets | cap), t_stop_s, t0_s (the detected transient), fraction_steps
  (t_stop / the run's t0 + T), and per target quantity Q: Q_adaptive, Q_adaptive_err,
  Q_adaptive_rel_err, Q_adaptive_n_eff, Q_t_eq_s, Q_full, Q_full_err, Q_rel_diff
  (Q_adaptive / Q_full - 1), Q_z (the difference over the combined error
  sqrt(se_a^2 + se_full^2)) and Q_agrees (|Q_z| <= n_sigma).

--complete-only skips run files that are not complete: no RUN.h5.sha256 beside it, or a
RUN.h5.ckpt or RUN.h5.lock (a run still going). The files are only read.
"""
import argparse
import math
import os
import sys

import pandas as pd

from lib import run_errors
from lib.adaptive_window import DEFAULT_RULE, DEFAULT_TARGETS, apply_rule, parse_targets
from lib.runfile import read_parameters

# target quantity -> its /observables series: run_errors.SERIES' columns of scale 1 (the
# relative error of a scaled column is its series' own).
OBSERVABLE = {col: name for col, name, scale in run_errors.SERIES if scale == "1"}


def complete_run(path):
    """A run file that vibro finished: its digest file is there, its checkpoint and lock not."""
    return (os.path.exists(f"{path}.sha256") and not os.path.exists(f"{path}.ckpt")
            and not os.path.exists(f"{path}.lock"))


def run_series(path, targets):
    """{quantity: (t, values)} of the targets the run records."""
    out = {}
    for name, _ in targets:
        if name not in OBSERVABLE:
            raise SystemExit(f"adaptive_window_check: target {name!r} is not one of "
                             f"{sorted(OBSERVABLE)}")
        got = run_errors.read_series(path, OBSERVABLE[name])  # the interval means, if any
        if got is not None:
            out[name] = got
    return out


def check_run(path, rule, n_sigma=2.0):
    """The row of one run (see the module's docstring)."""
    par = read_parameters(path)
    t0_run, t1_run = run_errors.measuring_window(par)
    # The cap: the run's own t0 + T unless given, and never past the run's end.
    rule = rule._replace(cap=t1_run if rule.cap is None else min(rule.cap, t1_run))
    final, _ = apply_rule(rule, run_series(path, rule.targets))
    full = run_errors.series_means(path)
    row = {"run": str(path), "stopped_by": "cap" if final.at_cap else "targets",
           "t_stop_s": final.t_check, "t0_s": final.t0_s,
           "fraction_steps": final.t_check / t1_run, "full_window_s": f"{t0_run:g}-{t1_run:g}"}
    for q in final.quantities:
        f = full[q.name]
        comb = math.hypot(q.window.stderr, f.stderr)
        z = (q.window.mean - f.mean) / comb if comb > 0 else math.nan
        row.update({f"{q.name}_adaptive": q.window.mean, f"{q.name}_adaptive_err": q.window.stderr,
                    f"{q.name}_adaptive_rel_err": q.rel_err,
                    f"{q.name}_adaptive_n_eff": q.window.n_eff, f"{q.name}_t_eq_s": q.t_eq_s,
                    f"{q.name}_full": f.mean, f"{q.name}_full_err": f.stderr,
                    f"{q.name}_rel_diff": q.window.mean / f.mean - 1.0, f"{q.name}_z": z,
                    f"{q.name}_agrees": bool(abs(z) <= n_sigma)})
    return row


def summary_lines(table, targets, n_sigma):
    """Per quantity: how many runs agree within n_sigma (and 1) combined errors; the steps."""
    lines = [f"{len(table)} runs; stopped by the targets: {(table.stopped_by == 'targets').sum()}"
             f"; fraction of steps: mean {table.fraction_steps.mean():.3f}, "
             f"min {table.fraction_steps.min():.3f}, max {table.fraction_steps.max():.3f}"]
    for name, _ in targets:
        if f"{name}_z" not in table:
            continue
        z = table[f"{name}_z"].dropna().abs()
        lines.append(f"{name}: {int((z <= n_sigma).sum())} of {z.size} within {n_sigma:g} "
                     f"combined s.e., {int((z <= 1).sum())} within 1; max |z| {z.max():.2f}")
    return lines


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--target", action="append", default=None,
                    help="NAME=RELATIVE_ERROR (repeatable; default K=0.05, omega_deg_s=0.10)")
    ap.add_argument("--min-time", type=float, default=DEFAULT_RULE.min_time)
    ap.add_argument("--check-every", type=float, default=DEFAULT_RULE.check_every)
    ap.add_argument("--cap", type=float, default=None, help="default: the run's t0 + T")
    ap.add_argument("--min-n-eff", type=float, default=DEFAULT_RULE.min_n_eff)
    ap.add_argument("--max-transient-fraction", type=float,
                    default=DEFAULT_RULE.max_transient_fraction)
    ap.add_argument("--n-sigma", type=float, default=2.0)
    ap.add_argument("--complete-only", action="store_true")
    ap.add_argument("--out", help="CSV of the rows (default: printed only)")
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args(argv)
    targets = parse_targets(a.target) if a.target else DEFAULT_TARGETS
    rule = DEFAULT_RULE._replace(min_time=a.min_time, check_every=a.check_every, cap=a.cap,
                                 min_n_eff=a.min_n_eff, targets=targets,
                                 max_transient_fraction=a.max_transient_fraction)
    runs = [p for p in a.runs if complete_run(p)] if a.complete_only else a.runs
    if not runs:
        print("adaptive_window_check: no complete run file", file=sys.stderr)
        return 1
    table = pd.DataFrame([check_run(p, rule, a.n_sigma) for p in runs])
    if a.out:
        table.to_csv(a.out, index=False, float_format="%.6g")
    with pd.option_context("display.width", 200, "display.max_columns", 40):
        print(table.drop(columns=["full_window_s"]).to_string(index=False))
    print("\n".join(summary_lines(table, targets, a.n_sigma)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
