"""One grain against a wall (cases wall_{plane,cylinder,cone}_{static,moving}): the trajectory
CSV and the contact's summary, with a check of the curvature LAMMPS puts into the Hertz factor
(R* inferred from the dumped force against LAMMPS' formula and the true geometry)."""
import math

import numpy as np

from ..material import contact, grain
from .io import (CSV_COLS, SOURCE, clean, contact_window, log_mass, read_avetime, read_dump,
                 write_traj_csv, write_yaml)

KN, GAMMA_N, MU = contact()["kn"], contact()["gamma_n"], contact()["mu"]
RADIUS, DENSITY = grain()["radius"], grain()["density"]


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


class WallDrive:
    """The wall's motion z = A (1 - cos(w t)), t = step * dt, and its velocity as LAMMPS has it."""

    def __init__(self, kind, moving, A, period, dt):
        self.kind, self.moving, self.A, self.dt = kind, moving, A, dt
        self.w = 2.0 * math.pi / period

    def dz(self, step):
        return self.A * (1.0 - math.cos(self.w * step * self.dt))

    def velocity(self, step):
        if not self.moving:
            return np.zeros(3)
        if self.kind == "cone":  # region move: backward difference of dz, 0 at step 0
            if step == 0:
                return np.zeros(3)
            return np.array([0.0, 0.0, (self.dz(step) - self.dz(step - 1)) / self.dt])
        return self.analytic(step)

    def analytic(self, step):  # what an analytic wall velocity would give (cone check only)
        return np.array([0.0, 0.0, self.A * self.w * math.sin(self.w * step * self.dt)])


def r_star(rw):
    """The Hertz radius R* of a grain against a wall of curvature radius rw (0: a plane)."""
    return RADIUS if rw == 0 else RADIUS * rw / (rw + RADIUS)


def wall_contacts(frames, steps, drive, period, mass):
    """Every dumped contact frame (step, Fn, |Ft|, overlap, normal) and the curvature checks:
    R* inferred from the force with the wall velocity LAMMPS used (step, overlap, R*) and with
    the analytic one (step, overlap, R*, LAMMPS rwall)."""
    dt = drive.dt
    cont, checks, checks_an = [], [], []
    for s in steps:
        f = frames[s][0]
        F = f[10:13]
        if np.linalg.norm(F) == 0.0:
            continue
        n, dist, rw_lmp, rw_geo = wall_geometry(drive.kind, f[1:4], s * dt, drive.A, period)
        delta = RADIUS - dist
        fn = F @ n
        ft = np.linalg.norm(F - fn * n)
        cont.append((s, fn, ft, delta, n))
        vhalf = f[4:7] - 0.5 * dt * F / mass     # velocity the force was computed with
        vn = (vhalf - drive.velocity(s)) @ n
        if delta > 0:
            rstar = (fn / (KN * delta - mass * GAMMA_N * vn)) ** 2 / delta
            checks.append((s, delta, rstar))
            vn_an = (vhalf - drive.analytic(s)) @ n
            checks_an.append((s, delta, (fn / (KN * delta - mass * GAMMA_N * vn_an)) ** 2 / delta,
                              rw_lmp))
    return cont, checks, checks_an


def curvature_check(frames, checks, checks_an, drive, period, smax, dmax):
    """R* inferred on the frames with at least 20 % of the max overlap, against LAMMPS' formula
    and the true geometry, overall and per frame (the contact point, hence r_local, moves)."""
    dt, kind, A = drive.dt, drive.kind, drive.A
    good = [c for c in checks if c[1] > 0.2 * dmax]
    rs = np.array([c[2] for c in good])
    _, _, rw_lmp, rw_geo = wall_geometry(kind, frames[smax][0][1:4], smax * dt, A, period)
    rstar_lmp = RADIUS if rw_lmp == 0 else RADIUS * rw_lmp / (rw_lmp + RADIUS)
    rstar_geo = RADIUS if math.isinf(rw_geo) else RADIUS * rw_geo / (rw_geo + RADIUS)
    rinf = float(np.median(rs))
    per_frame = [abs(c[2] - r_star(c[3])) / r_star(c[3]) for c in checks_an if c[1] > 0.2 * dmax]
    per_frame_bd = []
    for c in checks:
        if c[1] > 0.2 * dmax:
            _, _, rwf, _ = wall_geometry(kind, frames[c[0]][0][1:4], c[0] * dt, A, period)
            per_frame_bd.append(abs(c[2] - r_star(rwf)) / r_star(rwf))
    return {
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
           if drive.moving and kind == "cone" else {}),
    }


def reduce_wall(case, run, refdir):
    p, d = run["params"], run["dir"]
    dt, every = float(p["dt"]), int(p["dump_every"])
    kind = case.split("_")[1]
    moving = case.endswith("moving")
    A = float(p["A"]) if moving else 0.0
    period = float(p["period"])
    drive = WallDrive(kind, moving, A, period, dt)
    frames = read_dump(d / "dump.traj")
    nrows = write_traj_csv(refdir / "trajectory.csv", frames, dt)
    mass = log_mass(run["log"])
    win = contact_window(read_avetime(d / "force1.txt"))
    steps = sorted(frames)
    cont, checks, checks_an = wall_contacts(frames, steps, drive, period, mass)
    smax, fnmax, _, dmax, nmax = max(cont, key=lambda c: c[1])
    ratios = np.array([c[2] / abs(c[1]) for c in cont])
    a0, a1 = frames[steps[0]][0], frames[steps[-1]][0]
    vw_first = drive.velocity(win["first_step"])
    vw_last = drive.velocity(win["last_step"])
    vn0 = (a0[4:7] - vw_first) @ nmax
    vn1 = (a1[4:7] - vw_last) @ nmax
    summary = {
        "case": case,
        "source": SOURCE,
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
        "curvature_check": curvature_check(frames, checks, checks_an, drive, period, smax, dmax),
        "csv": {"file": "trajectory.csv", "rows": nrows, "columns": CSV_COLS,
                "rows_are": f"one per dumped step (every {every} steps, step 0 included)"},
    }
    write_yaml(refdir / "summary.yaml", clean(summary))
    return summary, frames
