"""The shaken bed of 500 grains (case shaken_bed_500): the settled initial state, the reference
run's trajectory (all grains at a few steps, some grains often), the divergence of perturbed
runs from it and the spread of their statistics."""
import math

import numpy as np

from .io import (CSV_COLS, clean, fmt, read_avetime, read_data_file, read_dump, write_traj_csv,
                 write_yaml)

STATE_COLS = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density"
STAT_NAMES = ["z_wall", "ke_trans_per_grain", "ke_rot_per_grain", "n_contacts_pair",
              "n_contacts_floor", "n_contacts_side", "z_cm"]


def write_divergence(runs, frames0, dt, refdir):
    """divergence.csv: how far the perturbed runs move from the reference run; returns the rows
    {step: [max dx, rms dx, max dv per run]} and the runs' names."""
    div_rows, div_cols = {}, []
    for name in [k for k in runs if k.startswith("perturb") or k == "roundoff"]:
        fr = read_dump(runs[name]["dir"] / "dump.traj")
        div_cols.append(name)
        for s in sorted(fr):
            dx = np.linalg.norm(fr[s][:, 1:4] - frames0[s][:, 1:4], axis=1)
            dv = np.linalg.norm(fr[s][:, 4:7] - frames0[s][:, 4:7], axis=1)
            div_rows.setdefault(s, []).extend([dx.max(), math.sqrt(np.mean(dx ** 2)), dv.max()])
    head = "step,time," + ",".join(f"{n}_max_dx,{n}_rms_dx,{n}_max_dv" for n in div_cols)
    (refdir / "divergence.csv").write_text(
        head + "\n" + "\n".join(f"{s},{fmt(s * dt)}," + ",".join(f"{v:.6e}" for v in div_rows[s])
                                for s in sorted(div_rows)) + "\n")
    return div_rows, div_cols


def write_statistics(runs, dt, refdir):
    """statistics.csv: the time series (every 100 steps) of every full-length run; returns the
    series {run: array}."""
    rows, series = [], {}
    for name, run in runs.items():
        if name in ("settle", "roundoff"):
            continue
        a = read_avetime(run["dir"] / "stats.txt")
        series[name] = a
        pr = run["params"]
        for r in a:
            rows.append(f"{name},{pr.get('perturb', '0.0')},{pr.get('seed', '0')},{int(r[0])},"
                        f"{fmt(r[0] * dt)}," + ",".join(fmt(v) for v in r[1:]))
    (refdir / "statistics.csv").write_text(
        "run,perturb_m_per_s,seed,step,time," + ",".join(STAT_NAMES) + "\n" + "\n".join(rows)
        + "\n")
    return series


def spread_of_means(series, dt, t0, t1):
    """Per statistic: each run's mean over the window [t0, t1] and their spread across runs."""
    spread = {}
    for j, nm in enumerate(STAT_NAMES[1:], start=2):
        means = {}
        for name, a in series.items():
            t = a[:, 0] * dt
            sel = (t >= t0) & (t <= t1)
            means[name] = float(np.mean(a[sel, j]))
        vals = np.array(list(means.values()))
        spread[nm] = {"window_mean_per_run": means, "mean": float(vals.mean()),
                      "std_across_runs": float(vals.std(ddof=1)),
                      "rel_std_across_runs": float(vals.std(ddof=1) / abs(vals.mean())),
                      "std_of_mean_estimate": float(vals.std(ddof=1) / math.sqrt(len(vals)))}
    return spread


def reduce_shaken_bed(case, runs, refdir):
    state = read_data_file(refdir / "initial.data")
    (refdir / "initial_state.csv").write_text(
        STATE_COLS + "\n"
        + "\n".join(f"{int(r[0])}," + ",".join(fmt(v) for v in r[1:]) for r in state) + "\n")
    ref = runs["seed0"]
    p = ref["params"]
    dt = float(p["dt"])
    frames0 = read_dump(ref["dir"] / "dump.traj")
    steps_all = list(range(0, 11)) + list(range(200, 2001, 200))
    n_all = write_traj_csv(refdir / "trajectory_all.csv", frames0, dt, steps=steps_all)
    tracked = set(range(1, 501, 25))
    n_tr = write_traj_csv(refdir / "trajectory_tracked.csv", frames0, dt,
                          steps=sorted(frames0), ids=tracked)
    div_rows, div_cols = write_divergence(runs, frames0, dt, refdir)
    series = write_statistics(runs, dt, refdir)
    t0, t1 = 0.2, float(p["nsteps"]) * dt
    A, period = float(p["A"]), float(p["period"])
    summary = {
        "case": case,
        "source": "LAMMPS (see lmp_version.txt); settle.in then input.in (command.txt); reduced "
                  "by workflow/scripts/lammps_reduce.py",
        "n_grains": int(len(state)), "dt_s": dt, "steps": int(p["nsteps"]),
        "skin_m": float(p["skin"]), "newton": "off", "gravity": [0.0, 0.0, -9.81],
        "cylinder_radius_m": float(p["Rcyl"]),
        "drive": {"z_wall": "A (1 - cos(2 pi t / period)) for floor and cylinder (fix wall/gran "
                            "wiggle z), t = step * dt", "A_m": A, "period_s": period,
                  "frequency_Hz": 1.0 / period,
                  "Gamma": (2 * math.pi / period) ** 2 * A / 9.81},
        "initial_state": "initial.data (write_data after 0.4 s of settling, v = omega = 0) = "
                         "initial_state.csv; every contact starts with empty tangential history",
        "mass_kg_lammps_formula": "4/3 pi r^3 density (read_data)",
        "perturbations": {k: {"perturb_m_per_s": r["params"].get("perturb", "0.0"),
                              "seed": r["params"].get("seed", "-"),
                              "steps": int(r["params"]["nsteps"])}
                          for k, r in runs.items() if k != "settle"},
        "perturbation_definition": "each velocity component += perturb * U(-1, 1) at t = 0 "
                                   "(LAMMPS random(), seeded)",
        "statistics_window_s": [t0, t1],
        "spread": spread_of_means(series, dt, t0, t1),
        "divergence_from_seed0_at": {
            name: {str(s): float(div_rows[s][3 * k]) for s in (10, 100, 500, 1000, 2000)}
            for k, name in enumerate(div_cols)},
        "files": {
            "initial_state.csv": STATE_COLS,
            "trajectory_all.csv": f"{CSV_COLS}; all grains at steps 0..10 and every 200 steps to "
                                  f"2000 ({n_all} rows)",
            "trajectory_tracked.csv": f"{CSV_COLS}; ids 1, 26, ..., 476 at steps 0..10 and every "
                                      f"10 steps to 2000 ({n_tr} rows)",
            "statistics.csv": "every 100 steps per run: instantaneous KE per grain, contacts",
            "divergence.csv": "max/rms |x_run - x_seed0| and max |v_run - v_seed0| per dumped "
                              "step (m, m/s)",
        },
    }
    write_yaml(refdir / "summary.yaml", clean(summary))
    return summary
