"""The workflow's cost model, measured from a finished run: workflow/cost/measured.yaml.

    cost_measure.py --results results/smoke --config workflow/config/smoke.yaml \\
        [--metadata .snakemake/metadata] [--out workflow/cost/measured.yaml] [--note TEXT]

(the target `cost_measure`, rules/plan.smk, runs it for the scale of its --configfile). It reads

- the DEM runs' benchmark files (results/<scale>/dem/runs/**/*.benchmark.tsv) with their
  result files: CPU time as vibro records it (/summary loop + prepare CPU time; the benchmark's
  sampled cpu_time only for a run without it), the step loop's wall time (/summary
  loop_wall_time_s; the rest of the benchmark's s is the job's start and write-out, a time per
  job), steps (/summary steps, or the run's config): CPU and wall ms per step, per variant;
- the speed runs' (results/<scale>/speed/runs/*.benchmark.tsv): the same, as variant `speed`;
- the packings' (results/<scale>/dem/packings/*.benchmark.tsv) with their configs: wall ms per
  step of the preparation (lib/plan.prepare_seconds over the time step; the benchmark's s is
  exact). No result file of a packing is kept and the benchmark's cpu_time stops being sampled
  15 s into a job (then every 30 s), so a packing's CPU time is estimated as its wall time times
  the share of a core the same run's DEM runs had (their CPU over their loop's wall time);
- every other job's wall time from Snakemake's metadata (.snakemake/metadata: start and end of
  each output of the results tree, a job = its rule and job hash): mean wall seconds per job of
  each rule, and of all of them (for a rule this run did not have).

and writes them with the machine, the date, the commit, the source and how busy the machine
was (the DEM jobs' CPU time over their wall time; the load average now; --note, or
VIBRO_COST_NOTE). lib/plan.py reads the file for every plan and ETA.
"""
import argparse
import base64
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

import pandas as pd
import yaml

from lib.plan import DEM_RULES, REPO, prepare_seconds
from lib.runfile import read_summary
from lib.wfio import job_cpu_seconds


def benchmark(path):
    """(wall seconds, sampled CPU seconds) of a Snakemake benchmark file."""
    row = pd.read_csv(path, sep="\t").iloc[0]
    return float(row["s"]), float(row["cpu_time"])


def run_record(bench, kind):
    """{kind, steps, cpu, wall, loop_wall, cpu_from} of one DEM or speed run from its
    benchmark file and result file (vibro's CPU and step-loop wall time, when recorded)."""
    wall, sampled = benchmark(bench)
    h5 = Path(str(bench)[: -len(".benchmark.tsv")] + ".h5")
    steps, cpu, cpu_from, loop_wall = None, sampled, "benchmark", None
    if h5.is_file():
        s = read_summary(h5)
        steps = float(s["steps"]) if "steps" in s else None
        if "loop_cpu_time_s" in s:
            cpu, cpu_from = job_cpu_seconds(h5), "vibro"
        if "loop_wall_time_s" in s:
            loop_wall = min(wall, float(s["loop_wall_time_s"]))
    if steps is None:
        cfg = Path(str(bench)[: -len(".benchmark.tsv")] + ".yaml")
        if not cfg.is_file():
            return None
        t = yaml.safe_load(cfg.read_text())["time"]
        steps = (float(t.get("transient", 0)) + float(t.get("measure", 0))) / float(t["dt"])
    return {"kind": kind, "steps": steps, "cpu": cpu, "wall": wall, "loop_wall": loop_wall,
            "cpu_from": cpu_from}


def packing_record(bench):
    """A packing: its wall time (the benchmark's s, exact) and its preparation's steps; its CPU
    time is estimated in `fit` (no result file of a packing is kept, and the benchmark's
    sampled cpu_time, kept as `sampled_cpu`, stops being sampled 15 s into the job)."""
    wall, sampled = benchmark(bench)
    cfg = Path(str(bench)[: -len(".benchmark.tsv")] + ".yaml")
    if not cfg.is_file():
        return None
    c = yaml.safe_load(cfg.read_text())
    steps = prepare_seconds(c.get("scene", {}).get("prepare")) / float(c["time"]["dt"])
    return {"kind": "packing", "steps": steps, "cpu": None, "sampled_cpu": sampled, "wall": wall,
            "loop_wall": None, "cpu_from": "estimate"}


