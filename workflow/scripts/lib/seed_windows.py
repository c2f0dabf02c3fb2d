"""The seed-window study (issue 21, item 5; rules/seed_windows.smk, scripts/seed_windows_tables.py,
reference/seed_windows/README.md): paper-scale DEM runs at the seed's windows (t0 = 13 s,
T = 33 s), 3 packing seeds per point, with and without the vane, at the points of the config's
`seed_windows` section:

  parts.convergence  the convergence study extended to Gamma < 1 and p != 92 Pa: points [A m,
                     f Hz, p Pa];
  parts.fig4d        the Figure 4(d) set: amplitudes_m x frequencies_Hz x pressures_Pa.

A point that two parts name is one point (its runs are made once; its `parts` says both). The run
files are the ones rules/dem.smk makes (`{root}/dem/runs/<variant>/p<p>_s<seed>/A<A>um_f<f>Hz.h5`,
root = the scale's results/<scale>, or `seed_windows.runs_root`), so on a cluster the target
makes them; with `complete_only` the rule lists only the runs that are complete now (is_complete),
so a partial table can be made while the study runs.

Pure functions here (tests/workflow/test_seed_windows.py): the runs of the section, which are
complete, the long tables (one row per run or point and quantity), the seeds' normalised
deviations and their rms (stats.seed_spread_rms), the claims this set can decide."""
import math
import os

import h5py
import numpy as np
import pandas as pd

from .points import dem_num
from .runfile import check_digest
from .stats import combine_seeds, seed_spread_rms

# Quantities of the long tables, in this order (dem_summarize.py's columns, docs/statistics.md).
QUANTITIES = ["omega_deg_s", "K", "Kbar", "eta", "lid_z", "w_drive", "w_d", "K_container"]
# The quantities pooled into the overall rms: one per series. Kbar is K's series scaled (the
# same z) and eta is <Omega>'s propagated (the same z to first order); counting them again would
# count the same deviations twice.
POOLED = ["omega_deg_s", "K", "K_container", "lid_z", "w_drive", "w_d"]
LONG_COLUMNS = ["point", "A_um", "f_Hz", "p_Pa", "variant", "seed", "quantity", "value", "stderr"]
SPREAD_RANGE = (0.6, 1.6)   # issue 21's criterion on the rms of the normalised deviations
# Files beside a run that say a job is still writing it (vibro's lock and spool, its checkpoint).
UNFINISHED = (".ckpt", ".lock", ".spool")


def point_name(a_um, f, p):
    """The name of a point in the tables: A26um_f400Hz_p924Pa."""
    return f"A{a_um}um_f{f}Hz_p{p}Pa"


def part_points(part):
    """(A um text, f Hz text, p Pa text) of one part of the section: its `points` ([A m, f Hz,
    p Pa] each) and its grid (amplitudes_m x frequencies_Hz x pressures_Pa)."""
    pts = [(dem_num(a * 1e6), dem_num(f), dem_num(p)) for a, f, p in part.get("points", [])]
    pts += [(dem_num(a * 1e6), dem_num(f), dem_num(p)) for a in part.get("amplitudes_m", [])
            for f in part.get("frequencies_Hz", []) for p in part.get("pressures_Pa", [])]
    return pts


def study_runs(section):
    """Every distinct run of the section, sorted: dicts with variant, A, f, p (texts, as in
    lib.points), seed, point (point_name) and parts (the parts naming the point, joined by +)."""
    parts = {}
    for name in sorted(section.get("parts", {})):
        for pt in part_points(section["parts"][name]):
            parts.setdefault(pt, []).append(name)
    runs = []
    for (a, f, p), names in parts.items():
        for variant in section.get("variants", ["vane", "novane"]):
            for seed in range(1, int(section.get("seeds", 3)) + 1):
                runs.append(dict(variant=variant, A=a, f=f, p=p, seed=seed,
                                 point=point_name(a, f, p), parts="+".join(names)))
    return sorted(runs, key=lambda r: (float(r["A"]), float(r["p"]), float(r["f"]),
                                       r["variant"], r["seed"]))


def listed_runs(section):
    """Runs as the parts list them, overlaps counted twice (the issue's count: 24 + 96)."""
    per_point = len(section.get("variants", ["vane", "novane"])) * int(section.get("seeds", 3))
    return sum(len(part_points(p)) for p in section.get("parts", {}).values()) * per_point


def run_file(root, run, ext="h5"):
    """The run's file as rules/dem.smk names it (common.smk's dem_run_file, root = RES)."""
    return (f"{root}/dem/runs/{run['variant']}/p{run['p']}_s{run['seed']}/"
            f"A{run['A']}um_f{run['f']}Hz.{ext}")


