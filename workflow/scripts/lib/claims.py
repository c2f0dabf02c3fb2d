"""Evaluates the checks of reference/claims.yaml on tables; verdicts come from the data only.

Each check returns (verdict, measured, tolerance, explanation) with verdict in
{"holds", "fails", "insufficient data"}; `measured` is a short text with the numbers and
`explanation` says, from the same data, why the verdict is what it is: which curves or points
decided it and how far they sit from the criterion."""
import math
import os

import numpy as np
import pandas as pd

from .dem_analysis import eta_min_table, fluid_branch
from .twoblock_analysis import collapse_exponent_scan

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
    the grid's own minimum is located, curves whose minimum is on the sweep's edge are skipped,
    and so are, with dip_below, curves whose smallest y is not below it (a flat curve)."""
    fac = float(c.get("x_factor", 1.0))
    dip = c.get("dip_below")
    locs, edge, flat = [], 0, 0
    for key, g in _groups(df, c.get("group")):
        g = g.sort_values(c["x"])
        if len(g) < 3:
            continue
        if dip is not None and not float(g[c["y"]].min()) < dip:
            flat += 1
            continue  # a curve that does not dip has no minimum, only round-off
        i = int(np.argmin(g[c["y"]].to_numpy()))
        if i in (0, len(g) - 1):
            edge += 1
            continue  # minimum on the sweep's edge: not located
        locs.append((key, fac * float(g[c["x"]].iloc[i])))
    name = c.get("x_label", c["x"])
    tol = f"> {c['threshold']}"
    skipped = (f"; {flat} curve(s) that do not dip below {dip:g} not counted" if flat else "")
    if not locs:
        return INSUFFICIENT, "no curve with an interior minimum", tol, \
            f"{edge} curve(s), every minimum on the sweep's edge" + skipped
    above = [x > c["threshold"] for _, x in locs]
    frac = float(np.mean(above))
    need = c.get("min_fraction", 1.0)
    text = f"minima at {name} = " + ", ".join(f"{x:.3g}" for _, x in locs)
    lo_key, lo = min(locs, key=lambda kx: kx[1])
    why = (f"{sum(above)} of {len(locs)} located minima beyond {c['threshold']:g} (needed "
           f"{need:.0%}); lowest at {name} = {lo:.3g} ({_key_text(c, lo_key)}), "
           f"{lo / c['threshold']:.2g} x the threshold"
           + (f"; {edge} curve(s) with the minimum on the edge not counted" if edge else "")
           + skipped)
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
    min_fraction of the resolved groups have no violation. x_from keeps the points with
    x >= x_from only; a table without the column y, or with no finite value in it (runs that do
    not record the quantity), is "no data" (insufficient)."""
    sign = 1.0 if c.get("direction", "increasing") == "increasing" else -1.0
    ns = float(c.get("n_sigma", 2.0))
    if c["y"] not in df or not df[c["y"]].notna().any():
        msg = (f"no data: the table has no column {c['y']}" if c["y"] not in df else
               f"no data: column {c['y']} has no finite value (its runs do not record it)")
        return INSUFFICIENT, msg, c.get("direction", "increasing"), msg
    err = c.get("y_err")
    if "x_from" in c:
        df = df[df[c["x"]] >= c["x_from"]]
    if err is not None and err not in df:
        err = None   # a table without the error column: steps judged without errors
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


def _fit_text(val, err):
    return f"{val:.3g} +- {err:.2g}"


def _in_range(val, err, lo, hi, ns):
    """(within lo - ns err <= val <= hi + ns err, distance outside [lo, hi] in s.e.)"""
    if lo <= val <= hi:
        return True, 0.0
    edge = lo if val < lo else hi
    dist = abs(val - edge) / err if err > 0 else math.inf
    return dist <= ns, dist


