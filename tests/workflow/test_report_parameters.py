"""The report's parameters are the ones that ran (issue 25, item 3).

Table 1 and the text take every DEM value from the study runs' /parameters (read through
lib/runfile.py), their job configs and the packings' records (PACKING.csv.geometry.yaml), and
the two-block values from the job configs; reference/parameters.yaml only gives the reference
column. The job configs here are made by the workflow's own code (make_dem_config.py --scale, as
rules/dem.smk runs it) from a smoke-like config; the run files and packing records are written
in vibro's layout (a synthetic run, no DEM job runs)."""
import copy
import hashlib
import json
import math
import shutil
import subprocess
import sys

import h5py
import numpy as np
import pytest
import yaml

import report_inputs as ri
from conftest import REPO, SCRIPTS, SNAKEMAKE, private_config
from lib import parameters, ran_parameters
from lib import report as report_lib

POUR = {"amplitude": 1.0e-3, "frequency": 50, "duration": 0.5, "taper": 8.0}


def smoke_like(tmp_path, overrides=None, pack_overrides=None):
    """workflow/config/smoke.yaml with dem.overrides and dem.pack_overrides of one's own."""
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["results"] = str(tmp_path / "results")
    if overrides:
        cfg["dem"]["overrides"] = overrides
    if pack_overrides:
        cfg["dem"]["pack_overrides"] = pack_overrides
    path = tmp_path / "scale.yaml"
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path, cfg


