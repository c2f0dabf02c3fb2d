"""Reduce raw LAMMPS output of the cross-check cases to small CSV/YAML files.

Called by lammps_run.py (reduce_case). Numbers are written with repr(), the
shortest text that reads back to the same double, so nothing is lost from the
%.17g dumps.
"""
import math
import re
from pathlib import Path

import numpy as np
import yaml

KN, KT, GAMMA_N, GAMMA_T, MU = 6.1e7, 7.0e7, 2.9e7, 2.3e5, 0.5
RADIUS, DENSITY = 0.002, 8057.0
TRAJ_COLS = ["id", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz",
             "fx", "fy", "fz", "tqx", "tqy", "tqz"]
CSV_COLS = "step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz"


# ----------------------------------------------------------------------------- io helpers
def read_dump(path: Path) -> dict:
    """LAMMPS custom dump -> {step: array (n, ncols) sorted by id}; columns as dumped."""
    frames, lines, i = {}, Path(path).read_text().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            assert lines[i + 8].startswith("ITEM: ATOMS") or lines[i + 8].startswith("ITEM: ENTRIES")
            block = lines[i + 9:i + 9 + n]
            arr = np.array([[float(v) for v in row.split()] for row in block]).reshape(n, -1)
            frames[step] = arr[np.argsort(arr[:, 0])] if "ATOMS" in lines[i + 8] else arr
            i += 9 + n
        else:
            i += 1
    return frames


def read_avetime(path: Path) -> np.ndarray:
    return np.loadtxt(path, comments="#", ndmin=2)


def fmt(v) -> str:
    return repr(float(v))


def yf(v) -> str:
    """float for YAML 1.1 readers too: the mantissa always has a dot (1.0e-07, not 1e-07)."""
    s = repr(float(v))
    if "e" in s and "." not in s.split("e")[0]:
        m, e = s.split("e")
        s = f"{m}.0e{e}"
    return s


def write_traj_csv(path: Path, frames: dict, dt: float, steps=None, ids=None) -> int:
    rows = []
    for step in (sorted(frames) if steps is None else steps):
        arr = frames[step]
        t = fmt(step * dt)
        for row in arr:
            if ids is not None and int(row[0]) not in ids:
                continue
            rows.append(f"{step},{t},{int(row[0])}," + ",".join(fmt(v) for v in row[1:16]))
    Path(path).write_text(CSV_COLS + "\n" + "\n".join(rows) + "\n")
    return len(rows)


def write_yaml(path: Path, data: dict, header: str = "") -> None:
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
    Path(path).write_text(header + text)


def log_mass(log: str) -> float:
    m = re.search(r"^MASS1 (\S+)", log, re.M)
    return float(m.group(1)) if m else None


def clean(x):
    """numpy scalars/arrays -> plain python for yaml."""
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple, np.ndarray)):
        return [clean(v) for v in x]
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x)
    return x


def contact_window(force1: np.ndarray) -> dict:
    """first/last step with a nonzero contact force on atom 1 (per-step output)."""
    steps = force1[force1[:, 1] > 0.0, 0].astype(int)
    if len(steps) == 0:
        return {"first_step": None, "last_step": None, "n_steps": 0}
    return {"first_step": int(steps.min()), "last_step": int(steps.max()),
            "n_steps_with_force": int(len(steps)),
            "contiguous": bool(len(steps) == steps.max() - steps.min() + 1)}


