"""Reading LAMMPS output (custom dumps, fix ave/time files, write_data files, logs) and writing
the reduced reference files (trajectory CSV, summary YAML).

Numbers are written with repr(), the shortest text that reads back to the same double, so
nothing is lost from the %.17g dumps.
"""
import re
from pathlib import Path

import numpy as np
import yaml

TRAJ_COLS = ["id", "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz",
             "fx", "fy", "fz", "tqx", "tqy", "tqz"]
CSV_COLS = "step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz"
# The provenance line of every summary.yaml (the reducer's command line).
SOURCE = ("LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by "
          "workflow/scripts/lammps_reduce.py")


def read_dump(path: Path) -> dict:
    """LAMMPS custom dump -> {step: array (n, ncols) sorted by id}; columns as dumped."""
    frames, lines, i = {}, Path(path).read_text().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            assert lines[i + 8].startswith(("ITEM: ATOMS", "ITEM: ENTRIES"))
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