def dem_records(results):
    res = Path(results)
    out = []
    for b in sorted(res.glob("dem/runs/*/*/*.benchmark.tsv")):
        out.append(run_record(b, b.parent.parent.name))
    for b in sorted(res.glob("speed/runs/*.benchmark.tsv")):
        out.append(run_record(b, "speed"))
    for b in sorted(res.glob("dem/packings/*.benchmark.tsv")):
        out.append(packing_record(b))
    return [r for r in out if r is not None]


def metadata_jobs(metadata, results):
    """[(rule, wall seconds)] of the jobs that wrote under `results`, from Snakemake's records
    (one file per output: its path, base64, split into '@'-prefixed folders when long)."""
    prefix = str(results).rstrip("/") + "/"
    jobs = {}
    root = Path(metadata)
    if not root.is_dir():
        return []
    for f in root.rglob("*"):
        if not f.is_file():
            continue
        parts = [p[1:] if p.startswith("@") else p for p in f.relative_to(root).parts]
        try:
            name = base64.urlsafe_b64decode("".join(parts)).decode()
            rec = json.loads(f.read_text())
        except (ValueError, UnicodeDecodeError):
            continue
        if not name.startswith(prefix) or rec.get("starttime") is None:
            continue
        if rec.get("endtime") is None or rec.get("incomplete"):
            continue
        # a job's hash is its rule's and its outputs': the same for every output of one job
        key = (rec.get("rule"), rec.get("job_hash"))
        start, end = jobs.get(key, (float("inf"), float("-inf")))
        jobs[key] = (min(start, float(rec["starttime"])), max(end, float(rec["endtime"])))
    return [(rule, end - start) for (rule, _), (start, end) in jobs.items() if end >= start]


def fit(records, other_jobs):
    """The cost model: per-kind ms per step (CPU; wall of the step loop, plus the jobs' mean
    start-up and write-out time), packings per preparation step, per-rule wall s per job."""
    runs = [r for r in records if r["kind"] != "packing"]
    timed = [r for r in runs if r["cpu_from"] == "vibro" and r["loop_wall"]]
    # How much of a core the DEM jobs had (vibro's CPU over its loop's wall time): the load.
    share = (sum(r["cpu"] for r in timed) / sum(r["loop_wall"] for r in timed)) if timed else None

    def per_step(rs, what):
        return 1e3 * sum(what(r) for r in rs) / sum(r["steps"] for r in rs)

    kinds = sorted({r["kind"] for r in runs})
    model = {"cpu_ms_per_step": {}, "wall_ms_per_step": {}}
    for k in kinds:
        rs = [r for r in runs if r["kind"] == k]
        model["cpu_ms_per_step"][k] = per_step(rs, lambda r: r["cpu"])
        model["wall_ms_per_step"][k] = per_step(rs, lambda r: r["loop_wall"] or r["wall"])
    model["wall_s_per_run_start"] = (statistics.fmean(r["wall"] - r["loop_wall"] for r in timed)
                                     if timed else 0.0)
    packs = [r for r in records if r["kind"] == "packing"]
    if packs:
        for r in packs:
            r["cpu"] = r["wall"] * share if share else r["sampled_cpu"]
        model["cpu_ms_per_packing_step"] = per_step(packs, lambda r: r["cpu"])
        model["wall_ms_per_packing_step"] = per_step(packs, lambda r: r["wall"])
        model["cpu_s_per_packing"] = statistics.fmean(r["cpu"] for r in packs)
        model["wall_s_per_packing"] = statistics.fmean(r["wall"] for r in packs)
        model["sampled_cpu_s_per_packing"] = statistics.fmean(r["sampled_cpu"] for r in packs)
        model["packing_steps"] = statistics.fmean(r["steps"] for r in packs)
    others = [(rule, t) for rule, t in other_jobs if rule not in DEM_RULES]
    by_rule = {}
    for rule, t in others:
        by_rule.setdefault(rule, []).append(t)
    model["wall_s_per_job"] = {r: statistics.fmean(ts) for r, ts in sorted(by_rule.items())}
    model["wall_s_other_job"] = statistics.fmean(t for _, t in others) if others else 0.0
    model["jobs_measured"] = {"dem_run": sum(r["kind"] != "speed" for r in runs),
                              "speed_run": sum(r["kind"] == "speed" for r in runs),
                              "dem_pack": len(packs), "other": len(others)}
    model["dem_cpu_share"] = share
    return model


