"""The sensitivity study (issue 21.4; lib/sensitivity.py, make_sensitivity_config.py,
sensitivity_analysis.py, rules/sensitivity.smk): the analysis recovers a known alpha of
eta ~ Kbar^alpha from a synthetic table (only the branch Gamma >= Gamma_m counts), the pressure
ratios and their geometric mean, the verdicts of the seed's claims on synthetic variants with
known answers, the blade placed under a packing's bed top, and each variant's config: valid for
the workflow's schema, and its DEM job configs those of rules/dem.smk."""
import math
import shlex
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

from conftest import REPO, SCRIPTS, SNAKEMAKE
from lib import sensitivity as sens

G = 9.81
ALPHA = -1.7
A_M = (26e-6, 58e-6)
F_HZ = (100, 200, 400, 700, 1000)
P_PA = (31.0, 924.0)


def synthetic_table(noise=0.0, seed=0, ratio=3.0):
    """A mean table as dem_summarize writes it: per (A, p) an eta(Gamma) curve whose minimum
    lies at the second frequency; from there on eta = c Kbar^ALPHA exactly (times lognormal noise),
    before it eta is 20 times what the power law gives (off the law: a fit that kept that point
    would not find ALPHA). eta(924) = ratio * eta(31) at every (A, f)."""
    rng = np.random.default_rng(seed)
    rows = []
    for a in A_M:
        for p in P_PA:
            for i, f in enumerate(F_HZ):
                gamma = (2 * math.pi * f) ** 2 * a / G
                # Kbar falls along the branch; at the high pressure it is lower by
                # ratio^(1/ALPHA), so that eta there is `ratio` times eta at the low one.
                kbar = (0.05 * (a / 26e-6) / (1.0 + 0.02 * gamma)
                        * (ratio ** (1.0 / ALPHA) if p == P_PA[1] else 1.0))
                eta = 2e-5 * kbar ** ALPHA
                if i == 0:
                    eta *= 20.0
                eta *= math.exp(noise * rng.standard_normal())
                rows.append({"variant": "vane", "A_m": a, "f_Hz": float(f), "p_Pa": p,
                             "Gamma": gamma, "eta": eta, "eta_err": eta * (0.03 + 0.01 * i),
                             "Kbar": kbar, "Kbar_err": 0.01 * kbar,
                             "omega_deg_s": 0.006 / eta, "omega_deg_s_err": 0.006 / eta * 0.03,
                             "K": kbar * p * math.pi * 0.002 ** 3, "K_err": 1e-10})
    return pd.DataFrame(rows)


def test_alpha_of_an_exact_power_law_on_the_branch():
    fit, minima, branch = sens.alpha_kbar(synthetic_table())
    assert len(minima) == 4
    assert not any(m["at_edge"] for m in minima)
    # The first frequency of each curve lies before its minimum and is left out.
    assert not (branch["f_Hz"] == F_HZ[0]).any()
    assert fit["n_points"] == len(branch) >= 12
    assert fit["alpha"] == pytest.approx(ALPHA, abs=1e-9)
    assert fit["alpha_unweighted"] == pytest.approx(ALPHA, abs=1e-9)
    assert fit["alpha_err"] < 1e-6 and fit["alpha_unweighted_err"] < 1e-6


def test_alpha_with_noise_lies_within_its_errors():
    fit, _, _ = sens.alpha_kbar(synthetic_table(noise=0.05, seed=3))
    for key in ("alpha", "alpha_unweighted"):
        assert abs(fit[key] - ALPHA) < 3 * fit[f"{key}_err"], fit
        assert 0 < fit[f"{key}_err"] < 0.5


