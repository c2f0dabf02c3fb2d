"""Evaluates the checks of reference/claims.yaml on tables; verdicts come from the data only.

Each check returns (verdict, measured, tolerance, explanation) with verdict in
{"holds", "fails", "insufficient data"}; `measured` is a short text with the numbers and
`explanation` says, from the same data, why the verdict is what it is: which curves or points
decided it and how far they sit from the criterion."""
import math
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
    """Every curve's (or min_fraction of the curves') interior minimum lies at x > threshold.
    x_factor rescales x first (e.g. (2 pi)^2: Gamma = A omega^2 / F_P instead of A f^2 / F_P);
    the grid's own minimum is located, curves whose minimum is on the sweep's edge are skipped."""
    fac = float(c.get("x_factor", 1.0))
    locs, edge = [], 0
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        if len(g) < 3:
            continue
        i = int(np.argmin(g[c["y"]].to_numpy()))
        if i in (0, len(g) - 1):
            edge += 1
            continue  # minimum on the sweep's edge: not located
        locs.append((key, fac * float(g[c["x"]].iloc[i])))
    name = c.get("x_label", c["x"])
    tol = f"> {c['threshold']}"
    if not locs:
        return INSUFFICIENT, "no curve with an interior minimum", tol, \
            f"{edge} curve(s), every minimum on the sweep's edge"
    above = [x > c["threshold"] for _, x in locs]
    frac = float(np.mean(above))
    need = c.get("min_fraction", 1.0)
    text = f"minima at {name} = " + ", ".join(f"{x:.3g}" for _, x in locs)
    lo_key, lo = min(locs, key=lambda kx: kx[1])
    why = (f"{sum(above)} of {len(locs)} located minima beyond {c['threshold']:g} (needed "
           f"{need:.0%}); lowest at {name} = {lo:.3g} ({_key_text(c, lo_key)}), "
           f"{lo / c['threshold']:.2g} x the threshold"
           + (f"; {edge} curve(s) with the minimum on the edge not counted" if edge else ""))
    return (HOLDS if frac >= need else FAILS), text, tol, why


def _key_text(c, key):
    group = c.get("group")
    if group is None:
        return "all"
    names = group if isinstance(group, list) else [group]
    vals = key if isinstance(key, tuple) else (key,)
    return ", ".join(f"{n} = {v:.3g}" if isinstance(v, (int, float, np.floating)) else f"{n} = {v}"
                     for n, v in zip(names, vals))


def smallest_x_value_near(df, c):
    vals = []
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        vals.append((key, float(g[c["y"]].iloc[0])))
    tol = f"{c['target']} +- {c['tolerance']}"
    if not vals:
        return INSUFFICIENT, "empty table", tol, "no rows"
    wkey, wv = max(vals, key=lambda kv: abs(kv[1] - c["target"]))
    worst = abs(wv - c["target"])
    text = f"{c['y']} at the smallest {c['x']}: " + ", ".join(f"{v:.4g}" for _, v in vals)
    why = (f"largest deviation from {c['target']:g}: {worst:.2g} ({_key_text(c, wkey)}), "
           f"{worst / c['tolerance']:.2g} x the tolerance")
    return (HOLDS if worst <= c["tolerance"] else FAILS), text, tol, why


def threshold_grows(df, c):
    thresholds = []
    for key, g in df.groupby(c["group"]):
        g = g.sort_values(c["x"])
        below = g[g[c["y"]] < c["level"]]
        if below.empty:
            msg = f"{c['group']} = {key}: {c['y']} never drops below {c['level']}"
            return INSUFFICIENT, msg, "increasing", msg
        thresholds.append((float(key), float(below[c["x"]].iloc[0])))
    if len(thresholds) < 2:
        return INSUFFICIENT, "fewer than two groups", "increasing", "fewer than two groups"
    thresholds.sort()
    pairs = list(zip(thresholds, thresholds[1:]))
    ok = all(b[1] > a[1] for a, b in pairs)
    text = "; ".join(f"{c['group']} = {p:g}: {c['x']} = {x:.3g}" for p, x in thresholds)
    against = [f"{a[0]:g} -> {b[0]:g}" for a, b in pairs if not b[1] > a[1]]
    why = (f"threshold rises at each of the {len(pairs)} steps in {c['group']}" if ok else
           f"threshold does not rise from {c['group']} = " + ", ".join(against))
    return (HOLDS if ok else FAILS), text, "increasing", why


def _spread(df, model, variable):
    row = df[(df["model"] == model) & (df["variable"] == variable)]
    return None if row.empty else float(row["spread"].iloc[0])


