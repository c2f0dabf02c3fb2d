"""The seed-window study's tables (issue 21, item 5; rules/seed_windows.smk,
workflow/scripts/seed_windows_tables.py, lib/seed_windows.py): the runs of the config section,
the partial input (complete runs only), the long format from synthetic run files, the seeds
combined as dem_summarize.py combines them, the spread check on synthetic seeds of known
spread, and the claims at the seed's windows."""
import hashlib
import math
import subprocess
import sys

import h5py
import numpy as np
import pandas as pd
import pytest
import yaml
from scipy.signal import lfilter

from conftest import REPO
from lib.claims import HOLDS, INSUFFICIENT
from lib.seed_windows import (LONG_COLUMNS, NOT_COMPUTABLE_TEXT, POOLED, is_complete,
                              listed_runs, parse_run_arg, run_arg, run_file, section_runs,
                              seed_deviations, spread_by_pressure, spread_summary, study_runs,
                              target_runs)
from lib.stats import combine_seeds, seed_spread_rms

SCRIPT = REPO / "workflow/scripts/seed_windows_tables.py"
SECTION = yaml.safe_load((REPO / "workflow/config/paper.yaml").read_text())["seed_windows"]
CLAIMS = REPO / "reference/claims.yaml"


def test_the_paper_section_lists_24_plus_96_runs_108_distinct():
    runs = study_runs(SECTION)
    assert listed_runs(SECTION) == 120
    # (26 um, 400 Hz, 924 Pa) and (58 um, 400 Hz, 31 Pa) are in both parts: run once
    assert len(runs) == 108
    keys = {(r["variant"], r["A"], r["f"], r["p"], r["seed"]) for r in runs}
    assert len(keys) == 108
    per_point = pd.DataFrame(runs).groupby("point").size()
    assert len(per_point) == 18 and (per_point == 6).all()   # 2 variants x 3 seeds
    both = {r["point"] for r in runs if r["parts"] == "convergence+fig4d"}
    assert both == {"A26um_f400Hz_p924Pa", "A58um_f400Hz_p31Pa"}
    assert {r["point"] for r in runs if r["parts"] == "convergence"} == {
        "A26um_f50Hz_p92Pa", "A58um_f30Hz_p92Pa"}
    # the files rules/dem.smk makes (common.smk's dem_run_file)
    r = next(r for r in runs if r["point"] == "A58um_f30Hz_p92Pa" and r["variant"] == "vane")
    assert run_file("results/paper", r) == "results/paper/dem/runs/vane/p92_s1/A58um_f30Hz.h5"
    item = run_arg(dict(r, path="x/y.h5"))
    assert parse_run_arg(item) == dict(r, path="x/y.h5")


def _touch(path, *suffixes):
    path.parent.mkdir(parents=True, exist_ok=True)
    for s in suffixes:
        (path.parent / (path.name + s)).write_text("x")


def test_complete_only_lists_the_complete_runs_only(tmp_path):
    section = {"variants": ["novane"], "seeds": 3,
               "parts": {"one": {"points": [[26e-6, 1000, 31]]}}}
    root = tmp_path / "results/paper"
    files = [run_file(str(root), r) for r in study_runs(section)]
    from pathlib import Path
    _touch(Path(files[0]), "", ".sha256")                      # complete
    _touch(Path(files[1]), "", ".sha256", ".lock", ".spool")   # being written (resumed)
    _touch(Path(files[2]), ".ckpt", ".spool")                  # running, no RUN.h5 yet
    assert [is_complete(f) for f in files] == [True, False, False]
    _touch(tmp_path / "nodigest.h5", "")
    assert not is_complete(str(tmp_path / "nodigest.h5"))     # RUN.h5 without its digest
    assert [r["path"] for r in section_runs(section, str(root), True)] == files[:1]
    assert [r["path"] for r in section_runs(section, str(root), False)] == files
    # the switch as --config gives it (text) and as YAML does (boolean)
    for on in (True, "true", "True"):
        got = target_runs(dict(section, complete_only=on), str(root), str(root))
        assert [r["path"] for r in got] == files[:1]
    assert len(target_runs(dict(section, complete_only="false"), str(root), str(root))) == 3
    # another results folder only with complete_only (its runs are never made here)
    with pytest.raises(ValueError, match="complete_only"):
        target_runs(section, str(root), "results/paper")
    assert len(target_runs(dict(section, complete_only=True), str(root), "results/paper")) == 1
    with pytest.raises(ValueError, match="no seed_windows section"):
        target_runs(None, str(root), str(root))
    with pytest.raises(ValueError, match="no run of the study is complete"):
        target_runs(dict(section, complete_only=True), str(tmp_path / "empty"), str(root))


