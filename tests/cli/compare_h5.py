"""Bitwise comparison of two vibro H5MD files: every group, dataset and attribute must be equal
(same names, shapes, dtypes and bytes; NaN equals NaN only through identical bits), except the
wall-clock, CPU-time and provenance attributes a resumed run cannot reproduce (docs/rheometer.md,
"Checkpoints and resume"). Usage: compare_h5.py A.h5 B.h5 [--ignore OBJECT@ATTR ...]; exit 1 with
the differences. --ignore adds an attribute the two processes set differently on purpose (e.g.
/provenance@threads for a run resumed with another thread count); it must still exist in both."""
import sys

import h5py
import numpy as np

# Attributes that record the process, not the run: wall-clock and CPU times, the host, and whether it
# was resumed.
EXCLUDED = {
    ("/summary", "loop_wall_time_s"),
    ("/summary", "prepare_wall_time_s"),
    ("/summary", "loop_cpu_time_s"),
    ("/summary", "prepare_cpu_time_s"),
    ("/summary", "particle_steps_per_s"),
    ("/summary", "multithreaded_steps"),
    ("/provenance", "wall_time_s"),
    ("/provenance", "start_time_utc"),
    ("/provenance", "hostname"),
    ("/provenance", "resumed_from_step"),
}


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    return a.tobytes() == b.tobytes()


def collect(f):
    objects = {}
    f.visititems(lambda name, obj: objects.__setitem__("/" + name, obj))
    objects["/"] = f
    return objects


def compare(path_a, path_b, ignored=()):
    excluded = EXCLUDED | set(ignored)
    problems, datasets = [], 0
    with h5py.File(path_a, "r") as fa, h5py.File(path_b, "r") as fb:
        oa, ob = collect(fa), collect(fb)
        for name in sorted(set(oa) ^ set(ob)):
            problems.append(f"{name}: only in {'A' if name in oa else 'B'}")
        for name in sorted(set(oa) & set(ob)):
            a, b = oa[name], ob[name]
            if isinstance(a, h5py.Dataset):
                datasets += 1
                if not isinstance(b, h5py.Dataset) or not same_bits(a[()], b[()]):
                    problems.append(f"{name}: dataset differs")
            keys = (set(a.attrs) | set(b.attrs)) - {k for o, k in excluded if o == name}
            for key in sorted(keys):
                if key not in a.attrs or key not in b.attrs:
                    problems.append(f"{name} @{key}: only in one file")
                elif not same_bits(a.attrs[key], b.attrs[key]):
                    problems.append(f"{name} @{key}: {a.attrs[key]!r} != {b.attrs[key]!r}")
        for obj, key in excluded:  # the excluded ones must at least exist
            for label, f in (("A", fa), ("B", fb)):
                if obj in f and key not in f[obj].attrs:
                    problems.append(f"{obj} @{key}: missing in {label}")
    return problems, datasets


if __name__ == "__main__":
    args = sys.argv[1:]
    ignored = []
    while "--ignore" in args:
        i = args.index("--ignore")
        obj, _, key = args[i + 1].partition("@")
        ignored.append((obj, key))
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit("usage: compare_h5.py A.h5 B.h5 [--ignore OBJECT@ATTR ...]")
    problems, datasets = compare(args[0], args[1], ignored)
    if problems:
        print("\n".join(problems[:40]), file=sys.stderr)
        sys.exit(1)
    print(f"identical: {datasets} datasets and their attributes")
