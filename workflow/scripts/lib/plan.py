"""What a workflow target will run and what it will cost, before it starts.

workflow/scripts/plan.py runs `snakemake -n` for the targets (nothing is executed), and this
module counts the jobs per rule and estimates the CPU time of the DEM jobs from measured
per-step costs: this scale's own results/<scale>/cost/scales.csv when it exists (rule
dem_cost), otherwise workflow/cost/measured.yaml. The Snakefile's `onstart` prints the same
summary from its DAG before any real run (rules/plan.smk), so every target says what it costs
before it starts.

Only the DEM jobs are costed (runs, packings, speed runs: they are the hours); the other jobs
(two-block sweeps, cross-check, tables, figures, report) are counted and take minutes.
"""
import re
from collections import Counter
from pathlib import Path

import pandas as pd
import yaml

REPO = Path(__file__).resolve().parents[3]
MEASURED = REPO / "workflow/cost/measured.yaml"
DEM_RULES = ("dem_run", "dem_pack", "speed_run")


def load_costs(results_dir, measured=MEASURED):
    """{'ms': {variant: CPU ms per step}, 's_pack': CPU s per packing, 'source': text}."""
    own = Path(results_dir) / "cost" / "scales.csv"
    if own.is_file():
        row = pd.read_csv(own).iloc[0]
        ms = {c[len("cpu_ms_per_step_"):]: float(row[c]) for c in row.index
              if c.startswith("cpu_ms_per_step_")}
        return {"ms": ms, "s_pack": float(row["cpu_s_per_packing"]),
                "source": f"{own} (measured at scale {row['measured_at']})"}
    m = yaml.safe_load(Path(measured).read_text())
    return {"ms": {k: float(v) for k, v in m["cpu_ms_per_step"].items()},
            "s_pack": float(m["cpu_s_per_packing"]),
            "source": f"{Path(measured).relative_to(REPO)} ({m['measured_at']})"}


def job_cpu_s(rule, wildcards, config, costs):
    """Estimated CPU seconds of one job, or None for a job that is not costed."""
    ms = costs["ms"]
    dearest = max(ms.values())
    if rule == "dem_run":
        t = config["dem"]["time"]
        steps = (t["transient"] + t["measure"]) / t["dt"]
        return steps * ms.get(wildcards.get("variant"), dearest) / 1e3
    if rule == "dem_pack":
        return costs["s_pack"]
    if rule == "speed_run":
        t = config["speed"]["time"]
        steps = (t["transient"] + t["measure"]) / float(wildcards["dt"])
        return steps * ms.get("vane", dearest) / 1e3
    return None


def _duration(seconds):
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def dem_estimate(jobs, config, cores=None, costs=None):
    """(DEM job counts per rule, CPU seconds, wall seconds on `cores` or None, costs) of jobs."""
    costs = costs or load_costs(f"{config['results']}/{config['scale']}")
    counts = Counter(rule for rule, _ in jobs)
    cpu = sum(job_cpu_s(rule, wc, config, costs) or 0.0 for rule, wc in jobs)
    dem = {r: counts[r] for r in DEM_RULES if counts[r]}
    wall = cpu / max(1, min(int(cores), sum(dem.values()))) if cores and dem else None
    return dem, cpu, wall, costs


def summary(jobs, config, cores=None, costs=None):
    """Lines that say what the jobs (a list of (rule, wildcards dict)) are and cost."""
    if not jobs:
        return ["plan: nothing to run"]
    counts = Counter(rule for rule, _ in jobs)
    lines = [f"plan: scale {config['scale']}, {len(jobs)} jobs: "
             + ", ".join(f"{r} {n}" for r, n in sorted(counts.items(),
                                                       key=lambda x: (-x[1], x[0])))]
    dem, cpu, wall, costs = dem_estimate(jobs, config, cores, costs)
    if dem:
        what = ", ".join(f"{n} {r}" for r, n in dem.items())
        text = f"plan: DEM jobs ({what}): about {_duration(cpu)} of CPU"
        if wall is not None:
            text += f", {_duration(wall)} of wall time on {cores} cores"
        lines.append(text + f"; per-step costs from {costs['source']}")
    else:
        lines.append("plan: no DEM job (the other jobs take seconds to minutes)")
    return lines


def default_scale_warning(jobs, config, default_configfile, cores=None, costs=None):
    """The line printed first when no --configfile was given and the targets would run DEM
    jobs: the scale that was picked for the user, its job count and its cost (empty list when
    no DEM job would run)."""
    dem, cpu, wall, costs = dem_estimate(jobs, config, cores, costs)
    if not dem:
        return []
    cost = f"about {_duration(cpu)} of CPU"
    if wall is not None:
        cost += f", {_duration(wall)} of wall time on {cores} cores"
    return [f"plan: WARNING: no --configfile given, so this is the default scale "
            f"{config['scale']} ({default_configfile}): {len(jobs)} jobs, "
            f"{sum(dem.values())} of them DEM jobs, {cost}. Stop now (Ctrl-C) and add "
            "--configfile workflow/config/smoke.yaml for the CI-sized run, or give the scale "
            "you mean; workflow/scripts/plan.py TARGET prints a plan without running anything."]


def parse_dry_run(text):
    """(rule, wildcards) of every job a `snakemake -n` listing shows."""
    jobs, current = [], None
    for line in text.splitlines():
        m = re.match(r"^(?:local)?rule (\w+):$", line.strip())
        if m:
            current = [m[1], {}]
            jobs.append(current)
            continue
        m = re.match(r"^wildcards: (.*)$", line.strip())
        if m and current is not None:
            current[1].update(kv.split("=", 1) for kv in m[1].split(", ") if "=" in kv)
    return [(r, wc) for r, wc in jobs]