def collapse_spread_below(df, c):
    s = _spread(df, c["model"], c["variable"])
    tol = f"< {c['tolerance']}"
    if s is None:
        return INSUFFICIENT, "no such curve set", tol, "no such curve set"
    why = f"spread {s:.3g} is {s / c['tolerance']:.2g} x the tolerance {c['tolerance']:g}"
    return (HOLDS if s < c["tolerance"] else FAILS), f"spread {s:.3g}", tol, why


def collapse_better(df, c):
    a, b = _spread(df, c["model"], c["variable"]), _spread(df, c["model"], c["than"])
    tol = f"smaller by > {c['margin']}"
    if a is None or b is None:
        return INSUFFICIENT, "no such curve sets", tol, "no such curve sets"
    text = f"spread over {c['variable']} {a:.3g}, over {c['than']} {b:.3g}"
    why = (f"{c['variable']} spreads {b - a:+.3g} less than {c['than']} (needed > "
           f"{c['margin']:g})")
    return (HOLDS if a < b - c["margin"] else FAILS), text, tol, why


def interior_maximum(df, c):
    found = []
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        if len(g) < 3:
            return INSUFFICIENT, "fewer than three points", "interior", \
                f"{_key_text(c, key)}: fewer than three points"
        i = int(np.argmax(g[c["y"]].to_numpy()))
        edge = "" if 0 < i < len(g) - 1 else ("low" if i == 0 else "high")
        found.append((key, not edge, float(g[c["x"]].iloc[i]), edge, float(g[c["x"]].max())))
    ok = all(f[1] for f in found)
    text = "maxima at " + ", ".join(f"{c['x']} = {x:.3g}" for _, _, x, _, _ in found)
    bad = [f for f in found if not f[1]]
    why = (f"all {len(found)} curves peak inside the grid" if ok else
           f"{len(bad)} of {len(found)} curves peak on the grid's edge: " + "; ".join(
               f"{_key_text(c, k)} at the {e} end ({c['x']} = {x:.3g}"
               + (f", grid ends at {xmax:.3g}" if e == "high" else "") + ")"
               for k, _, x, e, xmax in bad[:4]))
    return (HOLDS if ok else FAILS), text, "interior", why


def monotonic(df, c):
    """y rises (direction: increasing) or falls with x within every group. A step against the
    direction counts as a violation only when it exceeds n_sigma combined standard errors
    (column y_err), so noise alone cannot fail the claim, but neither can it pass it: a group
    whose total change is within the errors is "not resolved". The claim holds when at least
    min_fraction of the resolved groups have no violation."""
    sign = 1.0 if c.get("direction", "increasing") == "increasing" else -1.0
    ns = float(c.get("n_sigma", 2.0))
    err = c.get("y_err")
    good = bad = unresolved = 0
    worst = []
    biggest = None  # (step against the direction in combined s.e., group, x from, x to)
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        y = g[c["y"]].to_numpy(dtype=float)
        x = g[c["x"]].to_numpy(dtype=float)
        e = g[err].to_numpy(dtype=float) if err else np.zeros_like(y)
        e = np.where(np.isfinite(e), e, 0.0)
        if len(y) < 2 or not np.all(np.isfinite(y)):
            continue
        steps = sign * np.diff(y)
        comb = np.hypot(e[1:], e[:-1])
        tol = ns * comb
        total = sign * (y[-1] - y[0])
        if total <= ns * math.hypot(e[0], e[-1]) and not np.any(steps < -tol):
            unresolved += 1
            continue
        if np.any(steps < -tol):
            bad += 1
            worst.append(str(key))
            with np.errstate(divide="ignore", invalid="ignore"):
                z = np.where(comb > 0, -steps / comb, np.inf)
            j = int(np.argmax(np.where(steps < -tol, z, -np.inf)))
            if biggest is None or z[j] > biggest[0]:
                biggest = (float(z[j]), _key_text(c, key), x[j], x[j + 1])
        else:
            good += 1
    want = c.get("direction", "increasing")
    crit = f"{want}, >= {c.get('min_fraction', 1.0):g} of groups, {ns:g} s.e."
    if good + bad == 0:
        msg = f"{unresolved} group(s), none resolved beyond {ns:g} s.e."
        return INSUFFICIENT, msg, want, msg + ": the errors cover the whole change"
    frac = good / (good + bad)
    text = (f"{good} of {good + bad} resolved groups {want} in {c['x']}"
            + (f" ({unresolved} unresolved)" if unresolved else "")
            + (f"; against: {', '.join(worst[:4])}" if worst else ""))
    why = (f"{frac:.0%} of the resolved groups follow the trend (needed "
           f"{c.get('min_fraction', 1.0):.0%})")
    if biggest is not None:
        why += (f"; largest step against it: {biggest[0]:.3g} s.e. ({biggest[1]}, {c['x']} "
                f"{biggest[2]:.3g} -> {biggest[3]:.3g}; allowed {ns:g})")
    if unresolved:
        why += f"; {unresolved} group(s) change by less than {ns:g} s.e. overall"
    return (HOLDS if frac >= c.get("min_fraction", 1.0) else FAILS), text, crit, why


