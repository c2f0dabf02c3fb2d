"""What a workflow target will run and what it will cost, before it starts.

workflow/scripts/plan.py runs `snakemake -n` for the targets (nothing is executed), and this
module counts the jobs per rule and estimates their cost from the measured cost model
workflow/cost/measured.yaml (written by the target `cost_measure`, scripts/cost_measure.py,
from the benchmark files and job times of a finished run):

- DEM runs and speed runs: CPU and wall milliseconds per step (per variant), plus a wall time
  per run for its start and write-out;
- packings: CPU and wall milliseconds per step of the preparation (its simulated time, the
  pour, the shaking, the settling and the lid's fall, over the time step), so that a
  compacting shaken pour (quick, paper) costs its own length and not the loose pour's;
- every other job (configs, two-block sweeps, cross-check, tables, figures, the report): the
  measured wall seconds per job of its rule, or of an average other job for a rule the
  measurement did not run.

Estimates: the DEM jobs' CPU time (and that over the cores: their wall time on an idle
machine, were nothing else to run); and the wall time of all the jobs scheduled on the cores
with their dependencies (`schedule`), at the pace of the measured run (its machine and its
load, which measured.yaml states) and on idle cores (DEM jobs at their CPU time, the others at
their measured time times the share of a core the measured run's DEM jobs had). A scale's
own results/<scale>/cost/scales.csv (rule dem_cost), when it exists, replaces the DEM jobs' CPU
per step (this machine's); the packings' and the wall-time model come from measured.yaml.

The Snakefile prints the same summary from its DAG before any real run (rules/plan.smk,
`PlanAtStart`) and hands the per-job estimates to the progress log (scripts/progress_log.py,
the ETA).
"""
import heapq
import re
from collections import Counter
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[3]
MEASURED = REPO / "workflow/cost/measured.yaml"
DEM_RULES = ("dem_run", "dem_pack", "speed_run")
# Rules whose job takes every core the workflow has (the thread timing runs nothing beside it).
ALL_CORES_RULES = ("dem_thread_choice",)
# The preparation's phases (docs/packing.md) and vibro's defaults (docs/rheometer.md).
PREPARE_DEFAULTS = {"settle_time": 0.3, "compact": {"time": 0.2}, "rest_time": 0.1,
                    "lid_settle_time": 0.15, "pour_shake": {"duration": 0.0, "taper": 0.0}}


def load_costs(results_dir, measured=MEASURED):
    """The cost model: {'ms': {variant: CPU ms per step}, 's_pack': CPU s per packing,
    'source': text} and, from a measured.yaml that has them, 'pack_ms' (CPU ms per packing
    step), 'wall_ms' (the step loop's wall ms per step), 'run_start_s' (a run's wall time
    beside its loop), 'wall_pack_ms', 'rule_s' ({rule: wall s per job}), 'other_s' and
    'wall_source'. This scale's own cost/scales.csv, when it exists, replaces the DEM runs' CPU
    per step (and the CPU per packing, when the model has none per preparation step)."""
    m = yaml.safe_load(Path(measured).read_text())
    try:
        shown = Path(measured).resolve().relative_to(REPO)
    except ValueError:
        shown = Path(measured)
    source = f"{shown} ({m['measured_at'].split('; ')[0]})"  # without the note on the load
    costs = {"ms": {k: float(v) for k, v in m["cpu_ms_per_step"].items()},
             "s_pack": float(m.get("cpu_s_per_packing", 0.0)), "source": source}
    if "cpu_ms_per_packing_step" in m:
        costs["pack_ms"] = float(m["cpu_ms_per_packing_step"])
    if "wall_ms_per_step" in m:
        costs["wall_ms"] = {k: float(v) for k, v in m["wall_ms_per_step"].items()}
    if "wall_s_per_run_start" in m:
        costs["run_start_s"] = float(m["wall_s_per_run_start"])
    if "wall_ms_per_packing_step" in m:
        costs["wall_pack_ms"] = float(m["wall_ms_per_packing_step"])
    if "wall_s_per_job" in m:
        costs["rule_s"] = {k: float(v) for k, v in m["wall_s_per_job"].items()}
        costs["other_s"] = float(m.get("wall_s_other_job", 0.0))
        costs["cpu_share"] = float(m["dem_cpu_share"]) if m.get("dem_cpu_share") else None
        costs["wall_source"] = source
    own = Path(results_dir) / "cost" / "scales.csv"
    if own.is_file():
        import pandas as pd  # only here: the progress log imports this module at startup
        row = pd.read_csv(own).iloc[0]
        costs["ms"] = {c[len("cpu_ms_per_step_"):]: float(row[c]) for c in row.index
                       if c.startswith("cpu_ms_per_step_")}
        # its packings' CPU time is the benchmark files' sampled one (low); the model's per
        # preparation step, when it has one, stays
        costs["s_pack"] = float(row["cpu_s_per_packing"])
        costs["source"] = f"{own} (measured at scale {row['measured_at']})"
    return costs


