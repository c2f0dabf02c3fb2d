"""The sensitivity study (issue 21.4; workflow/config/sensitivity.yaml, rules/sensitivity.smk,
reference/sensitivity/README.md): one workflow config per variant, and the table of what each
variant gives (pure functions; tests/workflow/test_sensitivity.py tests them).

A variant is a bed state (the packing's preparation, dem.pack_overrides) and the height of the
vane blade's centre (scene.blade.center_z, in the packing and in every run: a packing is only
valid in the geometry it was prepared in). Its config is the `base` scale config (quick.yaml)
with its own scale name, results folder, studies, pack_overrides and overrides, so its jobs are
the workflow's jobs of that config (make_dem_config.py --scale).

Per variant the table gives the seed's Figure 4(d) exponent alpha of eta ~ Kbar^alpha on the
branch Gamma >= Gamma_m of every (A, p) curve, fitted as the claims fit it
(lib/dem_analysis.py: eta_min_table, fluid_branch, fit_row; weighted and unweighted), the ratio
eta(p_hi) / eta(p_lo) at every (A, f), their geometric mean and the ratio of the pooled
angular velocities (mean <Omega> over the (A, f) at each pressure), K at the no-vane study's
points, and the verdicts of the seed's claims that the variant's own tables test.
"""
import copy
import math

import numpy as np
import pandas as pd

from .claims import CHECKS, INSUFFICIENT
from .dem_analysis import eta_min_table, fit_row, fluid_branch

# The blade's shape where the base config does not set it (src/config/dem_config.hpp,
# RheometerSpec; docs/model.md, "Vane"): 4 spheres high at 1.5 radii, the grain radius.
BLADE_DEFAULTS = {"high": 4, "radius": 0.002}

# The workflow's six studies (workflow/schemas/config.schema.yaml asks for each): the two the
# study measures and, for the other four, the runs they repeat.
MEASURED = ("fig4_eta_pressure", "fig5_K_pressure")


def blade_half_height(base_vibro_cfg):
    """From the blade's centre to its top [m]: (high - 1) / 2 spacings plus a sphere radius."""
    blade = dict(BLADE_DEFAULTS)
    scene = base_vibro_cfg.get("scene", {})
    blade["radius"] = scene.get("radius", blade["radius"])
    blade.update(scene.get("blade", {}))
    spacing = blade.get("spacing", 1.5 * blade["radius"])
    return 0.5 * (int(blade["high"]) - 1) * float(spacing) + float(blade["radius"])


def blade_center_z(variant, half_height, reference_bed_top=None):
    """The blade's centre [m]: `blade_center_z`, or `blade_top_below_bed_top.m` under the
    reference packing's bed top (the top of its highest grain)."""
    if "blade_center_z" in variant:
        return float(variant["blade_center_z"])
    spec = variant["blade_top_below_bed_top"]
    if reference_bed_top is None:
        raise ValueError("blade_top_below_bed_top needs the reference packing's bed top")
    return round(float(reference_bed_top) - float(spec["m"]) - half_height, 6)


def filled_studies(studies):
    """The six studies of a workflow config from the two measured ones: fig1_K_map and
    fig3_K_gamma repeat the no-vane set, fig3_eta_gamma the vane set at its first pressure,
    fig6_wall_power the no-vane set's points without lid and vane (never made by the target)."""
    eta, k = studies["fig4_eta_pressure"], studies["fig5_K_pressure"]
    out = {
        "fig1_K_map": copy.deepcopy(k),
        "fig3_eta_gamma": dict(copy.deepcopy(eta), pressures_Pa=[eta["pressures_Pa"][0]]),
        "fig3_K_gamma": copy.deepcopy(k),
        "fig4_eta_pressure": copy.deepcopy(eta),
        "fig5_K_pressure": copy.deepcopy(k),
        "fig6_wall_power": dict(copy.deepcopy(k), variant="wallpower"),
    }
    return out


def variant_config(study, name, base_cfg, center_z):
    """The workflow config of variant `name`: the base scale config (quick.yaml, a dict) with
    scale = name, results = RESULTS/SCALE of the study, the study's vibro and threads, its
    studies, the bed's pack_overrides plus the blade's centre, and the blade's centre in every
    run (dem.overrides)."""
    v = study["variants"][name]
    cfg = copy.deepcopy(base_cfg)
    cfg["scale"] = name
    cfg["results"] = f"{study['results']}/{study['scale']}"
    cfg["vibro"] = study["vibro"]
    dem = cfg["dem"]
    dem["threads"] = study["threads"]
    dem["studies"] = filled_studies(study["studies"])
    dem["pack_overrides"] = {**copy.deepcopy(study["beds"][v["bed"]]),
                             "scene.blade.center_z": center_z}
    dem["overrides"] = {**dem.get("overrides", {}), "scene.blade.center_z": center_z}
    # The snapshot point must be a point of the grids (Figure 2 of the variant): the vane set's
    # first point.
    eta = study["studies"]["fig4_eta_pressure"]
    dem["snapshot"] = {"variant": "vane", "amplitude_m": eta["amplitudes_m"][0],
                       "frequency_Hz": eta["frequencies_Hz"][0],
                       "pressure_Pa": eta["pressures_Pa"][0]}
    return cfg