def make_config(*args):
    r = subprocess.run([sys.executable, str(SCRIPTS / "make_dem_config.py"), *map(str, args)],
                       cwd=REPO, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return yaml.safe_load(open(args[-1]).read())


# What vibro fills in that a job config leaves at its defaults (docs/rheometer.md), as
# /parameters carries it.
VIBRO_DEFAULTS = {
    "scene.count": 2600, "scene.radius": 0.002, "scene.density": 8057.0,
    "scene.container.disk_radius": 0.01, "scene.container.cone_height": 0.015,
    "scene.container.radius": 0.045, "scene.container.height": 0.1,
    "scene.blade.long": 10, "scene.blade.high": 4, "scene.blade.radius": 0.002,
    "scene.blade.spacing": 0.003, "scene.blade.center_z": 0.02, "scene.blade.density": 8057.0,
    "scene.lid.count_target": 1773, "scene.lid.members": 1780, "scene.lid.radius": 0.002,
    "scene.lid.gap": 2.0e-4, "scene.prepare.pour_shake.amplitude": 0.0,
    "scene.prepare.pour_shake.frequency": 50.0, "scene.prepare.pour_shake.duration": 0.0,
    "scene.prepare.pour_shake.taper": 0.0, "stability.max_overlap_ratio": 0.5,
}
PREPARE = {"settle_time": 0.3, "pour_shake": {"amplitude": 0.0, "frequency": 50, "duration": 0.0,
                                              "taper": 0.0},
           "compact": {"amplitude": 3.0e-4, "frequency": 50, "time": 0.2}, "rest_time": 0.1,
           "lid_settle_time": 0.15}


def flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flat(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def write_run(cfg_path, h5_path):
    """A run file with the /parameters vibro writes for the job config cfg_path (and its
    digest file, which lib/runfile.py checks)."""
    cfg = yaml.safe_load(cfg_path.read_text())
    sc = cfg["scene"]
    p = dict(VIBRO_DEFAULTS)
    for k, v in flat({"scene": {k: v for k, v in sc.items() if k not in ("container", "lid")},
                      "material": cfg["material"], "time": cfg["time"],
                      "neighbor": cfg["neighbor"]}).items():
        p[k] = v
    p["scene.amplitude"] = float(sc["amplitude"])
    p["scene.vane"] = int(bool(sc["vane"]))
    p["scene.lid.model"] = sc["lid"]["model"]
    p["scene.packing"] = str(cfg_path.parent / sc["packing"])
    p["material.tangential_damping"] = int(bool(cfg["material"]["tangential_damping"]))
    p["gravity.x"], p["gravity.y"], p["gravity.z"] = map(float, cfg["gravity"])
    p["scene.lid.mass"] = float(sc["pressure"]) * math.pi * 0.045 ** 2 / 9.81
    p["seed"] = int(cfg["seed"])
    with h5py.File(h5_path, "w") as f:
        g = f.create_group("parameters")
        for k, v in p.items():
            if isinstance(v, str):
                g.attrs[k] = np.bytes_(v)
            elif isinstance(v, bool) or isinstance(v, int):
                g.attrs[k] = np.int64(v)
            else:
                g.attrs[k] = np.float64(float(v))
        f.create_group("summary").attrs["K"] = 1.0e-7
    digest = hashlib.sha256(h5_path.read_bytes()).hexdigest()
    (h5_path.parent / (h5_path.name + ".sha256")).write_text(f"{digest}  {h5_path.name}\n")


def write_record(pack_cfg, csv_path):
    """The packing CSV and the record vibro writes beside it, from the pack job's config."""
    prep = copy.deepcopy(PREPARE)
    for k, v in pack_cfg["scene"].get("prepare", {}).items():
        if isinstance(v, dict):
            prep[k].update(v)
        else:
            prep[k] = v
    csv_path.write_text("id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n")
    record = {"geometry": {"count": 2600, "radius": 0.002},
              "prepared_with": dict(pressure=pack_cfg["scene"]["pressure"], **prep),
              "packing": {"solid_fraction": 0.57}}
    (csv_path.parent / (csv_path.name + ".geometry.yaml")).write_text(yaml.safe_dump(record))


POINTS = [("vane", "novane", 58, 150, 92), ("vane", "novane", 14, 400, 31),
          ("novane", "novane", 58, 150, 92), ("wallpower", "novane", 26, 50, 92)]


def scale_jobs(tmp_path, overrides=None, pack_overrides=None):
    """The job configs the rules would write for a few points of a smoke-like scale (its
    packings and runs), with run files and packing records: (runs [(variant, RUN.h5)], records)."""
    scale, cfg = smoke_like(tmp_path, overrides, pack_overrides)
    res = tmp_path / "results/smoke/dem"
    (res / "packings").mkdir(parents=True)
    records, runs = [], []
    for variant, _, a, f, p in POINTS:
        kind = "vane" if variant == "vane" else "novane"
        csv = res / "packings" / f"{kind}_p{p}_s1.csv"
        if not csv.exists():
            pack = make_config("pack", "--scale", scale, "--pressure", p, "--seed", 1,
                               "--vane", int(kind == "vane"), "--packing", csv,
                               "--out", csv.with_suffix(".yaml"))
            write_record(pack, csv)
            records.append(str(csv) + ".geometry.yaml")
        out = res / "runs" / variant / f"p{p}_s1" / f"A{a}um_f{f}Hz.yaml"
        out.parent.mkdir(parents=True, exist_ok=True)
        make_config("run", "--scale", scale, "--variant", variant, "--amplitude-um", a,
                    "--frequency", f, "--pressure", p, "--seed", 1, "--packing", csv,
                    "--out", out)
        write_run(out, out.with_suffix(".h5"))
        runs.append((variant, str(out.with_suffix(".h5"))))
    return runs, records, cfg


def report(tmp_path, runs, records, cfg, reference=REPO / "reference/parameters.yaml"):
    """report_inputs.py on these runs and records (claims and cross-check tables minimal)."""
    (tmp_path / "claims.csv").write_text("claim,text,measured,tolerance,verdict\nc,t,1,>0,holds\n")
    (tmp_path / "xc.csv").write_text(
        "case,quantity,deviation,tolerance,unit,within_tolerance,test_passed,detail\n"
        "head_on_slow,x,0,1e-10,relative,True,True,\n")
    (tmp_path / "job.yaml").write_text(
        "model: {kind: two_block, beta: 1.5, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}\n"
        "drive: {A: [0.03], F_P: 0.01}\nsweep: {Gamma: {min: 0.003, max: 30.0, n: 4}}\n")
    section = {"scale": "smoke", "dem": cfg["dem"], "report": {}, "experiment": {}}
    argv = ["--outdir", str(tmp_path / "gen"), "--tex-dir", str(tmp_path),
            "--claims", str(tmp_path / "claims.csv"), "--crosscheck", str(tmp_path / "xc.csv"),
            "--parameters", str(reference), "--figures", "[]", "--section", json.dumps(section),
            "--twoblock", f"fig7={tmp_path / 'job.yaml'}",
            "--runs", *[f"{v}={p}" for v, p in runs], "--packing-records", *records]
    assert ri.main(argv) == 0
    return {p.name: p.read_text() for p in (tmp_path / "gen").iterdir()}


def table_row(parameters_tex, key):
    """The cells of Table 1's row for KEY."""
    tex_key = r"\texttt{" + key.replace("_", r"\_").replace(".", r".\allowbreak{}").replace(
        r"\_", r"\_\allowbreak{}") + "}"
    line = next(ln for ln in parameters_tex.splitlines() if f"& {tex_key} &" in ln)
    return [c.strip() for c in line.rstrip(" \\").split("&")]


def test_a_torque_set_in_the_scale_config_is_the_torque_of_table_1(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path, overrides={"scene.torque": 0.009})
    out = report(tmp_path, runs, records, cfg)
    m = out["macros.tex"]
    assert r"\vbdef{par:scene.torque}{0.009~N\,m}" in m        # what ran (text: T = ...)
    assert r"\vbdef{ref:scene.torque}{0.006~N\,m}" in m        # the seed's, for comparison
    row = table_row(out["parameters.tex"], "scene.torque")
    assert row[2] == r"\textbf{0.009}" and row[3] == "0.006", row   # ran (bold: differs), ref
    # the rest of the scene came from the runs too: several pressures, and the lid's mass
    assert r"\vbdef{par:scene.pressure}{31, 92~Pa}" in m
    assert r"\vbdef{par:scene.lid.mass}{0.0201, 0.0597~kg}" in m
    # the walls' friction from the job configs, per kind of run
    assert table_row(out["parameters.tex"], "scene.container.friction")[2] == (
        r"\textbf{off (wallpower); on (novane, vane)}")
    assert r"\vbdef{dem:transient}{0.02}" in m and r"\vbran" + "true" in m


def test_without_an_override_the_torque_is_the_reference_and_not_bold(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path)
    out = report(tmp_path, runs, records, cfg)
    assert table_row(out["parameters.tex"], "scene.torque")[2:4] == ["0.006", "0.006"]


def test_the_reference_file_is_not_the_source_of_what_ran(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path, overrides={"scene.torque": 0.009})
    text = (REPO / "reference/parameters.yaml").read_text().replace(
        "key: scene.torque, value: 0.006", "key: scene.torque, value: 0.5")
    assert "value: 0.5" in text
    (tmp_path / "ref.yaml").write_text(text)
    out = report(tmp_path, runs, records, cfg, reference=tmp_path / "ref.yaml")
    assert r"\vbdef{par:scene.torque}{0.009~N\,m}" in out["macros.tex"]
    assert table_row(out["parameters.tex"], "scene.torque")[2:4] == [r"\textbf{0.009}", "0.5"]


def test_the_scales_pack_overrides_show_in_the_preparation_text(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path, pack_overrides={"scene.prepare.pour_shake": POUR})
    out = report(tmp_path, runs, records, cfg)
    prep = out["preparation.tex"]
    # the shaken pour, with the numbers the packings' records carry
    assert ("while the container is shaken vertically (the shaken pour: amplitude 1~mm, 50~Hz) "
            "at full amplitude for 0.5~s, then with an amplitude stepping down to zero over "
            "8~s") in " ".join(prep.split())
    assert "The 3 packings the runs of this build started from" in prep
    assert r"\texttt{dem.pack\_overrides} (\texttt{scene.prepare.pour\_shake})" in prep
    # against the base configuration, which the runs' own /parameters carry
    assert r"\texttt{pour\_shake.amplitude} 0.001 (base 0)" in prep
    assert r"\texttt{pour\_shake.taper} 8 (base 0)" in prep
    row = table_row(out["parameters.tex"], "scene.prepare.pour_shake.amplitude")
    assert row[2:4] == [r"\textbf{0.001}", "0"]
    assert r"\vbdef{par:scene.prepare.pour_shake.duration}{0.5~s}" in out["macros.tex"]


def test_the_base_preparation_is_described_without_a_shaken_pour(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path)
    prep = " ".join(report(tmp_path, runs, records, cfg)["preparation.tex"].split())
    assert "shaken" not in prep.replace("shaking", "")
    assert ("are compacted by a strong shaking (amplitude 0.3~mm, 50~Hz, for 0.2~s" in prep)
    assert r"the scale sets no \texttt{dem.pack\_overrides}" in prep


def test_packings_prepared_apart_get_a_sentence_each():
    base = {"pressure": 92, "settle_time": 0.3, "pour_shake.amplitude": 0, "compact.amplitude":
            3e-4, "compact.frequency": 50, "compact.time": 0.2, "rest_time": 0.1,
            "lid_settle_time": 0.15}
    lattice = dict(base, **{"insertion.kind": "lattice", "insertion.spacing": 0.0042,
                            "compact.time": 0})
    ran = {"runs": [], "twoblock": {},
           "packings": [{"path": "a", "kind": "vane", "prepared": base},
                        {"path": "b", "kind": "novane", "prepared": base},
                        {"path": "c", "kind": "plate", "prepared": lattice}]}
    text = " ".join(report_lib.preparation_tex(ran, {}).split())
    assert "Packings of kind novane, vane (2): The grains are placed at random" in text
    assert ("Packings of kind plate (1): The grains are placed on the nodes of a simple cubic "
            "lattice (spacing 4.2~mm)") in text
    assert "are not shaken again after the pour (no compaction phase)" in text


def test_a_run_whose_packing_record_is_not_given_is_refused(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path)
    with pytest.raises(SystemExit, match=r"started from the packing .*vane_p92_s1.csv, whose "
                                         r"record .* is not among the packing records"):
        report(tmp_path, runs, [r for r in records if "/vane_p92" not in r], cfg)


def test_a_damaged_run_file_is_refused_by_the_one_reader(tmp_path):
    runs, records, cfg = scale_jobs(tmp_path)
    path = runs[0][1]
    with h5py.File(path, "a") as f:          # changed after vibro wrote its digest
        f["parameters"].attrs["scene.torque"] = 0.1
    with pytest.raises(SystemExit, match="does not match its digest file"):
        report(tmp_path, runs, records, cfg)


def test_without_runs_the_text_falls_back_to_the_reference_values(tmp_path):
    out = report(tmp_path, [], [], {"dem": {"enabled": False}})
    m = out["macros.tex"]
    assert r"\vbranfalse" in m and r"\vbdef{par:scene.torque}{0.006~N\,m}" in m
    assert table_row(out["parameters.tex"], "scene.torque")[2:4] == ["--", "0.006"]
    # the two-block rows come from the job configs even so
    assert table_row(out["parameters.tex"], "model.beta")[2] == "1.5"
    assert "no DEM job ran" in out["preparation.tex"]


def test_every_reference_row_says_where_its_value_in_the_runs_is():
    rows = parameters.load(REPO / "reference/parameters.yaml")
    assert [r["key"] for r in rows if r["key"] not in ran_parameters.SPECS] == []
    ran = {"runs": [], "packings": [], "twoblock": {}}
    with pytest.raises(ran_parameters.RanError, match="does not say where"):
        ran_parameters.row_values([dict(rows[0], key="scene.new_knob")], ran)


def test_the_reference_agrees_with_the_base_job_config():
    """Every value workflow/config/dem/rheometer.yaml sets is the reference value of its row, so
    the two files cannot drift apart unseen (the report shows the runs' values beside them)."""
    base = yaml.safe_load((REPO / "workflow/config/dem/rheometer.yaml").read_text())
    values = flat(base)
    values["gravity"] = -float(base["gravity"][2])
    rows = {r["key"]: r["value"] for r in parameters.load(REPO / "reference/parameters.yaml")}
    checked, wrong = [], []
    for key, ref in rows.items():
        if key not in values:
            continue
        got = values[key]
        checked.append(key)
        if isinstance(got, bool):
            got = "on" if got else "off"
        same = (str(got) == str(ref) if isinstance(ref, str)
                else math.isclose(float(got), float(ref), rel_tol=1e-12))
        if not same:
            wrong.append(f"{key}: base {got!r}, reference {ref!r}")
    assert wrong == []
    assert {"scene.torque", "material.kn", "time.dt", "scene.prepare.settle_time",
            "scene.prepare.compact.amplitude", "gravity"} <= set(checked)


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_the_report_rule_reads_the_runs_and_the_packing_records(tmp_path):
    cfg = private_config(tmp_path, "smoke")
    res = f"{tmp_path}/results/smoke"
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", f"{res}/report/generated/macros.tex",
                        "-n", "-p", "--nolock", "--configfile", str(cfg)], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    cmd = next(ln for ln in r.stdout.splitlines()
               if "report_inputs.py" in ln and "--outdir" in ln)
    assert f" --runs novane={res}/dem/runs/novane/p92_s1/A14um_f50Hz.h5 " in cmd
    assert f" vane={res}/dem/runs/vane/p92_s1/A58um_f150Hz.h5 " in cmd
    assert f"wallpower={res}/dem/runs/wallpower/p92_s1/A26um_f50Hz.h5" in cmd
    assert f" --packing-records {res}/dem/packings/novane_p31_s1.csv.geometry.yaml" in cmd
    block = r.stdout[r.stdout.index("rule report_inputs:"):]
    inputs = block[:block.index("\n    output:")]
    assert f"{res}/dem/runs/vane/p92_s1/A58um_f150Hz.yaml" in inputs   # the job configs
    assert f"{res}/dem/packings/vane_p92_s1.csv.geometry.yaml" in inputs


def test_wall_friction_is_read_from_the_run_file_before_its_yaml():
    # A run that records scene.container.friction is reported by it even where its YAML says
    # otherwise or nothing; a run from before vibro recorded it falls back to the YAML, where an
    # absent key is vibro's default (on).
    from lib import ran_parameters as rp
    on, off = rp._onoff(True), rp._onoff(False)
    assert on != off
    yaml_on = {"scene": {"container": {"friction": True}}}
    assert rp._friction({"params": {"scene.container.friction": 0}, "config": yaml_on}) == off
    assert rp._friction({"params": {"scene.container.friction": 1}, "config": {}}) == on
    assert rp._friction({"params": {}, "config": {"scene": {"container": {"friction": False}}}}) \
        == off
    assert rp._friction({"params": {}, "config": {}}) == on
