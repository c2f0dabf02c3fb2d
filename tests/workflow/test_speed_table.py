"""speed_table: which reference each knob is compared with, and the lid height compared at the
lid's underside when the lid models differ (the plate's z is its underside, the glued lid's z
its members' centres, one lid radius higher)."""
import subprocess
import sys

import h5py
import pandas as pd
import pytest
import yaml

from conftest import SCRIPTS

LID_RADIUS = 0.002


def write_run(folder, name, lid, K, omega, lid_z, cpu_s=1.0):
    """A run as the speed rules leave it: RUN.yaml (scene.lid, scene.packing), RUN.h5 with a
    /summary, RUN.benchmark.tsv; the packing's sidecar holds the lid radius."""
    packing = f"{lid}_pack.csv"
    (folder / f"{packing}.geometry.yaml").write_text(yaml.safe_dump(
        {"geometry": {"lid.radius": LID_RADIUS, "lid.model": lid}}))
    (folder / f"{name}.yaml").write_text(yaml.safe_dump(
        {"scene": {"lid": {"model": lid}, "packing": packing}}))
    with h5py.File(folder / f"{name}.h5", "w") as f:
        s = f.create_group("summary")
        for k, v in dict(K=K, K_stderr=0.01 * K, mean_omega_deg_s=omega,
                         mean_omega_stderr_deg_s=0.1 * omega, lid_z_mean=lid_z,
                         lid_z_stderr=1e-5, loop_wall_time_s=cpu_s, steps=1000,
                         loop_cpu_time_s=0.8 * cpu_s, prepare_cpu_time_s=0.2 * cpu_s).items():
            s.attrs[k] = v
    # The benchmark file's CPU time as Snakemake samples it, short of the job's: not the cost.
    pd.DataFrame({"s": [cpu_s], "cpu_time": [cpu_s / 3]}).to_csv(
        folder / f"{name}.benchmark.tsv", sep="\t", index=False)
    return f"{folder / name}.h5:{folder / name}.benchmark.tsv"


@pytest.fixture
def table(tmp_path):
    # Production dt 1e-5 with the glued lid at z = 0.0343 (underside 0.0323); a finer dt; the
    # plate at dt 1e-5 (underside 0.0325); the fast mode: plate at dt 2.5e-5 (0.0321).
    runs = [("dt", "5e-06", write_run(tmp_path, "fine", "spheres", 1.0, 40.0, 0.0344)),
            ("dt", "1e-05", write_run(tmp_path, "prod", "spheres", 1.1, 50.0, 0.0343)),
            ("lid", "spheres", write_run(tmp_path, "prod2", "spheres", 1.1, 50.0, 0.0343)),
            ("lid", "plate", write_run(tmp_path, "plate", "plate", 1.21, 45.0, 0.0325)),
            ("mode", "fast", write_run(tmp_path, "fast", "plate", 0.99, 60.0, 0.0321, 0.4))]
    impact = tmp_path / "impact.csv"
    pd.DataFrame([dict(study="impact 1 m/s", knob="dt", value=1e-5, quantity="restitution",
                       result=0.44, reference=0.44, error=0.0, error_err=0.0, cost_s=0.1,
                       steps=540)]).to_csv(impact, index=False)
    out = tmp_path / "speed.csv"
    r = subprocess.run([sys.executable, str(SCRIPTS / "speed_table.py"), "--impact", str(impact),
                        "--production-dt", "1e-05", "--out", str(out)]
                       + [f"{k}:{v}:{spec}" for k, v, spec in runs],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return pd.read_csv(out)


def row(df, knob, value, quantity):
    sel = df[(df.knob == knob) & (df.value.astype(str) == value) & (df.quantity == quantity)]
    assert len(sel) == 1, (knob, value, quantity, df)
    return sel.iloc[0]


def test_dt_runs_against_the_finest(table):
    r = row(table, "dt", "1e-05", "K")
    assert r.reference == pytest.approx(1.0) and r.error == pytest.approx(0.1)


def test_fast_mode_against_the_default_mode(table):
    # The production dt's glued-lid run is the reference, not the finest dt.
    k = row(table, "mode", "fast", "K")
    assert k.reference == pytest.approx(1.1) and k.error == pytest.approx(0.11 / 1.1)
    om = row(table, "mode", "fast", "Omega")
    assert om.error == pytest.approx(10.0 / 50.0)
    # Error of the error: the two runs' standard errors in quadrature, over the reference.
    assert om.error_err == pytest.approx((6.0 ** 2 + 5.0 ** 2) ** 0.5 / 50.0)
    assert k.cost_s == pytest.approx(0.4)  # vibro's CPU time (loop + preparation)


def test_lid_height_at_the_underside_across_lid_models(table):
    # Glued lid: 0.0343 - 0.002 = 0.0323; plate 0.0325, fast 0.0321: errors of 0.6 % and 0.6 %,
    # where comparing the raw z would claim 5 % and 6 %.
    pl = row(table, "lid", "plate", "lid_z")
    assert pl.reference == pytest.approx(0.0323) and pl.result == pytest.approx(0.0325)
    fast = row(table, "mode", "fast", "lid_z")
    assert fast.error == pytest.approx(0.0002 / 0.0323)
    # Runs with one lid model compare their z as reported.
    assert row(table, "dt", "1e-05", "lid_z").reference == pytest.approx(0.0344)
