"""What each scale costs, from the CPU time measured at the scale that ran: CPU seconds per
step per variant, and per packing, times the runs and packings each scale's config asks for.

  scale_cost.py --steps-per-run N --runs VARIANT:RUN.h5 ... --packs BENCH.tsv ...
                --configs smoke.yaml quick.yaml paper.yaml --measured-scale S --out OUT.csv
                [--mode-runs DEFAULT.h5 FAST.h5]

A run's CPU time is the one vibro records (wfio.job_cpu_seconds); Snakemake's benchmark files,
which miss up to 30 s at the end of a job, are used only for the packings (no result file of
theirs is kept: CPU time low by at most 30 s a packing) and for runs written before vibro
recorded its CPU time (a warning says so). A path ending in .tsv is read as a benchmark file.

The DEM part only (study runs, speed-against-error runs, packings of both): the two-block and
cross-check jobs take minutes at every scale. With --mode-runs (the speed study's runs of the
default mode and of the fast mode, same point and simulated window), core_hours_fast is the
cost with the study runs in the fast mode: their CPU time times the measured ratio fast/default
(speed and packing jobs unchanged). Per-step
costs do not depend on the window length, so a smoke or quick measurement scales to the paper.
"""
import argparse
from pathlib import Path

import pandas as pd
import yaml

from lib.points import all_packings, all_points
from lib.wfio import REPO, job_cpu_seconds as cpu_seconds, write_csv_atomic


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps-per-run", type=int, required=True)
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--packs", nargs="+", required=True)
    ap.add_argument("--configs", nargs="+", required=True)
    ap.add_argument("--measured-scale", required=True)
    ap.add_argument("--mode-runs", nargs=2, metavar=("DEFAULT_RUN", "FAST_RUN"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    fast_ratio = (cpu_seconds(a.mode_runs[1]) / cpu_seconds(a.mode_runs[0]) if a.mode_runs
                  else None)
    per_step = {}
    for item in a.runs:
        variant, path = item.split(":", 1)
        per_step.setdefault(variant, []).append(cpu_seconds(path) / a.steps_per_run)
    per_step = {v: sum(x) / len(x) for v, x in per_step.items()}
    pack_s = sum(cpu_seconds(p) for p in a.packs) / len(a.packs)
    fallback = max(per_step.values())  # a variant this scale did not run: the dearest measured
    rows = []
    for cfg_path in a.configs:
        cfg = yaml.safe_load(open(cfg_path))
        dem = cfg["dem"]
        steps = (dem["time"]["transient"] + dem["time"]["measure"]) / dem["time"]["dt"]
        pts = all_points(dem)
        run_s = sum(per_step.get(pt["variant"], fallback) * steps for pt in pts)
        # The speed-against-error runs (rules/speed.smk): one per distinct (dt, skin, lid)
        # setting, each knob varied with the others at the production setting; the vane's cost.
        sp = cfg.get("speed", {})
        speed_steps = 0.0
        if sp:
            dt0 = float(dem["time"]["dt"])
            base = Path(dem["base"]) if Path(dem["base"]).exists() else REPO / dem["base"]
            skin0 = float(yaml.safe_load(base.read_text())["neighbor"]["skin"])
            settings = ({(float(v), skin0, "spheres") for v in sp["dt_s"]}
                        | {(dt0, float(v), "spheres") for v in sp["skin_m"]}
                        | {(dt0, skin0, lid) for lid in sp["lid"]}
                        | ({(float(sp["fast"]["dt_s"]), skin0, sp["fast"]["lid"])}
                           if "fast" in sp else set()))
            window = sp["time"]["transient"] + sp["time"]["measure"]
            speed_steps = sum(window / dt for dt, _, _ in settings)
        speed_s = per_step.get("vane", fallback) * speed_steps
        packs = len(all_packings(cfg))
        total_h = (run_s + speed_s + packs * pack_s) / 3600
        fast = {}
        if fast_ratio is not None:
            fast_h = (run_s * fast_ratio + speed_s + packs * pack_s) / 3600
            fast = dict(core_hours_fast=fast_h, wall_hours_2_cores_fast=fast_h / 2,
                        fast_cost_ratio=fast_ratio)
        rows.append(dict(scale=cfg["scale"], runs=len(pts), packings=packs,
                         speed_runs=len(settings) if sp else 0,
                         steps_per_run=int(round(steps)), core_hours=total_h,
                         wall_hours_2_cores=total_h / 2, wall_hours_64_cores=total_h / 64,
                         **fast,
                         measured_at=a.measured_scale,
                         **{f"cpu_ms_per_step_{v}": 1e3 * c for v, c in sorted(per_step.items())},
                         cpu_s_per_packing=pack_s))
    df = pd.DataFrame(rows)
    write_csv_atomic(df, a.out, float_format="%.4g")
    print(df.to_string(index=False))


if __name__ == "__main__":
    main()