def _base_config(config):
    base = Path(config["dem"]["base"])
    base = base if base.is_file() else REPO / base
    return yaml.safe_load(base.read_text())


def prepare_seconds(prepare):
    """Simulated seconds of a preparation (a config's scene.prepare, vibro's defaults for what
    it leaves out): shaken pour and its taper, settling, compaction, rest, the lid's settling."""
    prep = {**PREPARE_DEFAULTS, **(prepare or {})}
    shake = prep.get("pour_shake") or {}
    return (float(prep.get("settle_time") or 0) + float(shake.get("duration") or 0)
            + float(shake.get("taper") or 0) + float((prep.get("compact") or {}).get("time") or 0)
            + float(prep.get("rest_time") or 0) + float(prep.get("lid_settle_time") or 0))


def packing_steps(config):
    """Steps of one packing of the scale: its preparation's simulated time over the time step,
    from the base config (dem.base) with the scale's dem.pack_overrides."""
    base = _base_config(config)
    prep = dict(base.get("scene", {}).get("prepare", {}))
    dt = float(base.get("time", {}).get("dt", 1e-5))
    for key, value in config["dem"].get("pack_overrides", {}).items():
        if key.startswith("scene.prepare."):
            path = key[len("scene.prepare."):].split(".")
            target = prep
            for p in path[:-1]:
                target[p] = dict(target.get(p) or {})
                target = target[p]
            target[path[-1]] = value
        elif key == "time.dt":
            dt = float(value)
    return prepare_seconds(prep) / dt


def run_steps(rule, wildcards, config):
    """Steps of a DEM run (rule dem_run) or a speed run (speed_run), else None."""
    if rule == "dem_run":
        t = config["dem"]["time"]
        return (t["transient"] + t["measure"]) / t["dt"]
    if rule == "speed_run":
        t = config["speed"]["time"]
        return (t["transient"] + t["measure"]) / float(wildcards["dt"])
    return None


def _per_step(table, rule, wildcards):
    dearest = max(table.values())
    if rule == "speed_run":
        return table.get("speed", table.get("vane", dearest))
    return table.get(wildcards.get("variant"), dearest)


def job_cpu_s(rule, wildcards, config, costs):
    """Estimated CPU seconds of one DEM job, or None for a job that is not a DEM job."""
    steps = run_steps(rule, wildcards, config)
    if steps is not None:
        return steps * _per_step(costs["ms"], rule, wildcards) / 1e3
    if rule == "dem_pack":
        if "pack_ms" in costs:
            return packing_steps(config) * costs["pack_ms"] / 1e3
        return costs["s_pack"]
    return None


def job_wall_s(rule, wildcards, config, costs):
    """Estimated wall seconds of one job at the pace of the measured run (its machine and its
    load): DEM jobs from the wall time per step, other jobs from their rule's measured time, a
    target rule (costs['norun'], rules with nothing to run, as `all`) none."""
    if rule in costs.get("norun", ()):
        return 0.0
    steps = run_steps(rule, wildcards, config)
    if steps is not None and "wall_ms" in costs:
        return (steps * _per_step(costs["wall_ms"], rule, wildcards) / 1e3
                + costs.get("run_start_s", 0.0))
    if rule == "dem_pack" and "wall_pack_ms" in costs:
        return packing_steps(config) * costs["wall_pack_ms"] / 1e3
    cpu = job_cpu_s(rule, wildcards, config, costs)
    if cpu is not None:
        return cpu
    return costs.get("rule_s", {}).get(rule, costs.get("other_s", 0.0))


