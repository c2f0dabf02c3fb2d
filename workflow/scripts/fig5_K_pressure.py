"""Figure 5: granular temperature K against the lid pressure p, one curve per amplitude A, at
the frequency of the study (f = 400 Hz in the seed), no vane; K_p = p pi r^3 drawn for scale."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--table", required=True)
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.table)
    fig, ax = plt.subplots(figsize=(5.2, 4.0))
    fig.subplots_adjust(left=0.16, right=0.97, bottom=0.13, top=0.9)
    amps = sorted(df["A_um"].unique())
    colors = plt.cm.viridis(np.linspace(0, 0.85, max(len(amps), 2)))
    for c, a in zip(colors, amps):
        g = df[df["A_um"] == a].sort_values("p_Pa")
        ax.errorbar(g["p_Pa"], g["K"], yerr=figlib.bars(g["K_err"]), fmt="o-", color=c, ms=4,
                    capsize=2, label=rf"A = {a:g} {figlib.UM}")
    ps = np.array(sorted(df["p_Pa"].unique()))
    kp = df.drop_duplicates("p_Pa").sort_values("p_Pa")["Kp"]
    ax.plot(ps, kp, "k--", lw=0.8, label=r"$K_p = p \pi r^3$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("p [Pa]")
    ax.set_ylabel("K [J]")
    f_text = ", ".join(f"{v:g}" for v in sorted(df["f_Hz"].unique()))
    ax.set_title(f"K vs p at f = {f_text} Hz, no vane (scale {args.scale})")
    ax.legend()
    # Two or three pressures span less than a decade: label them, not 3x10^1, 4x10^1, 6x10^1.
    figlib.log_ticks(ax, "x", values=ps)
    figlib.finish(fig, args, [args.table])


if __name__ == "__main__":
    main()