def is_complete(path):
    """A run is complete when vibro wrote RUN.h5 and its digest RUN.h5.sha256 and no job is
    writing it any more (no RUN.h5.ckpt, .lock or .spool beside it)."""
    return (os.path.isfile(path) and os.path.isfile(f"{path}.sha256")
            and not any(os.path.exists(path + s) for s in UNFINISHED))


def flag(value):
    """A boolean config switch, also as --config's text ("true", "false")."""
    return str(value).lower() == "true"


def section_runs(section, root, complete_only=None):
    """The runs the target reads, each with its `path`: every run of the section, or, with
    complete_only (default: the section's `complete_only`), those complete now."""
    only = flag(section.get("complete_only", False)) if complete_only is None else complete_only
    out = []
    for run in study_runs(section):
        path = run_file(root, run)
        if not only or is_complete(path):
            out.append(dict(run, path=path))
    return out


def target_runs(section, root, scale_root):
    """The runs the target `seed_windows` reads (section_runs), refusing what cannot work:
    no section, runs read from another results folder (root != scale_root, whose runs this
    workflow never makes) without complete_only, or no run complete yet."""
    if not section:
        raise ValueError("the config has no seed_windows section (workflow/config/paper.yaml "
                         "has one: --configfile workflow/config/paper.yaml)")
    only = flag(section.get("complete_only", False))
    if root != scale_root and not only:
        raise ValueError(f"seed_windows.runs_root = {root} is not this scale's results "
                         f"({scale_root}): its runs are not made here, so set "
                         "seed_windows.complete_only too")
    runs = section_runs(section, root, only)
    if not runs:
        raise ValueError(f"seed_windows.complete_only: no run of the study is complete under "
                         f"{root}/dem/runs yet")
    return runs


def run_arg(run):
    """One command-line item of seed_windows_tables.py: PARTS:VARIANT:A:F:P:SEED:PATH."""
    return ":".join([run["parts"], run["variant"], run["A"], run["f"], run["p"],
                     str(run["seed"]), run["path"]])


def parse_run_arg(item):
    parts, variant, a, f, p, seed, path = item.split(":", 6)
    return dict(parts=parts, variant=variant, A=a, f=f, p=p, seed=int(seed), path=path,
                point=point_name(a, f, p))


def _finite(x):
    return x is not None and isinstance(x, (int, float, np.floating)) and math.isfinite(x)


def long_table(wide, keys, extra=()):
    """A long table from a wide one (dem_summarize's columns: <q>, <q>_err, ...): one row per
    row of `wide` and quantity of QUANTITIES it has with a finite value, LONG_COLUMNS first.
    `extra` maps long column -> wide suffix (e.g. ("stderr_block", "_err_block"))."""
    rows = []
    for _, r in wide.iterrows():
        for q in QUANTITIES:
            if q not in r or not _finite(r[q]):
                continue
            row = {k: r[k] for k in keys}
            row.update(quantity=q, value=float(r[q]), stderr=float(r.get(q + "_err", math.nan)))
            for col, suffix in extra:
                row[col] = float(r.get(q + suffix, math.nan))
            rows.append(row)
    cols = [c for c in LONG_COLUMNS if c in keys or c in ("quantity", "value", "stderr")]
    out = pd.DataFrame(rows, columns=cols + [c for c in keys if c not in cols]
                       + [c for c, _ in extra])
    return out


def seed_deviations(runs):
    """Per run and quantity of a long runs table: the point's weighted mean over its seeds
    (stats.combine_seeds) and the run's normalised deviation z = (x - mean) / stderr, for the
    points with two seeds or more with finite errors."""
    rows = []
    for (point, variant, q), g in runs.groupby(["point", "variant", "quantity"], sort=True):
        ok = g[np.isfinite(g["value"]) & np.isfinite(g["stderr"]) & (g["stderr"] > 0)]
        if len(ok) < 2:
            continue
        mean = combine_seeds(ok["value"], ok["stderr"])[0]
        for r in ok.itertuples():
            rows.append(dict(point=point, A_um=r.A_um, f_Hz=r.f_Hz, p_Pa=r.p_Pa,
                             variant=variant, seed=r.seed, quantity=q, value=r.value,
                             stderr=r.stderr, mean=mean, z=(r.value - mean) / r.stderr,
                             n_seeds=len(ok)))
    return pd.DataFrame(rows, columns=["point", "A_um", "f_Hz", "p_Pa", "variant", "seed",
                                       "quantity", "value", "stderr", "mean", "z", "n_seeds"])


def _rms_row(scope, runs):
    groups = [(g["value"].to_numpy(), g["stderr"].to_numpy())
              for _, g in runs.groupby(["point", "variant", "quantity"], sort=True)]
    rms, dof = seed_spread_rms(groups)
    dev = seed_deviations(runs)
    n = len(dev)
    per_seed = math.sqrt(float((dev["z"] ** 2).sum()) / n) if n else math.nan
    expected_per_seed = math.sqrt(dof / n) if n else math.nan
    lo, hi = SPREAD_RANGE
    return dict(scope=scope, rms=rms, dof=dof,
                n_points=int(dev.groupby(["point", "variant", "quantity"]).ngroups) if n else 0,
                n_runs=n, rms_scatter=(1 / math.sqrt(2 * dof)) if dof else math.nan,
                rms_per_seed=per_seed, expected_rms_per_seed=expected_per_seed,
                within_0p6_1p6=bool(lo <= rms <= hi) if math.isfinite(rms) else False)