def job_threads(rule, cores):
    return max(1, int(cores)) if cores and rule in ALL_CORES_RULES else 1


def schedule(durations, deps=None, cores=None, threads=None):
    """Wall seconds to run jobs {id: seconds} that wait for their deps {id: ids} on `cores`
    (None: as many as the jobs), each taking threads[id] cores (default 1): greedy list
    scheduling, the ready job with the longest chain of jobs after it first (what a scheduler
    that keeps the cores busy achieves; Snakemake's own order can only be as good)."""
    deps = {j: {d for d in (deps or {}).get(j, ()) if d in durations} for j in durations}
    threads = threads or {}
    cores = cores or max(1, len(durations))
    after = {j: [] for j in durations}
    for j, ds in deps.items():
        for d in ds:
            after[d].append(j)
    chain = {}
    for j in _topological(durations, deps, after)[::-1]:
        chain[j] = durations[j] + max((chain[a] for a in after[j]), default=0.0)
    waiting = {j: len(ds) for j, ds in deps.items()}
    ready = [(-chain[j], str(j), j) for j, n in waiting.items() if n == 0]
    heapq.heapify(ready)
    running, now, free = [], 0.0, cores
    while ready or running:
        held = []
        while ready:
            item = heapq.heappop(ready)
            need = min(cores, threads.get(item[2], 1))
            if need <= free:
                free -= need
                heapq.heappush(running, (now + durations[item[2]], str(item[2]), item[2], need))
            else:
                held.append(item)
                if free == 0:
                    break
        for item in held:
            heapq.heappush(ready, item)
        if not running:
            break  # a job that needs more cores than there are cannot wait for ever
        now, _, j, need = heapq.heappop(running)
        free += need
        for a in after[j]:
            waiting[a] -= 1
            if waiting[a] == 0:
                heapq.heappush(ready, (-chain[a], str(a), a))
    return now


def _topological(durations, deps, after):
    order, count = [], {j: len(deps[j]) for j in durations}
    todo = [j for j, n in count.items() if n == 0]
    while todo:
        j = todo.pop()
        order.append(j)
        for a in after[j]:
            count[a] -= 1
            if count[a] == 0:
                todo.append(a)
    return order + [j for j in durations if count[j] > 0]  # a cycle cannot happen; never lose one


def _duration(seconds):
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def dem_estimate(jobs, config, cores=None, costs=None):
    """(DEM job counts per rule, CPU seconds, wall seconds on `cores` or None, costs) of jobs:
    the DEM jobs' CPU time, and that CPU time over the cores (an idle machine)."""
    costs = costs or load_costs(f"{config['results']}/{config['scale']}")
    counts = Counter(rule for rule, _ in jobs)
    cpu = sum(job_cpu_s(rule, wc, config, costs) or 0.0 for rule, wc in jobs)
    dem = {r: counts[r] for r in DEM_RULES if counts[r]}
    wall = cpu / max(1, min(int(cores), sum(dem.values()))) if cores and dem else None
    return dem, cpu, wall, costs


def job_estimates(jobs, config, costs):
    """Wall seconds of each job (a list of (rule, wildcards)) at the measured run's pace."""
    return [job_wall_s(rule, wc, config, costs) for rule, wc in jobs]


def job_idle_s(rule, wildcards, config, costs):
    """Estimated wall seconds of one job on a core of its own: a DEM job's CPU time, another
    job's measured wall time times the share of a core the measured run's jobs had."""
    cpu = job_cpu_s(rule, wildcards, config, costs)
    if cpu is not None:
        return cpu
    if rule in costs.get("norun", ()):
        return 0.0
    share = costs.get("cpu_share") or 1.0
    return costs.get("rule_s", {}).get(rule, costs.get("other_s", 0.0)) * min(1.0, share)


