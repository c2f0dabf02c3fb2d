# Before any real run, print what the requested targets will run and an estimate of their cost
# (scripts/plan.py: DEM jobs costed from measured CPU time per step). `plan.py TARGET` prints the
# same without running anything.
import sys as _sys

from lib.plan import summary as plan_summary  # workflow/scripts on sys.path: rules/common.smk


def _needrun_jobs():
    """(rule, wildcards) of the jobs this invocation will run (Snakemake 7's DAG)."""
    dag = workflow.persistence.dag
    return [(job.rule.name, dict(job.wildcards_dict)) for job in dag.needrun_jobs()]


onstart:
    try:
        jobs = _needrun_jobs()
    except AttributeError:  # another Snakemake's internals: say so rather than guess
        print("plan: this Snakemake does not expose its job list; run "
              "workflow/scripts/plan.py TARGET for the estimate", file=_sys.stderr)
    else:
        cores = workflow.global_resources.get("_cores")
        for line in plan_summary(jobs, config, cores if cores and cores < 10**6 else None):
            print(line, file=_sys.stderr)