def test_pressure_ratios_and_their_geometric_mean():
    df = synthetic_table(ratio=3.0)
    ratios = sens.pressure_ratios(df, 31.0, 924.0)
    assert len(ratios) == 10
    for r in ratios:
        assert r["ratio"] == pytest.approx(3.0, rel=1e-12)
        i = F_HZ.index(int(r["f_Hz"]))
        rel = 0.03 + 0.01 * i                      # both pressures carry the same relative error
        assert r["ratio_err"] == pytest.approx(3.0 * math.sqrt(2) * rel, rel=1e-9)
    g, ge = sens.geometric_mean([2.0, 8.0], [0.2, 0.8])
    assert g == pytest.approx(4.0)
    assert ge == pytest.approx(4.0 * math.sqrt(0.1 ** 2 + 0.1 ** 2) / 2)
    # The pooled ratio: torque / mean <Omega> at each pressure; a vane that nearly stops at
    # the high pressure (<Omega> = 0.1 +- 1) makes its point's ratio meaningless, not the pool.
    om = pd.DataFrame([{"A_m": 1.0, "f_Hz": float(f), "p_Pa": p, "omega_deg_s": w,
                        "omega_deg_s_err": e}
                       for f, p, w, e in ((1, 31.0, 20.0, 1.0), (1, 924.0, 0.1, 1.0),
                                          (2, 31.0, 40.0, 2.0), (2, 924.0, 9.9, 1.0))])
    r, e, w_lo, e_lo, w_hi, e_hi = sens.pooled_ratio(om, 31.0, 924.0)
    assert (w_lo, w_hi) == pytest.approx((30.0, 5.0))
    assert (e_lo, e_hi) == pytest.approx((math.sqrt(5) / 2, math.sqrt(2) / 2))
    assert r == pytest.approx(6.0)
    assert e == pytest.approx(6.0 * math.hypot(e_lo / 30.0, e_hi / 5.0))
    row = sens.variant_row("v", df.assign(omega_deg_s=0.006 / df["eta"],
                                          omega_deg_s_err=0.006 / df["eta"] * 0.05),
                           None, 31.0, 924.0, {"bed": "x"})
    assert row["eta924_over_eta31_pooled"] == pytest.approx(3.0)
    assert row["eta924_over_eta31_geomean"] == pytest.approx(3.0)
    assert row["eta924_over_eta31_A26um_f400Hz"] == pytest.approx(3.0)
    assert row["alpha_Kbar"] == pytest.approx(ALPHA, abs=1e-9)
    assert row["bed"] == "x"


