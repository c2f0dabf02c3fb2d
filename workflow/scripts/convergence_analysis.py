"""The convergence study's tables from its runs (rules/convergence.smk; functions in
convergence.py).

  convergence_analysis.py --section JSON --series-out SERIES.csv --table-out TABLE.csv
      --answers-out ANSWERS.csv PREP:VARIANT:A_UM:F:RUN.h5 ...

SERIES.csv: per run and quantity (K without vane and with it, <Omega> and the lid height), on a
time grid: the running mean from t0 with its block standard error (`running_*`, t = t0 + T),
and the mean of the sliding window (t - width, t] with its error (`window_*`).
TABLE.csv: per run and quantity: the packing's solid fraction, the value over the compared
(quick-scale) window and over the seed window (t0, t0 + T], their difference in combined
standard errors, and the T from which the relative error stays within the target (measured on
the grid and extrapolated with 1/sqrt(T) from the full window).
ANSWERS.csv: per point, variant and quantity: after what time the two preparations' window
means agree within 2 combined standard errors, the T each target needs (the larger of the two
preparations), and the compared window's bias for each preparation.
"""
import argparse
import json
import math
import sys
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from convergence import (agreement_time, difference_in_se, running_means,  # noqa: E402
                         sliding_means, window_for_precision, window_mean)
from wfio import write_csv_atomic  # noqa: E402

# quantity -> (observable series, target key in the section's `targets`, which variants have it)
QUANTITIES = {
    "K": ("granular_temperature", "K", ("vane", "novane")),
    "omega_deg_s": ("vane_omega", "omega", ("vane",)),
    "lid_z": ("lid_z", "lid_z", ("vane", "novane")),
}


def read_series(path, name):
    with h5py.File(path, "r") as f:
        g = f[f"observables/{name}"]
        return g["time"][:].astype(float), g["value"][:].astype(float)


def read_summary(path):
    with h5py.File(path, "r") as f:
        return {k: (float(v) if np.isscalar(v) and not isinstance(v, (bytes, str)) else v)
                for k, v in f["summary"].attrs.items()}


def read_torque(path):
    """The vane's applied torque [N m] from the run's /parameters (nan without a vane)."""
    with h5py.File(path, "r") as f:
        p = f["parameters"].attrs
        return float(p["scene.torque"]) if "scene.torque" in p else math.nan


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--section", required=True)
    ap.add_argument("--series-out", required=True)
    ap.add_argument("--table-out", required=True)
    ap.add_argument("--answers-out", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    sec = json.loads(a.section)
    t0, T = float(sec["time"]["transient"]), float(sec["time"]["measure"])
    q0, qT = float(sec["compare_window"]["transient"]), float(sec["compare_window"]["measure"])
    width = float(sec["window_s"])
    n_grid = int(sec.get("grid_points", 60))
    targets = sec["targets"]
    grid_T = np.linspace(T / n_grid, T, n_grid)
    ends = np.arange(width, t0 + T + 1e-12, width)

    series_rows, table_rows, windows = [], [], {}
    for item in a.runs:
        prep, variant, amp, f, path = item.split(":", 4)
        s = read_summary(path)
        torque = read_torque(path) if variant == "vane" else math.nan
        for q, (obs, tkey, variants) in QUANTITIES.items():
            if variant not in variants:
                continue
            t, y = read_series(path, obs)
            key = dict(prep=prep, variant=variant, A_um=float(amp), f_Hz=float(f), quantity=q)
            run = running_means(t, y, t0, grid_T)
            win = sliding_means(t, y, width, ends)
            windows[(prep, variant, float(amp), float(f), q)] = win
            for tt, (m, e) in zip(t0 + grid_T, run):
                series_rows.append(dict(key, kind="running", t_s=tt, mean=m, se=e))
            for tt, (m, e) in zip(ends, win):
                series_rows.append(dict(key, kind="window", t_s=tt, mean=m, se=e))
            vq, eq = window_mean(t, y, q0, q0 + qT)
            vs, es = window_mean(t, y, t0, t0 + T)
            target = float(targets.get(tkey, math.nan))
            meas, extrap = window_for_precision(grid_T, run, target) if np.isfinite(target) \
                else (math.nan, math.nan)
            table_rows.append(dict(
                key, solid_fraction=s.get("packing_solid_fraction", math.nan),
                bed_height_m=s.get("packing_bed_height_m", math.nan),
                torque_N_m=torque,
                compare_t0_s=q0, compare_T_s=qT, value_compare=vq, se_compare=eq,
                t0_s=t0, T_s=T, value_seed=vs, se_seed=es,
                diff_in_se=difference_in_se(vq, eq, vs, es),
                rel_diff=(vq - vs) / vs if vs else math.nan,
                rel_se_seed=abs(es / vs) if vs else math.nan, target_rel_se=target,
                T_for_target_measured_s=meas, T_for_target_extrapolated_s=extrap))

    table = pd.DataFrame(table_rows)
    answers = []
    preps = list(sec["preparations"])
    if not table.empty:
        for (variant, amp, f, q), g in table.groupby(["variant", "A_um", "f_Hz", "quantity"]):
            r = dict(variant=variant, A_um=amp, f_Hz=f, quantity=q, window_s=width)
            have = [p for p in preps if (p, variant, amp, f, q) in windows]
            if len(have) >= 2:
                r["agree_after_s"] = agreement_time(ends, width, windows[(have[0], variant, amp, f, q)],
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
    write_csv_atomic(pd.DataFrame(series_rows), a.series_out, float_format="%.8g")
    write_csv_atomic(table, a.table_out, float_format="%.6g")
    write_csv_atomic(pd.DataFrame(answers), a.answers_out, float_format="%.6g")
    print(pd.DataFrame(answers).to_string(index=False))


if __name__ == "__main__":
    main()
