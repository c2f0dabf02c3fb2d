"""Convergence figure: for each drive point (rows) and quantity (columns: K without the vane,
<Omega> with it, the lid height with it), the sliding-window means of both preparations against
time with bands of +-1 block standard error, the running mean from t0 as a thicker line with
its band, and the seed's t0 and the compared (quick-scale) window marked. The windows and the
preparations come from the study's table (--table), so a figure drawn from a committed study
(reference/convergence) shows the windows that study was made with."""

import matplotlib.pyplot as plt
import pandas as pd

from lib import figlib

# (quantity, variant, label); K from the runs without the vane, as the seed measures it, or
# from the vane runs where a study ran only those.
COLUMNS = [("K", ("novane", "vane"), "K [J]"),
           ("omega_deg_s", ("vane",), r"$\Omega$ [deg/s] (vane)"),
           ("lid_z", ("vane", "novane"), "lid z [m]")]


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--series", required=True, nargs="+", help="running_means.csv (one per part)")
    p.add_argument("--table", required=True, nargs="+",
                   help="the study's table.csv (windows, preparations), one per part")
    args = p.parse_args()
    figlib.use_style()
    df = pd.concat([pd.read_csv(s) for s in args.series], ignore_index=True)
    table = pd.concat([pd.read_csv(t) for t in args.table], ignore_index=True)
    points = sorted({(a, f) for a, f in zip(df["A_um"], df["f_Hz"])},
                    key=lambda af: (af[0], -af[1]))
    preps = list(dict.fromkeys(table["prep"]))
    colors = dict(zip(preps, ["tab:orange", "tab:blue", "tab:green", "tab:red"]))
    windows = {c: sorted(set(table[c])) for c in ("t0_s", "compare_t0_s", "compare_T_s")}
    if any(len(v) != 1 for v in windows.values()):
        raise SystemExit(f"convergence_figure: {' '.join(args.table)} mix windows {windows}; "
                         "one study has one seed window and one compared window")
    t0 = float(windows["t0_s"][0])
    q0, qT = float(windows["compare_t0_s"][0]), float(windows["compare_T_s"][0])
    height = 2.6 * len(points) + 0.9
    fig, axes = plt.subplots(len(points), 3, figsize=(11, height), squeeze=False)
    # The legend goes in a strip above the panels (0.45 in), where it covers no curve.
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.08 + 0.12 / len(points),
                        top=1.0 - 0.75 / height, wspace=0.32, hspace=0.45)
    for i, (a, f) in enumerate(points):
        for j, (q, variants, label) in enumerate(COLUMNS):
            ax = axes[i][j]
            g = df[(df["A_um"] == a) & (df["f_Hz"] == f) & (df["quantity"] == q)]
            variant = next((v for v in variants if (g["variant"] == v).any()), variants[0])
            g = g[g["variant"] == variant]
            if len(variants) > 1:
                label += f" ({'no vane' if variant == 'novane' else 'vane'})"
            for prep in preps:
                for kind, lw, alpha in (("window", 0.8, 0.15), ("running", 1.8, 0.3)):
                    h = g[(g["prep"] == prep) & (g["kind"] == kind)].sort_values("t_s")
                    if h.empty:
                        continue
                    ax.plot(h["t_s"], h["mean"], "-", lw=lw, color=colors[prep],
                            label=f"{prep}, "
                                  f"{'running mean from t0' if kind == 'running' else 'window'}")
                    ax.fill_between(h["t_s"], h["mean"] - h["se"], h["mean"] + h["se"],
                                    color=colors[prep], alpha=alpha, lw=0)
            ax.axvline(t0, color="k", ls="--", lw=0.7)
            ax.axvspan(q0, q0 + qT, color="0.85", zorder=0)
            ax.set_title(rf"A = {a:g} {figlib.UM}, f = {f:g} Hz", fontsize=9)
            ax.set_ylabel(label, fontsize=8)
            if i == len(points) - 1:
                ax.set_xlabel("t [s]")
    with_lines = [ax for row in axes for ax in row if ax.get_legend_handles_labels()[0]]
    if with_lines:
        handles, labels = with_lines[0].get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=7, loc="upper center", ncol=len(labels),
                   frameon=False, bbox_to_anchor=(0.5, 1.0))
    fig.text(0.01, 0.005, f"scale {args.scale}; dashed: t0 = {t0:g} s; grey: the compared window "
             f"({q0:g} + {qT:g} s); bands: +-1 block s.e.", fontsize=8, va="bottom")
    figlib.finish(fig, args, args.series + args.table)


if __name__ == "__main__":
    main()
