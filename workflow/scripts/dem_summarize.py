"""Collects the DEM runs of one study into tidy tables (pandas).

  dem_summarize.py --study NAME --runs-out RUNS.csv --out MEAN.csv VARIANT:A_UM:F:P:SEED:RUN.h5 ...

RUNS.csv: one row per run, the run's /summary values (vibro's block-average standard errors)
plus the wall power per grain w_d (seed Appendix B) from the /observables series.
MEAN.csv: one row per (variant, A, f, p): the mean over seeds, its uncertainty (standard error
of the seeds' spread, or the run's own error for one seed), and the seeds' min and max.
"""
import argparse
import math

import pandas as pd

from lib.runfile import read_observable, read_parameters, read_summary
from lib.stats import block_mean_stderr, mean_over_seeds
from lib.wfio import write_csv_atomic

# (table column, /summary attribute, its standard error attribute)
SUMMARY = [("K", "K", "K_stderr"), ("K_container", "K_container", "K_container_stderr"),
           ("Kbar", "Kbar", "Kbar_stderr"),
           ("omega_deg_s", "mean_omega_deg_s", "mean_omega_stderr_deg_s"),
           ("eta", "eta", "eta_stderr"), ("lid_z", "lid_z_mean", "lid_z_stderr")]
# The packing a run started from (vibro's /summary packing_*; nan for runs of older vibro):
# solid fraction, bed height (the lid's underside) and lid height at the end of preparation.
PACKING = [("packing_solid_fraction", "packing_solid_fraction"),
           ("packing_bed_height_m", "packing_bed_height_m"), ("packing_lid_z_m", "packing_lid_z_m")]


def read_run(path):
    s = read_summary(path)
    par = read_parameters(path)
    t0 = float(par["time.transient"]) if "time.transient" in par else math.nan
    row = {"Gamma": float(s["gamma"]), "Kp": float(s["Kp"]), "particles": int(s["particles"]),
           "loop_wall_time_s": float(s["loop_wall_time_s"]), "steps": int(s["steps"])}
    for col, key, err in SUMMARY:
        row[col] = float(s.get(key, math.nan))
        row[col + "_err"] = float(s.get(err, math.nan))
    for col, key in PACKING:
        row[col] = float(s.get(key, math.nan))
    # w_d = (N dt)^-1 sum_i F_i^wall . dS_i: the wall power per grain over the window.
    t, value = read_observable(path, "wall_power")
    sel = t >= (t0 if math.isfinite(t0) else t[0])
    wd, wd_err = block_mean_stderr(value[sel] / row["particles"])
    row["w_d"], row["w_d_err"] = wd, wd_err
    return row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--study", required=True)
    ap.add_argument("--runs-out", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    rows = []
    for item in a.runs:
        variant, amp_um, f, p, seed, path = item.split(":", 5)
        try:
            row = read_run(path)
        except (OSError, KeyError) as e:
            raise SystemExit(f"dem_summarize: run {path} (variant {variant}, A = {amp_um} um, "
                             f"f = {f} Hz, p = {p} Pa, seed {seed}) is unreadable: {e}")
        row.update(study=a.study, variant=variant, A_um=float(amp_um), A_m=float(amp_um) * 1e-6,
                   f_Hz=float(f), p_Pa=float(p), seed=int(seed))
        rows.append(row)
    runs = pd.DataFrame(rows)
    runs["w_d_over_K"] = runs["w_d"] / runs["K"]
    front = ["study", "variant", "A_um", "A_m", "f_Hz", "p_Pa", "seed", "Gamma"]
    runs = runs[front + [c for c in runs.columns if c not in front]]
    runs = runs.sort_values(["A_m", "p_Pa", "f_Hz", "seed"]).reset_index(drop=True)
    write_csv_atomic(runs, a.runs_out, float_format="%.8g")

    key = ["variant", "A_um", "A_m", "f_Hz", "p_Pa"]
    out = []
    for k, g in runs.groupby(key, sort=True):
        r = dict(zip(key, k))
        r.update(study=a.study, Gamma=float(g["Gamma"].iloc[0]), Kp=float(g["Kp"].iloc[0]),
                 n_seeds=len(g))
        for col in [c for c, _, _ in SUMMARY] + ["w_d"]:
            m, e = mean_over_seeds(g[col], g[col + "_err"])
            r[col], r[col + "_err"] = m, e
            r[col + "_seed_min"], r[col + "_seed_max"] = float(g[col].min()), float(g[col].max())
        for col, _ in PACKING:
            r[col] = float(g[col].mean())
        r["w_d_over_K"] = r["w_d"] / r["K"]
        r["w_d_over_K_err"] = abs(r["w_d_over_K"]) * math.hypot(
            r["w_d_err"] / r["w_d"] if r["w_d"] else math.nan, r["K_err"] / r["K"])
        out.append(r)
    mean = pd.DataFrame(out)
    mean = mean[["study"] + key + [c for c in mean.columns if c not in key + ["study"]]]
    write_csv_atomic(mean, a.out, float_format="%.8g")
    print(f"dem_summarize: {a.study}: {len(runs)} runs, {len(mean)} points -> {a.out}")


if __name__ == "__main__":
    main()
