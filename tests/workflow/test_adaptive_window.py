"""The adaptive window's rule (lib/adaptive_window.py) and its check on finished runs
(adaptive_window_check.py; docs/statistics.md, "Adaptive windows"), on synthetic run-like
series; and the C++ port's reference data (tests/unit/observe/data/) against pymbar as installed
here."""
import csv
import hashlib
import math

import h5py
import numpy as np
import pytest
from scipy.signal import lfilter

import adaptive_window_check as awc
from conftest import REPO
from lib.adaptive_window import DEFAULT_RULE, Rule, apply_rule, check, check_times, parse_targets
from lib.stats import autocorrelated_mean

DT = 1e-3
RULE = Rule(min_time=0.5, check_every=0.25, cap=6.0, min_n_eff=50.0,
            targets=(("K", 0.008), ("omega_deg_s", 0.01)), max_transient_fraction=0.5)


def ar1(phi, n, rng):
    e = rng.normal(size=n)
    e[0] /= math.sqrt(1 - phi ** 2)
    return lfilter([1.0], [1.0, -phi], e)


def run_like(seed, omega_mean=500.0, n=6001):
    """Series at 1 ms from t = 0 like a run's: K with a transient that decays over 0.2 s (30 %
    at t = 0) on correlated noise (g about 39 samples), Omega correlated (g about 39 too)."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * DT
    k = 1e-7 * (1 + 0.3 * np.exp(-t / 0.2) + 0.02 * ar1(0.95, n, rng))
    omega = omega_mean + 5 * ar1(0.95, n, rng)
    return t, {"granular_temperature": k, "vane_omega": omega}


def write_run(path, seed=0, omega_mean=500.0, vane=True, t0=1.0, measure=5.0):
    t, series = run_like(seed, omega_mean)
    if not vane:
        del series["vane_omega"]
    with h5py.File(path, "w") as f:
        f.create_group("parameters").attrs.update({"time.transient": t0, "time.measure": measure,
                                                  "time.dt": 1e-5, "scene.torque": 0.006})
        f.create_group("summary").attrs.update({"Kp": 2.3e-6, "particles": 2000,
                                               "torque_n_m": 0.006})
        for name, v in series.items():
            g = f.create_group(f"observables/{name}")
            g["time"], g["value"], g["step"] = t, v, np.arange(t.size) * 100
    return t, series


def test_check_times():
    assert check_times(Rule(2.0, 1.0, 46.0, 20.0, ()))[:3] == [2.0, 3.0, 4.0]
    assert check_times(Rule(2.0, 1.0, 46.0, 20.0, ()))[-2:] == [45.0, 46.0]
    assert len(check_times(DEFAULT_RULE)) == 45
    assert check_times(Rule(2.0, 1.0, 10.5, 20.0, ()))[-2:] == [10.0, 10.5]
    assert check_times(Rule(2.0, 1.0, 2.0, 20.0, ())) == [2.0]
    with pytest.raises(ValueError):
        check_times(Rule(2.0, 0.0, 46.0, 20.0, ()))
    assert parse_targets(["K=0.05", "omega_deg_s=0.1"]) == (("K", 0.05), ("omega_deg_s", 0.1))
    for bad in ("K", "K=-1", "=0.1"):
        with pytest.raises(ValueError):
            parse_targets([bad])


def test_rule_stops_at_the_first_check_with_every_target_reached():
    t, s = run_like(1)
    series = {"K": (t, s["granular_temperature"]), "omega_deg_s": (t, s["vane_omega"])}
    final, checks = apply_rule(RULE, series)
    assert not final.at_cap and final.stop
    assert 1.0 < final.t_check < RULE.cap
    for q in final.quantities:
        assert q.reached and q.rel_err <= dict(RULE.targets)[q.name]
        assert q.window.n_eff >= RULE.min_n_eff
    assert all(not c.stop for c in checks[:-1])
    assert [c.t_check for c in checks] == check_times(RULE)[:len(checks)]
    # The transient (30 % decaying over 0.2 s) is cut: t0 lies after it, where it is below the
    # noise (0.02 x sd 3.2 = 6 %: about 3 decay times), and the window's mean is the plateau's.
    assert 0.2 < final.t0_s < 1.2
    k = final.quantities[0]
    assert k.window.mean == pytest.approx(1e-7, rel=3 * k.rel_err)
    # One check by hand: the window starts at the latest quantity's transient.
    c = check(RULE, series, final.t_check)
    assert c.t0_s == max(q.t_eq_s for q in c.quantities) == final.t0_s


def test_check_run_agrees_with_the_full_window(tmp_path):
    path = tmp_path / "run.h5"
    write_run(path, seed=2)
    row = awc.check_run(path, RULE)
    assert row["stopped_by"] == "targets"
    assert row["fraction_steps"] == pytest.approx(row["t_stop_s"] / 6.0)
    assert row["fraction_steps"] < 1
    for q in ("K", "omega_deg_s"):
        assert row[f"{q}_agrees"] and abs(row[f"{q}_z"]) <= 2
        assert row[f"{q}_adaptive_rel_err"] <= dict(RULE.targets)[q]
        comb = math.hypot(row[f"{q}_adaptive_err"], row[f"{q}_full_err"])
        assert row[f"{q}_z"] == pytest.approx((row[f"{q}_adaptive"] - row[f"{q}_full"]) / comb)
    # The full window is run_errors' [t0, t0 + T] = [1, 6] s: the plateau.
    assert row["K_full"] == pytest.approx(1e-7, rel=0.01)


def test_a_quantity_that_never_reaches_its_target_runs_to_the_cap(tmp_path):
    """A vane that does not turn (<Omega> about 0) has no relative error to reach."""
    path = tmp_path / "stuck.h5"
    write_run(path, seed=3, omega_mean=0.0)
    row = awc.check_run(path, RULE)
    assert row["stopped_by"] == "cap" and row["t_stop_s"] == 6.0 and row["fraction_steps"] == 1
    assert row["omega_deg_s_adaptive_rel_err"] > 0.01
    # --cap later than the run: the run's end.
    assert awc.check_run(path, RULE._replace(cap=100.0))["t_stop_s"] == 6.0


def test_run_without_vane_has_k_only(tmp_path):
    path = tmp_path / "novane.h5"
    write_run(path, seed=4, vane=False)
    row = awc.check_run(path, RULE)
    assert "omega_deg_s_adaptive" not in row and row["stopped_by"] == "targets"
    assert row["K_agrees"]


def test_agreement_over_replicas():
    """Over 30 synthetic runs the adaptive answer for K lies within 2 combined errors of the full
    window's [1, 6] s in 27 (95 of 100 over seeds 200-299), after 44 % of the steps on average.
    Against the true plateau (1e-7) its own 2 s.e. interval holds in 21 of 30 (89 of 100): the
    detected transient leaves part of the decay in (pymbar's t0 maximises N_eff, it does not
    remove the bias; the mean z is +0.5 to +0.7), and the rule stops at the first check whose
    error passes. These numbers are fixed by the seeds; the test keeps them from getting worse."""
    agree_full, agree_truth, fractions = 0, 0, []
    for seed in range(100, 130):
        t, s = run_like(seed)
        final, _ = apply_rule(RULE, {"K": (t, s["granular_temperature"])})
        k = final.quantities[0].window
        f = autocorrelated_mean(s["granular_temperature"][t >= 1.0 - 1e-9])
        agree_full += abs(k.mean - f.mean) <= 2 * math.hypot(k.stderr, f.stderr)
        agree_truth += abs(k.mean - 1e-7) <= 2 * k.stderr
        fractions.append(final.t_check / RULE.cap)
    assert agree_full >= 27 and agree_truth >= 21
    assert 0.3 < np.mean(fractions) < 0.6


def test_complete_run_and_cli(tmp_path, capsys):
    done, going = tmp_path / "done.h5", tmp_path / "going.h5"
    write_run(done, seed=5)
    write_run(going, seed=6)
    for p in (done, going):     # vibro's digest files (the readers check them)
        digest = hashlib.sha256(p.read_bytes()).hexdigest()
        (tmp_path / f"{p.name}.sha256").write_text(f"{digest}  {p.name}\n")
    (tmp_path / "going.h5.lock").write_text("")
    assert awc.complete_run(done) and not awc.complete_run(going)
    assert not awc.complete_run(tmp_path / "missing.h5")
    out = tmp_path / "check.csv"
    rc = awc.main(["--min-time", "0.5", "--check-every", "0.25", "--target", "K=0.008",
                   "--out", str(out), str(done), str(going)])
    assert rc == 0
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 2 and {r["stopped_by"] for r in rows} == {"targets"}
    assert all(float(r["fraction_steps"]) < 1 for r in rows)
    assert "K: 2 of 2 within 2 combined s.e." in capsys.readouterr().out
    assert awc.main(["--complete-only", str(going)]) == 1
    with h5py.File(done, "a") as f:      # changed after its digest: refused
        f["summary"].attrs["Kp"] = 1.0
    with pytest.raises(ValueError, match="does not match its digest"):
        awc.check_run(done, RULE)


def test_cpp_reference_data_is_pymbar_here():
    """tests/unit/observe/data/autocorrelation_reference.csv is what its script computes with
    the pymbar installed here (the C++ test compares the port with these numbers)."""
    import importlib.util
    data = REPO / "tests/unit/observe/data"
    spec = importlib.util.spec_from_file_location("make_ref",
                                                  data / "make_autocorrelation_reference.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    stored = {r["key"]: float(r["value"])
              for r in csv.DictReader((data / "autocorrelation_reference.csv").open())}
    series = mod.series()
    with (data / "autocorrelation_series.csv").open() as f:
        rows = list(csv.DictReader(f))
    for name, values in series.items():
        assert np.array_equal(values, [float(r[name]) for r in rows])
    now = mod.reference(series)
    assert set(now) == set(stored)
    for key, value in now.items():
        assert float(value) == stored[key], key
