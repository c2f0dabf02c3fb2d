"""The energy balance of the shaken bed (case energy_shaken_bed): the walls' work against the
change of kinetic, potential and elastic energy, from LAMMPS' per-step wall forces and a local
dump of the pair distances."""
import math

import numpy as np

from ..material import contact, grain
from .io import SOURCE, clean, fmt, read_avetime, read_dump, write_yaml

KN = contact()["kn"]
RADIUS = grain()["radius"]


def cumulative_work(power, dt):
    """The trapezoid sum of a per-step power from step 0 (0 at step 0)."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * dt)])


def reduce_energy(case, run, refdir):
    p, d = run["params"], run["dir"]
    dt = float(p["dt"])
    e = read_avetime(d / "energy_steps.txt")
    step, zw, vw, fzfl, fzsd, ket, ker, pe, ufl, usd = e.T
    pw_fl, pw_sd = fzfl * vw, fzsd * vw
    w_fl, w_sd = cumulative_work(pw_fl, dt), cumulative_work(pw_sd, dt)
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
                    f"{fmt(w_sd[i])},{fmt(ket[i])},{fmt(ker[i])},{fmt(pe[i])},"
                    f"{fmt(ufl[i] + usd[i])},{fmt(upair[s])},{fmt(dis)}")
    cols = ("step,time,z_wall,v_wall,W_walls,W_floor,W_side,KE_trans,KE_rot,PE_grav,"
            "E_el_wall,E_el_pair,dissipation")
    (refdir / "energy.csv").write_text(cols + "\n" + "\n".join(rows) + "\n")
    diss = np.array(diss)
    summary = {
        "case": case,
        "source": SOURCE,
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
