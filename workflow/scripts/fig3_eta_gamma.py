"""Figure 3: (a) the experiment's eta(Gamma) when reference data is supplied, (b) eta against
Gamma for each A (mean over seeds; bars: the seeds' min-max spread, or the run's standard error
for one seed), (c) K against Gamma for each A (no vane), (d) eta of the vane runs against K of
the runs without the vane at the same (A, f) (as the seed measures it), with the guides K^-2 and
K^-1.5 and, given --fit (eta_K_fit.csv, dem_eta_analysis.py), the fitted eta ~ K^alpha.
Lower error bars that run off a log axis end in a triangle on the panel's bottom edge.
Given --seed-window (the convergence study's table.csv), the points the study ran over the
seed's windows are drawn in (b)-(d) as open markers, one shape per preparation of the bed.

Panel (a): the seed's experimental data (Gnoli et al. 2018) is not distributed with vibro and
cannot be fetched offline. A user who has it adds a CSV with columns Gamma, eta [, eta_err]
at the path given by --experiment (config experiment.fig3a); the panel then plots it.
"""
from pathlib import Path

import matplotlib.lines
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib
from lib.dem_analysis import fig3_pairs
from lib.errorbar_marks import draw_fit, mark_clipped
from lib import seed_window_marks as swm


def draw_experiment(ax, exp):
    """Panel (a): the user-supplied measured series, eta against Gamma."""
    e = pd.read_csv(exp)
    missing = {"Gamma", "eta"} - set(e.columns)
    if missing:
        raise SystemExit(f"fig3: experimental file {exp} lacks column(s) {sorted(missing)}; "
                         "expected Gamma, eta and optionally eta_err")
    ax.errorbar(e["Gamma"], e["eta"], yerr=figlib.bars(e["eta_err"]) if "eta_err" in e else None,
                fmt="ks", ms=4, capsize=2)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_title("(a) experiment (user-supplied data)")
    ax.set_xlabel(r"$\Gamma$")
    ax.set_ylabel(r"$\eta$ [N m s/deg]")


def spread_bars(g, col):
    """Asymmetric bars: the seeds' min-max with several seeds, the standard error with one."""
    if (g["n_seeds"] > 1).any():
        return np.vstack([g[col] - g[col + "_seed_min"], g[col + "_seed_max"] - g[col]])
    return g[col + "_err"].to_numpy()


# main is longer than 80 lines on purpose: the four panels share the amplitude colours, the
# series drawn on each axis (mark_clipped needs them once the limits are final), the seed-window
# marks and the sidecar's input list; as separate functions each panel would take most of these
# as arguments and the figure would read worse.
def parse_args():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--eta", required=True, help="fig3_eta_gamma.csv (vane runs)")
    p.add_argument("--K", required=True, help="fig3_K_gamma.csv (no-vane runs)")
    p.add_argument("--experiment", required=True, help="optional experimental CSV (may be absent)")
    p.add_argument("--fit", help="eta_K_fit.csv: draws its K row on panel (d)")
    p.add_argument("--seed-window", nargs="+",
                   help="convergence table.csv (one per part): mark the seed-window runs")
    return p.parse_args()


def layout(args, inputs):
    """The figure and its panels (b), (c), (d); with the measured series, (a) drawn too."""
    exp = Path(args.experiment)
    if exp.is_file():
        # Four panels: (a) the measured series, (b)-(d) the simulation.
        fig, axes = plt.subplots(2, 2, figsize=(9.0, 7.4))
        fig.subplots_adjust(left=0.1, right=0.97, bottom=0.08, top=0.93, wspace=0.3,
                            hspace=0.36)
        (ax_a, ax_b), (ax_c, ax_d) = axes
        draw_experiment(ax_a, exp)
        inputs.append(str(exp))
        return fig, ax_b, ax_c, ax_d
    # No measured series: the three simulation panels in a row, lettered (b)-(d) as in the
    # seed's Figure 3 (and the report, the claims and the docs), and one line saying where
    # (a) went, instead of a quarter of the figure left empty.
    fig, (ax_b, ax_c, ax_d) = plt.subplots(1, 3, figsize=(12.0, 4.3))
    fig.subplots_adjust(left=0.065, right=0.985, bottom=0.14, top=0.84, wspace=0.3)
    fig.text(0.01, 0.985, "(a), the seed's measured $\\eta(\\Gamma)$ (Gnoli et al. 2018), is "
             "not drawn: those data are not available offline.\n"
             f"To draw it, add {args.experiment} (columns Gamma, eta[, eta_err]) and rerun "
             "the workflow.", fontsize=8, ha="left", va="top", color="0.25", linespacing=1.3)
    return fig, ax_b, ax_c, ax_d


def draw_runs(eta, kk, colors, ax_b, ax_c, ax_d):
    """The scale's points on (b), (c) and (d); returns what each panel drew (for the clipped
    bars' note) and the (d) pairs."""
    drawn = {ax_b: [], ax_c: [], ax_d: []}
    for a, g in eta.groupby("A_um"):
        g = g.sort_values("Gamma")
        bars = spread_bars(g, "eta")
        ax_b.errorbar(g["Gamma"], g["eta"], yerr=figlib.bars(bars), fmt="o-", ms=4,
                      capsize=2, color=colors[a], label=rf"A = {a:g} {figlib.UM}")
        drawn[ax_b].append((g["Gamma"], g["eta"], bars, colors[a]))
    pairs = fig3_pairs(eta, kk)
    amps = sorted(colors)
    for a, g in pairs.groupby(pairs["A_m"] * 1e6):
        a = min(amps, key=lambda v: abs(v - a))
        ax_d.errorbar(g["K"], g["eta"], xerr=figlib.bars(g["K_err"]),
                      yerr=figlib.bars(g["eta_err"]), fmt="o", ms=4, capsize=2, color=colors[a],
                      label=rf"A = {a:g} {figlib.UM}")
        drawn[ax_d].append((g["K"], g["eta"], g["eta_err"], colors[a]))
    for a, g in kk.groupby("A_um"):
        g = g.sort_values("Gamma")
        bars = spread_bars(g, "K")
        ax_c.errorbar(g["Gamma"], g["K"], yerr=figlib.bars(bars), fmt="o-", ms=4, capsize=2,
                      color=colors[a], label=rf"A = {a:g} {figlib.UM}")
        drawn[ax_c].append((g["Gamma"], g["K"], bars, colors[a]))
    return drawn, pairs


