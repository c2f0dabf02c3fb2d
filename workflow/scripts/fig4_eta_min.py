"""Figure 4: (a) eta against Gamma for two (A, p) pairs with eta_min marked, (b) eta_min against
A^2/p for every p, (c) eta on the branch Gamma >= Gamma_m against A^2/p, (d) the same against
Kbar = K / (p pi r^3), with the fitted eta ~ Kbar^alpha (--fit, eta_K_fit.csv). Inputs: the
Figure 4 table and its analysis (dem_eta_analysis.py). Colours are pressures and markers
amplitudes, keyed in (c) and (d); lower error bars of (a) that run off the log axis end in a
triangle on the bottom edge."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib
from lib.errorbar_marks import draw_fit, mark_clipped


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--table", required=True)
    p.add_argument("--eta-min", required=True)
    p.add_argument("--collapse", required=True)
    p.add_argument("--fit", help="eta_K_fit.csv: draws its Kbar row on panel (d)")
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.table)
    mins = pd.read_csv(args.eta_min)
    coll = pd.read_csv(args.collapse)
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 7.4))
    fig.subplots_adjust(left=0.1, right=0.97, bottom=0.08, top=0.93, wspace=0.3, hspace=0.36)
    (ax_a, ax_b), (ax_c, ax_d) = axes
    ps = sorted(df["p_Pa"].unique())
    amps = sorted(df["A_um"].unique())
    pcol = dict(zip(ps, plt.cm.plasma(np.linspace(0, 0.8, max(len(ps), 2)))))
    marks = dict(zip(amps, "osD^v<>"))

    # (a): the smallest A at the largest p and the largest A at the smallest p.
    drawn_a = []
    for a, pp in [(amps[0], ps[-1]), (amps[-1], ps[0])]:
        g = df[(df["A_um"] == a) & (df["p_Pa"] == pp)].sort_values("Gamma")
        line = ax_a.errorbar(g["Gamma"], g["eta"], yerr=figlib.bars(g["eta_err"]), fmt="o-",
                             ms=4, capsize=2, label=rf"A = {a:g} {figlib.UM}, p = {pp:g} Pa")
        drawn_a.append((g["Gamma"], g["eta"], g["eta_err"], line[0].get_color()))
        m = mins[(np.isclose(mins["A_m"], a * 1e-6)) & (mins["p_Pa"] == pp)]
        if not m.empty:
            ax_a.plot(m["Gamma_m"], m["eta_min"], "*", ms=13, mec="k", mew=0.6,
                      color=line[0].get_color())
    ax_a.set_title(r"(a) $\eta(\Gamma)$, star: $\eta_{min}$")
    ax_a.set_xlabel(r"$\Gamma$")

    for pp, g in mins.groupby("p_Pa"):
        g = g.sort_values("A2_over_p")
        ax_b.plot(g["A2_over_p"], g["eta_min"], "o-", color=pcol[pp], ms=4, label=f"p = {pp:g} Pa")
        edge = g[g["at_edge"]]
        ax_b.plot(edge["A2_over_p"], edge["eta_min"], "o", mfc="white", mec=pcol[pp], ms=6)
    spread = {r.variable: r.spread for r in coll.itertuples()}
    ax_b.set_title("(b) $\\eta_{min}$; spread (decades) on $A^2/p$: "
                   f"{spread.get('A^2/p', np.nan):.2g}, on $A/p$: {spread.get('A/p', np.nan):.2g}",
                   fontsize=9)
    ax_b.set_xlabel(r"$A^2/p$ [m$^2$/Pa]")

    gm = {(r.A_m, r.p_Pa): r.Gamma_m for r in mins.itertuples()}
    branch = df[[row.Gamma >= gm.get((row.A_m, row.p_Pa), np.inf) for row in df.itertuples()]]
    for (a, pp), g in branch.groupby(["A_um", "p_Pa"]):
        x = g["A_m"] ** 2 / g["p_Pa"]
        ax_c.errorbar(x, g["eta"], yerr=figlib.bars(g["eta_err"]), fmt=marks[a], color=pcol[pp],
                      ms=4, capsize=1.5)
        ax_d.errorbar(g["Kbar"], g["eta"], xerr=figlib.bars(g["Kbar_err"]),
                      yerr=figlib.bars(g["eta_err"]), fmt=marks[a], color=pcol[pp], ms=4,
                      capsize=1.5)
    for a in amps:
        ax_c.plot([], [], marks[a], color="0.4", label=rf"A = {a:g} {figlib.UM}")
    for pp in ps:
        for ax in (ax_c, ax_d):
            ax.plot([], [], "s", color=pcol[pp], label=f"p = {pp:g} Pa")
    inputs = [args.table, args.eta_min, args.collapse]
    if args.fit:
        draw_fit(ax_d, pd.read_csv(args.fit), "Kbar", "Kbar")
        inputs.append(args.fit)
    ax_c.set_title(r"(c) $\eta(\Gamma \geq \Gamma_m)$")
    ax_c.set_xlabel(r"$A^2/p$ [m$^2$/Pa]")
    ax_d.set_title(r"(d) $\eta(\Gamma \geq \Gamma_m)$ vs $\bar K$")
    ax_d.set_xlabel(r"$\bar K = K / (p \pi r^3)$")
    for ax in axes.flat:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylabel(r"$\eta$ [N m s/deg]")
    ax_a.legend(fontsize=7.5)
    ax_b.legend(fontsize=7.5)
    ax_c.legend(fontsize=7, ncol=2)
    ax_d.legend(fontsize=7, ncol=1)
    mark_clipped(ax_a, drawn_a)
    fig.text(0.99, 0.005, f"scale {args.scale}; open circles: minimum on the grid's edge",
             fontsize=8, ha="right", va="bottom")
    figlib.finish(fig, args, inputs)


if __name__ == "__main__":
    main()