# ----------------------------------------------------------------------------- two grains
def reduce_two_grains(case, run, refdir):
    p, d = run["params"], run["dir"]
    dt, every = float(p["dt"]), int(p["dump_every"])
    frames = read_dump(d / "dump.traj")
    nrows = write_traj_csv(refdir / "trajectory.csv", frames, dt)
    mass = log_mass(run["log"])
    win = contact_window(read_avetime(d / "force1.txt"))
    steps = sorted(frames)
    a0, a1 = frames[steps[0]], frames[steps[-1]]
    # contact frames (dumped) and the frame of maximum normal force
    ratios, fns, info = [], [], []
    for s in steps:
        f = frames[s]
        dx = f[0, 1:4] - f[1, 1:4]
        dist = np.linalg.norm(dx)
        n = dx / dist
        F = f[0, 10:13]
        if np.linalg.norm(F) == 0.0:
            continue
        fn = F @ n
        ft = np.linalg.norm(F - fn * n)
        fns.append((abs(fn), s, n, 2 * RADIUS - dist))
        ratios.append((s, ft / abs(fn) if fn != 0 else np.inf))
    fmax, smax, nmax, dmax = max(fns, key=lambda t: t[0])
    r = np.array([q for _, q in ratios])

    def rel(fr):
        vrel = fr[0, 4:7] - fr[1, 4:7]
        w = RADIUS * fr[0, 7:10] + RADIUS * fr[1, 7:10]
        vn = vrel @ nmax
        vt = vrel - vn * nmax
        slip = vt - np.cross(w, nmax)
        return vrel, vn, vt, slip

    vr0, vn0, vt0, sl0 = rel(a0)
    vr1, vn1, vt1, sl1 = rel(a1)
    summary = {
        "case": case,
        "source": "LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by "
                  "workflow/scripts/lammps_reduce.py",
        "dt_s": dt, "steps": int(p["nsteps"]), "dump_every": every, "skin_m": float(p["skin"]),
        "newton": "off", "gravity": [0.0, 0.0, 0.0],
        "mass_kg_lammps": mass, "radius_m": RADIUS, "density_kg_m3": DENSITY,
        "contact": {**win,
                    "duration_s": None if win["first_step"] is None else
                    (win["last_step"] - win["first_step"] + 1) * dt,
                    "resolution": "1 step (per-step |F| on atom 1, force1.txt); duration = "
                                  "(last - first + 1) * dt"},
        "max_normal_force_N": fmax, "step_of_max_normal_force": smax,
        "overlap_at_max_force_m": dmax,
        "normal_at_max_force": nmax.tolist(),
        "relative_velocity_before": vr0.tolist(), "relative_velocity_after": vr1.tolist(),
        "restitution_normal": abs(vn1) / abs(vn0),
        "restitution_definition": "|(v1 - v2).n| after / before, n = unit(x1 - x2) at the "
                                  "dumped frame of max normal force; 'after' = last dumped step",
    }
    if case.startswith("oblique"):
        summary.update({
            "incidence_angle_deg": math.degrees(math.atan2(np.linalg.norm(vt0), abs(vn0))),
            "rebound_angle_deg": math.degrees(math.atan2(np.linalg.norm(vt1), abs(vn1))),
            "angle_definition": "atan(|v_t| / |v_n|) of the relative centre velocity v1 - v2 "
                                "w.r.t. n (n at the frame of max normal force)",
            "contact_slip_velocity_before": sl0.tolist(),
            "contact_slip_velocity_after": sl1.tolist(),
            "spins_before": {"1": a0[0, 7:10].tolist(), "2": a0[1, 7:10].tolist()},
            "spins_after": {"1": a1[0, 7:10].tolist(), "2": a1[1, 7:10].tolist()},
            "velocities_after": {"1": a1[0, 4:7].tolist(), "2": a1[1, 4:7].tolist()},
            "max_Ft_over_Fn": float(r.max()),
            "Ft_over_Fn_first_contact_frame": float(r[0]),
            "Ft_over_Fn_first_frames": [float(v) for v in r[:8]],
            "fraction_of_contact_frames_sliding": float(np.mean(r >= 0.999 * MU)),
            "ratio_definition": "F on grain 1 split along n = unit(x1 - x2); dumped frames "
                                "(every dump_every steps) with nonzero force; sliding = "
                                "|Ft| >= 0.999 mu |Fn|",
        })
    summary["csv"] = {"file": "trajectory.csv", "rows": nrows, "columns": CSV_COLS,
                      "rows_are": f"one per grain per dumped step (every {every} steps, "
                                  f"step 0 included); forces/torques of that step, end-of-step "
                                  f"velocities"}
    write_yaml(refdir / "summary.yaml", clean(summary))
    return summary, frames


