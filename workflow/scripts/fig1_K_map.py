"""Figure 1: granular temperature K (lab frame) over amplitude A and frequency f, no vane.

Left: the map of log10 K on the (f, A) grid of the runs (one cell per run, grid values on the
axes). Right: K(f) per A with the runs' standard errors, the Gamma = 1 frequency marked.
Given --seed-window (the convergence study's table.csv), the points the study ran over the
seed's windows are drawn as open markers beside the scale's values (and ringed on the map).
"""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib
from lib import seed_window_marks as swm


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--table", required=True)
    p.add_argument("--seed-window", nargs="+",
                   help="convergence table.csv (one per part): mark the seed-window runs")
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.table)
    amps = sorted(df["A_um"].unique())
    freqs = sorted(df["f_Hz"].unique())
    grid = np.full((len(amps), len(freqs)), np.nan)
    for r in df.itertuples():
        grid[amps.index(r.A_um), freqs.index(r.f_Hz)] = np.log10(r.K) if r.K > 0 else np.nan

    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(9.5, 3.9))
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.15, top=0.9, wspace=0.42)
    m = ax0.pcolormesh(np.arange(len(freqs)), np.arange(len(amps)), grid, shading="nearest",
                       cmap="magma")
    ax0.set_xticks(range(len(freqs)), [f"{f:g}" for f in freqs], rotation=45)
    ax0.set_yticks(range(len(amps)), [f"{a:g}" for a in amps])
    ax0.set_xlabel("f [Hz]")
    ax0.set_ylabel(f"A [{figlib.UM}]")
    fig.colorbar(m, ax=ax0, label=r"$\log_{10} K$ [J]")
    ax0.set_title("(a) K(A, f), no vane")

    colors = plt.cm.viridis(np.linspace(0, 0.85, max(len(amps), 2)))
    for c, a in zip(colors, amps):
        g = df[df["A_um"] == a].sort_values("f_Hz")
        ax1.errorbar(g["f_Hz"], g["K"], yerr=figlib.bars(g["K_err"]), fmt="o-", color=c, ms=4,
                     capsize=2, label=f"A = {a:g} {figlib.UM}")
        f1 = float((g["f_Hz"] / np.sqrt(g["Gamma"])).iloc[0])  # Gamma grows as f^2: Gamma(f1) = 1
        if freqs[0] <= f1 <= freqs[-1]:
            ax1.axvline(f1, color=c, ls=":", lw=0.8)
    inputs = [args.table]
    if args.seed_window:
        inputs += args.seed_window
        marks = swm.select(swm.load(args.seed_window), "K", "novane")
        drawn = set()
        for r in marks.itertuples():
            c = colors[amps.index(r.A_um)] if r.A_um in amps else "k"
            swm.draw(ax1, r.f_Hz, r.value, None, r.se, r.prep, c, swm.label_once(drawn, r.prep),
                     r.t0_s, r.T_s)
            if r.A_um in amps and r.f_Hz in freqs:
                ax0.plot(freqs.index(r.f_Hz), amps.index(r.A_um), "o", ms=11, mfc="none",
                         mec="w", mew=1.2)
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("f [Hz]")
    ax1.set_ylabel("K [J]")
    ax1.set_title(r"(b) K(f); dotted: $\Gamma = 1$")
    ax1.legend(fontsize=7)
    # A grid of one decade or less (the smoke scale's 50, 150, 400 Hz) gets the grid's own
    # frequencies as labels, not matplotlib's overlapping 2x10^2, 3x10^2, 4x10^2.
    figlib.log_ticks(ax1, "x", values=freqs)
    figlib.log_ticks(ax1, "y")
    p_text = ", ".join(f"{v:g}" for v in sorted(df["p_Pa"].unique()))
    fig.text(0.99, 0.005, f"p = {p_text} Pa, scale {args.scale}", fontsize=8, ha="right",
             va="bottom")
    figlib.finish(fig, args, inputs)


if __name__ == "__main__":
    main()
