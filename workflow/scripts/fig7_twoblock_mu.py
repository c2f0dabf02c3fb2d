"""Figure 7: two-block model, <mu> against Gamma = A f^2 / F_P (Hertz), one curve per (A, F_P).

Reads the sweep-mode CSV of `vibro twoblock` (docs/twoblock.md). Periodic and contact points are
drawn as a line with small filled markers; irregular (chaotic) points as open markers with their
batch-means error bar. A star marks each curve's minimum (twoblock_analysis.mu_min_from_sweep).
"""
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import yaml

from lib import figlib
from lib.twoblock_analysis import mu_min_from_sweep


def model_label(model):
    kind = {1: "Hooke", 1.5: "Hertz"}.get(model.get("beta"), f"beta = {model.get('beta')}")
    return (f"{kind} contacts, $k_1 = {model.get('k1', 1):g}$, $k_2 = {model.get('k2', 1):g}$, "
            f"$\\gamma = {model.get('gamma', 5):g}$, $\\ell_0 = {model.get('l0', 1):g}$, "
            f"$m = {model.get('mass', 1):g}$ (model units)")


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--data", required=True)
    p.add_argument("--config", required=True)
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.data)
    model = yaml.safe_load(Path(args.config).read_text()).get("model", {})
    minima = {(m["A"], m["F_P"]): m for m in mu_min_from_sweep(df)}

    amps = sorted(df["A"].unique())
    fps = sorted(df["F_P"].unique())
    colors = plt.cm.viridis(np.linspace(0.0, 0.85, max(len(amps), 2)))
    markers = ["o", "s", "^", "D", "v", "P"]

    fig, axes = plt.subplots(1, len(fps), figsize=(max(7.0, 3.3 * len(fps) + 0.8), 4.6),
                             sharey=True, squeeze=False)
    fig.subplots_adjust(left=0.09, right=0.98, bottom=0.27, top=0.84, wspace=0.06)
    for ax, fp in zip(axes[0], fps):
        for i, a in enumerate(amps):
            g = df[(df["A"] == a) & (df["F_P"] == fp)].sort_values("Gamma")
            if g.empty:
                continue
            c, mk = colors[i], markers[i % len(markers)]
            ax.plot(g["Gamma"], g["mu"], "-", color=c, lw=1.1)
            reg = g["regime"] != "irregular"
            ax.plot(g["Gamma"][reg], g["mu"][reg], mk, color=c, ms=3)
            irr = g[~reg]
            if not irr.empty:
                ax.errorbar(irr["Gamma"], irr["mu"], yerr=irr["mu_err"], fmt=mk, ms=4,
                            mfc="white", mec=c, ecolor=c, elinewidth=0.8, capsize=1.5)
            m = minima[(a, fp)]
            if m["mu_min"] < 1 - 1e-6:  # a curve that never leaves contact has no minimum
                ax.plot(m["Gamma_min"], m["mu_min"], "*", ms=12, color=c, mec="k", mew=0.6,
                        zorder=5)
        ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
        ax.text(1.12, 1.045, r"$\Gamma = 1$", color="0.4", fontsize=8)
        ax.set_xscale("log")
        ax.set_xlim(df["Gamma"].min() / 1.3, df["Gamma"].max() * 1.3)
        ax.set_ylim(-0.02, 1.1)
        ax.set_title(f"$F_P = {fp:g}$")
        ax.set_xlabel(r"$\Gamma = A f^2 / F_P$")
    axes[0][0].set_ylabel(r"$\langle \mu \rangle$  (fraction of time in contact)")
    handles = [plt.Line2D([], [], color=colors[i], marker=markers[i % len(markers)], ms=4,
                          label=f"$A = {a:g}$") for i, a in enumerate(amps)]
    handles += [plt.Line2D([], [], ls="none", marker="o", ms=3, color="0.3",
                           label="periodic or contact"),
                plt.Line2D([], [], ls="none", marker="o", ms=4, mfc="white", mec="0.3",
                           label="irregular: mean $\\pm$ s.e."),
                plt.Line2D([], [], ls="none", marker="*", ms=11, color="0.6", mec="k", mew=0.6,
                           label=r"minimum $\mu_{\min}$ of the curve")]
    fig.legend(handles=handles, loc="lower center", ncol=3 if len(fps) < 3 else 6, fontsize=8,
               handlelength=1.6, columnspacing=1.2)
    fig.suptitle(model_label(model) + "\n" + r"$f$ in cycles per unit time", fontsize=9)
    figlib.finish(fig, args, [args.data, args.config],
                  extra={"minima": [minima[k] for k in sorted(minima)]})


if __name__ == "__main__":
    main()
