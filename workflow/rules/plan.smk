# Before any run, print what the requested targets will run and an estimate of their cost
# (lib/plan.py: every job costed from the measured cost model workflow/cost/measured.yaml, the
# DEM jobs per step, the others per job; the wall time of all the jobs scheduled on the cores
# with their dependencies), led by a warning when no --configfile was given and DEM jobs would
# run (the default scale was picked for the user). `plan.py TARGET` prints the same without
# running anything. The plan is printed when Snakemake reports its job stats (a dry run too,
# which calls no `onstart`), or else at `onstart`. The per-job estimates then go to the log
# handlers as a message of level 'vibro_plan': scripts/progress_log.py (--log-handler-script,
# as tools/run.sh and profiles/local pass it) turns them into an ETA as jobs finish.
#
# Target cost_measure: the cost model from this scale's run of `all` (scripts/cost_measure.py).
from snakemake.logging import logger as _logger

from lib.plan import PlanAtStart  # workflow/scripts on sys.path (rules/common.smk)

_PLAN = PlanAtStart(workflow, config, RES, DEFAULT_CONFIGFILE, _logger)
_logger.log_handler.append(_PLAN.at_job_stats)


onstart:
    _PLAN.show()


localrules: cost_measure


rule cost_measure:
    """Target: workflow/cost/measured.yaml, the cost model, from this scale's run of `all`."""
    input:
        # The whole run first (nothing when it is complete): the model is measured on it. A
        # function, since rule all comes after this file in the Snakefile.
        run=lambda w: list(rules.all.input),
        script="workflow/scripts/cost_measure.py",
        lib=lib_modules("workflow/scripts/cost_measure.py"),
    output:
        "workflow/cost/measured.yaml",
    log:
        f"{RES}/logs/cost_measure.log",
    params:
        py=unrecorded(PY),
        results=unrecorded(RES),
        configfile=unrecorded((list(workflow.overwrite_configfiles) or [DEFAULT_CONFIGFILE])[0]),
    # VIBRO_COST_NOTE: a note on the machine's state (e.g. its load by other jobs), recorded with
    # the measurement. --forcerun cost_measure measures again from a tree that has not changed.
    shell:
        "{params.py:q} {input.script:q} --results {params.results:q} --config {params.configfile:q}"
        " --metadata .snakemake/metadata --out {output:q} 2> {log:q}"