def test_the_analysis_script_on_a_synthetic_variant(tmp_path):
    """sensitivity_analysis.py end to end on a variant folder laid out as the workflow lays it."""
    root = tmp_path / "results" / "sensitivity" / "v1"
    (root / "tables").mkdir(parents=True)
    (root / "dem" / "packings").mkdir(parents=True)
    synthetic_table().to_csv(root / "tables" / "fig4_eta_pressure.csv", index=False)
    k = pd.DataFrame([{"variant": "novane", "A_m": a, "f_Hz": float(f), "p_Pa": 92.0,
                       "K": 1e-8 * f / 100, "K_err": 1e-10} for a in A_M for f in (100, 400)])
    k.to_csv(root / "tables" / "fig5_K_pressure.csv", index=False)
    for p in (31, 924):
        (root / "dem" / "packings" / f"vane_p{p}_s1.csv.geometry.yaml").write_text(yaml.safe_dump(
            {"packing": {"solid_fraction": 0.57, "bed_top": 0.0329, "bed_height": 0.0327}}))
    (root / "dem" / "packings" / "novane_p92_s1.csv.geometry.yaml").write_text(yaml.safe_dump(
        {"packing": {"solid_fraction": 0.55, "bed_top": 0.0336, "bed_height": 0.0334}}))
    scale = {"scale": "v1", "dem": {"base": "workflow/config/dem/rheometer.yaml",
                                    "overrides": {"scene.blade.center_z": 0.02},
                                    "pack_overrides": {"scene.prepare.pour_shake": {
                                        "amplitude": 1e-3, "frequency": 50, "duration": 0.5,
                                        "taper": 8.0}}}}
    (root / "scale.yaml").write_text(yaml.safe_dump(scale))
    out, pts = tmp_path / "t.csv", tmp_path / "p.csv"
    r = subprocess.run([sys.executable, str(SCRIPTS / "sensitivity_analysis.py"), "--variant",
                        "v1", str(root), str(root), "--baseline", "v1", "--out", str(out),
                        "--points-out", str(pts)], cwd=REPO, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(out)
    assert t.loc[0, "alpha_Kbar"] == pytest.approx(ALPHA, abs=1e-6)
    assert t.loc[0, "alpha_Kbar_unweighted"] == pytest.approx(ALPHA, abs=1e-6)
    assert t.loc[0, "blade_top_m"] == pytest.approx(0.0265)
    assert t.loc[0, "K_p92_A58um_f400Hz"] == pytest.approx(4e-8)
    assert t.loc[0, "bed"] == "pour shake 1 mm 50 Hz 0.5 s taper 8 s"
    assert t.loc[0, "solid_fraction_p924"] == pytest.approx(0.57)
    assert t.loc[0, "claim_alpha_Kbar"] == "holds"      # -1.7 lies in [-2, -1.5]
    assert t.loc[0, "claim_eta_rises_with_pressure"] == "holds"     # eta(924) = 3 eta(31)
    assert t.loc[0, "claim_K_grows_with_amplitude"] == "insufficient data"   # K same at both A
    assert t.loc[0, "solid_fraction_novane_p92"] == pytest.approx(0.55)
    assert t.loc[0, "bed_height_m_novane_p92"] == pytest.approx(0.0334)
    assert t.loc[0, "eta_vs_baseline_p924_geomean"] == pytest.approx(1.0)   # its own baseline
    p = pd.read_csv(pts)
    assert len(p) == 20 + 4 and p["on_branch"].sum() == t.loc[0, "alpha_Kbar_n_points"]


CLAIMS = yaml.safe_load((REPO / "reference/claims.yaml").read_text())["claims"]


def k_table(k_of):
    """A no-vane mean table at 92 Pa: K = k_of(A, f) at A_M x (100, 400, 1000) Hz, errors 1 %."""
    return pd.DataFrame([{"variant": "novane", "A_m": a, "f_Hz": float(f), "p_Pa": 92.0,
                          "K": k_of(a, f), "K_err": 0.01 * k_of(a, f)}
                         for a in A_M for f in (100, 400, 1000)])


def test_claim_verdicts_on_synthetic_variants():
    """The seed's claims that a variant's tables test, with known answers: alpha -1.7 and eta
    three times higher at 924 Pa hold; a bed whose eta falls with p, or whose K does not grow
    with A, fails; a variant without no-vane runs has no K verdict."""
    eta = synthetic_table(ratio=3.0)
    fit = sens.fit_table(sens.variant_row("v", eta, None, 31.0, 924.0))
    k_up = k_table(lambda a, f: 1e-8 * (a / 26e-6) ** 2 * 100.0 / f)
    out = sens.claim_verdicts(CLAIMS, fit, eta, k_up)
    assert set(out) == {c for cid in sens.STUDY_CLAIMS
                        for c in (sens.claim_column(cid), sens.claim_column(cid) + "_measured")}
    assert out["claim_alpha_Kbar"] == "holds"
    assert out["claim_eta_rises_with_pressure"] == "holds"
    assert out["claim_eta_rises_with_pressure_measured"].startswith("10 of 10 resolved")
    assert out["claim_K_grows_with_amplitude"] == "holds"
    # eta(924) = eta(31) / 3 at every (A, f); alpha is unchanged (Kbar moves with eta), and K
    # at 58 um half of 26 um's at every f.
    falling = synthetic_table(ratio=1.0 / 3.0)
    fit = sens.fit_table(sens.variant_row("w", falling, None, 31.0, 924.0))
    k_down = k_table(lambda a, f: 1e-8 * (26e-6 / a) * 100.0 / f)
    out = sens.claim_verdicts(CLAIMS, fit, falling, k_down)
    assert out["claim_alpha_Kbar"] == "holds"
    assert out["claim_eta_rises_with_pressure"] == "fails"
    assert out["claim_K_grows_with_amplitude"] == "fails"
    # alpha -0.6 +- 0.05 lies 18 s.e. above [-2, -1.5]; no K table: insufficient.
    fit = fit.assign(alpha=-0.6, alpha_err=0.05, alpha_unweighted=-0.6, alpha_unweighted_err=0.05)
    out = sens.claim_verdicts(CLAIMS, fit, eta, None)
    assert out["claim_alpha_Kbar"] == "fails"
    assert out["claim_K_grows_with_amplitude"] == "insufficient data"
    assert sens.claim_column("dem_K_grows_with_amplitude") == "claim_K_grows_with_amplitude"


def test_against_the_baseline():
    base = synthetic_table()
    other = base.assign(eta=2 * base["eta"], eta_err=2 * base["eta_err"], K=0.5 * base["K"],
                        K_err=0.5 * base["K_err"])
    g, e = sens.against_baseline(other, base, "eta")
    assert g == pytest.approx(2.0)
    rel = np.hypot(base["eta_err"] / base["eta"], base["eta_err"] / base["eta"])
    assert e == pytest.approx(2.0 * np.sqrt(np.sum(rel ** 2)) / len(base))
    assert sens.against_baseline(other, base, "K")[0] == pytest.approx(0.5)


def test_blade_under_the_bed_top():
    base = yaml.safe_load((REPO / "workflow/config/dem/rheometer.yaml").read_text())
    half = sens.blade_half_height(base)
    assert half == pytest.approx(0.0065)   # 4 spheres at 3 mm, radius 2 mm: 13.5 to 26.5 mm
    assert sens.blade_center_z({"blade_center_z": 0.02}, half) == 0.02
    v = {"blade_top_below_bed_top": {"m": 0.0043, "reference": "x", "pressure_Pa": 31}}
    assert sens.blade_center_z(v, half, 0.0329) == pytest.approx(0.0329 - 0.0043 - 0.0065)
    with pytest.raises(ValueError):
        sens.blade_center_z(v, half)


STUDY = yaml.safe_load((REPO / "workflow/config/sensitivity.yaml").read_text())


@pytest.mark.parametrize("name", sorted(STUDY["variants"]))
def test_each_variant_config_is_a_valid_workflow_config(name, tmp_path):
    jsonschema = pytest.importorskip("jsonschema")
    base = yaml.safe_load((REPO / STUDY["base"]).read_text())
    cfg = sens.variant_config(STUDY, name, base, 0.0213)
    jsonschema.validate(cfg, yaml.safe_load(
        (REPO / "workflow/schemas/config.schema.yaml").read_text()))
    assert cfg["scale"] == name and cfg["results"] == "results/sensitivity"
    dem = cfg["dem"]
    assert dem["pack_overrides"]["scene.blade.center_z"] == 0.0213
    assert dem["overrides"]["scene.blade.center_z"] == 0.0213
    bed = STUDY["beds"][STUDY["variants"][name]["bed"]]
    assert all(dem["pack_overrides"][k] == v for k, v in bed.items())
    assert dem["time"] == base["dem"]["time"]      # the quick scale's windows and dt
    assert dem["studies"]["fig4_eta_pressure"] == STUDY["studies"]["fig4_eta_pressure"]


def test_a_variants_jobs_are_the_workflows_jobs(tmp_path):
    """make_dem_config.py --scale VARIANT.yaml (rules/sensitivity.smk) writes what
    rules/dem.smk writes under that config (the scale's overrides as --set items)."""
    from lib.jobconfig import override_items, scale_pack_overrides, scale_run_overrides
    scale = tmp_path / "scale.yaml"
    r = subprocess.run([sys.executable, str(SCRIPTS / "make_sensitivity_config.py"), "--study",
                        "workflow/config/sensitivity.yaml", "--variant", "lattice_z20",
                        "--out", str(scale)], cwd=REPO, capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    dem = yaml.safe_load(scale.read_text())["dem"]
    pack = tmp_path / "p.csv"
    pack.write_text("")
    common = ["--pressure", "31", "--seed", "1"]
    outs = []
    for how in ("scale", "set"):
        extra = (["--scale", str(scale)] if how == "scale" else
                 [w for item in override_items(scale_pack_overrides(dem)) for w in ("--set", item)])
        out = tmp_path / f"pack_{how}.yaml"
        r = subprocess.run([sys.executable, str(SCRIPTS / "make_dem_config.py"), "pack",
                            dem["base"], *extra, *common, "--vane", "1", "--lid", "spheres",
                            "--packing", str(pack), "--out", str(out)], cwd=REPO,
                           capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        outs.append(out.read_text())
        extra = (["--scale", str(scale)] if how == "scale" else
                 [w for item in override_items(scale_run_overrides(dem)) for w in ("--set", item)])
        out = tmp_path / f"run_{how}.yaml"
        r = subprocess.run([sys.executable, str(SCRIPTS / "make_dem_config.py"), "run",
                            dem["base"], *extra, *common, "--variant", "vane", "--lid", "spheres",
                            "--amplitude-um", "26", "--frequency", "400", "--packing", str(pack),
                            "--transient", str(dem["time"]["transient"]),
                            "--measure", str(dem["time"]["measure"]), "--out", str(out)],
                           cwd=REPO, capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        outs.append(out.read_text())
    assert outs[0] == outs[2] and outs[1] == outs[3]
    packcfg, runcfg = yaml.safe_load(outs[0]), yaml.safe_load(outs[1])
    assert packcfg["scene"]["prepare"]["insertion"] == {"kind": "lattice", "spacing": 0.0042}
    assert packcfg["scene"]["blade"]["center_z"] == runcfg["scene"]["blade"]["center_z"] == 0.02
    assert "insertion" not in runcfg["scene"].get("prepare", {})


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_the_target_dry_runs():
    # --forceall: the whole plan whatever the checkout's results/sensitivity holds (a checkout
    # that has run the study would otherwise plan only the tables, or nothing).
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "sensitivity", "-n", "-p",
                        "--nolock", "-c1", "--forceall"], cwd=REPO, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    text = r.stdout + r.stderr
    assert "sensitivity_table" in text, text[-3000:]
    assert "make_dem_config.py" in text and shlex.quote("results/sensitivity") in text
