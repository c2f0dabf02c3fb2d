"""Figure 6: wall power per grain over K, w_d / K, against Gamma (no lid, no vane, walls
without tangential force; seed Appendix B); inset: w_d against f."""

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
    for a, g in df.groupby("A_um"):
        ax.errorbar(g["Gamma"], g["w_d_over_K"], yerr=figlib.bars(g["w_d_over_K_err"]), fmt="o-",
                    ms=4, capsize=2, label=rf"A = {a:g} $\mu$m")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\Gamma = (2\pi f)^2 A / g$")
    ax.set_ylabel(r"$w_d / K$ [1/s]")
    ax.set_title(f"wall power over K (no lid, no vane; scale {args.scale})")
    # w_d / K rises with Gamma from the lower left to the upper right: the inset sits in the
    # empty lower-right corner, clear of the curve around Gamma = 1, and the key above it.
    ax.legend(loc="upper left")
    ins = ax.inset_axes([0.60, 0.16, 0.36, 0.28])
    for a, g in df.groupby("A_um"):
        ins.errorbar(g["f_Hz"], g["w_d"], yerr=figlib.bars(g["w_d_err"]), fmt="o-", ms=3,
                     capsize=1.5)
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