def variant_results(study, name):
    """results/<scale>/ of the variant's config: RESULTS/SCALE/NAME."""
    return f"{study['results']}/{study['scale']}/{name}"


# ----------------------------------------------------------------------------- the table

def alpha_kbar(df):
    """The Figure 4(d) fit of a mean table (dem_summarize's fig4_eta_pressure.csv): Gamma_m per
    (A, p), the branch Gamma >= Gamma_m, eta ~ Kbar^alpha weighted and unweighted (the claims'
    fit_row). Returns (fit row, minima rows, branch)."""
    minima = eta_min_table(df)
    branch = fluid_branch(df, minima)
    row = fit_row("Kbar", branch["Kbar"], branch["eta"], branch["eta_err"],
                  "Gamma >= Gamma_m of each (A, p)")
    return row, minima, branch


def ratio_with_error(hi, hi_err, lo, lo_err):
    """hi / lo with the first-order error of independent hi and lo."""
    r = hi / lo
    return r, abs(r) * math.hypot(hi_err / hi, lo_err / lo)


def pressure_ratios(df, p_lo, p_hi):
    """eta(p_hi) / eta(p_lo) at every (A, f) both pressures have: rows of A_m, f_Hz, ratio,
    ratio_err."""
    key = ["A_m", "f_Hz"]
    lo = df[np.isclose(df["p_Pa"], p_lo)].set_index(key)
    hi = df[np.isclose(df["p_Pa"], p_hi)].set_index(key)
    rows = []
    for k in sorted(set(lo.index) & set(hi.index)):
        r, e = ratio_with_error(hi.loc[k, "eta"], hi.loc[k, "eta_err"], lo.loc[k, "eta"],
                                lo.loc[k, "eta_err"])
        rows.append({"A_m": float(k[0]), "f_Hz": float(k[1]), "ratio": float(r),
                     "ratio_err": float(e)})
    return rows


def pooled_ratio(df, p_lo, p_hi, torque_sign=1.0):
    """eta(p_hi) / eta(p_lo) of the pooled angular velocity: the mean over the (A, f) both
    pressures have of <Omega> (signed: the torque turns the vane forwards) at p_lo over that at
    p_hi, i.e. torque / mean <Omega> at each pressure. Where the vane nearly stops at p_hi, a
    point's own ratio is unbounded (eta = T / |<Omega>| with <Omega> within its error of 0); the
    pooled ratio stays defined as long as the mean <Omega> at p_hi is. Returns (ratio, error,
    mean Omega at p_lo, its error, at p_hi, its error)."""
    key = ["A_m", "f_Hz"]
    lo = df[np.isclose(df["p_Pa"], p_lo)].set_index(key)
    hi = df[np.isclose(df["p_Pa"], p_hi)].set_index(key)
    both = sorted(set(lo.index) & set(hi.index))
    if not both:
        return (math.nan,) * 6
    n = len(both)
    w_lo = torque_sign * float(lo.loc[both, "omega_deg_s"].sum()) / n
    w_hi = torque_sign * float(hi.loc[both, "omega_deg_s"].sum()) / n
    e_lo = float(np.sqrt((lo.loc[both, "omega_deg_s_err"] ** 2).sum())) / n
    e_hi = float(np.sqrt((hi.loc[both, "omega_deg_s_err"] ** 2).sum())) / n
    r, e = ratio_with_error(w_lo, e_lo, w_hi, e_hi)
    return r, e, w_lo, e_lo, w_hi, e_hi


def geometric_mean(values, errors):
    """exp(mean log x) of independent values, with the error propagated through the logs."""
    x = np.asarray(values, dtype=float)
    e = np.asarray(errors, dtype=float)
    ok = np.isfinite(x) & (x > 0) & np.isfinite(e)
    if not ok.any():
        return math.nan, math.nan
    g = float(np.exp(np.mean(np.log(x[ok]))))
    return g, g * float(np.sqrt(np.sum((e[ok] / x[ok]) ** 2))) / int(ok.sum())


def against_baseline(df, base, column):
    """Geometric mean over the (A, f, p) both tables have of column(df) / column(base), with
    its error (the two runs of a point are independent: different packings)."""
    key = ["A_m", "f_Hz", "p_Pa"]
    m = df[key + [column, f"{column}_err"]].merge(base[key + [column, f"{column}_err"]], on=key,
                                                  suffixes=("", "_base"))
    if m.empty:
        return math.nan, math.nan
    r = m[column] / m[f"{column}_base"]
    e = r.abs() * np.hypot(m[f"{column}_err"] / m[column],
                           m[f"{column}_err_base"] / m[f"{column}_base"])
    return geometric_mean(r, e)


def point_label(a_m, f_hz):
    return f"A{a_m * 1e6:g}um_f{f_hz:g}Hz"


