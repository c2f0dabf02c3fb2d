"""The reference values of tests/unit/observe/autocorrelation_test.cpp: pymbar's (and
lib/stats.py's, lib/adaptive_window.py's) numbers on fixed synthetic series, for the C++ port in
src/observe/autocorrelation.{hpp,cpp}.

  /usr/bin/python3 tests/unit/observe/data/make_autocorrelation_reference.py

writes, beside this script:

  autocorrelation_series.csv     the series, one per column, 2000 samples each, integer values
                                 (AR(1) series times 100, rounded, so that both sides read the
                                 same doubles from the text): ar05, ar09, ar099 (AR(1) with phi
                                 0.5, 0.9, 0.99 about 50, 100 and 300) and transient (AR(1),
                                 phi 0.9, about 100, plus 40 exp(-i / 150): a decaying start);
  autocorrelation_reference.csv  key,value: pymbar 3.1's statisticalInefficiency (fast False and
                                 True) and detectEquilibration (fast, nskip) on each series and
                                 on its tail from sample 500, lib/stats.py's autocorrelated_mean
                                 at max_points 2000 (no coarsening), 500 (groups of 4) and 190
                                 (groups of 11), and the adaptive rule (lib/adaptive_window.py)
                                 on transient and ar09 sampled every 0.01 s.

The values are printed with repr (17 significant digits: the doubles exactly). The series'
random numbers come from numpy's default_rng with fixed seeds; rerunning the script rewrites
the same files.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pymbar.timeseries as ts

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[3] / "workflow" / "scripts"))
from lib.adaptive_window import Rule, apply_rule  # noqa: E402
from lib.stats import autocorrelated_mean  # noqa: E402

N = 2000
# the adaptive rule's case: sample spacing, rule and the series of its two quantities
RULE_DT = 0.01
RULE = Rule(min_time=2.0, check_every=1.0, cap=20.0, min_n_eff=20.0,
            targets=(("transient", 0.0035), ("ar09", 0.0035)), max_transient_fraction=0.5)


def ar1(phi, n, seed):
    rng = np.random.default_rng(seed)
    e = rng.normal(size=n)
    x = np.empty(n)
    x[0] = e[0] / math.sqrt(1 - phi ** 2)
    for i in range(1, n):
        x[i] = phi * x[i - 1] + e[i]
    return x


def series():
    i = np.arange(N)
    raw = {"ar05": 50 + ar1(0.5, N, 11), "ar09": 100 + ar1(0.9, N, 12),
           "ar099": 300 + ar1(0.99, N, 13),
           "transient": 100 + ar1(0.9, N, 14) + 40 * np.exp(-i / 150.0)}
    return {k: np.round(100 * v).astype(np.int64).astype(float) for k, v in raw.items()}


def reference(s):
    ref = {}
    for name, x in s.items():
        for part, v in (("all", x), ("tail500", x[500:])):
            key = f"{name}.{part}"
            ref[f"{key}.g"] = ts.statisticalInefficiency(v, fast=False)
            ref[f"{key}.g_fast"] = ts.statisticalInefficiency(v, fast=True)
            for fast, nskip in ((True, 1), (True, 7), (False, 50)):
                t, g, neff = ts.detectEquilibration(v, fast=fast, nskip=nskip)
                k = f"{key}.equilibration.fast{int(fast)}.nskip{nskip}"
                ref[f"{k}.t0"], ref[f"{k}.g"], ref[f"{k}.n_eff"] = int(t), float(g), float(neff)
        for max_points in (2000, 500, 190):
            m = autocorrelated_mean(x, max_points=max_points)
            k = f"{name}.mean.max{max_points}"
            ref.update({f"{k}.mean": m.mean, f"{k}.se": m.stderr, f"{k}.g": m.g,
                        f"{k}.n_eff": m.n_eff, f"{k}.t_eq": m.t_eq})
    t = np.arange(N) * RULE_DT
    final, checks = apply_rule(RULE, {q: (t, s[q]) for q, _ in RULE.targets})
    ref["rule.t_stop"], ref["rule.at_cap"] = final.t_check, int(final.at_cap)
    ref["rule.t0"] = int(round(final.t0_s / RULE_DT))
    ref["rule.checks"] = len(checks)
    for q in final.quantities:
        ref[f"rule.{q.name}.mean"], ref[f"rule.{q.name}.se"] = q.window.mean, q.window.stderr
        ref[f"rule.{q.name}.rel_err"] = q.rel_err
    return ref


def main():
    s = series()
    names = list(s)
    with open(HERE / "autocorrelation_series.csv", "w", encoding="utf-8") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*(s[n] for n in names)):
            f.write(",".join(str(int(v)) for v in row) + "\n")
    with open(HERE / "autocorrelation_reference.csv", "w", encoding="utf-8") as f:
        f.write("key,value\n")
        for k, v in reference(s).items():
            f.write(f"{k},{v!r}\n")


if __name__ == "__main__":
    main()
