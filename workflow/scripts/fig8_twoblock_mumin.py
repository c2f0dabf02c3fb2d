"""Figure 8: two-block model, mu_min against A for several F_P, Hertz and Hooke contacts.

(a) mu_min(A) for the smallest and the largest F_P (filled: Hertz, open: Hooke), as the seed;
(b) Hooke data against A/F_P (exact collapse expected: the equations are invariant under
(A, F_P) -> (s A, s F_P)); (c) Hertz data against A^2/F_P (the seed's variable). Every F_P in the
data appears in (b) and (c). The collapse spread (twoblock_collapse.py) is printed in each panel.
Input: `vibro twoblock --mu-min` CSVs (docs/twoblock.md).
"""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib
from lib.twoblock_analysis import COLLAPSE_VARIABLES

MARKERS = ["o", "s", "<", "^", "D", "v"]


def fp_styles(fps):
    colors = plt.cm.plasma(np.linspace(0.05, 0.75, max(len(fps), 2)))
    return {fp: (colors[i], MARKERS[i % len(MARKERS)])
            for i, fp in enumerate(sorted(fps, reverse=True))}


def draw(ax, df, x_of, styles, filled, label_fmt, floor):
    """mu_min against x_of(A, F_P), one curve per F_P. A zero (no contact at all during the
    measurement) cannot sit on a log axis: it is drawn as a triangle on the axis floor."""
    for fp, g in df.groupby("F_P", sort=False):
        g = g.sort_values("A")
        c, mk = styles[fp]
        x = x_of(g["A"].to_numpy(), fp)
        y = g["mu_min"].to_numpy()
        pos = y > 0
        ax.errorbar(x[pos], y[pos], yerr=g["mu_err"].to_numpy()[pos], fmt=mk + "-", color=c,
                    ms=5, lw=1.0, mfc=c if filled else "white", mec=c, elinewidth=0.8,
                    capsize=1.5, label=label_fmt.format(fp=fp))
        if (~pos).any():
            ax.plot(x[~pos], np.full((~pos).sum(), floor), "v", color=c, ms=7,
                    mfc=c if filled else "white", clip_on=False, zorder=6)


def spread_note(collapse, model, variable):
    row = collapse[(collapse["model"] == model) & (collapse["variable"] == variable)]
    if row.empty or not np.isfinite(row["spread"].iloc[0]):
        return "collapse spread: n/a (ranges do not overlap)"
    r = row.iloc[0]
    return (f"collapse spread {r['spread']:.3f}\n"
            f"(mean max-min over {r['x_lo']:.3g}...{r['x_hi']:.3g})")


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--hertz", required=True)
    p.add_argument("--hooke", required=True)
    p.add_argument("--collapse", required=True)
    p.add_argument("--configs", nargs="*", default=[])
    args = p.parse_args()
    figlib.use_style()
    hertz, hooke = pd.read_csv(args.hertz), pd.read_csv(args.hooke)
    collapse = pd.read_csv(args.collapse)
    fps = sorted(set(hertz["F_P"]) | set(hooke["F_P"]))
    styles = fp_styles(fps)
    extremes = [max(fps), min(fps)]

    positive = pd.concat([hertz["mu_min"], hooke["mu_min"]])
    positive = positive[positive > 0]
    floor = positive.min() / 2.5 if not positive.empty else 1e-3

    fig, axes = plt.subplots(1, 3, figsize=(11.5, 4.0), sharey=True)
    fig.subplots_adjust(left=0.065, right=0.99, bottom=0.15, top=0.88, wspace=0.07)
    a, b, c = axes

    def ident(A, fp):
        return A

    for fp in extremes:
        draw(a, hertz[hertz["F_P"] == fp], ident, styles, True, "Hertz, $F_P = {fp:g}$", floor)
        draw(a, hooke[hooke["F_P"] == fp], ident, styles, False, "Hooke, $F_P = {fp:g}$", floor)
    a.set_xlabel(r"$A$")
    a.set_title(r"(a) $\mu_{\min}$ against $A$")

    draw(b, hooke, COLLAPSE_VARIABLES["A/F_P"][1], styles, False, "Hooke, $F_P = {fp:g}$", floor)
    b.set_xlabel(COLLAPSE_VARIABLES["A/F_P"][0])
    b.set_title(r"(b) Hooke against $A/F_P$")
    b.text(0.03, 0.04, spread_note(collapse, "hooke", "A/F_P"), transform=b.transAxes,
           fontsize=7.5, va="bottom")

    draw(c, hertz, COLLAPSE_VARIABLES["A^2/F_P"][1], styles, True, "Hertz, $F_P = {fp:g}$", floor)
    c.set_xlabel(COLLAPSE_VARIABLES["A^2/F_P"][0])
    c.set_title(r"(c) Hertz against $A^2/F_P$")
    alt = collapse[(collapse["model"] == "hertz") & (collapse["variable"] == "A^1.5/F_P")]
    alt_note = (f"\n(against $A^{{3/2}}/F_P$: {alt['spread'].iloc[0]:.3f})"
                if not alt.empty and np.isfinite(alt["spread"].iloc[0]) else "")
    c.text(0.03, 0.04, spread_note(collapse, "hertz", "A^2/F_P") + alt_note,
           transform=c.transAxes, fontsize=7.5, va="bottom")

    for ax in axes:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.legend(loc="lower left" if ax is a else "upper right", fontsize=7.5)
    a.set_ylabel(r"$\mu_{\min}$  (minimum over $f$ of $\langle\mu\rangle$)")
    a.set_ylim(floor, 2.2)
    fig.suptitle(r"Two-block model, $k_1 = k_2 = 1$, $\gamma = 5$ (model units); error bars: "
                 r"batch-means s.e. of irregular points; "
                 r"$\blacktriangledown$ on the axis: $\mu_{\min} = 0$ (no contact in the window)",
                 fontsize=9)
    figlib.finish(fig, args, [args.hertz, args.hooke, args.collapse] + list(args.configs))


if __name__ == "__main__":
    main()
