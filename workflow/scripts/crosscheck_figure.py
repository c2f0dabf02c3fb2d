"""Summary of vibro against LAMMPS (results/<scale>/crosscheck/table.csv, crosscheck_table.py).

(a) Two-body and one-grain-wall cases: the largest relative deviation of each quantity group over
the trajectory, log scale, with the tolerance the test asserts. Exact zeros are drawn at the
bottom of the axis and labelled 0. (b) The 500-grain shaken bed: every check as deviation divided
by its tolerance (trajectory in m and m/s, statistics in standard errors, energies relative), so
one axis holds them all; below 1 passes. A red bar marks a value outside tolerance or a failing
GoogleTest.
"""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib

FLOOR = 1e-20
QUANTITY_LABELS = {"x": "position", "v": "velocity", "omega": "angular velocity", "f": "force",
                   "torque": "torque"}


def bed_label(case, quantity):
    if case == "shaken_bed_500":
        return {"max_abs_dx": "trajectory, steps 0-2000: max |dx|",
                "max_abs_dv": "trajectory, steps 0-2000: max |dv|"}.get(quantity, quantity)
    if case.endswith("_statistics"):
        return f"statistics over runs: {quantity.replace('_', ' ')}"
    if case.startswith("energy"):
        return f"energy over 0.2 s: {quantity.replace('_', ' ')}"
    return f"{case}: {quantity}"


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--table", required=True)
    args = p.parse_args()
    figlib.use_style()
    df = pd.read_csv(args.table)
    bad = ~(df["within_tolerance"].astype(bool) & df["test_passed"].astype(bool))
    df["bad"] = bad

    tb = df[(df["unit"] == "relative") & df["quantity"].isin(QUANTITY_LABELS)]
    rest = df.drop(tb.index)
    cases = list(dict.fromkeys(tb["case"]))
    quantities = list(QUANTITY_LABELS)

    fig = plt.figure(figsize=(9.0, 8.2))
    a = fig.add_axes([0.1, 0.52, 0.88, 0.38])
    b = fig.add_axes([0.3, 0.06, 0.68, 0.33])
    width = 0.8 / len(quantities)
    colors = plt.cm.tab10(np.arange(len(quantities)))
    x = np.arange(len(cases))
    for k, q in enumerate(quantities):
        vals, edge = [], []
        for c in cases:
            row = tb[(tb["case"] == c) & (tb["quantity"] == q)]
            vals.append(float(row["deviation"].iloc[0]) if not row.empty else np.nan)
            edge.append("red" if (not row.empty and row["bad"].iloc[0]) else "none")
        vals = np.array(vals)
        shown = np.where(vals > 0, vals, FLOOR)
        xs = x - 0.4 + (k + 0.5) * width
        a.bar(xs, shown - FLOOR, width, bottom=FLOOR, color=colors[k], edgecolor=edge, lw=1.5,
              label=QUANTITY_LABELS[q])
        for xi, v in zip(xs, vals):
            if v == 0:
                a.text(xi, FLOOR * 3, "0", ha="center", va="bottom", fontsize=6.5)
    if not tb.empty:
        tol = tb["tolerance"].max()
        a.axhline(tol, color="k", ls="--", lw=1)
        a.text(len(cases) - 0.5, tol * 1.6, f"tolerance {tol:g}", ha="right", fontsize=8)
    a.set_yscale("log")
    a.set_ylim(FLOOR, 1e-6)
    a.set_xticks(x)
    a.set_xticklabels([c.replace("_", " ") for c in cases], rotation=30, ha="right", fontsize=8)
    a.set_ylabel("largest relative deviation from LAMMPS")
    a.set_title("(a) two grains, grain and wall: trajectories step by step")
    a.legend(ncol=5, loc="upper left", fontsize=7.5)

    labels = [bed_label(r.case, r.quantity) for r in rest.itertuples()]
    ratio = (rest["deviation"].abs() / rest["tolerance"]).to_numpy()
    shown = np.where(ratio > 0, ratio, FLOOR)
    y = np.arange(len(rest))
    b.barh(y, shown, color=["tab:red" if v else "tab:blue" for v in rest["bad"]])
    b.axvline(1.0, color="k", ls="--", lw=1)
    b.set_xscale("log")
    b.set_xlim(min(1e-5, np.nanmin(shown) / 3) if len(shown) else 1e-5, 1e3)
    b.set_yticks(y)
    b.set_yticklabels(labels, fontsize=7.5)
    b.invert_yaxis()
    b.set_xlabel("deviation / tolerance  (below 1 passes)")
    b.set_title("(b) 500-grain shaken bed")
    for yi, r in zip(y, rest.itertuples()):
        b.text(1.5, yi, f"{r.deviation:.2g} {r.unit}\n(tolerance {r.tolerance:g})", va="center",
               fontsize=7)
    n_bad = int(df["bad"].sum())
    fig.suptitle(f"vibro against LAMMPS 29Sep2021: {len(df)} checks, "
                 f"{len(df) - n_bad} within tolerance" + (f", {n_bad} NOT" if n_bad else ""),
                 fontsize=11)
    figlib.finish(fig, args, [args.table])


if __name__ == "__main__":
    main()
