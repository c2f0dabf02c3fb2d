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
Issue 24's targets (--suite issue24; both suites by default) make cases of their own, each with
its oracle (docs/robustness.md): links, private device nodes, FIFOs and directories planted at an
output's name and at its temporary names (NAME.partial, .ckpt, .ckpt.partial, .spool, .lock,
.sha256) for `dem`, `--final-state`, `twoblock` and `dump` (never written through or into,
refused with exit 2 naming the path, nothing partial left); two writers on one output (the
second refused at once, the first's files untouched and its output its own); path-valued keys
and options with shell characters (plain names to vibro; refused by the workflow's Snakefile,
`snakemake -n`, naming the key); YAML anchors, aliases and alias bombs (refused at once naming
the line).
The cases are a function of --suite, --seed and the case number only: `--case N` reruns one of
them and keeps its directory. Prints counts per target and per mutation class; exit 1 on any
violation.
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
import stat
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")
OUTCOMES = ["exit0", "exit1", "exit2", "crash", "hang", "badexit", "nomsg", "nan", "leftover",
            "through", "norefuse", "unnamed", "slow", "shell", "damaged", "missed"]
# Issue 24's (docs/robustness.md): written through a planted link or into a planted node;
# not refused (or exit 1) where a refusal is due; a refusal naming not the path, key or line;
# slower than "at once"; a shell ran a name; the first of two writers' files changed or its
# output not its own. "missed" (the first writer ended before it could be stopped) is no
# violation: that case tested nothing.
VIOLATIONS = ["crash", "hang", "badexit", "nomsg", "nan", "leftover", "through", "norefuse",
              "unnamed", "slow", "shell", "damaged"]

# --- YAML mutations -----------------------------------------------------------------------------

SPECIAL_NUMBERS = [float("nan"), float("inf"), float("-inf"), 1e300, -1e300, 1e20, -1e20, 0.0,
                   -1.0, 1e-300, 2.0**63, -(2.0**63), 4294967297]
WRONG_TYPES = ["text", [1, 2], {"a": 1}, True, None, "", [], "1e-5x", "0x10"]
# Private device nodes (made with mknod in the case's directory when a case names them), never the
# real /dev/null or /dev/urandom: scene.save_packing is an output, and a defective binary run as
# root replaces a device it writes to with a regular file (docs/robustness.md).
WRONG_PATHS = ["does/not/exist.csv", "dev_urandom_node", "dev_null_node", ".", "/",
               "corpus_dir_link"]
PRIVATE_NODES = {"dev_urandom_node": (1, 9), "dev_null_node": (1, 3)}


def make_private_nodes(case_dir, text):
    """The private nodes `text` names, in `case_dir` (root only; else the names stay absent)."""
    if os.geteuid() != 0:
        return
    for name, (major, minor) in PRIVATE_NODES.items():
        path = os.path.join(case_dir, name)
        if name in text and not os.path.lexists(path):
            os.mknod(path, 0o600 | stat.S_IFCHR, os.makedev(major, minor))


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
    make_private_nodes(case_dir, text)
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
    make_private_nodes(case_dir, text)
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


# --- issue 24 classes: planted names, concurrent writers, shell characters, YAML aliases -------
# Each of these targets makes a Case: the command, the classes, and an oracle of its own that
# runs after it (docs/robustness.md, "The fuzzer", tables of the issue 24 classes). Their seeds
# are valid, so every outcome but exit 0 and a refusal that names the path is a violation.

REPO = os.path.dirname(os.path.dirname(HERE))
SNAKEMAKE = "/usr/bin/snakemake"
# Private nodes only (mknod in the case's own directory): a test must never point at the real
# /dev/null, which a defective binary run as root replaces with a regular file. "full" makes a
# write into it fail (ENOSPC), so a run that writes into a planted device exits 1 and is caught.
DEVICES = {"null": (1, 3), "zero": (1, 5), "full": (1, 7)}
PLANT_KINDS = ["plant_link", "plant_dangling", "plant_link_device", "plant_device", "plant_fifo",
               "plant_link_fifo", "plant_directory", "plant_link_directory"]
# The content of a planted link's victim file: it must be the same after the run.
PRECIOUS = b"precious: must not change\n"
# Wall limit of a case of these targets (the seeds run in well under 1 s): a blocked open of a
# FIFO is a hang after this long, or after half of --timeout where that is longer (sanitizers).
NEW_WALL_S = 15.0


class Case:
    """A case of the issue 24 targets: `args` run in the case directory (or `runner` instead),
    then `check(rc, err, wall)` returns the violations and their detail lines."""

    def __init__(self, args, classes, check=None, runner=None, wall_s=None, cwd=None,
                 binary=None):
        self.args, self.classes, self.check, self.runner = args, classes, check, runner
        self.wall_s, self.cwd, self.binary = wall_s, cwd, binary


def can_mknod():
    return hasattr(os, "geteuid") and os.geteuid() == 0


def make_node(path, device):
    major, minor = DEVICES[device]
    os.mknod(path, 0o600 | stat.S_IFCHR, os.makedev(major, minor))


def file_state(path):
    """What lstat says of `path` (None if absent), the link's text, a file's bytes, a device's
    number: enough to tell whether anything changed."""
    try:
        s = os.lstat(path)
    except FileNotFoundError:
        return None
    kind = ("link" if stat.S_ISLNK(s.st_mode) else "dir" if stat.S_ISDIR(s.st_mode) else
            "chr" if stat.S_ISCHR(s.st_mode) else "fifo" if stat.S_ISFIFO(s.st_mode) else
            "file" if stat.S_ISREG(s.st_mode) else "other")
    extra = None
    if kind == "link":
        extra = os.readlink(path)
    elif kind == "chr":
        extra = s.st_rdev
    elif kind == "file":
        extra = (open(path, "rb").read(), s.st_mtime_ns)
    elif kind == "dir":
        extra = tuple(sorted(os.listdir(path)))
    return (kind, s.st_ino, extra)


class Plant:
    """Something planted at `name` (a path relative to the case directory): a link to a victim
    (a file, a device, a FIFO, a directory), a dangling link, a device node, a FIFO or a
    directory. Records what must not change."""

    def __init__(self, rng, case_dir, name, kind, victim_src=None):
        self.case_dir, self.name, self.kind = case_dir, name, kind
        self.path = os.path.join(case_dir, name)
        self.reader = None
        nodes = os.path.join(case_dir, "planted")
        os.makedirs(nodes, exist_ok=True)
        tag = name.replace("/", "_")
        self.target = None
        if os.path.lexists(self.path):
            os.remove(self.path)
        if kind == "plant_link":
            self.target = os.path.join(nodes, tag + ".victim")
            if victim_src:  # a valid input (a checkpoint, a spool) as the link's target
                shutil.copy(victim_src, self.target)
            else:
                open(self.target, "wb").write(PRECIOUS)
        elif kind == "plant_dangling":
            self.target = os.path.join(nodes, tag + ".nothing")
        elif kind in ("plant_link_device", "plant_device"):
            device = rng.choice(sorted(DEVICES))
            where = os.path.join(nodes, tag + "." + device) if kind == "plant_link_device" else self.path
            make_node(where, device)
            self.target = where if kind == "plant_link_device" else None
        elif kind in ("plant_fifo", "plant_link_fifo"):
            where = os.path.join(nodes, tag + ".fifo") if kind == "plant_link_fifo" else self.path
            os.mkfifo(where)
            self.target = where if kind == "plant_link_fifo" else None
            # Half of them with a reader held open: a write into the FIFO is then read back.
            if rng.random() < 0.5:
                self.reader = os.open(where, os.O_RDONLY | os.O_NONBLOCK)
        elif kind in ("plant_directory", "plant_link_directory"):
            where = os.path.join(nodes, tag + ".dir") if kind == "plant_link_directory" else self.path
            os.makedirs(where)
            open(os.path.join(where, "keep"), "wb").write(PRECIOUS)
            self.target = where if kind == "plant_link_directory" else None
        if self.target is not None:
            os.symlink(os.path.relpath(self.target, os.path.dirname(self.path)), self.path)
        self.before = file_state(self.path)
        self.target_before = file_state(self.target) if self.target else None

    def written(self):
        """Bytes a writer put into the planted FIFO (with a reader held), else b""."""
        if self.reader is None:
            return b""
        try:
            data = os.read(self.reader, 1 << 16)
        except BlockingIOError:
            data = b""
        os.close(self.reader)
        self.reader = None
        return data


def plant_oracle(plants, final_names, outputs, case_dir, fresh_outputs):
    """The oracle of a planted case (docs/robustness.md): returns check(rc, err, wall)."""
    def check(rc, err, wall):
        found, lines = [], []
        text = err.decode(errors="replace")
        for p in plants:
            data = p.written()
            if data:
                found.append("through")
                lines.append(f"{p.name}: {len(data)} bytes written into the planted FIFO")
            if p.target is not None and file_state(p.target) != p.target_before:
                found.append("through")
                lines.append(f"{p.name}: the link's target {os.path.basename(p.target)} changed "
                             f"({p.target_before and p.target_before[0]} -> "
                             f"{(file_state(p.target) or ('absent',))[0]})")
            now = file_state(p.path)
            if now is not None and now != p.before:
                ok = rc == 0 and p.name in final_names and now[0] == "file"
                if not ok:
                    found.append("through" if now[0] != "file" else "leftover")
                    lines.append(f"{p.name}: was {p.before[0]}, now {now[0]}")
        if rc == 1:
            found.append("norefuse")
            lines.append("exit 1 (a runtime failure) where the seed is valid: expected exit 0 or a "
                         "refusal (exit 2)")
        if rc == 2:
            named = [p.name for p in plants if os.path.basename(p.name) in text]
            if not named:
                found.append("unnamed")
                lines.append("the refusal names none of " + ", ".join(p.name for p in plants))
        planted = {p.name for p in plants}
        if rc != 0:
            for o in outputs:
                for name in (o, o + ".partial", o + ".lock"):
                    if name not in planted and os.path.lexists(os.path.join(case_dir, name)):
                        found.append("leftover")
                        lines.append(f"{name} left after exit {rc}")
            for name in fresh_outputs:
                if name not in planted and os.path.lexists(os.path.join(case_dir, name)):
                    found.append("leftover")
                    lines.append(f"{name} left after exit {rc}")
        if rc == 0:
            for o in outputs:
                st = file_state(os.path.join(case_dir, o))
                if st is None or st[0] != "file":
                    found.append("through")
                    lines.append(f"{o} is {st and st[0]} after exit 0, expected a regular file")
                for name in (o + ".partial", o + ".lock"):
                    if name not in planted and os.path.lexists(os.path.join(case_dir, name)):
                        found.append("leftover")
                        lines.append(f"{name} left after exit 0")
            if outputs_with_nan(case_dir, [o for o in outputs if not o.endswith(".xdmf")]):
                found.append("nan")
        return found, lines
    return check


def refusal_due(check, why):
    """`check`, and "norefuse" for an exit 0 as well (plant_oracle already counts an exit 1)."""
    def checked(rc, err, wall):
        found, lines = check(rc, err, wall)
        if rc == 0:
            found.append("norefuse")
            lines.append(f"exit 0 where {why}: expected a refusal (exit 2)")
        return found, lines
    return checked


def planted_names(rng, names):
    """One name (three quarters of the cases) or two, each with a kind."""
    count = 1 if rng.random() < 0.75 else 2
    picked = rng.sample(names, min(count, len(names)))
    kinds = PLANT_KINDS if can_mknod() else [k for k in PLANT_KINDS if "device" not in k]
    return [(n, rng.choice(kinds)) for n in picked]


def temporaries(out):
    return [out + s for s in (".partial", ".lock")]


def dem_temporaries(out):
    return [out + s for s in (".partial", ".ckpt", ".ckpt.partial", ".spool", ".lock", ".sha256",
                              ".sha256.partial")]


def target_plant_dem(rng, case_dir, ctx):
    resume = rng.random() < 0.25
    if resume:  # a valid checkpoint and spool of shaken_box.yaml, resumed
        copy_corpus(case_dir, "shaken_box.yaml")
        shutil.copy(ctx["ckpt"], os.path.join(case_dir, "out.h5.ckpt"))
        shutil.copy(ctx["spool"], os.path.join(case_dir, "out.h5.spool"))
        args = ["dem", "shaken_box.yaml", "--out", "out.h5", "--resume"]
    else:
        copy_corpus(case_dir, "particles.yaml")
        args = ["dem", "particles.yaml", "--out", "out.h5"]
        if rng.random() < 0.5:
            args += ["--checkpoint-every", str(rng.choice([7, 50, 200]))]
    plants = []
    for name, kind in planted_names(rng, ["out.h5"] + dem_temporaries("out.h5")):
        # A link at the checkpoint or spool of a resume points to a valid copy: refused even so
        # (a resume reads back only regular files), and nothing is written through it.
        src = None
        if resume and kind == "plant_link" and name in ("out.h5.ckpt", "out.h5.spool"):
            src = ctx["ckpt"] if name.endswith(".ckpt") else ctx["spool"]
        plants.append(Plant(rng, case_dir, name, kind, victim_src=src))
    classes = sorted({p.kind for p in plants}) + (["plant_resume"] if resume else [])
    fresh = [] if resume else ["out.h5.ckpt", "out.h5.spool", "out.h5.sha256"]
    check = plant_oracle(plants, {"out.h5", "out.h5.sha256"}, ["out.h5"], case_dir, fresh)
    if resume and any(p.name in ("out.h5.ckpt", "out.h5.spool") for p in plants):
        check = refusal_due(check, "a resume found no regular file at a planted checkpoint or "
                                   "spool")
    return Case(args, classes, check)


def target_plant_final_state(rng, case_dir, ctx):
    copy_corpus(case_dir, "particles.yaml")
    args = ["dem", "particles.yaml", "--out", "out.h5", "--final-state", "final.csv"]
    plants = [Plant(rng, case_dir, n, k)
              for n, k in planted_names(rng, ["final.csv"] + temporaries("final.csv"))]
    check = plant_oracle(plants, {"final.csv"}, ["out.h5", "final.csv"], case_dir,
                         ["out.h5.sha256"])
    return Case(args, sorted({p.kind for p in plants}), check)


def target_plant_twoblock(rng, case_dir, ctx):
    copy_corpus(case_dir, "twoblock.yaml")
    out = rng.choice(["out.csv", "out.h5"])
    plants = [Plant(rng, case_dir, n, k) for n, k in planted_names(rng, [out] + temporaries(out))]
    check = plant_oracle(plants, {out}, [out], case_dir, [])
    return Case(["twoblock", "twoblock.yaml", "--out", out], sorted({p.kind for p in plants}),
                check)


def target_plant_dump(rng, case_dir, ctx):
    shutil.copy(ctx["run_h5"], os.path.join(case_dir, "run.h5"))
    outs = rng.choice([["run.dump"], ["run.xdmf"], ["run.dump", "run.xdmf"]])
    args = ["dump", "run.h5"]
    for o in outs:
        args += ["--out" if o.endswith(".dump") else "--xdmf", o]
    names = [n for o in outs for n in [o] + temporaries(o)]
    plants = [Plant(rng, case_dir, n, k) for n, k in planted_names(rng, names)]
    check = plant_oracle(plants, set(outs), outs, case_dir, [])
    return Case(args, sorted({p.kind for p in plants}), check)


# Concurrent writers: the first run (two grains, 300000 steps, ~0.4 s) is stopped (SIGSTOP) at a
# random point once it holds its lock (and, checkpointed, has written a checkpoint); a second
# command on the same output must be refused at once, touching none of the first's files; the
# first, continued, must end with its own whole file, equal to a run made alone.
SLOW_YAML = """scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles:
    - {id: 1, x: [0, 0, 0.0021]}
    - {id: 2, x: [0, 0, 0.0070], v: [0, 0, -0.1]}
time: {dt: 1.0e-5, steps: 300000}
output: {every: 20000, observe_every: 1000}
"""
TWO_YAML = SLOW_YAML.replace("steps: 300000", "steps: 200").replace(
    "every: 20000, observe_every: 1000", "every: 20, observe_every: 10")
SECOND_WRITERS = {
    "writer2_plain": ["dem", "two.yaml", "--out", "out.h5"],
    "writer2_checkpointed": ["dem", "two.yaml", "--out", "out.h5", "--checkpoint-every", "50"],
    "writer2_resume": ["dem", "slow.yaml", "--out", "out.h5", "--resume"],
    "writer2_final_state": ["dem", "two.yaml", "--out", "other.h5", "--final-state", "out.h5"],
    "writer2_twoblock": ["twoblock", "twoblock.yaml", "--out", "out.h5"],
    "writer2_dump": ["dump", "run.h5", "--out", "out.h5"],
    "writer2_lammps_export": ["lammps-export", "two.yaml", "--dir", "out.h5"],
}
SECOND_OUTPUTS = ["other.h5", "other.h5.partial", "other.h5.lock", "other.h5.ckpt",
                  "other.h5.spool"]


def h5_datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name.startswith(("observables", "particles")):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def same_datasets(a, b):
    if sorted(a) != sorted(b):
        return False
    return all(np.array_equal(a[k], b[k], equal_nan=np.asarray(a[k]).dtype.kind == "f")
               for k in a)


def wait_stopped(pid, timeout_s=5.0):
    """True once /proc says `pid` is stopped (state T), False if it is not within timeout_s."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            with open(f"/proc/{pid}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
        except (OSError, IndexError):
            return False
        if state in ("T", "t"):
            return True
        time.sleep(0.0005)
    return False


def target_concurrent(rng, case_dir, ctx):
    open(os.path.join(case_dir, "slow.yaml"), "w").write(SLOW_YAML)
    open(os.path.join(case_dir, "two.yaml"), "w").write(TWO_YAML)
    copy_corpus(case_dir, "twoblock.yaml")
    shutil.copy(ctx["run_h5"], os.path.join(case_dir, "run.h5"))
    checkpointed = rng.random() < 0.5
    first = ["dem", "slow.yaml", "--out", "out.h5"]
    if checkpointed:
        first += ["--checkpoint-every", "20000"]
    second_kind = rng.choice(sorted(SECOND_WRITERS))
    delay = rng.random() * 0.15
    classes = ["writer1_checkpointed" if checkpointed else "writer1_plain", second_kind]

    def runner(opts, env):
        found, lines = [], []
        p1 = subprocess.Popen([opts.vibro] + first, cwd=case_dir, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, preexec_fn=limits(opts.memory, opts.timeout),
                              env=env)
        stopped = False
        try:
            deadline = time.monotonic() + 20
            need = ["out.h5.lock"] + (["out.h5.ckpt"] if checkpointed else [])
            while time.monotonic() < deadline and p1.poll() is None:
                if all(os.path.exists(os.path.join(case_dir, n)) for n in need):
                    break
                time.sleep(0.001)
            time.sleep(delay)
            if p1.poll() is not None:
                return ["missed"], ["the first run ended before it could be stopped"], 0, b""
            os.kill(p1.pid, signal.SIGSTOP)
            stopped = True
            # kill(2) returns before the target has stopped (it may be running on the other
            # core, writing a checkpoint): wait until the kernel reports it stopped.
            if not wait_stopped(p1.pid):
                return ["missed"], ["the first run did not stop within 5 s"], 0, b""
            mine = {n: file_state(os.path.join(case_dir, n)) for n in os.listdir(case_dir)
                    if n.startswith("out.h5")}
            if "out.h5.lock" not in mine:
                # Stopped in its exit path: out.h5 is in place and the lock already unlinked, so
                # a second writer rightly gets the lock and a different refusal (out.h5 exists).
                return ["missed"], ["the first run had released its lock when stopped"], 0, b""
            start = time.monotonic()
            p2 = subprocess.Popen([opts.vibro] + SECOND_WRITERS[second_kind], cwd=case_dir,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  preexec_fn=limits(opts.memory, opts.timeout), env=env)
            try:
                _, err2 = p2.communicate(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p2.pid, signal.SIGKILL)
                _, err2 = p2.communicate()
                found.append("hang")
            wall2 = time.monotonic() - start
            text = err2.decode(errors="replace")
            if p2.returncode < 0 and "hang" not in found:
                found.append("crash")
            if p2.returncode != 2 or "another vibro is writing" not in text:
                found.append("norefuse")
                lines.append(f"second writer: exit {p2.returncode}: {text[:300]}")
            elif wall2 > 5.0:
                found.append("slow")
                lines.append(f"second writer refused after {wall2:.2f} s, expected at once")
            now = {n: file_state(os.path.join(case_dir, n)) for n in os.listdir(case_dir)
                   if n.startswith("out.h5")}
            if now != mine:
                found.append("damaged")
                lines.append(f"the first run's files changed under it: {sorted(mine)} -> "
                             f"{sorted(now)}")
            for n in SECOND_OUTPUTS:
                if os.path.lexists(os.path.join(case_dir, n)):
                    found.append("leftover")
                    lines.append(f"the refused second writer left {n}")
            os.kill(p1.pid, signal.SIGCONT)
            stopped = False
            try:
                _, err1 = p1.communicate(timeout=120)
            except subprocess.TimeoutExpired:
                os.killpg(p1.pid, signal.SIGKILL)
                _, err1 = p1.communicate()
                found.append("hang")
            rc1 = p1.returncode
            if rc1 != 0:
                found.append("damaged")
                lines.append(f"the first run exited {rc1}: {err1.decode(errors='replace')[:300]}")
            else:
                try:
                    ok = same_datasets(h5_datasets(os.path.join(case_dir, "out.h5")),
                                       ctx["slow_datasets"])
                except OSError as e:
                    ok = False
                    lines.append(f"out.h5 unreadable: {e}")
                if not ok:
                    found.append("damaged")
                    lines.append("out.h5 differs from the first run's config run alone")
            for n in ("out.h5.lock", "out.h5.partial", "out.h5.ckpt", "out.h5.spool"):
                if os.path.lexists(os.path.join(case_dir, n)):
                    found.append("leftover")
                    lines.append(f"{n} left after the first run")
            return found, lines, p2.returncode, err2
        finally:
            if p1.poll() is None:
                if stopped:
                    os.kill(p1.pid, signal.SIGCONT)
                os.killpg(p1.pid, signal.SIGKILL)
                p1.communicate()
    return Case(None, classes, runner=runner)


# Path-valued keys with shell characters. The DEM config's (scene.particles_file, scene.packing,
# scene.save_packing) and the command line's (--out, --final-state, twoblock/dump --out) are
# plain file names to vibro: a file of that name is read or written, a missing one refused naming
# it verbatim, and nothing is ever run. The workflow config's path keys are refused by the
# Snakefile (lib/configcheck.py, the schema's patterns) naming the key, before any rule runs.
SHELL_BITS = [";touch {m}1", "$(touch {m}2)", "`touch {m}3`", " a space", "'q", '"dq', "|cat",
              "&& touch {m}4", "> {m}5", "*", "?", "~", "#x", "\\", "$HOME", "{{a,b}}", "\t",
              "é"]
# The workflow config's path-valued keys and names (tests/workflow/test_shell_quoting.py).
WORKFLOW_KEYS = ["results", "vibro", "lmp", "dem.base", "convergence.base", "twoblock.fig7.base",
                 "twoblock.fig8_hertz.base", "twoblock.fig8_hooke.base",
                 "twoblock.one_particle_energy.base", "crosscheck.tests.two_body",
                 "crosscheck.tests.shaken_bed", "experiment.fig3a", "report.convergence",
                 "scale", "slurm.account", "slurm.partition"]


def shell_name(rng, suffix):
    """A file name with one to three shell constructs; a shell that ran it (in the case
    directory, vibro's working directory) would make a file MARK1..MARK5 there. It starts with
    'p', so that no legitimate file's name starts with MARK."""
    bits = rng.sample(SHELL_BITS, rng.randint(1, 3))
    return "p" + "".join(b.format(m="MARK") for b in bits) + suffix


def marks(case_dir):
    """Files a shell would have made: any whose name starts with MARK, under the case dir."""
    found = []
    for root, dirs, files in os.walk(case_dir):
        found += [os.path.join(root, f) for f in files + dirs if f.startswith("MARK")]
    return found


def shell_oracle(case_dir, name, exists, produced):
    def check(rc, err, wall):
        found, lines = [], []
        text = err.decode(errors="replace")
        bad = marks(case_dir)
        if bad:
            found.append("shell")
            lines.append(f"a shell ran the name: {bad}")
        if exists and rc != 0:
            found.append("norefuse")
            lines.append(f"the file {name!r} exists, exit {rc}: {text[:300]}")
        if not exists:
            if rc != 2:
                found.append("norefuse")
                lines.append(f"the file {name!r} does not exist, exit {rc}")
            elif name not in text:
                found.append("unnamed")
                lines.append(f"the refusal does not name {name!r} verbatim: {text[:300]}")
        if rc == 0:
            for p in produced:
                st = file_state(os.path.join(case_dir, p))
                if st is None or st[0] != "file":
                    found.append("leftover" if st else "norefuse")
                    lines.append(f"{p!r} is {st and st[0]} after exit 0, expected the file")
        return found, lines
    return check


def workflow_case(rng, case_dir):
    cfg = yaml.safe_load(open(os.path.join(REPO, "workflow/config/smoke.yaml")))
    cfg["results"] = os.path.join(case_dir, "results")
    key = rng.choice(WORKFLOW_KEYS)
    mark = os.path.join(case_dir, "MARK")
    value = "x" + "".join(b.format(m=mark) for b in rng.sample(SHELL_BITS[:10], rng.randint(1, 3)))
    node = cfg
    *head, last = key.split(".")
    for k in head:
        node = node.setdefault(k, {})
    node[last] = value
    path = os.path.join(case_dir, "workflow.yaml")
    open(path, "w").write(yaml.safe_dump(cfg, sort_keys=False))
    args = ["-s", "workflow/Snakefile", "all", "-n", "--nolock", "--configfile", path]

    def check(rc, err, wall):
        found, lines = [], []
        text = err.decode(errors="replace")
        if marks(case_dir):
            found.append("shell")
            lines.append(f"a shell ran the value: {marks(case_dir)}")
        if rc == 0:
            found.append("norefuse")
            lines.append(f"snakemake -n accepted {key} = {value!r}")
        elif f"config key {key} = " not in text or "is refused" not in text:
            found.append("unnamed")
            lines.append(f"the refusal does not name the key {key}: {text[-400:]}")
        if os.path.exists(os.path.join(case_dir, "results")):
            found.append("leftover")
            lines.append("the dry run made the results folder")
        return found, lines
    return Case(args, ["shell_workflow_key"], check, wall_s=120.0, cwd=REPO, binary=SNAKEMAKE)


def target_shell_paths(rng, case_dir, ctx):
    if os.path.exists(SNAKEMAKE) and rng.random() < 0.08:
        return workflow_case(rng, case_dir)
    exists = rng.random() < 0.7
    kind = rng.choice(["particles_file", "packing", "save_packing", "cli_out", "cli_final_state",
                       "twoblock_out", "dump_out"])
    produced = []
    if kind == "particles_file":
        name = shell_name(rng, ".csv")
        tree = yaml.safe_load(open(os.path.join(CORPUS, "particles_file.yaml")))
        tree["scene"]["particles_file"] = name
        if exists:
            shutil.copy(os.path.join(CORPUS, "grains.csv"), os.path.join(case_dir, name))
        args = ["dem", "config.yaml", "--out", "out.h5"]
    elif kind in ("packing", "save_packing"):
        name = shell_name(rng, ".csv")
        tree = yaml.safe_load(open(os.path.join(CORPUS, "rheometer.yaml")))
        if kind == "packing":
            tree["scene"]["packing"] = name
            if exists:
                shutil.copy(os.path.join(CORPUS, "pack.csv"), os.path.join(case_dir, name))
                shutil.copy(os.path.join(CORPUS, "pack.csv.geometry.yaml"),
                            os.path.join(case_dir, name + ".geometry.yaml"))
        else:
            del tree["scene"]["packing"]
            tree["scene"]["save_packing"] = name
            exists = True  # an output: written under its name
            produced = [name, name + ".geometry.yaml"]
        args = ["dem", "config.yaml", "--out", "out.h5"]
    else:
        tree = None
        exists = True
        if kind == "cli_out":
            name = shell_name(rng, ".h5")
            copy_corpus(case_dir, "particles.yaml")
            args = ["dem", "particles.yaml", "--out", name]
        elif kind == "cli_final_state":
            name = shell_name(rng, ".csv")
            copy_corpus(case_dir, "particles.yaml")
            args = ["dem", "particles.yaml", "--out", "out.h5", "--final-state", name]
        elif kind == "twoblock_out":
            name = shell_name(rng, rng.choice([".csv", ".h5"]))
            copy_corpus(case_dir, "twoblock.yaml")
            args = ["twoblock", "twoblock.yaml", "--out", name]
        else:
            name = shell_name(rng, ".dump")
            shutil.copy(ctx["run_h5"], os.path.join(case_dir, "run.h5"))
            args = ["dump", "run.h5", "--out", name]
        produced = [name]
    if tree is not None:
        open(os.path.join(case_dir, "config.yaml"), "w").write(dump_yaml(tree))
    return Case(args, ["shell_" + kind], shell_oracle(case_dir, name, exists, produced))


# YAML anchors and aliases: refused at once (a pass over the parser's events, nothing expanded),
# naming the line of the first one. A comment or quoted text holding & or * is no anchor.
ALIAS_SEEDS = ["particles.yaml", "shaken_box.yaml", "rheometer.yaml", "twoblock.yaml",
               "one_particle.yaml", "pack.csv.geometry.yaml"]


def bomb(levels, width):
    rows = ["fuzz_bomb:", "  l0: &l0 [" + ", ".join(["lol"] * width) + "]"]
    for k in range(1, levels):
        rows.append(f"  l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * width) + "]")
    return "\n".join(rows) + "\n"


def scalar_lines(text):
    """Lines `indent key: value` of block mappings whose value is a plain scalar."""
    out = []
    for i, line in enumerate(text.splitlines()):
        m = re.match(r"^(\s*)([A-Za-z_][\w.]*): ([^\s#{\[&*|>][^#]*?)\s*$", line)
        if m:
            out.append(i)
    return out


def first_anchor_line(text):
    """The 1-based line of the first anchor or alias PyYAML's parser reports (None if none)."""
    try:
        for ev in yaml.parse(text):
            if isinstance(ev, yaml.AliasEvent) or getattr(ev, "anchor", None):
                return ev.start_mark.line + 1
    except yaml.YAMLError:
        return None
    return None


def mutate_alias(rng, text):
    lines = text.splitlines()
    cands = scalar_lines(text)
    choice = rng.choice(["alias_simple", "anchor_only", "alias_undefined", "alias_bomb",
                         "alias_merge", "alias_flow", "alias_comment", "alias_block"])
    parents = [i for i, line in enumerate(lines) if re.match(r"^\s*[A-Za-z_]\w*:\s*$", line)]
    if choice == "alias_block" and parents:
        # An anchor on a block mapping (`scene: &s`, its keys on the next lines).
        i = rng.choice(parents)
        lines[i] = lines[i].rstrip() + " &blk"
        return "\n".join(lines) + "\n", choice
    if choice == "alias_block":
        choice = "anchor_only"
    if choice == "alias_bomb":
        b = bomb(rng.randint(4, 10), rng.randint(3, 10))
        where = rng.choice(["start", "end"])
        text = b + text if where == "start" else text.rstrip("\n") + "\n" + b
        return text, choice
    if choice == "alias_comment" or not cands:
        i = rng.randrange(len(lines) + 1)
        lines.insert(i, "# a comment with &anchor and *alias is no anchor")
        return "\n".join(lines) + "\n", "alias_comment"
    if choice == "alias_flow":
        i = rng.choice(cands)
        key, value = lines[i].split(": ", 1)
        lines[i] = f"{key}: [&f {value}, *f]"
        return "\n".join(lines) + "\n", choice
    if choice == "alias_merge":
        lines.append("fuzz_base: &base {x: 1}")
        lines.append("fuzz_merged: {<<: *base, y: 2}")
        return "\n".join(lines) + "\n", choice
    i = rng.choice(cands)
    key, value = lines[i].split(": ", 1)
    if choice == "alias_undefined":
        lines[i] = f"{key}: *nowhere"
        return "\n".join(lines) + "\n", choice
    lines[i] = f"{key}: &a1 {value}"
    if choice == "alias_simple":
        later = [j for j in cands if j > i]
        if later:
            j = rng.choice(later)
            k2 = lines[j].split(": ", 1)[0]
            lines[j] = f"{k2}: *a1"
    return "\n".join(lines) + "\n", choice


def target_yaml_alias(rng, case_dir, ctx):
    seed = rng.choice(ALIAS_SEEDS)
    if seed == "pack.csv.geometry.yaml":
        copy_corpus(case_dir, "rheometer.yaml", "pack.csv")
        name, args = seed, ["dem", "rheometer.yaml", "--out", "out.h5"]
    elif seed in ("twoblock.yaml", "one_particle.yaml"):
        name, args = "config.yaml", ["twoblock", "config.yaml", "--out", "out.csv"]
    else:
        if seed == "rheometer.yaml":
            copy_corpus(case_dir, "pack.csv", "pack.csv.geometry.yaml")
        name, args = "config.yaml", ["dem", "config.yaml", "--out", "out.h5"]
    text, cls = mutate_alias(rng, open(os.path.join(CORPUS, seed)).read())
    open(os.path.join(case_dir, name), "w").write(text)
    line = first_anchor_line(text)

    def check(rc, err, wall):
        found, lines = [], []
        msg = err.decode(errors="replace")
        if cls == "alias_comment":
            if rc != 0 or "anchor" in msg:
                found.append("norefuse")
                lines.append(f"a comment with & and * was refused or failed: exit {rc}: {msg[:300]}")
            return found, lines
        # An alias of no anchor is refused by the parser itself, naming the line too.
        undefined = "the referenced anchor is not defined" in msg
        if rc != 2 or not (re.search(r"holds an (anchor|alias)", msg) or undefined):
            found.append("norefuse")
            lines.append(f"exit {rc}, expected the anchor refusal: {msg[:300]}")
        elif line is not None and f"line {line} holds" not in msg and not (
                undefined and f"line {line}," in msg):
            found.append("unnamed")
            lines.append(f"expected line {line} named: {msg[:300]}")
        if wall > 5.0:  # a bomb expanded takes minutes; a refusal, milliseconds
            found.append("slow")
            lines.append(f"refused after {wall:.2f} s, expected at once")
        out = args[args.index("--out") + 1]
        for n in (out, out + ".partial", out + ".lock"):
            if os.path.lexists(os.path.join(case_dir, n)):
                found.append("leftover")
                lines.append(f"{n} left")
        return found, lines
    return Case(args, [cls, "alias_in_" + seed.split(".")[0]], check)


ISSUE24_TARGETS = {
    "plant_dem": target_plant_dem,
    "plant_final_state": target_plant_final_state,
    "plant_twoblock": target_plant_twoblock,
    "plant_dump": target_plant_dump,
    "concurrent_writers": target_concurrent,
    "shell_paths": target_shell_paths,
    "yaml_alias": target_yaml_alias,
}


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
# Configs with the adaptive measuring window (time.adaptive: its keys mutated like any other,
# and its stop, cap and checkpoints run), from 22 Dec 2026.
ADAPTIVE_TARGETS = {
    "dem_adaptive": target_dem("shaken_box_adaptive.yaml"),
}
# The suites (--suite): issue12, the targets of 15 Dec (their case numbers as then, e.g.
# `--suite issue12 --seed 1012 --case 635`); issue24, the planted names, concurrent writers,
# shell characters and YAML aliases; adaptive, the adaptive window's configs; all, every target
# (the default, as ctest runs it).
SUITES = {"issue12": sorted(TARGETS), "issue24": sorted(ISSUE24_TARGETS),
          "adaptive": sorted(ADAPTIVE_TARGETS),
          "all": sorted(list(TARGETS) + list(ISSUE24_TARGETS) + list(ADAPTIVE_TARGETS))}
TARGETS.update(ISSUE24_TARGETS)
TARGETS.update(ADAPTIVE_TARGETS)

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


def run_command(opts, cmd, cwd, env, wall_s):
    """Runs `cmd` under the limits; returns (rc, out, err, hang, wall)."""
    start = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            preexec_fn=limits(opts.memory, opts.timeout), env=env)
    try:
        out, err = proc.communicate(timeout=wall_s)
        hang = proc.returncode in (-signal.SIGXCPU, -signal.SIGKILL)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        hang = True
    return proc.returncode, out, err, hang, time.monotonic() - start


def with_budget(opts, args):
    # The work budgets (src/apps/work_budget.hpp) refuse valid-but-long runs (a deleted time key
    # falls back to the seed's 46 s; a sweep of 2000 frequencies) with exit 2, so that a timeout
    # means a hang.
    if args and args[0] in ("dem", "lammps-export"):
        return args + ["--test-max-particle-steps", str(opts.budget)]
    if args and args[0] == "twoblock":
        return args + ["--test-max-twoblock-periods", str(opts.twoblock_budget)]
    return args


def run_case(index, opts, ctx):
    rng = random.Random(opts.seed * 1_000_003 + index)
    target = opts.targets[index % len(opts.targets)]
    case_dir = os.path.join(opts.work, f"case{index:06d}")
    os.makedirs(case_dir)
    made = TARGETS[target](rng, case_dir, ctx)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    extra, extra_lines = [], []
    if isinstance(made, Case):
        classes, outputs = made.classes, []
        if made.runner:
            start = time.monotonic()
            extra, extra_lines, rc, err = made.runner(opts, env)
            wall, hang, args = time.monotonic() - start, False, ["(two writers)"]
        else:
            args = made.args if made.binary else with_budget(opts, made.args)
            cmd = [made.binary or opts.vibro] + args
            wall_s = made.wall_s or max(NEW_WALL_S, opts.timeout / 2)
            rc, out, err, hang, wall = run_command(opts, cmd, made.cwd or case_dir, env, wall_s)
            if made.binary:
                err = out + err  # Snakemake prints its WorkflowError on stdout
    else:
        args, outputs, classes = made
        args = with_budget(opts, args)
        rc, out, err, hang, wall = run_command(opts, [opts.vibro] + args, case_dir, env,
                                               4 * opts.timeout)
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
        if rc != 0 and not isinstance(made, Case) and leftovers(case_dir, outputs):
            found.append("leftover")
        if isinstance(made, Case) and made.check:
            extra, extra_lines = made.check(rc, err, wall)
    if isinstance(made, Case) and "missed" in extra:
        found = ["missed"]
    for f in extra:
        if f not in found:
            found.append(f)
    violation = any(f in VIOLATIONS for f in found)
    detail = ""
    if violation:
        detail = (f"case {index} [{target}] {' '.join(classes)}: {' '.join(found)} rc={rc} "
                  f"args={' '.join(args)}\n  stderr: {err.decode(errors='replace')[:600]}")
        if "nan" in found and outputs:
            detail += f"\n  NaN in: {outputs_with_nan(case_dir, outputs)[:5]}"
        if "leftover" in found and outputs:
            detail += f"\n  left: {leftovers(case_dir, outputs)}"
        for line in extra_lines:
            detail += f"\n  {line}"
    if not violation and not opts.keep:
        shutil.rmtree(case_dir, ignore_errors=True)
    first = err.decode(errors="replace").strip().splitlines()
    log = f"{index}\t{target}\t{' '.join(classes)}\t{' '.join(found)}\t{first[0] if first else ''}"
    return index, target, classes, found, violation, detail, wall, log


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
    if "concurrent_writers" in opts.targets:
        # What the first of two writers must write: its config run alone.
        open(os.path.join(base, "slow.yaml"), "w").write(SLOW_YAML)
        subprocess.run([opts.vibro, "dem", "slow.yaml", "--out", "slow.h5"], cwd=base, check=True,
                       capture_output=True)
        ctx["slow_datasets"] = h5_datasets(os.path.join(base, "slow.h5"))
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
    ap.add_argument("--suite", choices=sorted(SUITES), default="all",
                    help="the targets: issue12 (those of 15 Dec, their case numbers as then), "
                         "issue24 (planted names, two writers, shell characters, YAML aliases) "
                         "or all")
    ap.add_argument("--case", type=int, help="run only this case and keep its directory")
    ap.add_argument("--work", help="directory for the cases (default: a temporary one)")
    ap.add_argument("--keep", action="store_true", help="keep every case directory")
    ap.add_argument("--log", help="write a line per case (number, target, classes, outcomes, "
                                  "the first line of stderr) to this file")
    ap.add_argument("--skip-unless-env", help="exit 77 (ctest: skipped) unless this variable is 1")
    opts = ap.parse_args()
    if opts.skip_unless_env and os.environ.get(opts.skip_unless_env) != "1":
        print(f"fuzz: skipped (set {opts.skip_unless_env}=1 to run)")
        return 77
    opts.vibro = os.path.abspath(opts.vibro)
    opts.memory = opts.memory_mib << 20
    opts.targets = SUITES[opts.suite]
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
    log_file = open(opts.log, "w") if opts.log else None
    with concurrent.futures.ThreadPoolExecutor(max_workers=opts.jobs) as pool:
        for index, target, classes, found, violation, detail, wall, log in pool.map(
                lambda i: run_case(i, opts, ctx), indices):
            if log_file:
                log_file.write(log + "\n")
                log_file.flush()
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
    print(f"vibro fuzz: {total} cases, suite {opts.suite}, seed {opts.seed}, {opts.jobs} jobs, "
          f"{elapsed:.1f} s wall "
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
    print("vibro fuzz: no crash, hang, bad exit code, silent failure, NaN output or leftover; "
          "nothing written through a planted link or node, every refusal due made and naming "
          "its path, key or line, no shell, no writer disturbed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
