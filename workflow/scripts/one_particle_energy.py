"""One-particle model (seed appendix C): mean kinetic energy against drive frequency f for
several gamma0, with gamma = gamma0 f^alpha. Markers: numerical integration (vibro); lines:
the closed form for Hooke springs (the CSV's energy_analytic column). A star marks each curve's
peak (twoblock_analysis.curve_extremum).
"""
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import yaml

from lib import figlib
from lib.twoblock_analysis import curve_extremum


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--data", required=True)
    p.add_argument("--config", required=True)
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.data)
    model = yaml.safe_load(Path(args.config).read_text()).get("model", {})
    g0s = sorted(df["gamma0"].unique())
    colors = plt.cm.cividis(np.linspace(0.0, 0.85, max(len(g0s), 2)))

    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.13, top=0.9)
    peaks = []
    for c, g0 in zip(colors, g0s):
        g = df[df["gamma0"] == g0].sort_values("f")
        fpk, epk, edge = curve_extremum(g["f"], g["energy"], kind="max")
        peaks.append({"gamma0": float(g0), "f_peak": fpk, "energy_peak": epk, "at_edge": edge})
        if g["energy_analytic"].notna().any():
            ax.plot(g["f"], g["energy_analytic"], "-", color=c, lw=1.0)
        ax.plot(g["f"], g["energy"], "o", color=c, ms=3.5, mfc="white",
                label=rf"$\gamma_0 = {g0:g}$, peak at $f = {fpk:.3g}$")
        if not edge:
            ax.plot(fpk, epk, "*", ms=11, color=c, mec="k", mew=0.6, zorder=5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"drive frequency $f$  (cycles per unit time)")
    ax.set_ylabel(r"mean kinetic energy $\langle m \dot x^2 / 2 \rangle$  (model units)")
    A = df["A"].iloc[0]
    beta = {1: "Hooke", 1.5: "Hertz"}.get(model.get("beta"), f"beta = {model.get('beta')}")
    ax.set_title(rf"One particle, {beta}, $k_1 = {model.get('k1', 1):g}$, $A = {A:g}$, "
                 rf"$\gamma = \gamma_0 f^{{{df['alpha'].iloc[0]:g}}}$", fontsize=9)
    handles, labels = ax.get_legend_handles_labels()
    handles += [plt.Line2D([], [], color="0.3", lw=1.0),
                plt.Line2D([], [], ls="none", marker="o", ms=3.5, mfc="white", color="0.3")]
    labels += ["closed form (Hooke)", "numerical (vibro twoblock)"]
    lo, hi = df["energy"].min(), df["energy"].max()
    ax.set_ylim(lo / 60, hi * 3)  # room for the legend below the curves
    ax.legend(handles, labels, loc="lower center", ncol=2, fontsize=7.2, columnspacing=1.0)
    figlib.finish(fig, args, [args.data, args.config], extra={"peaks": peaks})


if __name__ == "__main__":
    main()
