"""The one reader of vibro's HDF5 run files (`vibro dem CONFIG --out RUN.h5`; docs/rheometer.md).

Every script that reads a run file goes through these functions, so the layout is spelled out
here only:

  /summary                  attributes: the run's reduced values (K, eta, ... and their _stderr,
                            steps, loop_wall_time_s, loop_cpu_time_s, packing_*)
  /parameters               attributes: the resolved config under dotted keys (scene.amplitude,
                            time.transient, scene.container.radius, ...)
  /observables/NAME         a scalar series: step, time, value (granular_temperature,
                            vane_omega, lid_z, wall_power, kinetic_energy)
  /observables/snapshots/NAME   the same series at the snapshot times
  /particles/GROUP          the trajectory of one particle group (grains, vane, lid):
                            position/{value,step,time}, velocity/value, radius, species
  /particles/snapshots      full frames at output.snapshots: position/{value,time},
                            velocity/value, body (attribute `names`: the bodies' names)

Text attributes come back as str (vibro stores them as byte strings); numbers as h5py gives them.
Missing groups raise KeyError, as h5py does, unless a function says otherwise.

vibro writes each run file's SHA-256 beside it (RUN.h5.sha256, the format of sha256sum). Every
reader here checks a run file against it first: a run file whose digest file exists and does not
match (damaged in place after it was written, the same size or not) raises RunFileDigestError
naming both; a run file without a digest file (written before digests existed) is read as is.
"""
import hashlib
import os

import h5py
import numpy as np


class RunFileDigestError(ValueError):
    """A run file that does not match its digest file RUN.h5.sha256."""


_verified = {}  # path -> (size, mtime_ns) of the file when its digest last matched


def digest_path(path):
    """The digest file vibro writes beside a run file."""
    return f"{path}.sha256"


def check_digest(path):
    """Raises RunFileDigestError if `path` has a digest file that does not match its contents."""
    dpath = digest_path(path)
    if not os.path.exists(dpath):
        return
    st = os.stat(path)
    key = (st.st_size, st.st_mtime_ns)
    if _verified.get(path) == key:
        return
    with open(dpath, encoding="utf-8") as f:
        fields = f.read().split()
    recorded = fields[0].lower() if fields else ""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    actual = h.hexdigest()
    if actual != recorded:
        raise RunFileDigestError(
            f"run file {path} does not match its digest file {dpath} (sha256 "
            f"{recorded or 'missing'} recorded, {actual} now): it was changed or damaged after "
            f"vibro wrote it; rerun it (remove both files)")
    _verified[path] = key


def _open(path):
    check_digest(path)
    return h5py.File(path, "r")


def _text(value):
    return value.decode() if isinstance(value, bytes) else value


def _attrs(f, group):
    return {k: _text(v) for k, v in f[group].attrs.items()}


def read_summary(path):
    """The /summary attributes of a run: {name: value}."""
    with _open(path) as f:
        return _attrs(f, "summary")


def read_parameters(path):
    """The /parameters attributes of a run (its resolved config): {dotted key: value}."""
    with _open(path) as f:
        return _attrs(f, "parameters")


def read_observable(path, name, fields=("time", "value"), required=True):
    """The arrays `fields` of the series /observables/NAME, as a tuple in that order; None for a
    run without that series when not `required` (else KeyError)."""
    with _open(path) as f:
        key = f"observables/{name}"
        if key not in f:
            if required:
                raise KeyError(f"{path} has no /{key}")
            return None
        g = f[key]
        return tuple(g[field][()] for field in fields)


def trajectory_groups(f):
    """The particle groups of an open run file that carry a trajectory (not the snapshots)."""
    return [g for g in f["particles"] if g != "snapshots" and "position" in f["particles"][g]]


def read_trajectory(path, groups=None, arrays=True):
    """The trajectory of a run, its groups joined in file order (`groups` picks some).

    Returns a dict: groups (names; empty when the run wrote no trajectory), counts {group:
    particles}, steps and times of the frames (the first group's) and, with `arrays`, x and v
    (frames x particles x 3), radius and species (1 for a group without species)."""
    with _open(path) as f:
        names = trajectory_groups(f) if groups is None else list(groups)
        if not names:
            return {"groups": []}
        first = f[f"particles/{names[0]}/position"]
        out = {"groups": names,
               "counts": {g: len(f[f"particles/{g}/radius"]) for g in names},
               "steps": first["step"][()], "times": first["time"][()]}
        if arrays:
            grp = {g: f[f"particles/{g}"] for g in names}
            out["x"] = np.concatenate([grp[g]["position/value"][()] for g in names], axis=1)
            out["v"] = np.concatenate([grp[g]["velocity/value"][()] for g in names], axis=1)
            out["radius"] = np.concatenate([grp[g]["radius"][()] for g in names])
            out["species"] = np.concatenate(
                [grp[g]["species"][()] if "species" in grp[g]
                 else np.ones(len(grp[g]["radius"]), dtype=int) for g in names])
        return out


def read_last_snapshot(path):
    """The last full frame of /particles/snapshots, or None for a run that wrote none: a dict
    with x, v (particles x 3), time, body (per particle: -1 for a free grain, else the index of
    its body in `names`), names and lid_z (the lid's height at that frame, None without one)."""
    with _open(path) as f:
        if "particles/snapshots" not in f:
            return None
        snap = f["particles/snapshots"]
        lid = f.get("observables/snapshots/lid_z/value")
        return {"x": snap["position/value"][-1], "v": snap["velocity/value"][-1],
                "time": float(snap["position/time"][-1]), "body": snap["body"][:],
                "names": [str(_text(n)) for n in snap["body"].attrs["names"]],
                "lid_z": float(lid[-1]) if lid is not None else None}