# ----------------------------------------------------------------------------- one grain + wall
def wall_geometry(kind, pos, t, A, period):
    """unit normal (wall -> grain), distance centre-surface, LAMMPS rwall, geometric rwall."""
    w = 2.0 * math.pi / period
    if kind == "plane":
        zw = A * (1.0 - math.cos(w * t))
        return np.array([0.0, 0.0, 1.0]), pos[2] - zw, 0.0, math.inf
    if kind == "cylinder":
        rho = math.hypot(pos[0], pos[1])
        n = -np.array([pos[0], pos[1], 0.0]) / rho
        return n, 0.01 - rho, -2.0 * 0.01, -0.01
    # cone (static or moving along z by dz)
    dz = A * (1.0 - math.cos(w * t))
    p = np.array([pos[0], pos[1], pos[2] - dz])
    rho = math.hypot(p[0], p[1])
    e = np.array([p[0] / rho, p[1] / rho, 0.0])
    a, b = 0.01 * e, 0.045 * e + np.array([0.0, 0.0, 0.015])
    s = np.clip((p - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
    xs = a + s * (b - a)
    d = p - xs
    rloc = 0.01 + xs[2] * (0.045 - 0.01) / 0.015
    cosa = 0.015 / math.hypot(0.015, 0.035)  # normal's radial share: true curvature r_loc/cos
    return d / np.linalg.norm(d), float(np.linalg.norm(d)), -2.0 * rloc, -rloc / cosa


def reduce_wall(case, run, refdir):
    p, d = run["params"], run["dir"]
    dt, every = float(p["dt"]), int(p["dump_every"])
    kind = case.split("_")[1]
    moving = case.endswith("moving")
    A = float(p["A"]) if moving else 0.0
    period = float(p["period"])
    w = 2.0 * math.pi / period
    frames = read_dump(d / "dump.traj")
    nrows = write_traj_csv(refdir / "trajectory.csv", frames, dt)
    mass = log_mass(run["log"])
    win = contact_window(read_avetime(d / "force1.txt"))
    steps = sorted(frames)

    def vwall(step):
        if not moving:
            return np.zeros(3)
        if kind == "cone":  # region move: backward difference of dz, 0 at step 0
            if step == 0:
                return np.zeros(3)
            dzf = lambda s: A * (1.0 - math.cos(w * s * dt))
            return np.array([0.0, 0.0, (dzf(step) - dzf(step - 1)) / dt])
        return np.array([0.0, 0.0, A * w * math.sin(w * step * dt)])

    def vwall_analytic(step):  # what an analytic wall velocity would give (cone check only)
        return np.array([0.0, 0.0, A * w * math.sin(w * step * dt)])

    cont, checks, checks_an = [], [], []
    for s in steps:
        f = frames[s][0]
        F = f[10:13]
        if np.linalg.norm(F) == 0.0:
            continue
        n, dist, rw_lmp, rw_geo = wall_geometry(kind, f[1:4], s * dt if kind != "plane" else s * dt,
                                                A, period)
        delta = RADIUS - dist
        fn = F @ n
        ft = np.linalg.norm(F - fn * n)
        cont.append((s, fn, ft, delta, n))
        vhalf = f[4:7] - 0.5 * dt * F / mass     # velocity the force was computed with
        vn = (vhalf - vwall(s)) @ n
        if delta > 0:
            rstar = (fn / (KN * delta - mass * GAMMA_N * vn)) ** 2 / delta
            checks.append((s, delta, rstar))
            vn_an = (vhalf - vwall_analytic(s)) @ n
            checks_an.append((s, delta, (fn / (KN * delta - mass * GAMMA_N * vn_an)) ** 2 / delta,
                              rw_lmp))
    smax, fnmax, _, dmax, nmax = max(cont, key=lambda c: c[1])
    ratios = np.array([c[2] / abs(c[1]) for c in cont])
    a0, a1 = frames[steps[0]][0], frames[steps[-1]][0]
    vw_first = vwall(win["first_step"])
    vw_last = vwall(win["last_step"])
    vn0 = (a0[4:7] - vw_first) @ nmax
    vn1 = (a1[4:7] - vw_last) @ nmax
    # curvature check on frames with at least 20 % of the max overlap
    good = [c for c in checks if c[1] > 0.2 * dmax]
    rs = np.array([c[2] for c in good])
    _, _, rw_lmp, rw_geo = wall_geometry(kind, frames[smax][0][1:4], smax * dt, A, period)
    rstar_lmp = RADIUS if rw_lmp == 0 else RADIUS * rw_lmp / (rw_lmp + RADIUS)
    rstar_geo = RADIUS if math.isinf(rw_geo) else RADIUS * rw_geo / (rw_geo + RADIUS)
    rinf = float(np.median(rs))
    # per-frame comparison with the LAMMPS formula (the contact point, hence r_local, moves)
    rl = lambda rw: RADIUS if rw == 0 else RADIUS * rw / (rw + RADIUS)
    per_frame = [abs(c[2] - rl(c[3])) / rl(c[3]) for c in checks_an if c[1] > 0.2 * dmax]
    per_frame_bd = []
    for c in checks:
        if c[1] > 0.2 * dmax:
            _, _, rwf, _ = wall_geometry(kind, frames[c[0]][0][1:4], c[0] * dt, A, period)
            per_frame_bd.append(abs(c[2] - rl(rwf)) / rl(rwf))
    summary = {
        "case": case,
        "source": "LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by "
                  "workflow/scripts/lammps_reduce.py",
        "dt_s": dt, "steps": int(p["nsteps"]), "dump_every": every, "skin_m": float(p["skin"]),
        "newton": "off", "gravity": [0.0, 0.0, 0.0], "wall": kind, "moving": moving,
        "drive": ({"z_wall": "A (1 - cos(2 pi t / period)), t = step * dt",
                   "A_m": A, "period_s": period,
                   "wall_velocity": ("backward difference (dz(t_n) - dz(t_n-1)) / dt, 0 at step 0"
                                     if kind == "cone" else "analytic A w sin(w t)")}
                  if moving else None),
        "mass_kg_lammps": mass, "radius_m": RADIUS, "density_kg_m3": DENSITY,
        "contact": {**win, "duration_s": (win["last_step"] - win["first_step"] + 1) * dt,
                    "resolution": "1 step (per-step |F| on the grain, force1.txt)"},
        "max_normal_force_N": float(fnmax), "step_of_max_normal_force": int(smax),
        "overlap_at_max_force_m": float(dmax), "normal_at_max_force": nmax.tolist(),
        "velocity_before": a0[4:7].tolist(), "velocity_after": a1[4:7].tolist(),
        "spin_before": a0[7:10].tolist(), "spin_after": a1[7:10].tolist(),
        "wall_velocity_at_first_contact_step": vw_first.tolist(),
        "wall_velocity_at_last_contact_step": vw_last.tolist(),
        "restitution_normal": float(abs(vn1) / abs(vn0)),
        "restitution_definition": "|(v - v_wall).n| after / before; v_wall at the first / last "
                                  "contact step; n at the dumped frame of max normal force",
        "max_Ft_over_Fn": float(ratios.max()),
        "fraction_of_contact_frames_sliding": float(np.mean(ratios >= 0.999 * MU)),
        "curvature_check": {
            "method": "R* = (Fn / (kn delta - m gamma_n v_n))^2 / delta on dumped contact frames "
                      "with delta > 0.2 delta_max; v_n from the half-step velocity "
                      "v - dt/2 F/m (the one LAMMPS used) minus the wall velocity",
            "frames_used": int(len(rs)),
            "R_star_inferred_median_m": rinf,
            "R_star_inferred_min_max_m": [float(rs.min()), float(rs.max())],
            "rwall_lammps_m": rw_lmp,
            "R_star_lammps_formula_m": rstar_lmp,
            "R_star_true_geometry_m": rstar_geo,
            "rwall_true_geometry_m": None if math.isinf(rw_geo) else rw_geo,
            "rel_diff_inferred_vs_lammps_formula": abs(rinf - rstar_lmp) / rstar_lmp,
            "rel_diff_inferred_vs_true_geometry": abs(rinf - rstar_geo) / rstar_geo,
            "max_rel_diff_per_frame_vs_lammps_formula": float(max(per_frame_bd)),
            **({"max_rel_diff_per_frame_if_wall_velocity_were_analytic": float(max(per_frame)),
                "note": "the region's wall velocity is the backward difference: with it the "
                        "inferred R* matches per frame, with the analytic A w sin(w t) it does not"}
               if moving and kind == "cone" else {}),
        },
        "csv": {"file": "trajectory.csv", "rows": nrows, "columns": CSV_COLS,
                "rows_are": f"one per dumped step (every {every} steps, step 0 included)"},
    }
    write_yaml(refdir / "summary.yaml", clean(summary))
    return summary, frames


# ----------------------------------------------------------------------------- shaken bed
def read_data_file(path: Path) -> np.ndarray:
    """write_data of atom_style sphere -> rows id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density."""
    lines = Path(path).read_text().splitlines()
    atoms, vels, sec = {}, {}, None
    for ln in lines:
        s = ln.strip()
        if s.startswith("Atoms"):
            sec = "a"
            continue
        if s.startswith("Velocities"):
            sec = "v"
            continue
        if not s or sec is None:
            continue
        f = s.split()
        if sec == "a" and len(f) >= 7:
            atoms[int(f[0])] = (float(f[2]), float(f[3]), float(f[4]), float(f[5]), float(f[6]))
        elif sec == "v" and len(f) == 7:
            vels[int(f[0])] = tuple(float(v) for v in f[1:7])
    rows = []
    for i in sorted(atoms):
        diam, dens, x, y, z = atoms[i]
        rows.append([i, x, y, z, *vels.get(i, (0.0,) * 6), 0.5 * diam, dens])
    return np.array(rows)


def reduce_shaken_bed(case, runs, refdir):
    state = read_data_file(refdir / "initial.data")
    cols = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density"
    (refdir / "initial_state.csv").write_text(
        cols + "\n" + "\n".join(f"{int(r[0])}," + ",".join(fmt(v) for v in r[1:]) for r in state)
        + "\n")
    ref = runs["seed0"]
    p = ref["params"]
    dt = float(p["dt"])
    frames0 = read_dump(ref["dir"] / "dump.traj")
    steps_all = list(range(0, 11)) + list(range(200, 2001, 200))
    n_all = write_traj_csv(refdir / "trajectory_all.csv", frames0, dt, steps=steps_all)
    tracked = set(range(1, 501, 25))
    n_tr = write_traj_csv(refdir / "trajectory_tracked.csv", frames0, dt,
                          steps=sorted(frames0), ids=tracked)
    # divergence of perturbed runs from the reference run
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
    # statistics time series (every 100 steps) of all full-length runs
    stat_names = ["z_wall", "ke_trans_per_grain", "ke_rot_per_grain", "n_contacts_pair",
                  "n_contacts_floor", "n_contacts_side", "z_cm"]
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
        "run,perturb_m_per_s,seed,step,time," + ",".join(stat_names) + "\n" + "\n".join(rows) + "\n")
    t0, t1 = 0.2, float(p["nsteps"]) * dt
    spread = {}
    for j, nm in enumerate(stat_names[1:], start=2):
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
        "spread": spread,
        "divergence_from_seed0_at": {
            name: {str(s): float(div_rows[s][3 * k]) for s in (10, 100, 500, 1000, 2000)}
            for k, name in enumerate(div_cols)},
        "files": {
            "initial_state.csv": cols,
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


# ----------------------------------------------------------------------------- energy
def reduce_energy(case, run, refdir):
    p, d = run["params"], run["dir"]
    dt = float(p["dt"])
    e = read_avetime(d / "energy_steps.txt")
    step, zw, vw, fzfl, fzsd, ket, ker, pe, ufl, usd = e.T
    pw_fl, pw_sd = fzfl * vw, fzsd * vw
    cum = lambda pw: np.concatenate([[0.0], np.cumsum(0.5 * (pw[1:] + pw[:-1]) * dt)])
    w_fl, w_sd = cum(pw_fl), cum(pw_sd)
    pairs = read_dump(d / "dump.pairs")
    rstar = RADIUS / 2.0
    upair = {}
    for s, arr in pairs.items():
        delta = 2 * RADIUS - arr[:, 0]
        delta = delta[delta > 0]
        upair[s] = float(np.sum(0.4 * KN * math.sqrt(rstar) * delta ** 2.5))
    every = 10
    idx = np.arange(0, len(step), every)
    e0 = ket[0] + ker[0] + pe[0] + ufl[0] + usd[0] + upair[0]
    rows = []
    diss = []
    for i in idx:
        s = int(step[i])
        eel = ufl[i] + usd[i] + upair[s]
        w = w_fl[i] + w_sd[i]
        dis = w - (ket[i] + ker[i] + pe[i] + eel - e0)
        diss.append(dis)
        rows.append(f"{s},{fmt(s * dt)},{fmt(zw[i])},{fmt(vw[i])},{fmt(w)},{fmt(w_fl[i])},"
                    f"{fmt(w_sd[i])},{fmt(ket[i])},{fmt(ker[i])},{fmt(pe[i])},{fmt(ufl[i] + usd[i])},"
                    f"{fmt(upair[s])},{fmt(dis)}")
    cols = ("step,time,z_wall,v_wall,W_walls,W_floor,W_side,KE_trans,KE_rot,PE_grav,"
            "E_el_wall,E_el_pair,dissipation")
    (refdir / "energy.csv").write_text(cols + "\n" + "\n".join(rows) + "\n")
    diss = np.array(diss)
    summary = {
        "case": case,
        "source": "LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by "
                  "workflow/scripts/lammps_reduce.py",
        "initial_state": "../shaken_bed_500/initial.data (= initial_state.csv)",
        "dt_s": dt, "steps": int(p["nsteps"]), "skin_m": float(p["skin"]), "newton": "off",
        "drive": {"A_m": float(p["A"]), "period_s": float(p["period"]),
                  "z_wall": "A (1 - cos(2 pi t/period)), v_wall = A w sin(w t), t = step*dt"},
        "definitions": {
            "W_walls": "trapezoid sum over every step of P = (Fz_floor + Fz_side) * v_wall; "
                       "Fz_* = sum over grains of the z force of that wall (fix wall/gran "
                       "'contacts' column 4), computed with the wall velocity of that step",
            "KE_trans": "compute ke (sum 1/2 m v^2, end-of-step velocities)",
            "KE_rot": "compute erotate/sphere (sum 1/2 (2/5 m r^2) w^2)",
            "PE_grav": "sum m g z (z = 0 at the floor's rest position)",
            "E_el_wall": "sum 2/5 kn sqrt(R*) delta^(5/2) over wall contacts, R* = r (floor), "
                         "r rw/(rw + r) with rw = -2 R (cylinder, LAMMPS convention)",
            "E_el_pair": "the same over grain-grain contacts, R* = r/2 (from a local dump of "
                         "pair distances every 10 steps)",
            "dissipation": "W_walls - [(KE_trans + KE_rot + PE_grav + E_el) - same at t=0]; "
                           "tangential spring energy is not included",
        },
        "final": {"time_s": float(step[idx[-1]] * dt), "W_walls_J": float(w_fl[-1] + w_sd[-1]),
                  "W_floor_J": float(w_fl[-1]), "W_side_J": float(w_sd[-1]),
                  "dissipation_J": float(diss[-1])},
        "dissipation_decreasing_intervals_fraction": float(np.mean(np.diff(diss) < 0)),
        "dissipation_min_J": float(diss.min()),
        "max_E_el_J": float(np.max(ufl + usd)) + max(upair.values()),
        "csv": {"file": "energy.csv", "columns": cols, "rows_are": "every 10 steps"},
    }
    write_yaml(refdir / "summary.yaml", clean(summary))
    return summary


# ----------------------------------------------------------------------------- vibro configs
def vibro_config(case, summary, frames, params, refdir):
    cfgdir = refdir.parent / "vibro_configs"
    cfgdir.mkdir(exist_ok=True)
    lines = [f"# vibro config for the LAMMPS reference case reference/lammps/{case}/",
             "# generated by workflow/scripts/lammps_reduce.py; initial state = LAMMPS step 0",
             "scene:", "  kind: particles"]
    walls, drive, gravity = [], None, [0.0, 0.0, 0.0]
    if frames is not None:
        lines.append("  particles:")
        for row in frames[min(frames)]:
            lines.append("    - {x: [%s], v: [%s], omega: [%s], radius: %s, density: %s}" % (
                ", ".join(yf(v) for v in row[1:4]), ", ".join(yf(v) for v in row[4:7]),
                ", ".join(yf(v) for v in row[7:10]), yf(RADIUS), yf(DENSITY)))
    else:
        lines.append("  particles_file: ../shaken_bed_500/initial_state.csv")
    moving = case.endswith("moving") or "shaken" in case
    if "plane" in case or "shaken" in case:
        walls.append("    - {type: plane, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], "
                     f"moving: {str(moving).lower()}}}   # LAMMPS rwall = 0: R* = r")
    if "cylinder" in case or "shaken" in case:
        R = 0.02 if "shaken" in case else 0.01
        walls.append(f"    - {{type: cylinder, axis: z, radius: {yf(R)}, center: [0.0, 0.0], "
                     f"zmin: -1.0, zmax: 1.0, moving: {str(moving).lower()}}}"
                     f"   # LAMMPS rwall = -2R = {-2 * R}: R* = 2Rr/(2R - r)")
    if "cone" in case:
        walls.append("    - {type: cone, axis: z, center: [0.0, 0.0], r_bottom: 0.01, "
                     "r_top: 0.045, z_bottom: 0.0, z_top: 0.015, "
                     f"moving: {str(moving).lower()}}}"
                     "   # LAMMPS rwall = -2 * cone radius at the contact point; caps open")
    lines.append("  walls:" + ("" if walls else " []"))
    lines += walls
    lines.append(f"material: {{kn: {yf(KN)}, kt: {yf(KT)}, gamma_n: {yf(GAMMA_N)}, gamma_t: {yf(GAMMA_T)}, "
                 f"mu: {yf(MU)}, tangential_damping: true}}")
    lines.append(f"time: {{dt: {yf(params['dt'])}, steps: {int(params['nsteps'])}}}")
    if "shaken" in case:
        gravity = [0.0, 0.0, -9.81]
    lines.append(f"gravity: [{', '.join(yf(g) for g in gravity)}]")
    if moving:
        A, f = float(params["A"]), 1.0 / float(params["period"])
        vel = "backward_difference" if "cone" in case else "analytic"
        lines.append(f"drive: {{amplitude: {yf(A)}, frequency: {yf(f)}, phase: {yf(-math.pi / 2)}, "
                     f"offset: {yf(A)}, velocity: {vel}}}")
        lines.append("  # dz = offset + A sin(2 pi f t + phase) = A (1 - cos(2 pi f t)), t = step*dt")
        if "cone" in case:
            lines.append("  # LAMMPS region move: v_wall(step n) = (dz(t_n) - dz(t_n-1))/dt, "
                         "and exactly 0 at step 0")
    else:
        lines.append("drive: {amplitude: 0.0, frequency: 100.0, phase: 0.0, offset: 0.0, "
                     "velocity: analytic}   # no moving walls in this case")
    lines.append(f"neighbor: {{skin: {yf(params['skin'])}}}")
    out_every = int(params.get("dump_every", 10 if case == "energy_shaken_bed" else 100))
    lines.append(f"output: {{every: {out_every}}}")
    lines.append("seed: 1")
    (cfgdir / f"{case}.yaml").write_text("\n".join(lines) + "\n")


# ----------------------------------------------------------------------------- README
NOTES = {
    "plane": "LAMMPS uses rwall = 0 for zplane, i.e. R* = r in the Hertz factor sqrt(delta R*).",
    "cylinder": "LAMMPS uses rwall = -2R for a grain inside zcylinder (R* = r rw/(rw + r) = "
                "2Rr/(2R - r) = 2.222 mm for R = 10 mm), not the geometric -R (R* = 2.5 mm); the "
                "curvature_check in summary.yaml infers R* from the dumped force and confirms -2R. "
                "wiggle on a zcylinder changes only the wall velocity (along z), not its geometry.",
    "cone": "LAMMPS region cone gives rwall = -2 * (cone radius at the contact point), i.e. not "
            "the geometric normal curvature -r_local/cos(alpha); curvature_check confirms it. With "
            "'open' faces the region's match() is always true and surface() also tries the "
            "exterior side (a grain below/outside the cone would be pushed from outside).",
}


def write_case_readme(case, runs, refdir, summary):
    first = runs[list(runs)[-1] if case != "shaken_bed_500" else "seed0"]
    tmpl = Path("workflow/lammps") / f"{case}.in"
    head = []
    for ln in tmpl.read_text().splitlines():
        if not ln.startswith("#"):
            break
        head.append(ln.lstrip("#").strip())
    desc = " ".join(head).rstrip(".")
    p = first["params"]
    parts = [f"# LAMMPS reference: {case}", "", desc + ".",
             f"dt = {p['dt']} s, neighbour skin = {p['skin']} m (neigh_modify delay 0 every 1 "
             "check yes), newton off, one process, LAMMPS version in lmp_version.txt, the exact "
             "input(s) in input.in" + (" and settle.in" if case == "shaken_bed_500" else "") +
             ", the command line(s) in command.txt."]
    if "contact" in summary:
        c = summary["contact"]
        parts.append(f"Contact from step {c['first_step']} to {c['last_step']} "
                     f"(duration {c['duration_s']:.7g} s, 1-step resolution); normal restitution "
                     f"{summary['restitution_normal']:.6g} (definition in summary.yaml).")
        parts.append("trajectory.csv has one row per grain per dumped step (every "
                     f"{p['dump_every']} steps, step 0 included; forces and torques of that step, "
                     "end-of-step velocities), columns " + CSV_COLS + ". The step-0 row is the exact "
                     "initial state (LAMMPS parsed the decimal input); vibro_configs/" + case +
                     ".yaml repeats it.")
    for k, note in NOTES.items():
        if k in case:
            parts.append(note)
    if case.startswith("wall_"):
        cc = summary["curvature_check"]
        parts.append(f"Curvature check: inferred R* = {cc['R_star_inferred_median_m']:.10g} m, "
                     f"LAMMPS formula {cc['R_star_lammps_formula_m']:.10g} m, true geometry "
                     f"{cc['R_star_true_geometry_m']:.10g} m.")
    if case == "shaken_bed_500":
        parts.append("Files: initial.data (write_data of the settled bed), initial_state.csv "
                     "(the same, columns id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density), "
                     "trajectory_all.csv (all grains at steps 0..10 and every 200 steps to 2000), "
                     "trajectory_tracked.csv (ids 1, 26, ..., 476 every 10 steps to 2000), "
                     "statistics.csv (every 100 steps: per-grain translational and rotational KE, "
                     "grain-grain, floor and side contacts, centre-of-mass height, for the "
                     "reference run and 4 runs with velocities perturbed by 1e-9 m/s), "
                     "divergence.csv (distance of the perturbed runs and of a 1e-15 m/s "
                     "'round-off' run from the reference trajectory), summary.yaml (spread of the "
                     "window means across runs). A vibro trajectory that differs from LAMMPS only "
                     "by round-off should stay about as close as the 'roundoff' run.")
    if case == "energy_shaken_bed":
        parts.append("energy.csv (every 10 steps): W_walls (work of both walls), KE_trans, KE_rot, "
                     "PE_grav, elastic normal energy of wall and pair contacts, dissipation = "
                     "W_walls - delta(KE + PE + E_el); definitions in summary.yaml.")
    parts.append(f"Regenerate: `snakemake -s workflow/Snakefile -c1 crosscheck` (all cases) or "
                 f"`/usr/bin/python3 workflow/scripts/lammps_run.py {case}` from the repository "
                 "root; raw output goes to build/lammps_raw/" + case + "/.")
    (refdir / "README.md").write_text(parts[0] + "\n\n" + " ".join(parts[2:]) + "\n")


# ----------------------------------------------------------------------------- entry
def reduce_case(case, runs, refdir):
    if case.startswith("head_on") or case.startswith("oblique"):
        s, fr = reduce_two_grains(case, runs["main"], refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, fr, runs["main"]["params"], refdir)
    elif case.startswith("wall_"):
        s, fr = reduce_wall(case, runs["main"], refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, fr, runs["main"]["params"], refdir)
    elif case == "shaken_bed_500":
        s = reduce_shaken_bed(case, runs, refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, None, runs["seed0"]["params"], refdir)
    elif case == "energy_shaken_bed":
        s = reduce_energy(case, runs["main"], refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, None, runs["main"]["params"], refdir)
    else:
        raise ValueError(case)
