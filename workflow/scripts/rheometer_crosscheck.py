#!/usr/bin/python3
"""Rheometer cross-check, vibro vs LAMMPS 29Sep2021 (reference/lammps/rheometer/).

For seeds 1, 2, 3 a full-size packing is prepared with vibro (default geometry, p = 92 Pa;
cached under build/xc/seedS/packing.csv). From each packing, at two drive points (A, f), the
measuring run (torque on, vane free, lid on the bed) is done by vibro (drive.velocity:
backward_difference, the wall velocity LAMMPS' `region ... move v_dz` uses) and by the
`vibro lammps-export` of the same config in LAMMPS, same dt and the same sampling interval.
Both are reduced the same way from their series:
  <Omega> = mean of the vane angular velocity [deg/s] over samples with t0 <= t <= t0 + T,
  K       = mean over the same samples of the free grains' translational KE per grain [J]
            (lab frame),
with standard errors from 16 block means (as vibro's /summary). The trajectories agree to
round-off for ~100 steps and then decorrelate (chaos); the comparison is statistical over seeds.

Usage (repository root, after building vibro):
  /usr/bin/python3 workflow/scripts/rheometer_crosscheck.py \
      [--vibro build-xc/vibro] [--work build/xc] [--t0 0.05] [--T 0.15] [--jobs 2] \
      [--out reference/lammps/rheometer]
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from lib.runfile import read_observable
from lib.stats import truncated_block_stats

DT = 1.0e-5
OBSERVE_EVERY = 100
SEEDS = (1, 2, 3)
POINTS = ((5.8e-5, 100.0), (2.6e-5, 200.0))  # Gamma = A (2 pi f)^2 / g = 2.3, 4.2
BLOCKS = 16
DEG_PER_RAD = 180.0 / math.pi

MATERIAL = ("material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, "
            "tangential_damping: true}")


def scene_head(amplitude, frequency):
    return (f"scene:\n  kind: rheometer\n  amplitude: {amplitude!r}\n  frequency: {frequency!r}\n"
            "  pressure: 92\n  torque: 0.006\n")


def tail(seed):
    return (f"{MATERIAL}\ngravity: [0, 0, -9.81]\ndrive: {{velocity: backward_difference}}\n"
            f"neighbor: {{skin: 0.001}}\nseed: {seed}\n")


def run(cmd, cwd, log):
    t = time.time()
    with open(log, "w") as f:
        subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, check=True,
                       env=dict(os.environ, OMPI_MCA_btl="self"))
    return time.time() - t


def prepare(vibro, work, seed):
    d = os.path.join(work, f"seed{seed}")
    os.makedirs(d, exist_ok=True)
    if os.path.exists(os.path.join(d, "packing.csv")):
        return 0.0
    with open(os.path.join(d, "prepare.yaml"), "w") as f:
        f.write(scene_head(5.8e-5, 100.0) + "  save_packing: packing.csv\n"
                f"time: {{dt: {DT}, transient: 0.00001, measure: 0.00001}}\n" + tail(seed) +
                "output: {every: 100000000, observe_every: 100000000, energy: false, "
                "trajectory: false}\n")
    return run([vibro, "dem", "prepare.yaml", "--out", "prepare.h5"], d,
               os.path.join(d, "prepare.log"))


def case_dir(work, seed, a, f):
    return os.path.join(work, f"seed{seed}", f"A{a * 1e6:g}um_f{f:g}Hz")


def setup_case(vibro, work, seed, a, f, t0, tm):
    d = case_dir(work, seed, a, f)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "run.yaml"), "w") as fh:
        fh.write(scene_head(a, f) + "  packing: ../packing.csv\n"
                 f"time: {{dt: {DT}, transient: {t0!r}, measure: {tm!r}}}\n" + tail(seed) +
                 f"output: {{every: 100000000, observe_every: {OBSERVE_EVERY}, energy: false, "
                 "trajectory: false}\n")
    shutil.rmtree(os.path.join(d, "lmp"), ignore_errors=True)
    subprocess.run([vibro, "lammps-export", "run.yaml", "--dir", "lmp"], cwd=d, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return d


def run_vibro(vibro, d):
    return run([vibro, "dem", "run.yaml", "--out", "run.h5"], d, os.path.join(d, "vibro.log"))


def run_lammps(d, steps):
    ld = os.path.join(d, "lmp")
    return run(["lmp", "-in", "in.lmp", "-log", "log.lammps", "-screen", "none", "-var", "steps",
                str(steps), "-var", "obs_every", str(OBSERVE_EVERY)], ld,
               os.path.join(ld, "stdout.txt"))


def block_stats(x):
    return truncated_block_stats(x, BLOCKS)


def window(t, t0, tm):
    t = np.asarray(t)
    return (t >= t0 - 0.5 * DT) & (t <= t0 + tm + 0.5 * DT)


def reduce_vibro(d, t0, tm):
    run = os.path.join(d, "run.h5")
    t, omega = read_observable(run, "vane_omega")
    w = window(t, t0, tm)
    omega = omega[w]
    tk, k = read_observable(run, "granular_temperature")
    assert np.allclose(tk, t)
    k = k[w]
    # The samples at the sampling steps, as LAMMPS' output: both sides reduced alike. (vibro's
    # /summary averages every step's values, its interval means, which LAMMPS does not write.)
    mo, so = block_stats(omega)
    mk, sk = block_stats(k)
    return mo, so, mk, sk, int(w.sum())


def reduce_lammps(d, t0, tm):
    rows = np.loadtxt(os.path.join(d, "lmp", "observables.txt"), comments="#", ndmin=2)
    t = rows[:, 0] * DT
    w = window(t, t0, tm)
    omega = rows[w, 1] * DEG_PER_RAD
    k = rows[w, 3]
    mo, so = block_stats(omega)
    mk, sk = block_stats(k)
    return mo, so, mk, sk, int(w.sum())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vibro", default="build-xc/vibro")
    ap.add_argument("--work", default="build/xc")
    ap.add_argument("--t0", type=float, default=0.05)
    ap.add_argument("--T", type=float, default=0.15)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="reference/lammps/rheometer")
    a = ap.parse_args()
    vibro = os.path.abspath(a.vibro)
    work = os.path.abspath(a.work)
    os.makedirs(work, exist_ok=True)
    steps = int(round((a.t0 + a.T) / DT))
    start = time.time()
    with ThreadPoolExecutor(a.jobs) as ex:
        prep = list(ex.map(lambda s: prepare(vibro, work, s), SEEDS))
    print("prepare [s]:", [round(x, 1) for x in prep], flush=True)
    cases = [(s, A, f) for s in SEEDS for (A, f) in POINTS]
    dirs = {c: setup_case(vibro, work, *c, a.t0, a.T) for c in cases}
    jobs = [("vibro", c) for c in cases] + [("lammps", c) for c in cases]
    # Longest first (LAMMPS) so that two workers finish together.
    jobs.sort(key=lambda j: j[0] != "lammps")

    def go(j):
        code, c = j
        w = run_vibro(vibro, dirs[c]) if code == "vibro" else run_lammps(dirs[c], steps)
        print(f"{code} seed {c[0]} A {c[1]:g} f {c[2]:g}: {w:.1f} s", flush=True)
        return j, w

    with ThreadPoolExecutor(a.jobs) as ex:
        walls = dict(ex.map(go, jobs))
    total = time.time() - start
    os.makedirs(a.out, exist_ok=True)
    fields = ["code", "seed", "A_m", "f_Hz", "mean_omega_deg_s", "mean_omega_stderr_deg_s",
              "K_J", "K_stderr_J", "samples", "wall_s"]
    out_rows = []
    for code in ("vibro", "lammps"):
        for c in cases:
            red = reduce_vibro if code == "vibro" else reduce_lammps
            mo, so, mk, sk, n = red(dirs[c], a.t0, a.T)
            out_rows.append([code, c[0], f"{c[1]:g}", f"{c[2]:g}", f"{mo:.6g}", f"{so:.3g}",
                             f"{mk:.6g}", f"{sk:.3g}", n, f"{walls[(code, c)]:.1f}"])
    with open(os.path.join(a.out, "results.csv"), "w", newline="") as fh:
        fh.write(f"# rheometer cross-check: dt {DT} s, t0 {a.t0} s, T {a.T} s ({steps} steps), "
                 f"sampled every {OBSERVE_EVERY} steps, stderr from {BLOCKS} block means; "
                 f"wall_s on {a.jobs} shared cores; regenerate: "
                 "workflow/scripts/rheometer_crosscheck.py\n")
        wr = csv.writer(fh)
        wr.writerow(fields)
        wr.writerows(out_rows)
    # Example input and the exact LAMMPS version.
    ex_dir = dirs[(1, *POINTS[0])]
    shutil.copy(os.path.join(ex_dir, "lmp", "in.lmp"), os.path.join(a.out, "in.lmp"))
    shutil.copy(os.path.join(ex_dir, "run.yaml"), os.path.join(a.out, "vibro_run.yaml"))
    with open(os.path.join(ex_dir, "lmp", "log.lammps")) as fh:
        first = fh.readline().strip()
    with open(os.path.join(a.out, "lmp_version.txt"), "w") as fh:
        fh.write(first + "\n")
    for r in out_rows:
        print(",".join(map(str, r)))
    print(f"total wall {total:.0f} s", flush=True)


if __name__ == "__main__":
    sys.exit(main())