def all_jobs_wall(jobs, config, cores=None, costs=None, deps=None):
    """{'pace': wall seconds of all the jobs on `cores` with their dependencies at the pace of
    the measured run (its machine and load), 'idle': the same on idle cores, 'dem' and 'other':
    the summed seconds of the DEM jobs and of the others at that pace, 'share': the share of a
    core the measured run's DEM jobs had}; None when the cost model has no wall times (a
    measured.yaml from before the model of every job)."""
    costs = costs or load_costs(f"{config['results']}/{config['scale']}")
    if "rule_s" not in costs:
        return None
    est = job_estimates(jobs, config, costs)
    idle = [job_idle_s(r, wc, config, costs) for r, wc in jobs]
    threads = {i: job_threads(r, cores) for i, (r, _) in enumerate(jobs)}
    dem = sum(e for e, (r, _) in zip(est, jobs) if r in DEM_RULES)
    return {"pace": schedule(dict(enumerate(est)), deps, cores, threads),
            "idle": schedule(dict(enumerate(idle)), deps, cores, threads),
            "dem": dem, "other": sum(est) - dem, "share": costs.get("cpu_share")}


def summary(jobs, config, cores=None, costs=None, deps=None):
    """Lines that say what the jobs (a list of (rule, wildcards dict)) are and cost; deps
    ({index: indices of the jobs it waits for}) make the wall time of all jobs a schedule,
    without them the jobs are taken as independent."""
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
            text += (f", {_duration(wall)} of wall time on {cores} cores"
                     " if they had nothing else to do")
        lines.append(text + f"; per-step costs from {costs['source']}")
    else:
        lines.append("plan: no DEM job")
    every = all_jobs_wall(jobs, config, cores, costs, deps)
    if every is not None:
        on = f"on {cores} cores" if cores else "with a core for every job"
        n_other = len(jobs) - sum(dem.values())
        busy = (f" (its DEM jobs had {100 * every['share']:.0f} % of a core each)"
                if every["share"] else "")
        text = (f"plan: all {len(jobs)} jobs {on}, {'without' if deps is None else 'with'} their "
                f"dependencies: about {_duration(every['pace'])} of wall time at the pace of the "
                f"measured run{busy}, about {_duration(every['idle'])} on idle cores; job time "
                f"at that pace {_duration(every['dem'])} in the {sum(dem.values())} DEM jobs, "
                f"{_duration(every['other'])} in the {n_other} others")
        if costs["wall_source"] != costs["source"]:
            text += f"; wall times from {costs['wall_source']}"
        lines.append(text)
    return lines


def default_scale_warning(jobs, config, default_configfile, cores=None, costs=None, deps=None):
    """The line printed first when no --configfile was given and the targets would run DEM
    jobs: the scale that was picked for the user, its job count and its cost (empty list when
    no DEM job would run)."""
    dem, cpu, wall, costs = dem_estimate(jobs, config, cores, costs)
    if not dem:
        return []
    every = all_jobs_wall(jobs, config, cores, costs, deps)
    cost = f"about {_duration(cpu)} of CPU in DEM jobs"
    if every is not None and cores:
        cost += (f", {_duration(every['pace'])} of wall time on {cores} cores at the pace of the "
                 f"measured run ({_duration(every['idle'])} on idle cores)")
    elif wall is not None and cores:
        cost += f", {_duration(wall)} of wall time on {cores} cores"
    return [f"plan: WARNING: no --configfile given, so this is the default scale "
            f"{config['scale']} ({default_configfile}): {len(jobs)} jobs, "
            f"{sum(dem.values())} of them DEM jobs, {cost}. Stop now (Ctrl-C) and add "
            "--configfile workflow/config/smoke.yaml for the CI-sized run, or give the scale "
            "you mean; workflow/scripts/plan.py TARGET prints a plan without running anything."]


def job_key(rule, wildcards):
    """The identity of a job across the plan and Snakemake's messages: its rule and wildcards."""
    return f"{rule}[" + ",".join(f"{k}={wildcards[k]}" for k in sorted(wildcards)) + "]"


