"""The table of the sensitivity study (issue 21.4; rules/sensitivity.smk, lib/sensitivity.py).

  sensitivity_analysis.py --variant NAME DIR K_DIR [--variant ...] --baseline NAME
                          --out TABLE.csv --points-out POINTS.csv

DIR is the variant's results/<scale>/ (results/sensitivity/NAME): its scale.yaml, its tables
tables/fig4_eta_pressure.csv (vane runs, the Figure 4(d) set) and the vane packings'
sidecars dem/packings/vane_p<p>_s1.csv.geometry.yaml; K_DIR holds tables/fig5_K_pressure.csv
(the runs without the vane; the variant's own DIR, or another variant's whose bed it shares).

TABLE.csv, one row per variant: the bed and the blade (centre, top), the vane packings' solid
fraction and bed top at the lowest and highest pressure, alpha of eta ~ Kbar^alpha on the branch
Gamma >= Gamma_m of each (A, p) curve, weighted by eta's relative errors and unweighted, each
with its residual-scaled error (the claims' fit, lib/dem_analysis.fit_row), the number of
branch points and of curves whose minimum lies on the grid's edge, eta(p_hi)/eta(p_lo) at each
(A, f) with its error and their geometric mean, and K without the vane at each (A, f, p) of the
no-vane table; `*_vs_baseline_se` columns give alpha's difference from the baseline's in
combined standard errors, and `eta_vs_baseline_p<p>_geomean` (`K_...`) the geometric mean over
the vane runs' (A, f) at pressure p of the variant's eta (K) over the baseline's. The
no-vane packing's solid fraction, bed top and lid height (bed_height: the lid's underside) come
with each no-vane pressure. `claim_*` (with `claim_*_measured`, the check's numbers) are the
verdicts of the seed's claims that the variant's tables test (lib/sensitivity.STUDY_CLAIMS, the
rules of reference/claims.yaml): `claim_alpha_Kbar` of dem_eta_power_law_in_Kbar (alpha in
[-2, -1.5], both fits within 2 s.e.) on the variant's fit, `claim_eta_rises_with_pressure` on
its vane table and `claim_K_grows_with_amplitude` on its no-vane table (the variant's
fig1_K_map).
POINTS.csv: every mean-table row of every variant (vane and no-vane), with `on_branch`.
Errors are the tables' `_err` columns: the autocorrelation errors of docs/statistics.md.
"""
import argparse
import math
from pathlib import Path

import pandas as pd
import yaml

from lib.sensitivity import (against_baseline, alpha_kbar, blade_half_height, claim_verdicts,
                             fit_table, variant_row)
from lib.wfio import write_csv_atomic


def read_variant(name, root, k_root):
    root, k_root = Path(root), Path(k_root)
    scale = yaml.safe_load((root / "scale.yaml").read_text())
    eta = pd.read_csv(root / "tables" / "fig4_eta_pressure.csv")
    k_file = k_root / "tables" / "fig5_K_pressure.csv"
    k = pd.read_csv(k_file) if k_file.is_file() else None
    p_lo, p_hi = float(eta["p_Pa"].min()), float(eta["p_Pa"].max())
    center = float(scale["dem"]["overrides"]["scene.blade.center_z"])
    half = blade_half_height(yaml.safe_load(Path(scale["dem"]["base"]).read_text()))
    extra = {"bed": describe_bed(scale["dem"]["pack_overrides"]), "blade_center_z_m": center,
             "blade_top_m": center + half, "K_from": k_root.name}
    for p, tag in ((p_lo, "lo"), (p_hi, "hi")):
        side = root / "dem" / "packings" / f"vane_p{p:g}_s1.csv.geometry.yaml"
        rec = yaml.safe_load(side.read_text())["packing"]
        extra[f"solid_fraction_p{p:g}"] = float(rec["solid_fraction"])
        extra[f"bed_top_m_p{p:g}"] = float(rec["bed_top"])
        extra[f"bed_height_m_p{p:g}"] = float(rec["bed_height"])
    for p in (sorted(set(k["p_Pa"])) if k is not None else []):
        side = k_root / "dem" / "packings" / f"novane_p{p:g}_s1.csv.geometry.yaml"
        if side.is_file():
            rec = yaml.safe_load(side.read_text())["packing"]
            extra[f"solid_fraction_novane_p{p:g}"] = float(rec["solid_fraction"])
            extra[f"bed_top_m_novane_p{p:g}"] = float(rec["bed_top"])
            extra[f"bed_height_m_novane_p{p:g}"] = float(rec["bed_height"])
    row = variant_row(name, eta, k, p_lo, p_hi, extra)
    _, minima, branch = alpha_kbar(eta)
    pts = eta.assign(variant=name, study="fig4_eta_pressure",
                     on_branch=eta.index.isin(branch.index))
    if k is not None:
        pts = pd.concat([pts, k.assign(variant=name, study="fig5_K_pressure", on_branch=False)],
                        ignore_index=True)
    return row, pts, eta, k


