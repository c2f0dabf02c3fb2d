# Shared names for the rules: interpreter, scale, folders, and the helpers that pass a config
# section to a script (it goes into the figure's provenance sidecar).
import ast
import functools
import json
import os
import shlex
import sys
from pathlib import Path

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
    import hashlib
    from pathlib import Path

    p = Path(path)
    return hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "missing"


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
    """The three files a figure rule writes: PNG, PDF and the provenance sidecar."""
    return {"png": f"{FIG}/{name}.png", "pdf": f"{FIG}/{name}.pdf", "sidecar": f"{FIG}/{name}.json"}


def figure_args(name, rule, section):
    """The arguments every figure script takes (see lib/figlib.figure_parser)."""
    return (f"--out {shlex.quote(f'{FIG}/{name}')} --scale {shlex.quote(SCALE)} --rule {rule}"
            f" --section {json_arg(section)}")