def plan_message(jobs, config, cores=None, costs=None, deps=None, ids=None):
    """What rules/plan.smk hands to the progress log (a log message of level 'vibro_plan'):
    every job's key, Snakemake job id, estimated wall seconds and threads, the dependencies
    (by key), the cores and the source of the costs."""
    costs = costs or load_costs(f"{config['results']}/{config['scale']}")
    est = job_estimates(jobs, config, costs)
    keys = [job_key(r, wc) for r, wc in jobs]
    every = all_jobs_wall(jobs, config, cores, costs, deps)
    return {"level": "vibro_plan", "cores": cores,
            "source": costs.get("wall_source", costs["source"]),
            "modelled": "rule_s" in costs,
            "total_s": every["pace"] if every else None,
            "jobs": [{"key": k, "rule": r, "jobid": (ids[i] if ids else None), "est_s": e,
                      "threads": job_threads(r, cores)}
                     for i, (k, (r, _), e) in enumerate(zip(keys, jobs, est))],
            "deps": {keys[i]: [keys[d] for d in ds] for i, ds in (deps or {}).items() if ds}}


class PlanAtStart:
    """The plan printed before a run (rules/plan.smk): from Snakemake 7's DAG of the jobs it
    will run, once, when Snakemake reports its job stats (a dry run too) or at `onstart`; then
    handed to the log handlers as a message of level 'vibro_plan' (the progress log's ETA) and,
    with VIBRO_PLAN_JSON set, written there for scripts/plan.py."""

    def __init__(self, workflow, config, results, default_configfile, logger):
        self.workflow, self.config, self.results = workflow, config, results
        self.default_configfile, self.logger, self.shown = default_configfile, logger, False

    def at_job_stats(self, msg):
        if msg.get("level") == "run_info" and str(msg.get("msg", "")).startswith("Job stats"):
            self.show()

    def dag_jobs(self):
        """(rule, wildcards) of the jobs this invocation will run, their job ids and their
        dependencies among them ({index: [indices]})."""
        dag = self.workflow.persistence.dag
        needrun = list(dag.needrun_jobs())
        index = {job: i for i, job in enumerate(needrun)}
        deps = {}
        for job, i in index.items():
            ds = [index[d] for d in dag.dependencies.get(job, {}) if d in index]
            if ds:
                deps[i] = ds
        ids = []
        for job in needrun:
            try:
                ids.append(dag.jobid(job))
            except Exception:  # noqa: BLE001 (ids are a convenience: the key is rule + wildcards)
                ids.append(None)
        return [(job.rule.name, dict(job.wildcards_dict)) for job in needrun], ids, deps

    def show(self):
        import json
        import os
        import sys
        if self.shown:
            return
        self.shown = True
        try:
            jobs, ids, deps = self.dag_jobs()
        except AttributeError:  # another Snakemake's internals: say so rather than guess
            print("plan: this Snakemake does not expose its job list; run "
                  "workflow/scripts/plan.py TARGET for the estimate", file=sys.stderr)
            return
        wf, config = self.workflow, self.config
        cores = wf.global_resources.get("_cores")
        cores = cores if cores and cores < 10**6 else None
        costs = load_costs(self.results)
        # rules with nothing to run (targets such as `all`) cost nothing
        costs["norun"] = {r.name for r in wf.rules if getattr(r, "norun", False)}
        lines = summary(jobs, config, cores, costs, deps=deps)
        if not wf.overwrite_configfiles:
            lines = default_scale_warning(jobs, config, self.default_configfile, cores, costs,
                                          deps=deps) + lines
        for line in lines:
            print(line, file=sys.stderr)
        dump = os.environ.get("VIBRO_PLAN_JSON")
        if dump:
            with open(dump, "w") as f:
                json.dump({"jobs": jobs, "deps": deps, "norun": sorted(costs["norun"])}, f)
        message = plan_message(jobs, config, cores, costs, deps=deps, ids=ids)
        self.logger.handler(dict(message, results=self.results))


def parse_dry_run(text):
    """(rule, wildcards) of every job a `snakemake -n` listing shows."""
    jobs, current = [], None
    for line in text.splitlines():
        m = re.match(r"^(?:local)?(?:rule|checkpoint) (\w+):$", line.strip())
        if m:
            current = [m[1], {}]
            jobs.append(current)
            continue
        m = re.match(r"^wildcards: (.*)$", line.strip())
        if m and current is not None:
            current[1].update(kv.split("=", 1) for kv in m[1].split(", ") if "=" in kv)
    return [(r, wc) for r, wc in jobs]