def power_law_both_fits(df, c):
    """The seed's exponent range [lo, hi] against both fits of a power law (eta_K_fit.csv's row
    `select`: alpha and alpha_err weighted by the points' errors, alpha_unweighted and
    alpha_unweighted_err with equal weights). One rule, fixed before the seed-window runs
    (issue 21.3): the claim holds when BOTH fits reach [lo, hi] within n_sigma of their own
    standard errors, fails when either does not, and is insufficient data when either fit has
    fewer than min_points points or no finite error (a table without the unweighted columns)."""
    lo, hi, ns = c["lo"], c["hi"], float(c.get("n_sigma", 2.0))
    tol = f"[{lo}, {hi}] within {ns:g} s.e., weighted and unweighted"
    rows = df
    for k, v in c.get("select", {}).items():
        rows = rows[rows[k] == v] if k in rows else rows.iloc[0:0]
    if rows.empty:
        return INSUFFICIENT, "no such row", tol, f"no fit row with {c.get('select', {})}"
    r = rows.iloc[0]
    n = int(r["n_points"]) if "n_points" in r else 0
    fits = {}
    for name, v, e in (("weighted", "alpha", "alpha_err"),
                       ("unweighted", "alpha_unweighted", "alpha_unweighted_err")):
        val = float(r[v]) if v in r else math.nan
        err = float(r[e]) if e in r else math.nan
        fits[name] = (val, err)
    bad = [k for k, (v, e) in fits.items() if not (np.isfinite(v) and np.isfinite(e))]
    if bad or n < c.get("min_points", 3):
        msg = f"fits on {n} points; no finite {', '.join(bad) or 'error'} fit"
        return INSUFFICIENT, msg, tol, msg + f" (needs {c.get('min_points', 3)} points)"
    text = (f"alpha = {_fit_text(*fits['weighted'])} weighted, "
            f"{_fit_text(*fits['unweighted'])} unweighted ({n} points)")
    parts, ok = [], True
    for name, (val, err) in fits.items():
        inside, dist = _in_range(val, err, lo, hi, ns)
        ok &= inside
        edge = f"below {lo:g}" if val < lo else f"above {hi:g}"
        parts.append(f"{name} {val:.3g} " + ("inside" if dist == 0 else
                     f"{dist:.2g} s.e. {edge}"))
    (vw, ew), (vu, eu) = fits["weighted"], fits["unweighted"]
    why = ("; ".join(parts) + f" (allowed {ns:g}); the two fits differ by "
           f"{(vw - vu) / math.hypot(ew, eu):+.2g} combined s.e.")
    if "selection" in r and isinstance(r["selection"], str):
        why += f"; fit over {r['selection']}"
    return (HOLDS if ok else FAILS), text, tol, why


def best_collapse_exponent(df, c):
    """The exponent n of A^n / F_P that collapses the mu_min(A) curves best
    (twoblock_analysis.collapse_exponent_scan: the spread of the decreasing branches over a grid
    of n, the best n with the interval where the spread stays within its own jackknife error).
    Holds when `expected` lies in that interval."""
    below = float(c.get("branch_below", 0.99))
    scan = collapse_exponent_scan(df, level=below)
    want = float(c["expected"])
    tol = f"n = {want:g} within the best n's interval"
    if not math.isfinite(scan["n_best"]):
        msg = f"{scan['n_curves']} curve(s): no overlap to scan"
        return INSUFFICIENT, msg, tol, msg
    text = (f"best n = {scan['n_best']:.3g} (interval {scan['n_lo']:.3g} to {scan['n_hi']:.3g}; "
            f"spread {scan['spread_min']:.3g} +- {scan['spread_err']:.2g})")
    ok = scan["n_lo"] <= want <= scan["n_hi"]
    s_want = scan["spread_at"](want)
    why = f"at n = {want:g} the spread is {s_want:.3g}"
    if scan["spread_err"] > 0:
        why += (f", {(s_want - scan['spread_min']) / scan['spread_err']:.2g} of its errors above "
                f"the minimum at n = {scan['n_best']:.3g}")
    why += f"; {scan['n_curves']} curves, their decreasing branches (from mu_min < {below:g})"
    return (HOLDS if ok else FAILS), text, tol, why


def _mean_log_range(df, y, vary, fixed):
    ranges = []
    for _, g in df.groupby(fixed):
        if g[vary].nunique() >= 2 and (g[y] > 0).all():
            ly = np.log10(g[y].to_numpy(dtype=float))
            ranges.append(ly.max() - ly.min())
    return (float(np.mean(ranges)) if ranges else math.nan), len(ranges)


