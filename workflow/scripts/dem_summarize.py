"""Collects the DEM runs of one study into tidy tables (pandas).

  dem_summarize.py --study NAME --runs-out RUNS.csv --out MEAN.csv VARIANT:A_UM:F:P:SEED:RUN.h5 ...

RUNS.csv: one row per run, the run's /summary values plus, from the /observables series, the
seed's wall power per grain w_d (sum F_wall . v_grain / N, /observables/wall_power_grains; nan
for runs that do not record it) and the drive's input per grain w_drive (F . v_wall / N,
/observables/wall_power), two different quantities (docs/model.md, "Wall power"). Every
time mean's standard error `<col>_err` comes from its series' autocorrelation over the window
[t0, t0 + T] (lib/run_errors.py, pymbar; with `_g`, `_n_eff`, `_t_eq_s`); the engine's 16-block
error is kept as `<col>_err_block`. docs/statistics.md.
MEAN.csv: one row per (variant, A, f, p): the seeds combined with their in-run errors
(stats.combine_seeds: inverse-variance weighted mean, its error scaled by the Birge ratio
`<col>_birge` when the seeds scatter more than their errors; `<col>_err_internal` unscaled),
the block errors combined as before (`<col>_err_block`), and the seeds' min and max.
"""
import argparse
import math

import pandas as pd

from lib.run_errors import acf_columns, measuring_window, window_values
from lib.runfile import read_parameters, read_summary
from lib.stats import block_mean_stderr, combine_seeds, mean_over_seeds
from lib.wfio import write_csv_atomic

# (table column, /summary attribute, its standard error attribute)
SUMMARY = [("K", "K", "K_stderr"), ("K_container", "K_container", "K_container_stderr"),
           ("Kbar", "Kbar", "Kbar_stderr"),
           ("omega_deg_s", "mean_omega_deg_s", "mean_omega_stderr_deg_s"),
           ("eta", "eta", "eta_stderr"), ("lid_z", "lid_z_mean", "lid_z_stderr")]
# The packing a run started from (vibro's /summary packing_*; nan for runs of older vibro):
# solid fraction, bed height (the lid's underside) and lid height at the end of preparation.
# The time means whose error comes from the series' autocorrelation (lib/run_errors.py).
ERROR_COLUMNS = [c for c, _, _ in SUMMARY] + ["w_drive", "w_d"]
PACKING = [("packing_solid_fraction", "packing_solid_fraction"),
           ("packing_bed_height_m", "packing_bed_height_m"), ("packing_lid_z_m", "packing_lid_z_m")]


def read_run(path):
    s = read_summary(path)
    par = read_parameters(path)
    t0, t1 = measuring_window(par, s)
    row = {"Gamma": float(s["gamma"]), "Kp": float(s["Kp"]), "particles": int(s["particles"]),
           "loop_wall_time_s": float(s["loop_wall_time_s"]), "steps": int(s["steps"])}
    acf = acf_columns(path)
    for col, key, err in SUMMARY:
        row[col] = float(s.get(key, math.nan))
        row[col + "_err_block"] = float(s.get(err, math.nan))
    for col, key in PACKING:
        row[col] = float(s.get(key, math.nan))
    # The drive's input F . v_wall per grain over the window, and the seed's Appendix B w_d =
    # (N dt)^-1 sum_i F_i^wall . dS_i of the grains (vibro's /observables/wall_power_grains).
    value = window_values(path, "wall_power", t0, t1, par)  # its interval means, if any
    row["w_drive"], row["w_drive_err_block"] = block_mean_stderr(value / row["particles"])
    row["w_d"] = acf["w_d_acf_mean"]  # nan for a run that does not record it
    row["w_d_err_block"] = math.nan
    for col in [c for c in ERROR_COLUMNS if c in row]:
        row[col + "_err"] = acf[col + "_se_acf"]
        for suffix in ("_g", "_n_eff", "_t_eq_s"):
            row[col + suffix] = acf[col + suffix]
    return row


def seed_columns(col, g):
    """A point's columns for one quantity from its runs g (docs/statistics.md, Seeds)."""
    m, e, internal, birge, _ = combine_seeds(g[col], g[col + "_err"])
    if not math.isfinite(m):   # no run with a finite error (e.g. one-sample windows): plain mean
        m = float(g[col].mean())
    return {col: m, col + "_err": e, col + "_err_internal": internal, col + "_birge": birge,
            col + "_err_block": mean_over_seeds(g[col], g[col + "_err_block"])[1],
            col + "_seed_min": float(g[col].min()), col + "_seed_max": float(g[col].max())}


def eta_from_omega(r, g):
    """A point's eta from its combined <Omega> (eta = torque / |<Omega>|, error propagated):
    weighting each seed's eta by its own error would favour the seeds with the smaller eta,
    whose error is the smaller; the block-error columns keep the plain mean's."""
    om, om_err = r["omega_deg_s"], r["omega_deg_s_err"]
    torque = float((g["eta"] * g["omega_deg_s"].abs()).mean())
    if not (math.isfinite(om) and om != 0 and math.isfinite(torque)):
        return {}
    eta = torque / abs(om)
    rel = eta / abs(om)
    return {"eta": eta, "eta_err": rel * om_err,
            "eta_err_internal": rel * r["omega_deg_s_err_internal"],
            "eta_birge": r["omega_deg_s_birge"]}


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
    runs["w_drive_over_K"] = runs["w_drive"] / runs["K"]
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
        for col in [c for c in ERROR_COLUMNS if c in runs]:
            r.update(seed_columns(col, g))
        r.update(eta_from_omega(r, g))
        for col, _ in PACKING:
            r[col] = float(g[col].mean())
        for w in ("w_d", "w_drive"):
            r[w + "_over_K"] = r[w] / r["K"]
            r[w + "_over_K_err"] = abs(r[w + "_over_K"]) * math.hypot(
                r[w + "_err"] / r[w] if r[w] else math.nan, r["K_err"] / r["K"])
        out.append(r)
    mean = pd.DataFrame(out)
    mean = mean[["study"] + key + [c for c in mean.columns if c not in key + ["study"]]]
    write_csv_atomic(mean, a.out, float_format="%.8g")
    print(f"dem_summarize: {a.study}: {len(runs)} runs, {len(mean)} points -> {a.out}")


if __name__ == "__main__":
    main()
