"""Figure 3 draws user-supplied experimental data in panel (a) and refuses a file without the
columns it needs; the DEM figure scripts run on small synthetic tables."""
import subprocess
import sys

import numpy as np
import pandas as pd

from conftest import REPO

SCRIPTS = REPO / "workflow" / "scripts"


def mean_table(path, variant):
    rows = []
    for a in (14.0, 58.0):
        for f in (50.0, 150.0, 400.0):
            gamma = (2 * np.pi * f) ** 2 * a * 1e-6 / 9.81
            r = dict(study="t", variant=variant, A_um=a, A_m=a * 1e-6, f_Hz=f, p_Pa=92.0,
                     Gamma=gamma, Kp=2.3e-6, n_seeds=1)
            for col, val in (("K", 1e-8 * gamma), ("eta", 1e-4 / gamma), ("Kbar", 0.01 * gamma),
                             ("omega_deg_s", 60.0 * gamma), ("K_container", 1e-8 * gamma),
                             ("lid_z", 0.035), ("w_d", 1e-4 * gamma)):
                r.update({col: val, col + "_err": 0.05 * val, col + "_seed_min": val,
                          col + "_seed_max": val})
            rows.append(r)
    pd.DataFrame(rows).to_csv(path, index=False)


def run_fig3(tmp_path, experiment):
    mean_table(tmp_path / "eta.csv", "vane")
    mean_table(tmp_path / "K.csv", "novane")
    return subprocess.run([sys.executable, str(SCRIPTS / "fig3_eta_gamma.py"), "--eta",
                           str(tmp_path / "eta.csv"), "--K", str(tmp_path / "K.csv"),
                           "--experiment", str(experiment), "--out", str(tmp_path / "fig3"),
                           "--scale", "test"], capture_output=True, text=True, cwd=REPO)


def test_fig3_without_experiment_keeps_the_panel_with_a_note(tmp_path):
    out = run_fig3(tmp_path, tmp_path / "absent.csv")
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "fig3.png").stat().st_size > 0 and (tmp_path / "fig3.json").exists()


def test_fig3_plots_user_data_and_records_it(tmp_path):
    exp = tmp_path / "exp.csv"
    exp_table = pd.DataFrame(dict(Gamma=[0.5, 1, 2, 4], eta=[4e-4, 2e-4, 1e-4, 1.2e-4]))
    exp_table.to_csv(exp, index=False)
    out = run_fig3(tmp_path, exp)
    assert out.returncode == 0, out.stderr
    assert "exp.csv" in (tmp_path / "fig3.json").read_text()


def test_fig3_refuses_experiment_without_eta(tmp_path):
    exp = tmp_path / "exp.csv"
    pd.DataFrame(dict(Gamma=[0.5, 1], viscosity=[1, 2])).to_csv(exp, index=False)
    out = run_fig3(tmp_path, exp)
    assert out.returncode != 0
    assert "eta" in out.stderr and "exp.csv" in out.stderr
    assert not (tmp_path / "fig3.png").exists()


def test_fig2_refuses_a_run_without_snapshots(tmp_path):
    import h5py

    run = tmp_path / "run.h5"
    with h5py.File(run, "w") as f:
        f.create_group("parameters").attrs["scene.count"] = 10
        f.create_group("observables")
    out = subprocess.run([sys.executable, str(SCRIPTS / "fig2_apparatus.py"), "--run", str(run),
                          "--out", str(tmp_path / "fig2"), "--scale", "test"],
                         capture_output=True, text=True, cwd=REPO)
    assert out.returncode != 0
    assert "output.snapshots" in out.stderr
    assert not (tmp_path / "fig2.png").exists()


def seed_window_table(path):
    """A convergence table as convergence_analysis.py writes it: both preparations at one point,
    K without the vane and <Omega> with it (torque 0.006 N m)."""
    rows = []
    for prep, k, om in (("loose", 2.0e-8, 12.0), ("compacted", 1.9e-8, -10.0)):
        base = dict(prep=prep, A_um=58.0, f_Hz=150.0, t0_s=13.0, T_s=33.0)
        rows.append(dict(base, variant="novane", quantity="K", value_seed=k, se_seed=1e-10,
                         torque_N_m=float("nan")))
        rows.append(dict(base, variant="vane", quantity="omega_deg_s", value_seed=om, se_seed=0.5,
                         torque_N_m=0.006))
    pd.DataFrame(rows).to_csv(path, index=False)


def test_seed_window_marks_derive_eta_and_gamma(tmp_path):
    from lib import seed_window_marks as swm
    seed_window_table(tmp_path / "conv.csv")
    m = swm.load([tmp_path / "conv.csv"])
    eta = swm.select(m, "eta", "vane").set_index("prep")
    # eta = T / |<Omega>| whatever the sense of rotation; se = T se_Omega / Omega^2
    assert np.isclose(eta.loc["loose", "value"], 0.006 / 12.0)
    assert np.isclose(eta.loc["compacted", "value"], 0.006 / 10.0)
    assert np.isclose(eta.loc["compacted", "se"], 0.006 * 0.5 / 100.0)
    k = swm.select(m, "K", "novane")
    assert len(k) == 2 and np.allclose(k["Gamma"], 58e-6 * (2 * np.pi * 150) ** 2 / 9.81)


def test_fig1_and_fig3_mark_the_seed_window_points(tmp_path):
    seed_window_table(tmp_path / "conv.csv")
    mean_table(tmp_path / "eta.csv", "vane")
    mean_table(tmp_path / "K.csv", "novane")
    runs = [[str(SCRIPTS / "fig3_eta_gamma.py"), "--eta", str(tmp_path / "eta.csv"), "--K",
             str(tmp_path / "K.csv"), "--experiment", str(tmp_path / "absent.csv"),
             "--out", str(tmp_path / "fig3")],
            [str(SCRIPTS / "fig1_K_map.py"), "--table", str(tmp_path / "K.csv"),
             "--out", str(tmp_path / "fig1")]]
    for argv, name in zip(runs, ("fig3", "fig1")):
        out = subprocess.run([sys.executable] + argv + ["--seed-window", str(tmp_path / "conv.csv"),
                                                        "--scale", "test"],
                             capture_output=True, text=True, cwd=REPO)
        assert out.returncode == 0, out.stderr
        # the study's table is a recorded input of the figure (provenance)
        assert "conv.csv" in (tmp_path / f"{name}.json").read_text()
    bad = tmp_path / "bad.csv"
    pd.DataFrame(dict(prep=["loose"], value_seed=[1.0])).to_csv(bad, index=False)
    out = subprocess.run([sys.executable] + runs[1] + ["--seed-window", str(bad), "--scale", "t"],
                         capture_output=True, text=True, cwd=REPO)
    assert out.returncode != 0 and "bad.csv lacks column(s)" in out.stderr
