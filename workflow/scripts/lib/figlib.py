"""Shared plumbing for the figure scripts: house style, arguments, provenance sidecars.

Every figure script ends with `finish(fig, args, inputs)`, which writes <stem>.png, <stem>.pdf
and then <stem>.json (the sidecar). Each file is first written under a hidden temporary name
in the same folder and renamed when complete, and the sidecar is written last, so an
interrupted job leaves nothing that looks finished.
"""
import argparse
import json
import sys
from pathlib import Path

import matplotlib

from .wfio import atomic_output, git_describe, repo_relative, sha256_of, write_text_atomic

# The backend is chosen before pyplot is imported (no display on the machines that run this).
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after matplotlib.use, on purpose)

# Every workflow/scripts module counts as a helper: the entry scripts' folder and this package.
SCRIPTS = Path(__file__).resolve().parents[1]

STYLE = {
    "figure.dpi": 100,
    "savefig.dpi": 200,
    "font.size": 10,
    "axes.labelsize": 11,
    "axes.titlesize": 11,
    "legend.fontsize": 8.5,
    "legend.frameon": False,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
    "lines.markersize": 5,
    "axes.grid": False,
    "svg.hashsalt": "vibro",
}


def use_style():
    plt.rcParams.update(STYLE)


def bars(err):
    """Error bars for errorbar(): None when not one value is finite. matplotlib 3.6 stops with
    StopIteration on bars that are all NaN, which a run too short for block errors gives (e.g.
    the smoke scale at a larger dt: fewer samples than blocks); the points are drawn without
    bars then."""
    if err is None:
        return None
    import numpy as np
    return err if np.isfinite(np.asarray(err, dtype=float)).any() else None


def figure_parser(description):
    """Arguments every figure script takes; scripts add their own inputs."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--out", required=True, help="output stem: writes STEM.png, STEM.pdf, STEM.json")
    p.add_argument("--scale", required=True, help="workflow scale (smoke, quick, paper)")
    p.add_argument("--section", default="{}",
                   help="JSON text of the workflow config section used (goes into the sidecar)")
    p.add_argument("--rule", default="", help="Snakemake rule that made the figure")
    p.add_argument("--provenance", nargs="*", default=[],
                   help="further files to record in the sidecar (e.g. the run's config)")
    return p


def _helper_modules():
    """The workflow/scripts modules the running script imported (workflow/scripts/*.py and the
    package workflow/scripts/lib, subpackages included), with their sha256."""
    found = {}
    for mod in list(sys.modules.values()):
        f = getattr(mod, "__file__", None)
        if f and Path(f).suffix == ".py" and SCRIPTS in Path(f).resolve().parents:
            found[repo_relative(f)] = sha256_of(f)
    return dict(sorted(found.items()))


def sidecar(stem, inputs, scale, section, rule="", script=None, extra=None):
    """The provenance record: what went in (with sha256), which code, which scale and config."""
    stem = Path(stem)
    outputs = {}
    for ext in (".png", ".pdf"):
        f = stem.with_suffix(ext)
        if f.exists():
            outputs[f.name] = sha256_of(f)
    record = {
        "figure": stem.name,
        "outputs_sha256": outputs,
        "inputs": [{"path": repo_relative(p), "sha256": sha256_of(p)} for p in inputs],
        "script": {"path": repo_relative(script), "sha256": sha256_of(script)} if script else None,
        "helper_modules": _helper_modules(),
        "git_commit": git_describe(),
        "scale": scale,
        "rule": rule,
        "config": section,
        "python": sys.version.split()[0],
        "matplotlib": matplotlib.__version__,
    }
    if extra:
        record.update(extra)
    return record


def finish(fig, args, inputs, extra=None):
    """Save the figure (PNG and PDF, atomically), then the sidecar; close the figure."""
    stem = Path(args.out)
    script = Path(sys.argv[0])
    with atomic_output(stem.with_suffix(".png")) as tmp:
        fig.savefig(tmp, format="png")
    with atomic_output(stem.with_suffix(".pdf")) as tmp:
        fig.savefig(tmp, format="pdf", metadata={"CreationDate": None})
    plt.close(fig)
    section = json.loads(args.section) if isinstance(args.section, str) else args.section
    inputs = list(inputs) + list(args.provenance)
    record = sidecar(stem, inputs, args.scale, section, rule=args.rule, script=script, extra=extra)
    write_text_atomic(stem.with_suffix(".json"),
                      json.dumps(record, indent=2, sort_keys=True) + "\n")
