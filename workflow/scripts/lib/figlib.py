"""Shared plumbing for the figure scripts: house style, arguments, provenance sidecars.

Every figure script ends with `finish(fig, args, inputs)`, which writes <stem>.png, <stem>.pdf
and then <stem>.json (the sidecar). Each file is first written under a hidden temporary name
in the same folder and renamed when complete, and the sidecar is written last, so an
interrupted job leaves nothing that looks finished.
"""
import argparse
import json
import math
import sys
from pathlib import Path

import matplotlib
import matplotlib.ticker as mticker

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


# Micrometres in every title, label and legend: the micro sign (U+00B5, upright as a unit's
# prefix should be; DejaVu Sans, matplotlib's default font, has it), never "um" or math-italic mu.
UM = "\u00b5m"


def use_style():
    plt.rcParams.update(STYLE)


def _label_width_px(ax, text):
    """Rough width of a tick label in display pixels: 0.6 em per character, math markup
    ($, ^, braces, backslash commands) not counted."""
    size = matplotlib.font_manager.FontProperties(
        size=plt.rcParams["xtick.labelsize"]).get_size_in_points()
    plain = text.replace("\\times", "x")
    plain = "".join(c for c in plain if c not in "${}^\\")
    return 0.6 * size * len(plain) * ax.figure.dpi / 72.0


def _fits(ax, axis, ticks, labels, gap_px):
    """True when the labels at `ticks` (data units, inside the view) do not touch each other."""
    tr = ax.transData
    pos = [tr.transform((t, 1.0) if axis == "x" else (1.0, t))[0 if axis == "x" else 1]
           for t in ticks]
    if axis == "x":
        half = [_label_width_px(ax, s) / 2 for s in labels]
    else:  # y labels sit side by side vertically: their height is what may collide
        h = plt.rcParams["ytick.labelsize"]
        h = matplotlib.font_manager.FontProperties(size=h).get_size_in_points()
        half = [0.75 * h * ax.figure.dpi / 72.0] * len(labels)
    return all(abs(pos[i + 1] - pos[i]) >= half[i] + half[i + 1] + gap_px
               for i in range(len(pos) - 1))


def _plain(v):
    return f"{v:g}"


def log_ticks(ax, axis="x", values=None, max_labels=8, gap_px=6.0):
    """Labelled major ticks on a log axis that never overlap, whatever its span; call it after
    the axis' limits are final. matplotlib's default labels the minor ticks of an axis that spans
    about one decade (3x10^2, 4x10^2, ... side by side, at the smoke scale's grids) and none at
    all on a shorter one. Tried in order, the first that fits wins:
      the given `values` (the data's grid, e.g. the drive frequencies), if at most max_labels;
      the decades, in the usual 10^n form, if the view holds two or more;
      1-2-5, then 1-2-3-5, then 1..9 times the decades, as plain numbers (50, 100, 200);
      at last three linear ticks (an axis spanning a few percent).
    A candidate fits when it has two labels or more (three for the mantissa sets, so a decade
    axis is not labelled by two stray mantissas) and no two labels come closer than gap_px.
    Minor ticks stay, unlabelled."""
    a = ax.xaxis if axis == "x" else ax.yaxis
    lo, hi = sorted(ax.get_xlim() if axis == "x" else ax.get_ylim())
    if not (lo > 0 and hi > lo):
        return
    inside = [v for v in sorted(set(float(v) for v in (values if values is not None else [])))
              if lo <= v <= hi]
    e0, e1 = math.floor(math.log10(lo)), math.ceil(math.log10(hi))

    def mantissas(subs):
        return [m * 10.0 ** e for e in range(e0, e1 + 1) for m in subs
                if lo <= m * 10.0 ** e <= hi]

    sci = mticker.LogFormatterSciNotation()
    decades = [10.0 ** e for e in range(e0, e1 + 1) if lo <= 10.0 ** e <= hi]
    candidates = []
    if 2 <= len(inside) <= max_labels:
        candidates.append((inside, [_plain(v) for v in inside], 2))
    candidates.append((decades, [f"$10^{{{round(math.log10(v))}}}$" for v in decades], 2))
    for subs in ((1, 2, 5), (1, 2, 3, 5), tuple(range(1, 10))):
        t = mantissas(subs)
        if len(t) <= max_labels:
            candidates.append((t, [_plain(v) for v in t], 3))
    for ticks, labels, least in candidates:
        if len(ticks) >= least and _fits(ax, axis, ticks, labels, gap_px):
            if labels and labels[0].startswith("$10^"):
                a.set_major_locator(mticker.LogLocator(base=10))
                a.set_major_formatter(sci)
            else:
                a.set_major_locator(mticker.FixedLocator(ticks))
                a.set_major_formatter(mticker.FixedFormatter(labels))
            a.set_minor_formatter(mticker.NullFormatter())
            return
    ticks = list(mticker.MaxNLocator(nbins=3, steps=[1, 2, 2.5, 5, 10]).tick_values(lo, hi))
    ticks = [t for t in ticks if lo <= t <= hi]
    a.set_major_locator(mticker.FixedLocator(ticks))
    a.set_major_formatter(mticker.FixedFormatter([_plain(t) for t in ticks]))
    a.set_minor_formatter(mticker.NullFormatter())


def declutter(annotations, pad_px=1.0, max_rows=6):
    """Place text annotations of one axes so that none overlaps another (value labels of points
    that sit close together). Each keeps its own offset if it is free there; else it tries the
    other side of its point (left, then below right, below left) and then rows above its own
    place, one label height each, as long as it stays inside the axes (the last row if none is
    free). Annotations placed with textcoords="offset points"; call it when the figure's layout
    is final."""
    if not annotations:
        return
    fig = annotations[0].figure
    renderer = fig.canvas.get_renderer()
    frame = annotations[0].axes.get_window_extent(renderer)
    placed = []

    def free(ann):
        box = ann.get_window_extent(renderer).padded(pad_px)
        return (frame.y0 <= box.y0 and box.y1 <= frame.y1
                and not any(box.overlaps(b) for b in placed))

    for ann in sorted(annotations, key=lambda t: t.get_window_extent(renderer).x0):
        dx, dy = ann.xyann
        ha, va = ann.get_ha(), ann.get_va()
        h = ann.get_window_extent(renderer).height * 72.0 / fig.dpi + pad_px
        tries = [(dx, dy, ha, va), (-dx, dy, "right", va), (dx, -dy, ha, "top"),
                 (-dx, -dy, "right", "top")]
        tries += [(dx, dy + k * h, ha, va) for k in range(1, max_rows + 1)]
        for tdx, tdy, tha, tva in tries:
            ann.xyann = (tdx, tdy)
            ann.set_ha(tha)
            ann.set_va(tva)
            if free(ann):
                break
        placed.append(ann.get_window_extent(renderer))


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
