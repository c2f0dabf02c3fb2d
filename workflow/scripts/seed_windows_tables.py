"""The tables of the seed-window study (issue 21, item 5; rules/seed_windows.smk;
reference/seed_windows/README.md) from its run files.

  seed_windows_tables.py --claims reference/claims.yaml --out-dir DIR \
      PARTS:VARIANT:A_UM:F:P:SEED:RUN.h5 ...

Each run is read by dem_summarize.read_run (the /summary means, the autocorrelation errors of
lib/run_errors.py), each point's seeds are combined by dem_summarize's seed_columns and
eta_from_omega (stats.combine_seeds; docs/statistics.md), so every number here is the one
dem_summarize.py gives for the same runs. DIR gets:

  runs.csv             one row per run and quantity: point, A_um, f_Hz, p_Pa, variant, seed,
                       quantity, value, stderr (the series' autocorrelation error), then parts,
                       Gamma, stderr_block (the engine's 16 blocks), g, n_eff, t_eq_s;
  points.csv           one row per point, variant and quantity: the seeds combined (value,
                       stderr = internal x max(1, Birge), stderr_internal, birge, n_seeds,
                       seed_min, seed_max, stderr_spread: the seeds' standard deviation over
                       sqrt(n), dem_summarize's `_err_block` of a point);
  seeds_vs_stderr.csv  rows `seed`: each seed's z = (x - weighted mean) / its own stderr; rows
                       `rms`: stats.seed_spread_rms per quantity and over the pooled quantities
                       (lib.seed_windows.POOLED), with the rms per seed beside it; rows
                       `rms_pressure`: the same over each pressure's points (p_Pa);
  fits.csv             eta ~ Kbar^alpha on the branch Gamma >= Gamma_m of each (A, p) curve of
                       the vane points (the claims' fit, dem_analysis.fit_row, weighted and
                       unweighted), and for comparison K of the vane runs, Kbar and K of the
                       no-vane twins; rows of nan without vane points;
  claims.csv           reference/claims.yaml's claims, its rules unchanged (lib.claims.evaluate
                       on these points as the tables they read), others marked not computable;
  cost.csv             per run: vibro's CPU time (/summary loop + preparation, wfio's
                       job_cpu_seconds), Snakemake's benchmark (CPU and wall seconds;
                       RUN.benchmark.tsv beside the run, read when it is there, not an input:
                       dem_run writes it), and /provenance (the binary's git_describe and dirty,
                       threads, start time, the step a resumed run restarted from);
  adaptive.csv         per run: the adaptive window's rule (its defaults) on the run's series
                       from t = 0 against the full window (adaptive_window_check.check_run):
                       where it would have stopped, its means and their z.
"""
import argparse
import math
import os
import tempfile

import pandas as pd
import yaml

from adaptive_window_check import check_run
from dem_summarize import ERROR_COLUMNS, eta_from_omega, read_run, seed_columns
from lib.adaptive_window import DEFAULT_RULE
from lib.claims import evaluate
from lib.dem_analysis import eta_min_table, fit_row, fluid_branch
from lib.seed_windows import (NOT_COMPUTABLE_TEXT, long_table, not_computable_reason,
                              parse_run_arg, read_benchmark, read_provenance, seed_deviations,
                              spread_by_pressure, spread_summary)
from lib.wfio import job_cpu_seconds, write_csv_atomic

POINT_KEYS = ["point", "A_um", "f_Hz", "p_Pa", "variant"]


def wide_runs(items):
    """One row per run: dem_summarize.read_run's columns plus the point."""
    rows = []
    for item in items:
        run = parse_run_arg(item)
        try:
            row = read_run(run["path"])
        except (OSError, KeyError, ValueError) as e:
            raise SystemExit(f"seed_windows_tables: run {run['path']} ({run['point']}, "
                             f"{run['variant']}, seed {run['seed']}) is unreadable: {e}")
        row.update(point=run["point"], parts=run["parts"], variant=run["variant"],
                   A_um=float(run["A"]), A_m=float(run["A"]) * 1e-6, f_Hz=float(run["f"]),
                   p_Pa=float(run["p"]), seed=run["seed"], path=run["path"])
        rows.append(row)
    return pd.DataFrame(rows)


