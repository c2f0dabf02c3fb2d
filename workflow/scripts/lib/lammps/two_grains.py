"""Two grains colliding (cases head_on_*, oblique_*): the trajectory CSV and the contact's
summary (duration, peak force, restitution and, for the oblique cases, angles and sliding)."""
import math

import numpy as np

from ..material import contact, grain
from .io import (CSV_COLS, SOURCE, clean, contact_window, log_mass, read_avetime, read_dump,
                 write_traj_csv, write_yaml)

MU = contact()["mu"]
RADIUS, DENSITY = grain()["radius"], grain()["density"]


def contact_frames(frames, steps):
    """The dumped frames with a contact force: the frame of maximum normal force (|Fn|, step,
    normal, overlap) and the |Ft|/|Fn| ratio of every contact frame."""
    ratios, fns = [], []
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
    return max(fns, key=lambda t: t[0]), np.array([q for _, q in ratios])


def relative_motion(fr, n):
    """Relative centre velocity v1 - v2 of a frame, its parts along and across n, and the
    contact point's slip velocity."""
    vrel = fr[0, 4:7] - fr[1, 4:7]
    w = RADIUS * fr[0, 7:10] + RADIUS * fr[1, 7:10]
    vn = vrel @ n
    vt = vrel - vn * n
    slip = vt - np.cross(w, n)
    return vrel, vn, vt, slip


def oblique_summary(a0, a1, before, after, r):
    """The oblique cases' extra summary: angles, slip, spins, the Ft/Fn ratios."""
    _, vn0, vt0, sl0 = before
    _, vn1, vt1, sl1 = after
    return {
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
    }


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
    (fmax, smax, nmax, dmax), r = contact_frames(frames, steps)
    before, after = relative_motion(a0, nmax), relative_motion(a1, nmax)
    summary = {
        "case": case,
        "source": SOURCE,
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
        "relative_velocity_before": before[0].tolist(),
        "relative_velocity_after": after[0].tolist(),
        "restitution_normal": abs(after[1]) / abs(before[1]),
        "restitution_definition": "|(v1 - v2).n| after / before, n = unit(x1 - x2) at the "
                                  "dumped frame of max normal force; 'after' = last dumped step",
    }
    if case.startswith("oblique"):
        summary.update(oblique_summary(a0, a1, before, after, r))
    summary["csv"] = {"file": "trajectory.csv", "rows": nrows, "columns": CSV_COLS,
                      "rows_are": f"one per grain per dumped step (every {every} steps, "
                                  f"step 0 included); forces/torques of that step, end-of-step "
                                  f"velocities"}
    write_yaml(refdir / "summary.yaml", clean(summary))
    return summary, frames