def weaker_dependence(df, c):
    """log y varies less over `weak` (at fixed `strong`) than over `strong` (at fixed `weak`):
    ratio = mean range of log10 y over weak / mean range over strong < tolerance."""
    def mean_range(vary, fixed):
        ranges = []
        for _, g in df.groupby(fixed):
            if g[vary].nunique() >= 2 and (g[c["y"]] > 0).all():
                ly = np.log10(g[c["y"]].to_numpy(dtype=float))
                ranges.append(ly.max() - ly.min())
        return float(np.mean(ranges)) if ranges else math.nan
    weak = mean_range(c["weak"], c["strong"])
    strong = mean_range(c["strong"], c["weak"])
    tol = f"ratio < {c['tolerance']}"
    if not (np.isfinite(weak) and np.isfinite(strong)) or strong == 0:
        msg = "fewer than two values of each variable"
        return INSUFFICIENT, msg, tol, msg
    ratio = weak / strong
    text = (f"log10 {c['y']} ranges {weak:.3g} over {c['weak']}, {strong:.3g} over "
            f"{c['strong']}; ratio {ratio:.3g}")
    why = f"ratio {ratio:.3g} is {ratio / c['tolerance']:.2g} x the limit {c['tolerance']:g}"
    return (HOLDS if ratio < c["tolerance"] else FAILS), text, tol, why


def value_in_range(df, c):
    """A fitted value (column `value`, its standard error `error`) in the row where `select`
    matches lies within [lo, hi] allowing n_sigma errors; a fit with nan error or fewer than
    min_points points is insufficient data."""
    rows = df
    for k, v in c.get("select", {}).items():
        if k not in rows:
            rows = rows.iloc[0:0]
            break
        rows = rows[rows[k] == v]
    lo, hi, ns = c["lo"], c["hi"], float(c.get("n_sigma", 2.0))
    tol = f"[{lo}, {hi}] within {ns:g} s.e."
    if rows.empty:
        return INSUFFICIENT, "no such row", tol, f"no fit row with {c.get('select', {})}"
    r = rows.iloc[0]
    val, err = float(r[c["value"]]), float(r[c["error"]])
    n = int(r["n_points"]) if "n_points" in r else 0
    if not (np.isfinite(val) and np.isfinite(err)) or n < c.get("min_points", 3):
        msg = f"fit on {n} points: {val:.3g} +- {err:.3g}"
        return INSUFFICIENT, msg, tol, msg + f" (needs {c.get('min_points', 3)} and a finite error)"
    text = f"{c['value']} = {val:.3g} +- {err:.2g} ({n} points)"
    if lo <= val <= hi:
        why = f"{val:.3g} lies inside [{lo:g}, {hi:g}]"
    else:
        edge = lo if val < lo else hi
        dist = abs(val - edge) / err if err > 0 else math.inf
        why = (f"{val:.3g} lies {dist:.2g} s.e. {'below' if val < lo else 'above'} {edge:g} "
               f"(allowed {ns:g})")
    if "selection" in r and isinstance(r["selection"], str):
        why += f"; fit over {r['selection']}"
    return (HOLDS if lo - ns * err <= val <= hi + ns * err else FAILS), text, tol, why


CHECKS = {f.__name__: f for f in (
    min_location_above, smallest_x_value_near, threshold_grows, collapse_spread_below,
    collapse_better, interior_maximum, monotonic, weaker_dependence, value_in_range)}


def evaluate(claims, results_dir):
    rows = []
    for c in claims:
        path = os.path.join(results_dir, c["table"])
        if not os.path.exists(path):
            verdict, measured, tol = INSUFFICIENT, f"table {c['table']} not produced", "-"
            why = f"the scale produced no {c['table']}"
        else:
            df = pd.read_csv(path)
            verdict, measured, tol, why = CHECKS[c["check"]](df, c)
        rows.append(dict(claim=c["id"], text=c["text"], measured=measured, tolerance=tol,
                         verdict=verdict, explanation=why))
    return pd.DataFrame(rows)