def machine():
    cpu = next((ln.split(":", 1)[1].strip() for ln in
                Path("/proc/cpuinfo").read_text().splitlines() if ln.startswith("model name")),
               platform.processor() or "?") if Path("/proc/cpuinfo").is_file() else "?"
    os_name = "?"
    if Path("/etc/os-release").is_file():
        for ln in Path("/etc/os-release").read_text().splitlines():
            if ln.startswith("PRETTY_NAME="):
                os_name = ln.split("=", 1)[1].strip('"')
    return {"host": platform.node(), "os": os_name, "cores": os.cpu_count(), "cpu": cpu}


def commit():
    r = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=REPO, capture_output=True,
                       text=True)
    return r.stdout.strip() or "unknown"


def rounded(x):
    if isinstance(x, dict):
        return {k: rounded(v) for k, v in x.items()}
    if isinstance(x, float):
        return float(f"{x:.4g}")
    return x


def write(model, out, scale, results, note):
    m = machine()
    newest = max((p.stat().st_mtime for p in Path(results).rglob("*.benchmark.tsv")),
                 default=None)
    date = (datetime.datetime.fromtimestamp(newest, datetime.timezone.utc)
            .strftime("%Y-%m-%d %H:%M UTC") if newest else "unknown")
    load = round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None
    share = model.get("dem_cpu_share")
    busy = (f"the DEM jobs had {100 * share:.0f} % of a core each" if share else "")
    measured_at = (f"{scale} scale, commit {commit()}, {date}, {m['os']}, {m['cores']} cores"
                   + (f", {busy}" if busy else "") + (f"; {note}" if note else ""))
    doc = {"measured_at": measured_at,
           "source": (f"{results}: {model['jobs_measured']['dem_run']} run, "
                      f"{model['jobs_measured']['speed_run']} speed-run and "
                      f"{model['jobs_measured']['dem_pack']} packing benchmark files with their "
                      f"result files and configs; {model['jobs_measured']['other']} other jobs' "
                      "times from .snakemake/metadata (scripts/cost_measure.py, target "
                      "cost_measure)"),
           "machine": m, "date": date, "load_average_at_measurement": load, "note": note or None,
           **rounded({k: v for k, v in model.items()})}
    header = (
        "# The workflow's cost model (lib/plan.py reads it for every plan and the progress log's\n"
        "# ETA), written by the target cost_measure (scripts/cost_measure.py) from a finished\n"
        "# run: DEM and speed runs per step (CPU as vibro records it; wall time of the step loop,\n"
        "# plus wall_s_per_run_start a run), packings per step of their preparation (wall time\n"
        "# from the benchmark files; CPU estimated as wall time x dem_cpu_share, the share of a\n"
        "# core the run's DEM runs had), every other job per job of its rule (wall seconds from\n"
        "# .snakemake/metadata). Wall times are the measured run's, on its machine under its\n"
        "# load (measured_at, note, dem_cpu_share). Regenerate with\n"
        "#   snakemake -s workflow/Snakefile -c2 cost_measure --forcerun cost_measure \\\n"
        "#       --configfile <the scale's config>\n")
    tmp = Path(out).with_name(f".{Path(out).name}.partial.{os.getpid()}")
    tmp.write_text(header + yaml.safe_dump(doc, sort_keys=False, width=100))
    tmp.replace(out)
    return doc


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", required=True, help="the scale's results folder")
    ap.add_argument("--config", required=True, help="the scale's workflow config")
    ap.add_argument("--metadata", default=".snakemake/metadata")
    ap.add_argument("--out", default=os.environ.get("VIBRO_COST_OUT")
                    or str(REPO / "workflow/cost/measured.yaml"))
    ap.add_argument("--note", default=os.environ.get("VIBRO_COST_NOTE", ""))
    a = ap.parse_args(argv)
    scale = yaml.safe_load(Path(a.config).read_text())["scale"]
    records = dem_records(a.results)
    if not any(r["kind"] not in ("packing", "speed") for r in records):
        print(f"cost_measure: no DEM run with a benchmark file under {a.results}: run the scale "
              "first", file=sys.stderr)
        return 1
    model = fit(records, metadata_jobs(a.metadata, a.results))
    doc = write(model, a.out, scale, a.results, a.note)
    print(f"cost_measure: wrote {a.out}: {doc['source']}")
    print(yaml.safe_dump({k: doc[k] for k in ("cpu_ms_per_step", "wall_ms_per_step")},
                         sort_keys=False), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