def wide_points(runs):
    """One row per (point, variant): the seeds combined as dem_summarize.py's MEAN table."""
    out = []
    for k, g in runs.groupby(POINT_KEYS, sort=True):
        r = dict(zip(POINT_KEYS, k))
        r.update(parts=g["parts"].iloc[0], A_m=float(g["A_m"].iloc[0]),
                 Gamma=float(g["Gamma"].iloc[0]), Kp=float(g["Kp"].iloc[0]), n_seeds=len(g))
        for col in [c for c in ERROR_COLUMNS if c in runs]:
            r.update(seed_columns(col, g))
        r.update(eta_from_omega(r, g))
        out.append(r)
    return pd.DataFrame(out)


def runs_long(runs):
    extra = [("stderr_block", "_err_block"), ("g", "_g"), ("n_eff", "_n_eff"),
             ("t_eq_s", "_t_eq_s")]
    long = long_table(runs, POINT_KEYS + ["seed", "parts", "Gamma"], extra)
    return long.sort_values(["A_um", "p_Pa", "f_Hz", "variant", "quantity", "seed"],
                            kind="stable").reset_index(drop=True)


def points_long(points):
    extra = [("stderr_internal", "_err_internal"), ("birge", "_birge"),
             ("seed_min", "_seed_min"), ("seed_max", "_seed_max"),
             ("stderr_spread", "_err_block")]
    long = long_table(points, POINT_KEYS + ["n_seeds", "parts", "Gamma"], extra)
    return long.sort_values(["A_um", "p_Pa", "f_Hz", "variant", "quantity"],
                            kind="stable").reset_index(drop=True)


def spread_table(long):
    dev = seed_deviations(long).assign(row="seed")
    summary = spread_summary(long).rename(columns={"scope": "quantity"}).assign(row="rms")
    by_p = spread_by_pressure(long).rename(columns={"scope": "quantity"}).assign(
        row="rms_pressure")
    table = pd.concat([dev, summary, by_p], ignore_index=True)
    return table[["row"] + [c for c in table.columns if c != "row"]]


def fig4d_points(points):
    """The vane points of the Figure 4(d) part as fig4_eta_pressure.csv's columns."""
    vane = points[(points["variant"] == "vane") & points["parts"].str.contains("fig4d")]
    return vane.sort_values(["A_m", "p_Pa", "f_Hz"]).reset_index(drop=True)


def fits(points):
    """The alpha fits: the claims' (eta ~ Kbar^alpha, vane runs, the branch Gamma >= Gamma_m of
    each (A, p) curve; dem_eta_analysis.py's Kbar row) and three for comparison."""
    vane = fig4d_points(points)
    if vane.empty or "eta" not in vane:
        empty = pd.Series([], dtype=float)
        return pd.DataFrame([fit_row(v, empty, empty, empty, "no vane points of the Figure 4(d) "
                                     "set yet") for v in ("Kbar", "K_branch", "Kbar_novane_branch",
                                                          "K_novane")])
    branch = fluid_branch(vane, eta_min_table(vane))
    key = ["A_m", "f_Hz", "p_Pa"]
    nov = points[points["variant"] == "novane"][key + ["K", "Kbar"]]
    twins = vane.merge(nov, on=key, suffixes=("", "_novane"))
    twins_branch = branch.merge(nov, on=key, suffixes=("", "_novane"))
    return pd.DataFrame([
        fit_row("Kbar", branch["Kbar"], branch["eta"], branch["eta_err"],
                "Figure 4(d) set at the seed's windows: Gamma >= Gamma_m of each (A, p)"),
        fit_row("K_branch", branch["K"], branch["eta"], branch["eta_err"],
                "the same branch; K with the vane"),
        fit_row("Kbar_novane_branch", twins_branch["Kbar_novane"], twins_branch["eta"],
                twins_branch["eta_err"], "the same branch; Kbar of the no-vane twins"),
        fit_row("K_novane", twins["K_novane"], twins["eta"], twins["eta_err"],
                "every vane point of the set; K of the no-vane twins")])


def claims_table(claims_path, points, fit):
    """The claims of reference/claims.yaml at the seed's windows: those the set decides through
    lib.claims.evaluate on its own tables (rules unchanged), the others marked."""
    claims = yaml.safe_load(open(claims_path))["claims"]
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(f"{d}/tables")
        vane = fig4d_points(points)
        if not vane.empty and "eta" in vane:
            vane.to_csv(f"{d}/tables/fig4_eta_pressure.csv", index=False)
            fit.to_csv(f"{d}/tables/eta_K_fit.csv", index=False)
        rows = []
        for c in claims:
            why = not_computable_reason(c)
            if why is None:
                row = evaluate([c], d).iloc[0].to_dict()
                if not os.path.exists(f"{d}/{c['table']}"):
                    row["explanation"] = ("no vane point of the Figure 4(d) set among these "
                                          "runs yet")
                rows.append(row)
            else:
                rows.append(dict(claim=c["id"], text=c["text"], measured="-", tolerance="-",
                                 verdict=NOT_COMPUTABLE_TEXT, explanation=why))
    return pd.DataFrame(rows)