def ar1(phi, n, rng):
    e = rng.normal(size=n)
    e[0] /= math.sqrt(1 - phi ** 2)
    return lfilter([1.0], [1.0, -phi], e)


def write_run(path, seed, vane, k_mean=1e-7, omega_mean=50.0, t0=0.1, measure=0.4):
    """A complete run file in vibro's layout (runfile.py): AR(1) series at 1 ms, the /summary
    means over the window, /provenance, the digest file and a benchmark file beside it."""
    rng = np.random.default_rng(seed + (100 if vane else 0))
    t = np.arange(0, 601) * 1e-3
    series = {"granular_temperature": k_mean * (1 + 0.05 * ar1(0.8, t.size, rng)),
              "granular_temperature_container": 2e-7 * (1 + 0.01 * rng.normal(size=t.size)),
              "lid_z": 0.035 + 1e-5 * rng.normal(size=t.size),
              "wall_power": 0.2 + 0.01 * rng.normal(size=t.size),
              "wall_power_grains": 0.1 + 0.01 * rng.normal(size=t.size)}
    if vane:
        series["vane_omega"] = omega_mean * (1 + 0.1 * ar1(0.9, t.size, rng))
    sel = (t >= t0 - 1e-12) & (t <= t0 + measure + 1e-12)
    kp = 2.3e-6
    summary = {"Kp": kp, "particles": 2000, "torque_n_m": 0.006, "gamma": 2.3,
               "loop_wall_time_s": 5.0, "loop_cpu_time_s": 4.0, "prepare_cpu_time_s": 0.5,
               "steps": 60000, "K": series["granular_temperature"][sel].mean(),
               "K_stderr": 1e-10, "Kbar": series["granular_temperature"][sel].mean() / kp,
               "lid_z_mean": series["lid_z"][sel].mean(),
               "K_container": series["granular_temperature_container"][sel].mean()}
    if vane:
        om = series["vane_omega"][sel].mean()
        summary.update(mean_omega_deg_s=om, eta=0.006 / om)
    path.parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(path, "w") as f:
        f.create_group("parameters").attrs.update({"time.transient": t0, "time.measure": measure,
                                                  "scene.torque": 0.006})
        f.create_group("summary").attrs.update(summary)
        f.create_group("provenance").attrs.update({"git_describe": b"abc1234", "dirty": 0,
                                                   "threads": 1, "resumed_from_step": -1})
        for name, v in series.items():
            g = f.create_group(f"observables/{name}")
            g["time"], g["value"], g["step"] = t, v, np.arange(t.size) * 10
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    (path.parent / (path.name + ".sha256")).write_text(f"{digest}  {path.name}\n")
    (path.parent / (path.stem + ".benchmark.tsv")).write_text(
        "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
        "6.0\t0:00:06\t30\t46\t16\t18\t0\t1\t80\t4.2\n")


def synthetic_study(tmp_path):
    section = {"variants": ["vane", "novane"], "seeds": 3,
               "parts": {"fig4d": {"amplitudes_m": [26e-6], "frequencies_Hz": [400],
                                   "pressures_Pa": [31]}}}
    root = tmp_path / "results/paper"
    runs = section_runs(section, str(root), False)
    from pathlib import Path
    for r in runs:
        write_run(Path(r["path"]), r["seed"], r["variant"] == "vane")
    return runs


# The adaptive rule's checks for runs of 0.6 s (its defaults, 2 s and 1 s, are for the paper's
# 46 s): every 50 ms from 0.1 s.
ADAPTIVE_ARGS = ["--adaptive-min-time", "0.1", "--adaptive-check-every", "0.05"]


