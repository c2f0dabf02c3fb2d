# Before any run, print what the requested targets will run and an estimate of their cost
# (lib/plan.py: DEM jobs costed from measured CPU time per step), led by a warning when no
# --configfile was given and DEM jobs would run (the default scale was picked for the user).
# `plan.py TARGET` prints the same without running anything. The plan is printed when Snakemake
# reports its job stats (a dry run too, which calls no `onstart`), or else at `onstart`.
import sys as _sys

from snakemake.logging import logger as _logger

from lib.plan import default_scale_warning, summary as plan_summary  # workflow/scripts on sys.path

_PLAN_SHOWN = []


def _needrun_jobs():
    """(rule, wildcards) of the jobs this invocation will run (Snakemake 7's DAG)."""
    dag = workflow.persistence.dag
    return [(job.rule.name, dict(job.wildcards_dict)) for job in dag.needrun_jobs()]


def _show_plan():
    if _PLAN_SHOWN:
        return
    _PLAN_SHOWN.append(True)
    try:
        jobs = _needrun_jobs()
    except AttributeError:  # another Snakemake's internals: say so rather than guess
        print("plan: this Snakemake does not expose its job list; run "
              "workflow/scripts/plan.py TARGET for the estimate", file=_sys.stderr)
        return
    cores = workflow.global_resources.get("_cores")
    cores = cores if cores and cores < 10**6 else None
    lines = plan_summary(jobs, config, cores)
    if not workflow.overwrite_configfiles:
        lines = default_scale_warning(jobs, config, DEFAULT_CONFIGFILE, cores) + lines
    for line in lines:
        print(line, file=_sys.stderr)


def _plan_at_job_stats(msg):
    if msg.get("level") == "run_info" and str(msg.get("msg", "")).startswith("Job stats"):
        _show_plan()


_logger.log_handler.append(_plan_at_job_stats)


onstart:
    _show_plan()
