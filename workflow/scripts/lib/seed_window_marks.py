"""The values measured over the seed's windows (t0 = 13 s, T = 33 s) by the convergence study,
for marking on Figures 1 and 3: where the study ran a point of the figure's grid, the figure
shows that point's seed-window value beside the scale's own (shorter-window) value.

load([table.csv, ...]) -> one row per (preparation, variant, A, f, quantity) with the seed-window
value and its block standard error, Gamma = A (2 pi f)^2 / g, and the derived eta = T/|<Omega>|
of the vane runs (torque from the table's torque_N_m column)."""
import math

import pandas as pd

G = 9.81  # m/s^2, the magnitude of the study's gravity (workflow/config/dem/*.yaml)
MARKERS = {"loose": "*", "compacted": "D"}
COLUMNS = ["prep", "variant", "A_um", "f_Hz", "quantity", "value_seed", "se_seed", "t0_s", "T_s"]


def read_one(path):
    t = pd.read_csv(path)
    missing = [c for c in COLUMNS if c not in t.columns]
    if missing:
        raise SystemExit(f"seed_window_marks: {path} lacks column(s) {', '.join(missing)}")
    return t


def load(paths):
    """paths: the table.csv of each part of the study (one, or several for a study run in parts)."""
    t = pd.concat([read_one(p) for p in paths], ignore_index=True)
    if "torque_N_m" not in t.columns:
        t["torque_N_m"] = float("nan")
    rows = t[COLUMNS + ["torque_N_m"]].rename(columns={"value_seed": "value", "se_seed": "se"})
    eta = rows[(rows["quantity"] == "omega_deg_s") & rows["torque_N_m"].notna()].copy()
    w = eta["value"].abs()
    eta["se"] = eta["torque_N_m"] * eta["se"] / (w * w)   # first-order propagation
    eta["value"] = eta["torque_N_m"] / w
    eta["quantity"] = "eta"
    rows = pd.concat([rows, eta], ignore_index=True).drop(columns="torque_N_m")
    rows["Gamma"] = rows["A_um"] * 1e-6 * (2 * math.pi * rows["f_Hz"]) ** 2 / G
    return rows.reset_index(drop=True)


def select(marks, quantity, variant):
    return marks[(marks["quantity"] == quantity) & (marks["variant"] == variant)]


def draw(ax, x, y, xerr, yerr, prep, color, label=True, t0=13.0, T=33.0):
    """One seed-window point: an open marker per preparation, in the amplitude's colour."""
    ax.errorbar(x, y, xerr=xerr, yerr=yerr, fmt=MARKERS.get(prep, "s"), ms=8, mfc="none",
                mec=color, mew=1.3, ecolor=color, capsize=2, zorder=5,
                label=(f"{t0:g} + {T:g} s window, {prep}" if label else None))


def label_once(drawn, prep):
    """True the first time a preparation is drawn on a panel (one legend entry each)."""
    if prep in drawn:
        return False
    drawn.add(prep)
    return True