def run_tables(tmp_path, runs):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, str(SCRIPT), "--claims", str(CLAIMS), "--out-dir",
                        str(out)] + ADAPTIVE_ARGS + [run_arg(x) for x in runs],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def test_runs_csv_is_long_one_row_per_run_and_quantity(tmp_path):
    runs = synthetic_study(tmp_path)
    out = run_tables(tmp_path, runs)
    t = pd.read_csv(out / "runs.csv")
    assert list(t.columns[:9]) == LONG_COLUMNS
    # every quantity of a vane run; the no-vane runs lack <Omega> and eta
    vane = t[t["variant"] == "vane"]
    assert set(vane["quantity"]) == {"omega_deg_s", "K", "Kbar", "eta", "lid_z", "w_drive",
                                     "w_d", "K_container"}
    assert set(t[t["variant"] == "novane"]["quantity"]) == set(vane["quantity"]) - {
        "omega_deg_s", "eta"}
    assert not t.duplicated(["point", "variant", "seed", "quantity"]).any()
    assert len(t) == 3 * 8 + 3 * 6
    # the values and errors are dem_summarize.read_run's (autocorrelation errors)
    from dem_summarize import read_run
    r = runs[0]
    row = read_run(r["path"])
    mine = t[(t["variant"] == r["variant"]) & (t["seed"] == r["seed"])].set_index("quantity")
    for q in ("K", "Kbar", "lid_z", "w_drive"):
        assert mine.loc[q, "value"] == pytest.approx(row[q], rel=1e-7)
        assert mine.loc[q, "stderr"] == pytest.approx(row[q + "_err"], rel=1e-7)
        assert mine.loc[q, "g"] == pytest.approx(row[q + "_g"], rel=1e-7)
    assert (t["point"] == "A26um_f400Hz_p31Pa").all() and (t["A_um"] == 26).all()
    cost = pd.read_csv(out / "cost.csv")
    assert len(cost) == 6 and (cost["git_describe"] == "abc1234").all()
    assert (cost["cpu_s"] == 4.5).all() and (cost["benchmark_wall_s"] == 6.0).all()
    # adaptive.csv: a row per run, keyed by its point, the check's row for that run's file
    import adaptive_window_check as awc
    from lib.adaptive_window import DEFAULT_RULE
    ad = pd.read_csv(out / "adaptive.csv")
    assert len(ad) == 6 and "run" not in ad
    mine = ad[(ad["variant"] == r["variant"]) & (ad["seed"] == r["seed"])].iloc[0]
    want = awc.check_run(r["path"], DEFAULT_RULE._replace(min_time=0.1, check_every=0.05))
    assert mine["point"] == "A26um_f400Hz_p31Pa" and mine["stopped_by"] == want["stopped_by"]
    for col in ("t_stop_s", "t0_s", "fraction_steps", "K_adaptive", "K_full", "K_z"):
        assert mine[col] == pytest.approx(want[col], rel=1e-5)   # adaptive.csv holds 6 digits
    assert ad["omega_deg_s_z"].notna().sum() == 3          # the vane runs only