def describe_bed(pack_overrides):
    """The bed's preparation in words, from the variant's dem.pack_overrides."""
    prep = pack_overrides.get("scene.prepare", {})
    ps = pack_overrides.get("scene.prepare.pour_shake", prep.get("pour_shake", {}))
    parts = []
    if prep.get("insertion", {}).get("kind") == "lattice":
        parts.append(f"lattice {prep['insertion']['spacing'] * 1e3:g} mm")
    if ps.get("amplitude", 0) > 0:
        parts.append(f"pour shake {ps['amplitude'] * 1e3:g} mm {ps['frequency']:g} Hz "
                     f"{ps['duration']:g} s taper {ps.get('taper', 0):g} s")
    else:
        parts.append("no pour shake")
    if "compact" in prep and prep["compact"].get("time", 1) == 0:
        parts.append("no compaction")
    return "; ".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--variant", nargs=3, action="append", required=True,
                    metavar=("NAME", "DIR", "K_DIR"))
    ap.add_argument("--baseline", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--points-out", required=True)
    ap.add_argument("--claims", default="reference/claims.yaml")
    a = ap.parse_args()
    rows, points, etas, ks = [], [], {}, {}
    for name, root, k_root in a.variant:
        row, pts, etas[name], ks[name] = read_variant(name, root, k_root)
        rows.append(row)
        points.append(pts)
    if a.baseline in etas:
        base = etas[a.baseline]
        for row in rows:
            df = etas[row["variant"]]
            for p in sorted(set(df["p_Pa"])):
                for col in ("eta", "K"):
                    tag = f"{col}_vs_baseline_p{p:g}_geomean"
                    row[tag], row[f"{tag}_err"] = against_baseline(
                        df[df["p_Pa"] == p], base[base["p_Pa"] == p], col)
    claims = yaml.safe_load(Path(a.claims).read_text())["claims"]
    for row in rows:
        name = row["variant"]
        row.update(claim_verdicts(claims, fit_table(row), etas[name], ks[name]))
    table = pd.DataFrame(rows)
    base = table[table["variant"] == a.baseline]
    if len(base):
        b = base.iloc[0]
        for col in ("alpha_Kbar", "alpha_Kbar_unweighted"):
            table[f"{col}_vs_baseline_se"] = [
                (r[col] - b[col]) / math.hypot(r[f"{col}_err"], b[f"{col}_err"])
                if r["variant"] != a.baseline else 0.0 for _, r in table.iterrows()]
    write_csv_atomic(table, a.out, float_format="%.6g")
    write_csv_atomic(pd.concat(points, ignore_index=True), a.points_out, float_format="%.6g")
    show = [c for c in ("variant", "blade_center_z_m", "solid_fraction_p31", "alpha_Kbar",
                        "alpha_Kbar_err", "alpha_Kbar_unweighted", "alpha_Kbar_unweighted_err",
                        "eta924_over_eta31_geomean", "eta924_over_eta31_geomean_err",
                        "eta924_over_eta31_pooled", "eta924_over_eta31_pooled_err",
                        "claim_alpha_Kbar")
            if c in table]
    print(table[show].to_string(index=False))


if __name__ == "__main__":
    main()
