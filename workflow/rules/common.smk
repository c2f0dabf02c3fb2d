# Shared names for the rules: interpreter, scale, folders, the config sections of the stages,
# and every helper function of the rule files (one place for them, so that each rules/*.smk
# holds only its stage's rules and values: `snakemake --lint`, tests/lint/python_lint.sh).
import ast
import functools
import hashlib
import json
import os
import shlex
import sys
from pathlib import Path

import yaml
from snakemake.exceptions import WorkflowError

# The python3 on PATH may be another interpreter; the one running Snakemake has the packages.
PY = sys.executable
SCALE = config["scale"]
RES = f"{config['results']}/{SCALE}"
# Every scale keeps its own figures and report under results/<scale>/, so scales never mix; the
# committed figures/ is a copy of the quick scale's, made only by the `publish` target.
FIG = f"{RES}/figures"
REPORT = f"{RES}/report"
VIBRO = config["vibro"]

# The workflow's Python code: entry scripts in workflow/scripts/, shared modules in the package
# workflow/scripts/lib/ (lib/__init__.py). A script run as `{PY} workflow/scripts/X.py` finds
# `lib` beside itself; the Snakefile imports it too (lib.points in rules/dem.smk, lib.plan in
# rules/plan.smk), through this one entry on sys.path (paths are relative to the repository
# root, the folder Snakemake runs in, as every path of these rules).
SCRIPTS = "workflow/scripts"
sys.path.insert(0, SCRIPTS)

# What a rule's shell command uses comes through its params (as `py=unrecorded(PY)`, then
# `{params.py:q}`), not from module globals; values that were never rerun triggers (the
# interpreter, the scale's folders and name, the convergence section) stay none
# (lib/ruleparams.py says why).
from lib.ruleparams import unrecorded  # noqa: E402


def _module_file(parts):
    """The file of module workflow/scripts/<parts> (a .py or a package's __init__.py), or None."""
    base = Path(SCRIPTS, *parts)
    for f in (base.with_suffix(".py"), base / "__init__.py"):
        if f.is_file():
            return f
    return None