def weaker_dependence_than(df, c):
    """log10 y varies less over `weak` (this table, at fixed `fixed`) than over `strong` (the
    table `strong_table`, at the same values of `fixed`): ratio of the mean ranges < tolerance.
    Only the values of `fixed` present in both tables count."""
    tol = f"ratio < {c['tolerance']}"
    path = os.path.join(c.get("_results_dir", "."), c["strong_table"])
    if not os.path.exists(path):
        msg = f"table {c['strong_table']} not produced"
        return INSUFFICIENT, msg, tol, msg
    other = pd.read_csv(path)
    fixed = c["fixed"]
    common = set(df[fixed].unique()) & set(other[fixed].unique())
    weak, nw = _mean_log_range(df[df[fixed].isin(common)], c["y"], c["weak"], fixed)
    strong, ns = _mean_log_range(other[other[fixed].isin(common)], c["y"], c["strong"], fixed)
    if not (np.isfinite(weak) and np.isfinite(strong)) or strong == 0:
        msg = f"no {fixed} with two values of {c['weak']} and of {c['strong']}"
        return INSUFFICIENT, msg, tol, msg
    ratio = weak / strong
    text = (f"log10 {c['y']} ranges {weak:.3g} over {c['weak']}, {strong:.3g} over "
            f"{c['strong']} ({c['strong_table']}); ratio {ratio:.3g}")
    why = (f"ratio {ratio:.3g} is {ratio / c['tolerance']:.2g} x the limit {c['tolerance']:g}; "
           f"means over {nw} and {ns} values of {fixed}")
    return (HOLDS if ratio < c["tolerance"] else FAILS), text, tol, why


def _resolved_decades(g, ns):
    """Decades between the branch's largest eta and its smallest, each moved ns errors toward
    the other (what the errors cannot take away); 0 when they overlap."""
    eta = g["eta"].to_numpy(dtype=float)
    err = g["eta_err"].to_numpy(dtype=float) if "eta_err" in g else np.zeros_like(eta)
    err = np.where(np.isfinite(err), err, 0.0)
    hi = float(np.max(eta - ns * err))
    lo = float(np.min(eta + ns * err))
    return math.log10(hi / lo) if hi > lo > 0 else 0.0


def branch_span_decades(df, c):
    """On the branch Gamma >= Gamma_m of each (A, p) curve (dem_analysis.fluid_branch), eta
    spans at least `decades` decades beyond n_sigma errors; the claim holds when at least
    min_fraction of the curves with min_points branch points do."""
    need, ns = float(c["decades"]), float(c.get("n_sigma", 2.0))
    frac_need = float(c.get("min_fraction", 1.0))
    tol = f">= {need:g} decades in >= {frac_need:.0%} of the branches"
    branch = fluid_branch(df, eta_min_table(df))
    spans = []
    for (a, p), g in branch.groupby(["A_m", "p_Pa"], sort=True):
        if len(g) >= c.get("min_points", 3) and (g["eta"] > 0).all():
            spans.append(((a, p), _resolved_decades(g, ns),
                          math.log10(g["eta"].max() / g["eta"].min())))
    if not spans:
        msg = f"no branch with {c.get('min_points', 3)} points"
        return INSUFFICIENT, msg, tol, msg
    wide = [s for s in spans if s[1] >= need]
    frac = len(wide) / len(spans)
    text = (f"{len(wide)} of {len(spans)} branches span >= {need:g} decades; resolved spans "
            + ", ".join(f"{s[1]:.2g} ({s[2]:.2g} raw)" for s in spans))
    (a, p), res, raw = min(spans, key=lambda s: s[1])
    why = (f"{frac:.0%} of the branches (needed {frac_need:.0%}); narrowest at A = {a:.3g} m, "
           f"p = {p:g} Pa: {res:.2g} decades beyond {ns:g} s.e. ({raw:.2g} raw)")
    return (HOLDS if frac >= frac_need else FAILS), text, tol, why


CHECKS = {f.__name__: f for f in (
    min_location_above, smallest_x_value_near, threshold_grows, collapse_spread_below,
    collapse_better, interior_maximum, monotonic, weaker_dependence, value_in_range,
    power_law_both_fits, best_collapse_exponent, weaker_dependence_than, branch_span_decades)}


def evaluate(claims, results_dir):
    rows = []
    for c in claims:
        path = os.path.join(results_dir, c["table"])
        if not os.path.exists(path):
            verdict, measured, tol = INSUFFICIENT, f"table {c['table']} not produced", "-"
            why = f"the scale produced no {c['table']}"
        else:
            df = pd.read_csv(path)
            verdict, measured, tol, why = CHECKS[c["check"]](df, dict(c, _results_dir=results_dir))
        rows.append(dict(claim=c["id"], text=c["text"], measured=measured, tolerance=tol,
                         verdict=verdict, explanation=why))
    return pd.DataFrame(rows)