def spread_summary(runs, pooled=POOLED):
    """The rms of the normalised deviations (stats.seed_spread_rms: sum z^2 over the sum of
    n - 1, 1 when the in-run errors are right) per quantity and over the pooled quantities
    (`all`); with dof, its own expected scatter 1/sqrt(2 dof), and the rms per seed
    sqrt(sum z^2 / n_runs) with its expectation sqrt(dof / n_runs) (sqrt(2/3) for 3 seeds)."""
    rows = [_rms_row(q, g) for q, g in runs.groupby("quantity", sort=False)
            if q in QUANTITIES]
    rows.sort(key=lambda r: QUANTITIES.index(r["scope"]))
    rows.append(_rms_row("all", runs[runs["quantity"].isin(pooled)]))
    return pd.DataFrame(rows)


def spread_by_pressure(runs, pooled=POOLED):
    """spread_summary over each pressure's points alone, with their p_Pa. The check is read per
    pressure because its premise differs between them: under the 924 Pa lid a bed keeps its
    packing's state through the whole window (reference/seed_windows/README.md, "The packings'
    memory"), so there the seeds' spread holds the packings' differences, which no in-run
    error can see, while at 31 Pa the bed rearranges within the window."""
    parts = [spread_summary(g, pooled).assign(p_Pa=p)
             for p, g in runs.groupby("p_Pa", sort=True)]
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


# The claims of reference/claims.yaml this set decides, by the table each reads: the vane points
# of the Figure 4(d) set are a fig4_eta_pressure table (two pressures at each (A, f), four
# frequencies on each (A, p) curve) and their eta ~ Kbar^alpha fit an eta_K_fit row. Every other
# claim: the reason it is not computable from the seed-window set.
COMPUTABLE_TABLES = ("tables/fig4_eta_pressure.csv", "tables/eta_K_fit.csv")
NOT_COMPUTABLE = {
    "dem_eta_falls_with_amplitude": "it reads Figure 3's vane runs at p = 92 Pa "
                                    "(tables/fig3_eta_gamma.csv); the set's two points at 92 Pa "
                                    "have different f",
    "dem_eta_power_law_in_K": "it fits Figure 3's (A, f) points at p = 92 Pa (eta with the vane, "
                              "K without); the set has two such points, the rule needs 4",
    "dem_eta_min_collapse_a2_over_p": "the eta_min(A) curves of p = 31 and 924 Pa over two "
                                      "amplitudes do not overlap in A/p or A^2/p",
    "dem_K_interior_maximum_in_f": "it reads Figure 1's f grid at p = 92 Pa "
                                   "(tables/fig1_K_map.csv), not in the set",
    "dem_K_grows_with_amplitude": "it reads Figure 1's grid at p = 92 Pa "
                                  "(tables/fig1_K_map.csv), not in the set",
    "dem_K_weak_in_pressure": "its reference, the variation over f, is Figure 1's at p = 92 Pa "
                              "(tables/fig1_K_map.csv), not in the set",
}
NOT_COMPUTABLE_TEXT = "not computable from the seed-window set"


def not_computable_reason(claim):
    """None when the set decides `claim` (a dict of reference/claims.yaml), else why not."""
    if claim["id"] in NOT_COMPUTABLE:
        return NOT_COMPUTABLE[claim["id"]]
    if claim["table"] in COMPUTABLE_TABLES:
        return None
    if claim["table"].startswith("twoblock/"):
        return "a two-block model claim"
    if "fig6" in claim["table"]:
        return "the wall-power runs (no lid, no vane) are not in the set"
    return f"its table {claim['table']} is not made from the set"


def read_provenance(path):
    """The /provenance attributes of a run file (git_describe, dirty, threads, start_time_utc,
    resumed_from_step, ...) as text or numbers; {} for a run without them. runfile.py has no
    reader for this group; the digest is checked through it first."""
    check_digest(path)
    with h5py.File(path, "r") as f:
        if "provenance" not in f:
            return {}
        return {k: (v.decode() if isinstance(v, bytes) else v)
                for k, v in f["provenance"].attrs.items()}


def read_benchmark(path):
    """Snakemake's benchmark file of a job (s, cpu_time, ...: its one row), or {} if absent."""
    if not os.path.isfile(path):
        return {}
    t = pd.read_csv(path, sep="\t")
    return {} if t.empty else {k: t[k].iloc[0] for k in t.columns}
