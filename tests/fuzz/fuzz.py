#!/usr/bin/python3
"""Structure-aware fuzzer of the vibro command line (issue 12; docs/robustness.md).

Each case takes a valid seed from tests/fuzz/corpus (a DEM config of each scene kind, a particles
CSV, a rheometer packing and its sidecar, a two-block config) or an input made from one at start
(an H5MD run for `dump`, a checkpoint and spool for `dem --resume`), applies one to three
mutations that know the input's structure (a deleted key, a wrong type, NaN/inf/huge/negative/
zero values, an unknown or duplicated key, a second YAML document, truncation, bit flips, an extra
CSV field, a wrong path, a shortened or NaN-filled HDF5 dataset, a bad CLI option) and runs the
subcommand under a time and memory limit. It asserts, for every case:
  no signal (crash), no timeout (hang: over --timeout seconds of CPU time, or 4 times that of
  wall time), exit code in {0, 1, 2}, a message on stderr for 1 and 2,
  no NaN in any output of an exit-0 run, no output (nor .partial, nor an orphan spool) after a
  failure, no sanitizer report.
The cases are a function of --seed and the case number only: `--case N` reruns one of them and
keeps its directory. Prints counts per target and per mutation class; exit 1 on any violation.
"""
import argparse
import collections
import concurrent.futures
import copy
import math
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")
OUTCOMES = ["exit0", "exit1", "exit2", "crash", "hang", "badexit", "nomsg", "nan", "leftover"]
VIOLATIONS = ["crash", "hang", "badexit", "nomsg", "nan", "leftover"]

# --- YAML mutations -----------------------------------------------------------------------------

SPECIAL_NUMBERS = [float("nan"), float("inf"), float("-inf"), 1e300, -1e300, 1e20, -1e20, 0.0,
                   -1.0, 1e-300, 2.0**63, -(2.0**63), 4294967297]
WRONG_TYPES = ["text", [1, 2], {"a": 1}, True, None, "", [], "1e-5x", "0x10"]
WRONG_PATHS = ["does/not/exist.csv", "/dev/urandom", "/dev/null", ".", "/", "corpus_dir_link"]


