"""Figure 6: wall power per grain over K, w_d / K, against Gamma (no lid, no vane, walls
without tangential force; seed Appendix B); inset: w_d against f. w_d is the seed's quantity,
sum F_wall . v_grain per grain (filled markers); the drive's input F . v_wall per grain, a
different quantity (it also holds what the wall contacts dissipate), is drawn dashed with open
markers beside it (docs/model.md, "Wall power"). Runs that do not record the seed's w_d show
the drive's input only."""

import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import pandas as pd

from lib import figlib


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--table", required=True)
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.table).sort_values("Gamma")
    fig, ax = plt.subplots(figsize=(5.4, 4.1))
    fig.subplots_adjust(left=0.15, right=0.97, bottom=0.13, top=0.9)
    seed = "w_d" in df and df["w_d"].notna().any()
    drive = "w_drive" in df and df["w_drive"].notna().any()
    for i, (a, g) in enumerate(df.groupby("A_um")):
        color = f"C{i}"
        if seed:
            ax.errorbar(g["Gamma"], g["w_d_over_K"], yerr=figlib.bars(g["w_d_over_K_err"]),
                        fmt="o-", ms=4, capsize=2, color=color,
                        label=rf"$w_d/K$, A = {a:g} {figlib.UM}")
        if drive:
            ax.errorbar(g["Gamma"], g["w_drive_over_K"], yerr=figlib.bars(g["w_drive_over_K_err"]),
                        fmt="o--", ms=4, mfc="none", capsize=2, color=color,
                        label=rf"drive input $F\cdot v_{{wall}}/NK$, A = {a:g} {figlib.UM}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\Gamma = (2\pi f)^2 A / g$")
    ax.set_ylabel(r"$w_d / K$ [1/s]")
    ax.set_title(f"wall power over K (no lid, no vane; scale {args.scale})")
    # w_d / K rises with Gamma from the lower left to the upper right: the inset sits in the
    # empty lower-right corner, clear of the curve around Gamma = 1, and the key above it.
    ax.legend(loc="upper left", fontsize=8)
    ins = ax.inset_axes([0.60, 0.16, 0.36, 0.28])
    for i, (a, g) in enumerate(df.groupby("A_um")):
        if seed:
            ins.errorbar(g["f_Hz"], g["w_d"], yerr=figlib.bars(g["w_d_err"]), fmt="o-", ms=3,
                         capsize=1.5, color=f"C{i}")
        if drive:
            ins.errorbar(g["f_Hz"], g["w_drive"], yerr=figlib.bars(g["w_drive_err"]), fmt="o--",
                         ms=3, mfc="none", capsize=1.5, color=f"C{i}")
    ins.set_xscale("log")
    ins.set_yscale("log")
    ins.set_xlabel("f [Hz]", fontsize=8)
    ins.set_ylabel(r"$w_d$ [W]", fontsize=8)
    ins.tick_params(labelsize=7)
    # Plain numbers on the inset's f axis: its minor ticks would print 2 x 10^2 and overlap.
    ins.xaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ins.xaxis.set_minor_formatter(mticker.NullFormatter())
    figlib.finish(fig, args, [args.table])


if __name__ == "__main__":
    main()