def variant_row(name, eta_df, k_df, p_lo, p_hi, extra=None):
    """One row of table.csv: the variant, its alpha (weighted and unweighted, with errors), the
    ratio eta(p_hi)/eta(p_lo) at each (A, f) and their geometric mean, K (with its error) at each
    point of the no-vane table k_df (None: not measured)."""
    fit, minima, branch = alpha_kbar(eta_df)
    row = {"variant": name, **(extra or {}),
           "alpha_Kbar": fit["alpha"], "alpha_Kbar_err": fit["alpha_err"],
           "alpha_Kbar_unweighted": fit["alpha_unweighted"],
           "alpha_Kbar_unweighted_err": fit["alpha_unweighted_err"],
           "alpha_Kbar_n_points": fit["n_points"],
           "Gamma_m_at_edge": int(sum(bool(m["at_edge"]) for m in minima))}
    ratios = pressure_ratios(eta_df, p_lo, p_hi)
    tag = f"eta{p_hi:g}_over_eta{p_lo:g}"
    for r in ratios:
        row[f"{tag}_{point_label(r['A_m'], r['f_Hz'])}"] = r["ratio"]
        row[f"{tag}_{point_label(r['A_m'], r['f_Hz'])}_err"] = r["ratio_err"]
    g, ge = geometric_mean([r["ratio"] for r in ratios], [r["ratio_err"] for r in ratios])
    row[f"{tag}_geomean"], row[f"{tag}_geomean_err"] = g, ge
    r, re_, w_lo, e_lo, w_hi, e_hi = pooled_ratio(eta_df, p_lo, p_hi)
    row[f"{tag}_pooled"], row[f"{tag}_pooled_err"] = r, re_
    row[f"omega_mean_p{p_lo:g}"], row[f"omega_mean_p{p_lo:g}_err"] = w_lo, e_lo
    row[f"omega_mean_p{p_hi:g}"], row[f"omega_mean_p{p_hi:g}_err"] = w_hi, e_hi
    if k_df is not None:
        for r in k_df.sort_values(["A_m", "f_Hz", "p_Pa"]).itertuples():
            lab = f"K_p{r.p_Pa:g}_{point_label(r.A_m, r.f_Hz)}"
            row[lab], row[lab + "_err"] = float(r.K), float(r.K_err)
    return row


# ----------------------------------------------------------------------------- the claims

# The claims of reference/claims.yaml that a variant's own tables test, and which of them stands
# for the claim's table: the Kbar fit of the vane set for tables/eta_K_fit.csv (row Kbar), the
# vane set itself for tables/fig4_eta_pressure.csv, and the no-vane set for
# tables/fig1_K_map.csv (the variant's config gives fig1_K_map the no-vane set's runs:
# filled_studies). Left out: the claims that need a grid or a table the study does not make, and
# two its grid cannot decide: dem_eta_minimum_beyond_gamma_1 (the grid starts at Gamma 1.05, so
# every interior minimum lies beyond 1) and dem_K_interior_maximum_in_f (three frequencies from
# 100 Hz: 58 um has its maximum at 100 Hz on the quick scale's grid, this grid's edge).
STUDY_CLAIMS = {
    "dem_eta_power_law_in_Kbar": "fit",
    "dem_eta_rises_with_pressure": "eta",
    "dem_K_grows_with_amplitude": "K",
}


def claim_column(claim_id):
    """The table's column of a claim's verdict: claim_alpha_Kbar for the power law in Kbar (the
    name the depth part committed), else claim_ and the id without its dem_ prefix."""
    if claim_id == "dem_eta_power_law_in_Kbar":
        return "claim_alpha_Kbar"
    return "claim_" + claim_id.removeprefix("dem_")


def fit_table(row):
    """The Kbar fit of a variant row as lib/claims.power_law_both_fits reads eta_K_fit.csv."""
    return pd.DataFrame([{"variable": "Kbar", "n_points": row["alpha_Kbar_n_points"],
                          "alpha": row["alpha_Kbar"], "alpha_err": row["alpha_Kbar_err"],
                          "alpha_unweighted": row["alpha_Kbar_unweighted"],
                          "alpha_unweighted_err": row["alpha_Kbar_unweighted_err"]}])


def claim_verdicts(claims, fit, eta_df, k_df):
    """The verdict and the measured text of each STUDY_CLAIMS claim (claims: the list of
    reference/claims.yaml) on a variant's tables: fit (fit_table), eta_df (its vane set's mean
    table), k_df (its no-vane set's, or None). A claim the variant cannot test (no such table,
    or the claim missing from the file) is "insufficient data"."""
    by_id = {c["id"]: c for c in claims}
    tables = {"fit": fit, "eta": eta_df, "K": k_df}
    out = {}
    for cid, which in STUDY_CLAIMS.items():
        col, df, c = claim_column(cid), tables[which], by_id.get(cid)
        if c is None:
            verdict, measured = INSUFFICIENT, f"no claim {cid} in the claims file"
        elif df is None:
            verdict, measured = INSUFFICIENT, "not measured for this variant"
        else:
            verdict, measured, _, _ = CHECKS[c["check"]](df, dict(c))
        out[col], out[f"{col}_measured"] = verdict, measured
    return out
