"""Speed against error table: rheometer runs with one shortcut each, against the reference
run (the finest dt for dt; the production dt's run for the skin; the first lid model, the
glued spheres, for the lid; the production setting, the default mode, for the fast mode's run,
knob `mode`), plus the impact table.

  speed_table.py --impact impact.csv --production-dt DT --out speed_vs_error.csv \
      KNOB:VALUE:RUN.h5:BENCHMARK.tsv ...

cost_s is the run's CPU time as vibro records it (wfio.job_cpu_seconds: loading the packing
included); for a run written before vibro recorded it, the Snakemake benchmark file's, which
misses up to 30 s at the end of a job.

The lid height of runs with different lid models is compared at the lid's underside: the
plate's z is its underside, the glued lid's z its members' centres, one lid radius higher (the
radius from the packing's sidecar, `lid.radius`).

For K and <Omega> the "error" is |x - x_ref| / |x_ref| with its standard error from the two
runs' block-average errors: runs that differ in dt follow different chaotic trajectories, so an
error within about two standard errors is not resolved from the statistical noise.
"""
import argparse
import math
import sys
from pathlib import Path

import h5py
import pandas as pd
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from wfio import job_cpu_seconds, write_csv_atomic  # noqa: E402

QUANTITIES = [("K", "K", "K_stderr"), ("Omega", "mean_omega_deg_s", "mean_omega_stderr_deg_s"),
              ("lid_z", "lid_z_mean", "lid_z_stderr")]


def summary(path):
    with h5py.File(path, "r") as f:
        return {k: v for k, v in f["summary"].attrs.items() if not isinstance(v, bytes)}


def lid_underside_offset(run_h5):
    """How far the lid's underside sits below the z its run reports (0 for the plate, the lid
    radius for the glued spheres), from the run's config (RUN.yaml beside RUN.h5) and its
    packing's sidecar."""
    cfg_path = Path(run_h5).with_suffix(".yaml")
    scene = yaml.safe_load(cfg_path.read_text())["scene"]
    if scene.get("lid", {}).get("model", "spheres") == "plate":
        return 0.0
    side = (cfg_path.parent / scene["packing"]).with_name(Path(scene["packing"]).name
                                                           + ".geometry.yaml")
    geometry = yaml.safe_load(side.read_text())["geometry"]
    return float(geometry["lid.radius"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--impact", required=True)
    ap.add_argument("--production-dt", required=True, help="dt of the skin and lid runs (text)")
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    runs = {}
    order = []
    for item in a.runs:
        knob, value, path, bench = item.split(":", 3)
        runs[(knob, value)] = summary(path)
        runs[(knob, value)]["lid_underside_z"] = (float(runs[(knob, value)]["lid_z_mean"])
                                                  - lid_underside_offset(path))
        runs[(knob, value)]["lid_underside_stderr"] = runs[(knob, value)]["lid_z_stderr"]
        runs[(knob, value)]["cpu_s"] = job_cpu_seconds(path, bench)
        order.append((knob, value))
    dt_ref = next(k for k in order if k[0] == "dt")
    lid_ref = next(k for k in order if k[0] == "lid")
    if ("dt", a.production_dt) not in runs:
        raise SystemExit(f"speed_table: the dt list lacks the production dt {a.production_dt}: "
                         "the skin runs have no reference (config speed.dt_s)")
    refs = {"dt": runs[dt_ref], "skin": runs[("dt", a.production_dt)], "lid": runs[lid_ref],
            "mode": runs[("dt", a.production_dt)]}
    rows = []
    for knob, value in order:
        ref = refs[knob]
        s = runs[(knob, value)]
        for q, key, err in QUANTITIES:
            if q == "lid_z" and knob in ("lid", "mode"):
                # Lid models differ: compare the underside (the bed's top).
                key, err = "lid_underside_z", "lid_underside_stderr"
            if key not in s or key not in ref:
                continue
            x, r = float(s[key]), float(ref[key])
            same = s is ref
            e = 0.0 if same else abs(x - r) / abs(r)
            ee = 0.0 if same else math.hypot(float(s[err]), float(ref[err])) / abs(r)
            rows.append(dict(study="rheometer", knob=knob,
                             value=float(value) if knob in ("dt", "skin") else value, quantity=q,
                             result=x, reference=r, error=e, error_err=ee,
                             cost_s=float(s["cpu_s"]),
                             loop_wall_time_s=float(s["loop_wall_time_s"]),
                             cost_per_step_ms=1e3 * float(s["loop_wall_time_s"]) / float(s["steps"])))
    table = pd.concat([pd.DataFrame(rows), pd.read_csv(a.impact)], ignore_index=True)
    write_csv_atomic(table, a.out, float_format="%.6g")
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