def draw_guides(ax_d, pairs):
    """The seed's guides K^-2 and K^-1.5 through the points' geometric centre."""
    ok = (pairs["K"] > 0) & (pairs["eta"] > 0)
    if ok.sum() >= 1:
        k0 = float(np.exp(np.log(pairs["K"][ok]).median()))
        e0 = float(np.exp(np.log(pairs["eta"][ok]).median()))
        kg = np.geomspace(pairs["K"][ok].min(), pairs["K"][ok].max(), 20)
        ax_d.plot(kg, e0 * (kg / k0) ** -2.0, "k--", lw=0.8, label=r"$K^{-2}$")
        ax_d.plot(kg, e0 * (kg / k0) ** -1.5, "k:", lw=0.8, label=r"$K^{-1.5}$")


def draw_seed_window(tables, colors, ax_b, ax_c, ax_d):
    """The runs at the seed's windows (the convergence study's table) on (b), (c) and (d)."""
    marks = swm.load(tables)

    def color(a):
        return colors.get(a, "k")

    seen = {ax_b: set(), ax_c: set(), ax_d: set()}
    sw_eta, sw_K = swm.select(marks, "eta", "vane"), swm.select(marks, "K", "novane")
    for ax, m in ((ax_b, sw_eta), (ax_c, sw_K)):
        for r in m.itertuples():
            swm.draw(ax, r.Gamma, r.value, None, r.se, r.prep, color(r.A_um),
                     swm.label_once(seen[ax], r.prep), r.t0_s, r.T_s)
    # (d) pairs as the scale's: eta of a vane run against K of the run without the vane at
    # the same point and preparation
    for r in sw_eta.itertuples():
        k = sw_K[(sw_K["prep"] == r.prep) & (sw_K["A_um"] == r.A_um) & (sw_K["f_Hz"] == r.f_Hz)]
        if len(k):
            swm.draw(ax_d, float(k["value"].iloc[0]), r.value, float(k["se"].iloc[0]), r.se,
                     r.prep, color(r.A_um), swm.label_once(seen[ax_d], r.prep), r.t0_s, r.T_s)


def label_axes(ax_b, ax_c, ax_d, n_seeds):
    ax_b.set_title(f"(b) vane runs, mean of {n_seeds} seed(s)")
    ax_c.set_title("(c) no vane")
    ax_d.set_title(r"(d) $\eta$ (vane) vs K (no vane)")
    for ax in (ax_b, ax_c, ax_d):
        ax.set_xscale("log")
        ax.set_yscale("log")
    ax_b.legend(fontsize=7.5)
    ax_c.legend(fontsize=7.5)
    # (d) lists its lines only (the guides and the fit): its markers are (b)'s and (c)'s, whose
    # legends name them; eta falls as K grows, so the upper right corner is free for it (the
    # lower left one holds the note of lower bars that run off the axis).
    lines = [(h, lab) for h, lab in zip(*ax_d.get_legend_handles_labels())
             if isinstance(h, matplotlib.lines.Line2D)]
    ax_d.legend([h for h, _ in lines], [lab for _, lab in lines], fontsize=7.5,
                loc="upper right", title="markers as in (b)", title_fontsize=7.5)
    for ax in (ax_b, ax_c):
        ax.set_xlabel(r"$\Gamma = (2\pi f)^2 A / g$")
    ax_b.set_ylabel(r"$\eta$ [N m s/deg]")
    ax_c.set_ylabel("K [J]")
    ax_d.set_xlabel("K [J]")
    ax_d.set_ylabel(r"$\eta$ [N m s/deg]")


def main():
    args = parse_args()
    figlib.use_style()
    eta = pd.read_csv(args.eta)
    kk = pd.read_csv(args.K)
    inputs = [args.eta, args.K]
    fig, ax_b, ax_c, ax_d = layout(args, inputs)
    amps = sorted(set(eta["A_um"]) | set(kk["A_um"]))
    colors = dict(zip(amps, plt.cm.viridis(np.linspace(0, 0.85, max(len(amps), 2)))))
    drawn, pairs = draw_runs(eta, kk, colors, ax_b, ax_c, ax_d)
    draw_guides(ax_d, pairs)
    if args.fit:
        draw_fit(ax_d, pd.read_csv(args.fit), "K", "K")
        inputs.append(args.fit)
    if args.seed_window:
        inputs += args.seed_window
        draw_seed_window(args.seed_window, colors, ax_b, ax_c, ax_d)
    label_axes(ax_b, ax_c, ax_d, int(eta["n_seeds"].max()))
    for ax, series in drawn.items():
        mark_clipped(ax, series)
    fig.text(0.99, 0.005, f"scale {args.scale}", fontsize=8, ha="right", va="bottom")
    figlib.finish(fig, args, inputs)


if __name__ == "__main__":
    main()