def paths_of(node, prefix=()):
    """Every (path, value) in a YAML tree; a path is a tuple of keys and list indices."""
    out = [(prefix, node)]
    if isinstance(node, dict):
        for k, v in node.items():
            out += paths_of(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += paths_of(v, prefix + (i,))
    return out


def get_parent(root, path):
    node = root
    for p in path[:-1]:
        node = node[p]
    return node


def numeric_value(rng, old):
    choice = rng.random()
    if choice < 0.55:
        return rng.choice(SPECIAL_NUMBERS)
    if choice < 0.8 and isinstance(old, (int, float)) and not isinstance(old, bool):
        return -old if rng.random() < 0.5 else old * rng.choice([1e3, 1e-3, 10.0, 0.1])
    return rng.choice(WRONG_TYPES)


def classify_number(v):
    if isinstance(v, float) and math.isnan(v):
        return "nan"
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        if v == 0:
            return "zero"
        if abs(v) >= 1e15:
            return "huge"
        if abs(v) <= 1e-100:
            return "tiny"
        if v < 0:
            return "negative"
        return "scaled"
    return "wrong_type"


def mutate_tree(rng, root):
    """One structural mutation of a YAML tree in place; returns its class name."""
    nodes = [(p, v) for p, v in paths_of(root) if p]
    if not nodes:
        return "none"
    path, value = rng.choice(nodes)
    parent = get_parent(root, path)
    key = path[-1]
    r = rng.random()
    if r < 0.12 and isinstance(parent, dict):
        del parent[key]
        return "delete_key"
    if r < 0.18 and isinstance(parent, dict):
        parent["fuzz_unknown_key"] = 1
        return "unknown_key"
    if r < 0.24 and isinstance(parent, list):
        if rng.random() < 0.5 and len(parent) > 0:
            parent.pop(key)
            return "delete_element"
        parent.append(copy.deepcopy(value))
        return "extra_element"
    if isinstance(value, str) and (key in ("particles_file", "packing", "save_packing")):
        parent[key] = rng.choice(WRONG_PATHS)
        return "wrong_path"
    if isinstance(value, (dict, list)):
        parent[key] = rng.choice(WRONG_TYPES + SPECIAL_NUMBERS)
        return "wrong_type"
    if isinstance(value, bool) or isinstance(value, str):
        parent[key] = rng.choice(WRONG_TYPES + [1, 0, float("nan")])
        return "wrong_type" if not isinstance(parent[key], float) else "nan"
    new = numeric_value(rng, value)
    parent[key] = new
    return classify_number(new)


def dump_yaml(tree):
    return yaml.safe_dump(tree, default_flow_style=None, sort_keys=False, width=1000)


def mutate_text(rng, text):
    """A text-level mutation of a YAML or CSV file; returns (text, class)."""
    r = rng.random()
    if r < 0.3 and text:
        return text[: rng.randrange(len(text))], "truncate"
    if r < 0.6 and text:
        data = bytearray(text.encode())
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(len(data))
            data[i] ^= 1 << rng.randrange(8)
        return data.decode("latin-1"), "bitflip"
    lines = text.splitlines(True)
    if r < 0.8 and lines:
        # A duplicated line: in YAML a duplicate key (top-level or nested), in CSV a repeated row.
        i = rng.randrange(len(lines))
        lines.insert(i + 1, lines[i])
        return "".join(lines), "duplicate_line"
    if r < 0.9:
        return text + "\n---\n" + rng.choice(["junk", "seed: 4", "{a: 1}"]) + "\n", "extra_document"
    return text + "\0\xff\xfe", "garbage_tail"


# --- CSV mutations ------------------------------------------------------------------------------

def mutate_csv(rng, text):
    lines = text.splitlines()
    if rng.random() < 0.35 or len(lines) < 2:
        return mutate_text(rng, text)
    row = rng.randrange(1, len(lines))
    cells = lines[row].split(",")
    r = rng.random()
    if r < 0.15:
        cells.insert(rng.randrange(len(cells) + 1), rng.choice(["", "0", "1e-3"]))
        cls = "extra_field"
    elif r < 0.25 and len(cells) > 1:
        cells.pop(rng.randrange(len(cells)))
        cls = "missing_field"
    else:
        col = rng.randrange(len(cells))
        value = rng.choice(["nan", "inf", "-inf", "1e300", "-1e300", "0", "-0.002", "-1",
                            "1e-300", "x", "", " 1", "1e20", "0x1p3", "NaN", "1,"])
        cells[col] = value
        cls = {"nan": "nan", "NaN": "nan", "inf": "inf", "-inf": "inf", "1e300": "huge",
               "-1e300": "huge", "1e20": "huge", "0": "zero", "-0.002": "negative",
               "-1": "negative", "1e-300": "tiny"}.get(value, "wrong_type")
    lines[row] = ",".join(cells)
    return "\n".join(lines) + "\n", cls


# --- HDF5 mutations -----------------------------------------------------------------------------

def damage_bytes(rng, path, max_flips, keep_whole=False):
    """Truncates the file (keep_whole: possibly to its full length) or flips 1..max_flips of its
    bits, in place; returns the class. The random draws are those the cases were seeded with."""
    data = bytearray(open(path, "rb").read())
    if rng.random() < 0.5:
        data = data[: rng.randrange(len(data) + (1 if keep_whole else 0))]
        cls = "truncate"
    else:
        for _ in range(rng.randint(1, max_flips)):
            i = rng.randrange(len(data))
            data[i] ^= 1 << rng.randrange(8)
        cls = "bitflip"
    open(path, "wb").write(bytes(data))
    return cls


def mutate_h5(rng, src, dst):
    """A structural (h5py) or byte-level mutation of an HDF5 file; returns its class."""
    shutil.copy(src, dst)
    r = rng.random()
    if r < 0.35:
        return damage_bytes(rng, dst, 16)
    with h5py.File(dst, "r+") as f:
        datasets = []
        f.visititems(lambda name, obj: datasets.append(name) if isinstance(obj, h5py.Dataset) else None)
        datasets = [d for d in datasets if d.startswith("particles")] or datasets
        name = rng.choice(datasets)
        ds = f[name]
        data = ds[()]
        parent, leaf = os.path.split(name)
        r = rng.random()
        if r < 0.3:
            del f[name]
            return "delete_dataset"
        if r < 0.65 and np.ndim(data) >= 1 and len(data) > 0:
            cut = data[: rng.randrange(len(data))]
            del f[name]
            f[parent].create_dataset(leaf, data=cut)
            return "short_dataset"
        if r < 0.85 and np.ndim(data) >= 1 and np.issubdtype(np.asarray(data).dtype, np.floating):
            bad = np.array(data, dtype=float)
            flat = bad.reshape(-1)
            flat[rng.randrange(flat.size)] = rng.choice([np.nan, np.inf, -np.inf, 1e300])
            ds[...] = bad
            return "nan_value"
        del f[name]
        f[parent].create_dataset(leaf, data=np.array([b"junk"]))
        return "wrong_type"


# --- targets ------------------------------------------------------------------------------------

def yaml_case(rng, seed_name, case_dir):
    """A seed config, mutated structurally (1-3 times) or as text; returns (path, classes)."""
    text = open(os.path.join(CORPUS, seed_name)).read()
    classes = []
    if rng.random() < 0.75:
        tree = yaml.safe_load(text)
        for _ in range(rng.choice([1, 1, 1, 2, 3])):
            classes.append(mutate_tree(rng, tree))
        text = dump_yaml(tree)
    else:
        text, cls = mutate_text(rng, text)
        classes.append(cls)
    path = os.path.join(case_dir, "config.yaml")
    open(path, "w", encoding="latin-1", errors="replace").write(text)
    return path, classes


def copy_corpus(case_dir, *names):
    for n in names:
        shutil.copy(os.path.join(CORPUS, n), os.path.join(case_dir, n))


def cli_mutation(rng, args, out_name):
    """Sometimes replaces or adds a command-line option; returns (args, class or None)."""
    if rng.random() > 0.15:
        return args, None
    choice = rng.choice(["threads", "checkpoint", "out_dir", "out_self", "final_same"])
    if choice == "threads":
        return args + ["--threads", rng.choice(["0", "-1", "99999", "x", "nan", "2"])], "cli_option"
    if choice == "checkpoint":
        return args + ["--checkpoint-every", rng.choice(["0", "-5", "1", "1e3", "nan"])], "cli_option"
    if choice == "out_dir":
        i = args.index("--out")
        return args[: i + 1] + ["no/such/dir/" + out_name] + args[i + 2:], "wrong_path"
    if choice == "out_self":
        i = args.index("--out")
        return args[: i + 1] + [args[1]] + args[i + 2:], "out_is_input"
    return args + ["--final-state", out_name], "out_is_input"


def target_dem(seed_name, extra=()):
    def make(rng, case_dir, ctx):
        copy_corpus(case_dir, *extra)
        config, classes = yaml_case(rng, seed_name, case_dir)
        args = ["dem", config, "--out", "out.h5"]
        outputs = ["out.h5"]
        if rng.random() < 0.2:
            args += ["--final-state", "final.csv"]
            outputs.append("final.csv")
        if rng.random() < 0.15:
            args += ["--checkpoint-every", str(rng.choice([7, 50, 1000]))]
        args, cls = cli_mutation(rng, args, "out.h5")
        if cls:
            classes.append(cls)
        return args, outputs, classes
    return make


def target_particles_csv(rng, case_dir, ctx):
    copy_corpus(case_dir, "particles_file.yaml")
    text, cls = mutate_csv(rng, open(os.path.join(CORPUS, "grains.csv")).read())
    open(os.path.join(case_dir, "grains.csv"), "w", encoding="latin-1", errors="replace").write(text)
    return ["dem", "particles_file.yaml", "--out", "out.h5"], ["out.h5"], [cls]


def target_packing(rng, case_dir, ctx):
    copy_corpus(case_dir, "rheometer.yaml", "pack.csv", "pack.csv.geometry.yaml")
    if rng.random() < 0.5:
        name = "pack.csv"
        text, cls = mutate_csv(rng, open(os.path.join(CORPUS, name)).read())
    else:
        name = "pack.csv.geometry.yaml"
        raw = open(os.path.join(CORPUS, name)).read()
        if rng.random() < 0.7:
            tree = yaml.safe_load(raw)
            cls = mutate_tree(rng, tree)
            text = dump_yaml(tree)
        else:
            text, cls = mutate_text(rng, raw)
    open(os.path.join(case_dir, name), "w", encoding="latin-1", errors="replace").write(text)
    return ["dem", "rheometer.yaml", "--out", "out.h5"], ["out.h5"], [cls]


def target_checkpoint(rng, case_dir, ctx):
    """A run killed after a checkpoint, its checkpoint or spool mutated, then resumed."""
    copy_corpus(case_dir, "shaken_box.yaml")
    shutil.copy(ctx["ckpt"], os.path.join(case_dir, "out.h5.ckpt"))
    shutil.copy(ctx["spool"], os.path.join(case_dir, "out.h5.spool"))
    victim = os.path.join(case_dir, rng.choice(["out.h5.ckpt", "out.h5.spool"]))
    cls = damage_bytes(rng, victim, 8, keep_whole=True)
    args = ["dem", "shaken_box.yaml", "--out", "out.h5", "--resume"]
    if rng.random() < 0.2:
        args += ["--threads", "2"]
    return args, ["out.h5"], [cls]


def target_dump(rng, case_dir, ctx):
    cls = mutate_h5(rng, ctx["run_h5"], os.path.join(case_dir, "run.h5"))
    classes = [cls]
    args = ["dump", "run.h5"]
    outputs = []
    if rng.random() < 0.8:
        args += ["--out", "run.dump"]
        outputs.append("run.dump")
    if rng.random() < 0.4 or not outputs:
        args += ["--xdmf", "run.xdmf"]
        outputs.append("run.xdmf")
    if rng.random() < 0.3:
        args.append("--snapshots")
    if rng.random() < 0.3:
        args += [rng.choice(["--from", "--to"]),
                 rng.choice(["nan", "inf", "-1", "0.001", "1e300", "x", "0"])]
        classes.append("cli_option")
    if rng.random() < 0.05:
        args += ["--out", "run.h5"]
        classes.append("out_is_input")
    return args, outputs, classes


def target_twoblock(seed_name):
    def make(rng, case_dir, ctx):
        config, classes = yaml_case(rng, seed_name, case_dir)
        out = rng.choice(["out.csv", "out.h5", "out.txt", "no/dir/out.csv"])
        args = ["twoblock", config, "--out", out]
        if seed_name == "twoblock.yaml" and rng.random() < 0.2:
            args.append("--mu-min")
        return args, [out], classes
    return make


def target_lammps_export(rng, case_dir, ctx):
    seed = rng.choice(["particles.yaml", "shaken_box.yaml"])
    config, classes = yaml_case(rng, seed, case_dir)
    return ["lammps-export", config, "--dir", "lmp"], ["lmp"], classes


TARGETS = {
    "dem_particles": target_dem("particles.yaml"),
    "dem_shaken_box": target_dem("shaken_box.yaml"),
    "dem_rheometer": target_dem("rheometer.yaml", ("pack.csv", "pack.csv.geometry.yaml")),
    "particles_csv": target_particles_csv,
    "packing": target_packing,
    "checkpoint": target_checkpoint,
    "dump": target_dump,
    "twoblock": target_twoblock("twoblock.yaml"),
    "one_particle": target_twoblock("one_particle.yaml"),
    "lammps_export": target_lammps_export,
}

# --- checks -------------------------------------------------------------------------------------

NAN_TOKEN = re.compile(rb"(?<![A-Za-z_])(nan|inf)(?![A-Za-z_])", re.IGNORECASE)
# HDF5 columns that are NaN by design: no closed form for Hertz springs (docs/twoblock.md). In
# a CSV such a value is an empty cell, and any "nan" or "inf" text is a violation.
NAN_ALLOWED_COLUMNS = {"energy_analytic"}


def h5_has_nan(path):
    bad = []

    def visit(name, obj):
        for k, v in obj.attrs.items():
            a = np.asarray(v)
            if np.issubdtype(a.dtype, np.floating) and not np.all(np.isfinite(a)):
                bad.append(f"{name}@{k}")
        if isinstance(obj, h5py.Dataset) and np.issubdtype(obj.dtype, np.floating):
            leaf = name.rsplit("/", 1)[-1]
            if leaf not in NAN_ALLOWED_COLUMNS and not np.all(np.isfinite(obj[()])):
                bad.append(name)
    with h5py.File(path, "r") as f:
        visit("/", f)
        f.visititems(visit)
    return bad


def text_has_nan(path):
    data = open(path, "rb").read()
    if path.endswith(".csv"):
        lines = data.splitlines()
        if not lines:
            return []
        for line in lines[1:]:
            for cell in line.split(b","):
                if NAN_TOKEN.fullmatch(cell.strip() or b"x"):
                    return [path]
        return []
    if path.endswith(".lmp"):
        # LAMMPS input: INF is its keyword for an unbounded region side; vibro prints a
        # non-finite number in lower case.
        return [path] if re.search(rb"(?<![A-Za-z_])(nan|inf)(?![A-Za-z_])", data) else []
    return [path] if NAN_TOKEN.search(data) else []


def outputs_with_nan(case_dir, outputs):
    bad = []
    for o in outputs:
        p = os.path.join(case_dir, o)
        if os.path.isdir(p):
            for name in os.listdir(p):
                bad += text_has_nan(os.path.join(p, name))
        elif os.path.isfile(p):
            if o.endswith(".h5"):
                bad += h5_has_nan(p)
            elif not o.endswith(".xdmf"):
                bad += text_has_nan(p)
    return bad


def leftovers(case_dir, outputs):
    left = []
    for o in outputs:
        for name in (o, o + ".partial"):
            if os.path.lexists(os.path.join(case_dir, name)):
                left.append(name)
    spool = os.path.join(case_dir, "out.h5.spool")
    if os.path.exists(spool) and not os.path.exists(os.path.join(case_dir, "out.h5.ckpt")):
        left.append("out.h5.spool (no checkpoint)")
    return left


def limits(memory_bytes, cpu_s):
    def apply():
        os.setsid()
        if memory_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        # A hang is a case that keeps computing: CPU time, unlike wall time, does not depend on
        # what else the (shared) machine runs. SIGXCPU at the soft limit, SIGKILL at the hard.
        cpu = max(1, math.ceil(cpu_s))
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
    return apply


def run_case(index, opts, ctx):
    rng = random.Random(opts.seed * 1_000_003 + index)
    target = opts.targets[index % len(opts.targets)]
    case_dir = os.path.join(opts.work, f"case{index:06d}")
    os.makedirs(case_dir)
    args, outputs, classes = TARGETS[target](rng, case_dir, ctx)
    # The work budgets (src/apps/work_budget.hpp) refuse valid-but-long runs (a deleted time key
    # falls back to the seed's 46 s; a sweep of 2000 frequencies) with exit 2, so that a timeout
    # means a hang.
    env = dict(os.environ, OMP_NUM_THREADS="1")
    if args and args[0] in ("dem", "lammps-export"):
        args = args + ["--test-max-particle-steps", str(opts.budget)]
    elif args and args[0] == "twoblock":
        args = args + ["--test-max-twoblock-periods", str(opts.twoblock_budget)]
    start = time.monotonic()
    proc = subprocess.Popen([opts.vibro] + args, cwd=case_dir, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, preexec_fn=limits(opts.memory, opts.timeout),
                            env=env)
    try:
        out, err = proc.communicate(timeout=4 * opts.timeout)
        hang = proc.returncode in (-signal.SIGXCPU, -signal.SIGKILL)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        hang = True
    wall = time.monotonic() - start
    rc = proc.returncode
    found = []
    if hang:
        found.append("hang")
    elif b"Sanitizer" in err or b"runtime error:" in err or rc < 0:
        found.append("crash")
    elif rc not in (0, 1, 2):
        found.append("badexit")
    else:
        found.append(f"exit{rc}")
        if rc != 0 and not err.strip():
            found.append("nomsg")
        if rc == 0 and outputs_with_nan(case_dir, outputs):
            found.append("nan")
        if rc != 0 and leftovers(case_dir, outputs):
            found.append("leftover")
    violation = any(f in VIOLATIONS for f in found)
    detail = ""
    if violation:
        detail = (f"case {index} [{target}] {' '.join(classes)}: {' '.join(found)} rc={rc} "
                  f"args={' '.join(args)}\n  stderr: {err.decode(errors='replace')[:600]}")
        if "nan" in found:
            detail += f"\n  NaN in: {outputs_with_nan(case_dir, outputs)[:5]}"
        if "leftover" in found:
            detail += f"\n  left: {leftovers(case_dir, outputs)}"
    if not violation and not opts.keep:
        shutil.rmtree(case_dir, ignore_errors=True)
    return index, target, classes, found, violation, detail, wall


def prepare_context(opts):
    """Inputs made by vibro itself from the seeds: an H5MD run for dump, a checkpoint + spool."""
    ctx = {}
    base = os.path.join(opts.work, "inputs")
    os.makedirs(base)
    for n in ("particles.yaml", "shaken_box.yaml"):
        shutil.copy(os.path.join(CORPUS, n), base)
    subprocess.run([opts.vibro, "dem", "particles.yaml", "--out", "run.h5"], cwd=base, check=True,
                   capture_output=True)
    ctx["run_h5"] = os.path.join(base, "run.h5")
    # Killed (test hook, SIGKILL) after step 60 with checkpoints every 25 steps.
    subprocess.run([opts.vibro, "dem", "shaken_box.yaml", "--out", "out.h5", "--checkpoint-every",
                    "25", "--test-stop-after-step", "60"], cwd=base, capture_output=True)
    ctx["ckpt"] = os.path.join(base, "out.h5.ckpt")
    ctx["spool"] = os.path.join(base, "out.h5.spool")
    for k in ("ckpt", "spool"):
        if not os.path.exists(ctx[k]):
            raise SystemExit(f"fuzz: could not make the {k} input in {base}")
    return ctx


def table(title, rows, total=False):
    names = sorted(rows)
    width = max([len(title)] + [len(n) for n in names])
    print(f"{title:<{width}} " + " ".join(f"{o:>8}" for o in OUTCOMES) + f" {'cases':>7}")
    for n in names:
        c = rows[n]
        print(f"{n:<{width}} " + " ".join(f"{c.get(o, 0):>8}" for o in OUTCOMES) +
              f" {c['cases']:>7}")
    if total:
        # Every case is in exactly one target; a case with several mutation classes is counted
        # once in each, so only the per-target table has a meaningful total.
        c = sum(rows.values(), collections.Counter())
        print(f"{'total':<{width}} " + " ".join(f"{c.get(o, 0):>8}" for o in OUTCOMES) +
              f" {c['cases']:>7}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vibro", required=True)
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=30.0,
                    help="CPU seconds per case (and 4 times that of wall time)")
    ap.add_argument("--memory-mib", type=int, default=4096,
                    help="address-space limit per case (0: none, needed under ASan)")
    ap.add_argument("--budget", type=float, default=2e6,
                    help="--test-max-particle-steps of every dem/lammps-export case (a run larger than this is refused)")
    ap.add_argument("--twoblock-budget", type=float, default=1000,
                    help="--test-max-twoblock-periods of every twoblock case (25 times the seed's 40 periods;"
                         " at the largest gamma allowed, 16 ms of CPU a period)")
    ap.add_argument("--case", type=int, help="run only this case and keep its directory")
    ap.add_argument("--work", help="directory for the cases (default: a temporary one)")
    ap.add_argument("--keep", action="store_true", help="keep every case directory")
    ap.add_argument("--skip-unless-env", help="exit 77 (ctest: skipped) unless this variable is 1")
    opts = ap.parse_args()
    if opts.skip_unless_env and os.environ.get(opts.skip_unless_env) != "1":
        print(f"fuzz: skipped (set {opts.skip_unless_env}=1 to run)")
        return 77
    opts.vibro = os.path.abspath(opts.vibro)
    opts.memory = opts.memory_mib << 20
    opts.targets = sorted(TARGETS)
    own_work = opts.work is None
    opts.work = opts.work or tempfile.mkdtemp(prefix="vibro-fuzz-")
    os.makedirs(opts.work, exist_ok=True)
    indices = [opts.case] if opts.case is not None else list(range(opts.cases))
    if opts.case is not None:
        opts.keep = True
    start = time.monotonic()
    ctx = prepare_context(opts)
    per_target = collections.defaultdict(collections.Counter)
    per_class = collections.defaultdict(collections.Counter)
    details = []
    slowest = (0.0, None)
    with concurrent.futures.ThreadPoolExecutor(max_workers=opts.jobs) as pool:
        for index, target, classes, found, violation, detail, wall in pool.map(
                lambda i: run_case(i, opts, ctx), indices):
            per_target[target]["cases"] += 1
            for f in found:
                per_target[target][f] += 1
            for cls in set(classes):
                per_class[cls]["cases"] += 1
                for f in found:
                    per_class[cls][f] += 1
            if violation:
                details.append(detail)
            slowest = max(slowest, (wall, index))
    elapsed = time.monotonic() - start
    total = sum(c["cases"] for c in per_target.values())
    print(f"vibro fuzz: {total} cases, seed {opts.seed}, {opts.jobs} jobs, {elapsed:.1f} s wall "
          f"(slowest case {slowest[1]}: {slowest[0]:.2f} s)")
    table("target", per_target, total=True)
    print()
    table("mutation", per_class)
    for d in details:
        print("VIOLATION " + d)
    if details:
        print(f"vibro fuzz: {len(details)} violation(s); rerun one with --case N "
              f"(case directories kept under {opts.work})")
        return 1
    if own_work and not opts.keep:
        shutil.rmtree(opts.work, ignore_errors=True)
    print("vibro fuzz: no crash, hang, bad exit code, silent failure, NaN output or leftover")
    return 0


if __name__ == "__main__":
    sys.exit(main())