@functools.lru_cache(maxsize=None)
def _imported_lib_files(path):
    """The lib modules one file imports directly (`from lib... import`, `import lib...`, and
    relative imports inside lib), with the packages on their way."""
    path = Path(path)
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            mods = [a.name.split(".") for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                pkg = path.parent
                for _ in range(node.level - 1):
                    pkg = pkg.parent
                head = list(pkg.relative_to(SCRIPTS).parts) + (node.module or "").split(".")
            else:
                head = (node.module or "").split(".")
            head = [h for h in head if h]
            # `from P import x` imports P, and P.x when x is a module
            mods = [head] + [head + [a.name] for a in node.names]
        else:
            continue
        for parts in mods:
            if not parts or parts[0] != "lib":
                continue
            for k in range(1, len(parts) + 1):
                f = _module_file(parts[:k])
                if f is not None:
                    found.add(str(f))
    return frozenset(found)


def lib_modules(script):
    """Every workflow/scripts/lib module `script` imports, directly or through other lib modules
    (sorted paths): a rule lists them as inputs, so a change to one reruns the rules whose
    scripts use it."""
    todo, seen = [script], set()
    while todo:
        for f in _imported_lib_files(todo.pop()):
            if f not in seen:
                seen.add(f)
                todo.append(f)
    return sorted(seen)


DEM_ENABLED = config["dem"]["enabled"]

# The convergence study at the seed's windows that the report and Figures 1 and 3 show (the
# target `convergence`'s tables, copied there as reference/convergence/README.md says); left
# out, with a note in the report, while the folder holds no study.
# `report.convergence` is one folder or a list of them (a study run in parts, each part the
# target at a cut config); `null` turns it off (the smoke scale: another apparatus).
_conv = config.get("report", {}).get("convergence", "reference/convergence/seed_windows")
REPORT_CONVERGENCE = [_conv] if isinstance(_conv, str) else list(_conv or [])
REPORT_CONVERGENCE_FILES = {k: [f"{d}/{k}.csv" for d in REPORT_CONVERGENCE]
                            for k in ("table", "answers", "running_means")}
REPORT_HAS_CONVERGENCE = bool(REPORT_CONVERGENCE) and all(
    os.path.exists(f) for files in REPORT_CONVERGENCE_FILES.values() for f in files)
SEED_WINDOW_TABLE = REPORT_CONVERGENCE_FILES["table"] if REPORT_HAS_CONVERGENCE else []
SEED_WINDOW_ARG = (f"--seed-window {' '.join(map(shlex.quote, SEED_WINDOW_TABLE))}"
                   if REPORT_HAS_CONVERGENCE else "")


def file_digest(path):
    """sha256 of a file (or 'missing'). Binaries are inputs through ancient() plus this digest
    as a parameter: a relink that leaves the bytes unchanged reruns nothing, a changed binary
    reruns its jobs (Snakemake's params rerun trigger)."""
    p = Path(path)
    return hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "missing"


def tree_digest(root):
    """sha256 over the names and contents of every file under root (the LAMMPS references of
    rules/crosscheck_report.smk: a parameter, so regenerated references rerun the binaries)."""
    h = hashlib.sha256()
    for p in sorted(Path(root).rglob("*")):
        if p.is_file():
            h.update(str(p).encode())
            h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()


def json_arg(value):
    """A config value as one shell word of JSON text."""
    return shlex.quote(json.dumps(value, sort_keys=True))


# No shell from data: every path or name a rule's `shell:` command interpolates is quoted, as
# `{input:q}`, `{output:q}`, `{params.x:q}`, or, for a parameter that is several words built
# here (a list of files, `--set` items), each word through words() or shlex.quote. The
# path-valued config keys are also held to safe characters by the schema
# (schemas/config.schema.yaml, definitions.path; tests/workflow/test_shell_quoting.py).
def words(items):
    """Items as shell words, each quoted: one parameter that is several arguments."""
    return " ".join(shlex.quote(str(i)) for i in items)


def figure_files(name):
    """The three files of a figure: PNG, PDF and the provenance sidecar."""
    return {"png": f"{FIG}/{name}.png", "pdf": f"{FIG}/{name}.pdf", "sidecar": f"{FIG}/{name}.json"}


def figure_args(name, rule, section):
    """The arguments every figure script takes (see lib/figlib.figure_parser)."""
    return (f"--out {shlex.quote(f'{FIG}/{name}')} --scale {shlex.quote(SCALE)} --rule {rule}"
            f" --section {json_arg(section)}")


# ---- The DEM chain (rules/dem.smk, figures_dem.smk, viewing.smk, speed.smk) ----------------
DEM = config["dem"]

# The runs and packings of the config (workflow/scripts/lib/points.py, also used by scale_cost.py).
from lib.points import (PACKING_KINDS, all_points, dem_num, packing_kind as _packing_kind,  # noqa: E402
                        packings, study_points)
# What the scale adds to every job config (also applied by `make_dem_config.py --scale`).
from lib.jobconfig import scale_lid, scale_pack_overrides, scale_run_overrides  # noqa: E402

# The scale's lid (config dem.lid): `plate` with dem.time.dt = 2.5e-5 s is the fast mode
# (docs/rheometer.md, "Fast mode"): lidded variants run under the plate, from plate packings.
DEM_LID = scale_lid(DEM)


def dem_packing_kind(variant):
    return _packing_kind(variant, DEM_LID)


def dem_study_points(name):
    """The runs of one study: dicts with variant, A (um text), f, p, seed."""
    return study_points(DEM, name)


def dem_snapshot_packing():
    """The packing the snapshot point's runs start from (its first seed's)."""
    pt = dem_snapshot_point()
    return f"{RES}/dem/packings/{dem_packing_kind(pt['variant'])}_p{pt['p']}_s1.csv"


def dem_snapshot_point():
    s = DEM["snapshot"]
    return dict(variant=s["variant"], A=dem_num(s["amplitude_m"] * 1e6), f=dem_num(s["frequency_Hz"]),
                p=dem_num(s["pressure_Pa"]), seed=1)


def dem_run_file(pt, ext="h5"):
    return f"{RES}/dem/runs/{pt['variant']}/p{pt['p']}_s{pt['seed']}/A{pt['A']}um_f{pt['f']}Hz.{ext}"


def set_args(overrides):
    """make_dem_config.py --set arguments for a mapping of dotted vibro keys to values."""
    return " ".join(f"--set {shlex.quote(k)}={json_arg(v)}" for k, v in overrides.items())


def dem_runtime_min(steps_per_s=2000.0):
    """SLURM runtime request: the run's steps at a conservative 2000 steps/s, plus the load."""
    steps = (DEM["time"]["transient"] + DEM["time"]["measure"]) / DEM["time"]["dt"]
    return int(10 + 2 * steps / steps_per_s / 60)


# Threads per DEM job (config dem.threads): a number, or `auto`: chosen from a measurement on the
# machine that runs the workflow (checkpoint dem_thread_choice, scripts/thread_choice.py): the
# scale's snapshot run timed with 1 .. dem.max_threads threads, at most cores // jobs threads per
# job of the sweep (separate jobs fill the cores better than threads), all cores for a job that
# runs alone (the viewing run). Packings use one thread under `auto` (the timing needs a packing).
DEM_THREAD_CHOICE = f"{RES}/dem/thread_choice.json"


def dem_threads_auto():
    return DEM["threads"] == "auto"


def dem_thread_choice_input(wildcards=None):
    return [DEM_THREAD_CHOICE] if dem_threads_auto() else []


def _chosen_threads(key):
    with open(checkpoints.dem_thread_choice.get().output[0]) as f:
        return int(json.load(f)[key])


def dem_threads(wildcards=None):
    """Threads of one job of the sweep."""
    return _chosen_threads("threads") if dem_threads_auto() else int(DEM["threads"])


def dem_threads_alone(wildcards=None):
    """Threads of a job that runs by itself (the viewing run)."""
    return _chosen_threads("threads_alone") if dem_threads_auto() else int(DEM["threads"])


def dem_cores():
    """Cores a DEM job may use: the workflow's --cores, at most this machine's (under --slurm,
    where --cores may be unset or a count of jobs, this machine's)."""
    machine = os.cpu_count() or 1
    try:
        given = workflow.cores
    except WorkflowError:  # no --cores (SLURM)
        given = None
    return max(1, min(int(given), machine)) if given else machine


def dem_pack_threads(wildcards=None):
    return 1 if dem_threads_auto() else int(DEM["threads"])


# ---- Speed against error (rules/speed.smk; its fast-mode pair is also an input of dem_cost) ----
SPEED = config["speed"]


def speed_cases():
    """(knob, value text) of every scene run. References: the first (finest) dt for the dt
    runs, the production dt's run for the skin runs, the first lid model for the lid runs, the
    production setting (the default mode) for the fast mode's run."""
    return ([("dt", f"{v:g}") for v in SPEED["dt_s"]] + [("skin", f"{v:g}") for v in SPEED["skin_m"]]
            + [("lid", v) for v in SPEED["lid"]] + ([("mode", "fast")] if "fast" in SPEED else []))


# A case changes one knob; the others keep the production setting (the workflow's dt, the base
# config's skin, the glued lid). Runs are named by their whole setting, so cases that come to
# the same setting (the production dt, the production skin, the glued lid) share one run.
with open(DEM["base"]) as _base:
    SPEED_BASE_SKIN = float(yaml.safe_load(_base)["neighbor"]["skin"])


def speed_run_file(knob, value, ext="h5"):
    if knob == "mode":  # the fast mode: its shortcuts together (config speed.fast)
        dt, skin, lid = float(SPEED["fast"]["dt_s"]), SPEED_BASE_SKIN, SPEED["fast"]["lid"]
        return f"{RES}/speed/runs/dt{dt:g}_skin{skin:g}_{lid}.{ext}"
    dt = float(value) if knob == "dt" else float(DEM["time"]["dt"])
    skin = float(value) if knob == "skin" else SPEED_BASE_SKIN
    lid = value if knob == "lid" else "spheres"
    return f"{RES}/speed/runs/dt{dt:g}_skin{skin:g}_{lid}.{ext}"


def fast_mode_runs():
    """Result files of the default mode's and the fast mode's speed runs (same point, same
    simulated window; their /summary holds the CPU time), or none without speed.fast."""
    if "fast" not in SPEED:
        return []
    return [speed_run_file("dt", f"{float(DEM['time']['dt']):g}"), speed_run_file("mode", "fast")]


def speed_packing(lid):
    """The first seed's packing at the point's p, settled under the run's lid model."""
    kind = "plate" if lid == "plate" else "vane"
    return f"{RES}/dem/packings/{kind}_p{dem_num(SPEED['point']['pressure_Pa'])}_s1.csv"


# ---- Convergence of the windows (rules/convergence.smk) ------------------------------------
CONV = config.get("convergence", {})
CONV_DIR = f"{RES}/convergence"


def conv_points():
    return [dict(A=dem_num(a * 1e6), f=dem_num(f)) for a, f in CONV.get("points", [])]


def conv_run_file(prep, variant, pt, ext="h5"):
    return f"{CONV_DIR}/runs/{prep}/{variant}/A{pt['A']}um_f{pt['f']}Hz.{ext}"


def conv_runs():
    return [(prep, v, pt) for prep in CONV.get("preparations", {})
            for v in CONV.get("variants", ["vane", "novane"]) for pt in conv_points()]
