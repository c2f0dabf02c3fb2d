"""Speed against error (docs/model.md, Speed against error): relative error of each quantity
against the reference setting, over the cost of the run, one panel per shortcut (time step,
Verlet skin, lid model with the fast mode beside it) and one for the contact-level impacts.
Errors with their standard error (rheometer runs); points at exactly zero error (the reference
itself, or a bit-identical result) cannot sit on a log axis: they are drawn as open triangles on
the panel's bottom edge and the legend says so."""

import matplotlib.pyplot as plt
import matplotlib.transforms as mtransforms
import numpy as np
import pandas as pd

from lib import figlib


def cost_limits(ax, xs, right=1.35):
    """Log cost axis spanning the costs, with room on the right for the last point's label;
    figlib.log_ticks labels it once the layout is final (a factor of 2 to 4 at the rheometer
    panels, where a plain log axis has no labelled tick, or labels that overlap)."""
    ax.set_xscale("log")
    xs = np.asarray([x for x in xs if x > 0], float)
    if xs.size:
        ax.set_xlim(xs.min() / 1.25, xs.max() * right)


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--table", required=True)
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.table)
    # The fast mode (knob `mode`: the plate lid and a larger dt together, against the default
    # mode) shares the lid's panel: both are against the glued lid at the production dt.
    panels = [("rheometer", ("dt",), "(a) time step"), ("rheometer", ("skin",), "(b) Verlet skin"),
              ("rheometer", ("lid", "mode"), "(c) lid model; fast mode"),
              ("impact", ("dt",), "(d) two-grain impact, dt")]
    fig, axes = plt.subplots(1, 4, figsize=(13.0, 3.8), sharey=True)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.16, top=0.88, wspace=0.08)
    notes = {}  # the value labels of each panel
    for ax, (study, knob, title) in zip(axes, panels):
        sel = df[df["knob"].isin(knob) & (df["study"].str.startswith(study))]
        # A two-grain impact costs milliseconds, below the process start-up: its cost axis is
        # the number of steps instead.
        xcol = "steps" if study == "impact" else "cost_s"
        # Exact zeros go on the bottom edge (x in data, y in axes coordinates).
        edge = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
        labelled = {}
        for (st, kn, q), g in sel.groupby(["study", "knob", "quantity"]):
            g = g.sort_values(xcol)
            err = g["error"].to_numpy(float)
            sig = g["error_err"].fillna(0).to_numpy(float)
            nz = err > 0
            label = ((q if len(knob) == 1 else f"{kn}: {q}") if study == "rheometer"
                     else f"{st[7:]}: {q}")
            # Lower bars clipped just above zero: a bar reaching zero has no log position.
            lower = np.minimum(sig[nz], err[nz] * 0.999)
            line = ax.errorbar(g[xcol].to_numpy()[nz], err[nz], yerr=[lower, sig[nz]], fmt="o-",
                               ms=4, capsize=2, label=label)
            colour = line[0].get_color()
            if (~nz).any():
                ax.plot(g[xcol].to_numpy()[~nz], np.full((~nz).sum(), 0.02), "v", ms=6,
                        mfc="none", color=colour, transform=edge, clip_on=False)
            # One value label per x (the quantities of a setting share it), by the highest point.
            for x, y, v in zip(g[xcol], err, g["value"]):
                labelled[x] = (max(labelled.get(x, (0.0, v))[0], y), v)
        ax.set_yscale("log")
        notes[ax] = []
        for x, (y, v) in labelled.items():
            text = f"{v:g}" if not isinstance(v, str) else v
            if y > 0:
                notes[ax].append(ax.annotate(text, (x, y), fontsize=6.5,
                                             textcoords="offset points", xytext=(3, 4)))
            else:
                notes[ax].append(ax.annotate(text, (x, 0.02), xycoords=edge, fontsize=6.5,
                                             textcoords="offset points", xytext=(5, 2)))
        cost_limits(ax, sel[xcol], right=1.8 if study == "impact" else 1.35)
        if len(sel) and not (sel["error"] > 0).any():
            ax.text(0.5, 0.5, "every setting gives exactly\nthe reference's result (error 0)",
                    transform=ax.transAxes, ha="center", va="center", fontsize=8, color="0.3")
        ax.set_title(title)
        ax.set_xlabel("cost: steps" if study == "impact" else "cost: CPU time of the run [s]")
        ax.legend(fontsize=6.5, loc="upper right" if study == "impact" else "best")
    axes[0].set_ylabel("relative error against the reference")
    # With the layout final: tick labels that cannot overlap, and value labels of settings whose
    # costs are nearly equal (the skins: the same steps, the same cost) stacked, not overprinted.
    for ax in axes:
        figlib.log_ticks(ax, "x")
        figlib.declutter(notes.get(ax, []))
    fig.text(0.99, 0.005, f"scale {args.scale}; labels: the knob's value; open triangles on "
             "the bottom edge: exactly zero error (the reference itself or identical bits)",
             fontsize=8, ha="right", va="bottom")
    figlib.finish(fig, args, [args.table])


if __name__ == "__main__":
    main()
