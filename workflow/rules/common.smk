# Shared names for the rules: interpreter, scale, folders, and the helpers that pass a config
# section to a script (it goes into the figure's provenance sidecar).
import json
import shlex
import sys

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
FIGLIB = ["workflow/scripts/figlib.py", "workflow/scripts/wfio.py"]

DEM_ENABLED = config["dem"]["enabled"]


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


def figure_files(name):
    """The three files a figure rule writes: PNG, PDF and the provenance sidecar."""
    return {"png": f"{FIG}/{name}.png", "pdf": f"{FIG}/{name}.pdf", "sidecar": f"{FIG}/{name}.json"}


def figure_args(name, rule, section):
    """The arguments every figure script takes (see figlib.figure_parser)."""
    return f"--out {FIG}/{name} --scale {SCALE} --rule {rule} --section {json_arg(section)}"
