"""Evaluates the checks of reference/claims.yaml on tables; verdicts come from the data only.

Each check returns (verdict, measured, tolerance) with verdict in
{"holds", "fails", "insufficient data"}; `measured` is a short text with the numbers."""
import os

import numpy as np
import pandas as pd

HOLDS, FAILS, INSUFFICIENT = "holds", "fails", "insufficient data"


def _groups(df, group):
    if group is None:
        return [((), df)]
    if isinstance(group, list) and len(group) == 1:
        group = group[0]
    return list(df.groupby(group))


def min_location_above(df, c):
    locs = []
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        if len(g) < 3:
            continue
        i = int(np.argmin(g[c["y"]].to_numpy()))
        if i in (0, len(g) - 1):
            continue  # minimum on the sweep's edge: not located
        locs.append(float(g[c["x"]].iloc[i]))
    if not locs:
        return INSUFFICIENT, "no curve with an interior minimum", f"> {c['threshold']}"
    frac = float(np.mean([x > c["threshold"] for x in locs]))
    text = f"minima at {c['x']} = " + ", ".join(f"{x:.3g}" for x in locs)
    return (HOLDS if frac >= c.get("min_fraction", 1.0) else FAILS), text, f"> {c['threshold']}"


def smallest_x_value_near(df, c):
    vals = []
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        vals.append(float(g[c["y"]].iloc[0]))
    if not vals:
        return INSUFFICIENT, "empty table", f"{c['target']} +- {c['tolerance']}"
    worst = max(abs(v - c["target"]) for v in vals)
    text = f"{c['y']} at the smallest {c['x']}: " + ", ".join(f"{v:.4g}" for v in vals)
    return (HOLDS if worst <= c["tolerance"] else FAILS), text, f"{c['target']} +- {c['tolerance']}"


def threshold_grows(df, c):
    thresholds = []
    for key, g in df.groupby(c["group"]):
        g = g.sort_values(c["x"])
        below = g[g[c["y"]] < c["level"]]
        if below.empty:
            return INSUFFICIENT, f"{c['group']} = {key}: {c['y']} never drops below {c['level']}", "increasing"
        thresholds.append((float(key), float(below[c["x"]].iloc[0])))
    if len(thresholds) < 2:
        return INSUFFICIENT, "fewer than two groups", "increasing"
    thresholds.sort()
    ok = all(b[1] > a[1] for a, b in zip(thresholds, thresholds[1:]))
    text = "; ".join(f"{c['group']} = {p:g}: {c['x']} = {x:.3g}" for p, x in thresholds)
    return (HOLDS if ok else FAILS), text, "increasing"


def _spread(df, model, variable):
    row = df[(df["model"] == model) & (df["variable"] == variable)]
    return None if row.empty else float(row["spread"].iloc[0])


def collapse_spread_below(df, c):
    s = _spread(df, c["model"], c["variable"])
    if s is None:
        return INSUFFICIENT, "no such curve set", f"< {c['tolerance']}"
    return (HOLDS if s < c["tolerance"] else FAILS), f"spread {s:.3g}", f"< {c['tolerance']}"


def collapse_better(df, c):
    a, b = _spread(df, c["model"], c["variable"]), _spread(df, c["model"], c["than"])
    if a is None or b is None:
        return INSUFFICIENT, "no such curve sets", f"margin {c['margin']}"
    text = f"spread over {c['variable']} {a:.3g}, over {c['than']} {b:.3g}"
    return (HOLDS if a < b - c["margin"] else FAILS), text, f"smaller by > {c['margin']}"


def interior_maximum(df, c):
    found = []
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        if len(g) < 3:
            return INSUFFICIENT, "fewer than three points", "interior"
        i = int(np.argmax(g[c["y"]].to_numpy()))
        found.append((key, 0 < i < len(g) - 1, float(g[c["x"]].iloc[i])))
    ok = all(f[1] for f in found)
    text = "maxima at " + ", ".join(f"{c['x']} = {x:.3g}" for _, _, x in found)
    return (HOLDS if ok else FAILS), text, "interior"


CHECKS = {f.__name__: f for f in (min_location_above, smallest_x_value_near, threshold_grows,
                                   collapse_spread_below, collapse_better, interior_maximum)}


def evaluate(claims, results_dir):
    rows = []
    for c in claims:
        path = os.path.join(results_dir, c["table"])
        if not os.path.exists(path):
            verdict, measured, tol = INSUFFICIENT, f"table {c['table']} not produced", "-"
        else:
            df = pd.read_csv(path)
            verdict, measured, tol = CHECKS[c["check"]](df, c)
        rows.append(dict(claim=c["id"], text=c["text"], measured=measured, tolerance=tol,
                         verdict=verdict))
    return pd.DataFrame(rows)