def cost_table(runs):
    rows = []
    for r in runs.itertuples():
        bench = read_benchmark(r.path[: -len(".h5")] + ".benchmark.tsv")
        prov = read_provenance(r.path)
        try:
            cpu = job_cpu_seconds(r.path)
        except (OSError, KeyError):   # an older run without its CPU time or benchmark file
            cpu = math.nan
        rows.append(dict(point=r.point, variant=r.variant, seed=r.seed, cpu_s=cpu,
                         benchmark_cpu_s=float(bench.get("cpu_time", math.nan)),
                         benchmark_wall_s=float(bench.get("s", math.nan)),
                         loop_wall_s=float(r.loop_wall_time_s), steps=int(r.steps),
                         git_describe=prov.get("git_describe", ""),
                         dirty=prov.get("dirty", ""), threads=prov.get("threads", ""),
                         start_time_utc=prov.get("start_time_utc", ""),
                         resumed_from_step=prov.get("resumed_from_step", "")))
    cost = pd.DataFrame(rows)
    cost["cpu_ms_per_step"] = 1e3 * cost["cpu_s"] / cost["steps"]
    return cost


def adaptive_table(runs, rule=DEFAULT_RULE):
    """The adaptive window's rule (by default its defaults, lib.adaptive_window.DEFAULT_RULE)
    applied to each run's series from t = 0, against the run's full window:
    adaptive_window_check.py's row per run, keyed by the point instead of the file's path."""
    rows = []
    for r in runs.itertuples():
        row = check_run(r.path, rule)
        del row["run"]
        rows.append({"point": r.point, "A_um": r.A_um, "f_Hz": r.f_Hz, "p_Pa": r.p_Pa,
                     "variant": r.variant, "seed": r.seed, **row})
    return pd.DataFrame(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--claims", required=True, help="reference/claims.yaml")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--adaptive-min-time", type=float, default=DEFAULT_RULE.min_time,
                    help="s; the adaptive rule's first check (adaptive.csv)")
    ap.add_argument("--adaptive-check-every", type=float, default=DEFAULT_RULE.check_every,
                    help="s; between the adaptive rule's checks (adaptive.csv)")
    ap.add_argument("runs", nargs="*", help="PARTS:VARIANT:A_UM:F:P:SEED:RUN.h5")
    a = ap.parse_args()
    if not a.runs:
        raise SystemExit("seed_windows_tables: no run is complete yet (seed_windows.complete_only)")
    runs = wide_runs(a.runs)
    points = wide_points(runs)
    long = runs_long(runs)
    fit = fits(points)
    out = a.out_dir
    write_csv_atomic(long, f"{out}/runs.csv", float_format="%.8g")
    write_csv_atomic(points_long(points), f"{out}/points.csv", float_format="%.8g")
    spread = spread_table(long)
    write_csv_atomic(spread, f"{out}/seeds_vs_stderr.csv", float_format="%.6g")
    write_csv_atomic(fit, f"{out}/fits.csv", float_format="%.6g")
    write_csv_atomic(claims_table(a.claims, points, fit), f"{out}/claims.csv")
    write_csv_atomic(cost_table(runs), f"{out}/cost.csv", float_format="%.6g")
    rule = DEFAULT_RULE._replace(min_time=a.adaptive_min_time,
                                 check_every=a.adaptive_check_every)
    write_csv_atomic(adaptive_table(runs, rule), f"{out}/adaptive.csv", float_format="%.6g")
    rms = spread[spread["row"] == "rms"].set_index("quantity")
    print(f"seed_windows_tables: {len(runs)} runs, {len(points)} points "
          f"({int((points['n_seeds'] >= 2).sum())} with two seeds or more); rms of the seeds' "
          f"normalised deviations over all: {rms.loc['all', 'rms']:.3g} "
          f"(dof {int(rms.loc['all', 'dof'])}) -> {out}")


if __name__ == "__main__":
    main()