def test_points_csv_combines_the_seeds_as_dem_summarize_does(tmp_path):
    runs = synthetic_study(tmp_path)
    out = run_tables(tmp_path, runs)
    pts = pd.read_csv(out / "points.csv").set_index(["variant", "quantity"])
    items = [f"{r['variant']}:{r['A']}:{r['f']}:{r['p']}:{r['seed']}:{r['path']}" for r in runs]
    r = subprocess.run([sys.executable, str(REPO / "workflow/scripts/dem_summarize.py"),
                        "--study", "t", "--runs-out", str(tmp_path / "r.csv"),
                        "--out", str(tmp_path / "m.csv")] + items, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    mean = pd.read_csv(tmp_path / "m.csv").set_index("variant")
    for variant in ("vane", "novane"):
        for q in ("K", "Kbar", "lid_z", "w_drive") + (("omega_deg_s", "eta") if variant == "vane"
                                                      else ()):
            p = pts.loc[(variant, q)]
            assert p["value"] == pytest.approx(mean.loc[variant, q], rel=1e-7)
            assert p["stderr"] == pytest.approx(mean.loc[variant, q + "_err"], rel=1e-7)
            assert p["n_seeds"] == 3
    # and that is the weighted mean with the PDG scale factor (stats.combine_seeds)
    long = pd.read_csv(out / "runs.csv")
    k = long[(long["variant"] == "novane") & (long["quantity"] == "K")]
    m, se, internal, birge, n = combine_seeds(k["value"], k["stderr"])
    p = pts.loc[("novane", "K")]
    assert (p["value"], p["stderr"], p["stderr_internal"], p["birge"]) == pytest.approx(
        (m, se, internal, birge), rel=1e-5)   # runs.csv holds 8 digits
    # eta of the point: the torque over the combined <Omega>, not a weighted mean of the seeds'
    om = pts.loc[("vane", "omega_deg_s"), "value"]
    assert pts.loc[("vane", "eta"), "value"] == pytest.approx(0.006 / om, rel=1e-7)


def synthetic_long(n_points, error_scale, seed=3, quantity="K"):
    """A long runs table of n_points points x 3 seeds whose values scatter by their errors
    e_i (unequal, 0.5 to 2) around each point's truth; the stated stderr is e_i * error_scale."""
    rng = np.random.default_rng(seed)
    rows = []
    for i in range(n_points):
        truth = rng.uniform(1, 10)
        for s in (1, 2, 3):
            e = rng.uniform(0.5, 2.0)
            rows.append(dict(point=f"P{i}", A_um=26, f_Hz=400, p_Pa=31, variant="novane",
                             seed=s, quantity=quantity, value=truth + e * rng.normal(),
                             stderr=e * error_scale))
    return pd.DataFrame(rows, columns=LONG_COLUMNS)


def test_the_spread_check_finds_right_and_halved_errors():
    right = spread_summary(synthetic_long(400, 1.0)).set_index("scope")
    assert right.loc["K", "dof"] == 800 and right.loc["K", "n_points"] == 400
    assert 0.93 < right.loc["K", "rms"] < 1.07           # 1 within 2.5 of its own scatter
    assert right.loc["K", "rms_scatter"] == pytest.approx(1 / math.sqrt(1600))
    assert bool(right.loc["K", "within_0p6_1p6"])
    # the rms per seed (sum z^2 over the 3 seeds, not the 2 dof): sqrt(2/3) when right
    assert right.loc["K", "expected_rms_per_seed"] == pytest.approx(math.sqrt(2 / 3))
    assert abs(right.loc["K", "rms_per_seed"] - math.sqrt(2 / 3)) < 0.06
    halved = spread_summary(synthetic_long(400, 0.5)).set_index("scope")
    assert 1.86 < halved.loc["K", "rms"] < 2.14 and not bool(halved.loc["K", "within_0p6_1p6"])
    # the table's rms is stats.seed_spread_rms, and its z are the deviations it sums
    t = synthetic_long(50, 1.0)
    dev = seed_deviations(t)
    rms, dof = seed_spread_rms([(g["value"], g["stderr"]) for _, g in t.groupby("point")])
    assert math.sqrt((dev["z"] ** 2).sum() / dof) == pytest.approx(rms)
    assert spread_summary(t).set_index("scope").loc["K", "rms"] == pytest.approx(rms)


def test_the_overall_rms_pools_one_quantity_per_series():
    k = synthetic_long(100, 1.0, seed=1)
    kbar = k.assign(quantity="Kbar", value=k["value"] / 2, stderr=k["stderr"] / 2)
    lid = synthetic_long(100, 0.5, seed=2, quantity="lid_z")
    table = spread_summary(pd.concat([k, kbar, lid], ignore_index=True)).set_index("scope")
    assert "Kbar" not in POOLED and "eta" not in POOLED
    assert table.loc["Kbar", "rms"] == pytest.approx(table.loc["K", "rms"])   # the same z
    assert table.loc["all", "dof"] == 400        # K and lid_z, Kbar not counted again
    both = math.sqrt((table.loc["K", "rms"] ** 2 + table.loc["lid_z", "rms"] ** 2) / 2)
    assert table.loc["all", "rms"] == pytest.approx(both)


def test_the_spread_per_pressure_reads_each_pressures_points_alone():
    # errors right at 31 Pa, a third of the spread at 924 Pa (a packing's memory): the pooled
    # rms mixes the two, the rows per pressure tell them apart
    right = synthetic_long(300, 1.0, seed=4)
    short = synthetic_long(300, 1 / 3, seed=5)
    short = short.assign(point=short["point"] + "_924", p_Pa=924)
    both = pd.concat([right, short], ignore_index=True)
    by_p = spread_by_pressure(both).set_index(["p_Pa", "scope"])
    assert 0.92 < by_p.loc[(31, "K"), "rms"] < 1.08        # 1 within 2.7 of its scatter 0.029
    assert 2.75 < by_p.loc[(924, "K"), "rms"] < 3.25
    assert bool(by_p.loc[(31, "all"), "within_0p6_1p6"])
    assert not bool(by_p.loc[(924, "all"), "within_0p6_1p6"])
    assert by_p.loc[(31, "K"), "dof"] == 600 and by_p.loc[(924, "K"), "dof"] == 600
    # each row is spread_summary of its pressure's runs, the pooled one their quadrature mean
    assert by_p.loc[(924, "K"), "rms"] == pytest.approx(
        spread_summary(short).set_index("scope").loc["K", "rms"])
    pooled = spread_summary(both).set_index("scope").loc["K", "rms"]
    assert pooled == pytest.approx(math.sqrt((by_p.loc[(31, "K"), "rms"] ** 2
                                              + by_p.loc[(924, "K"), "rms"] ** 2) / 2))


def test_points_of_one_seed_do_not_enter_the_spread():
    t = synthetic_long(3, 1.0)
    t = t[~((t["point"] == "P0") & (t["seed"] > 1))]
    table = spread_summary(t).set_index("scope")
    assert table.loc["K", "dof"] == 4 and table.loc["K", "n_points"] == 2


def fig4d_points():
    """Wide vane and no-vane points of a Figure 4(d)-like set: eta = 1e-3 Kbar^-1.75 with Kbar
    peaked at 400 Hz, so each (A, p) curve has its minimum inside the grid."""
    rows = []
    for a in (26, 58):
        for p in (31, 924):
            for f, shape in zip((200, 400, 700, 1000), (0.5, 1.0, 0.6, 0.3)):
                kbar = shape * (a / 26) * (31 / p) ** 0.5
                eta = 1e-3 * kbar ** -1.75
                gamma = a * 1e-6 * (2 * math.pi * f) ** 2 / 9.81
                for variant in ("vane", "novane"):
                    rows.append(dict(point=f"A{a}um_f{f}Hz_p{p}Pa", A_um=a, f_Hz=f, p_Pa=p,
                                     variant=variant, parts="fig4d", A_m=a * 1e-6, Gamma=gamma,
                                     Kbar=kbar, K=kbar * p * 1e-9,
                                     eta=eta if variant == "vane" else math.nan,
                                     eta_err=0.02 * eta if variant == "vane" else math.nan))
    return pd.DataFrame(rows)


def test_the_claims_at_the_seed_windows_use_the_rules_unchanged():
    import seed_windows_tables as swt
    points = fig4d_points()
    fit = swt.fits(points).set_index("variable")
    assert fit.loc["Kbar", "alpha"] == pytest.approx(-1.75, abs=1e-9)
    assert fit.loc["Kbar", "alpha_unweighted"] == pytest.approx(-1.75, abs=1e-9)
    assert fit.loc["Kbar_novane_branch", "alpha"] == pytest.approx(-1.75, abs=1e-9)
    claims = swt.claims_table(CLAIMS, points, fit.reset_index()).set_index("claim")
    ids = [c["id"] for c in yaml.safe_load(CLAIMS.read_text())["claims"]]
    assert list(claims.index) == ids                      # every claim, in the file's order
    decided = claims[claims["verdict"] != NOT_COMPUTABLE_TEXT].index
    assert set(decided) == {"dem_eta_power_law_in_Kbar", "dem_eta_rises_with_pressure",
                            "dem_eta_minimum_beyond_gamma_1", "dem_eta_branch_spans_decades"}
    assert claims.loc["dem_eta_power_law_in_Kbar", "verdict"] == HOLDS
    assert claims.loc["dem_eta_rises_with_pressure", "verdict"] == HOLDS
    assert claims.loc["dem_eta_minimum_beyond_gamma_1", "verdict"] == HOLDS
    # without vane points: the decided claims have no data, said so
    nov = points[points["variant"] == "novane"]
    empty = swt.claims_table(CLAIMS, nov, swt.fits(nov)).set_index("claim")
    assert (empty.loc[list(decided), "verdict"] == INSUFFICIENT).all()
    assert empty.loc["dem_eta_power_law_in_Kbar", "explanation"].startswith("no vane point")
