"""What a workflow target will run and what it will cost, before it starts.

    plan.py TARGET ... [--configfile CONFIG.yaml] [--cores N] [--config KEY=VALUE ...] [--forceall]

runs `snakemake -n` for the targets (nothing is executed), counts the jobs per rule and
estimates their cost (lib/plan.py: the cost model, its sources and the summary, which the
Snakefile prints before a run too): the DEM jobs' CPU time and the wall time of all the jobs on
--cores cores with their dependencies (the dry run's DAG, which rules/plan.smk writes to the
file named by VIBRO_PLAN_JSON; from the job listing, without dependencies, if it did not).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from lib.plan import REPO, load_costs, parse_dry_run, summary


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("targets", nargs="+")
    p.add_argument("--configfile", default=str(REPO / "workflow/config/quick.yaml"))
    p.add_argument("--cores", type=int, default=2)
    p.add_argument("--config", nargs="*", default=[], metavar="KEY=VALUE",
                   help="passed to snakemake --config (e.g. verify_runs=true)")
    p.add_argument("--forceall", action="store_true",
                   help="the whole chain, as from a fresh clone, whatever exists already")
    p.add_argument("--snakemake", default="/usr/bin/snakemake")
    a = p.parse_args(argv)
    config = yaml.safe_load(Path(a.configfile).read_text())
    with tempfile.TemporaryDirectory() as tmp:
        dump = Path(tmp) / "plan.json"
        run = subprocess.run([a.snakemake, "-s", "workflow/Snakefile", *a.targets, "-n", "--nolock",
                              "--configfile", a.configfile]
                             + (["--forceall"] if a.forceall else [])
                             + (["--config", *a.config] if a.config else []),
                             cwd=REPO, capture_output=True, text=True, timeout=600,
                             env=dict(os.environ, VIBRO_PLAN_JSON=str(dump)))
        planned = json.loads(dump.read_text()) if dump.is_file() else None
    if run.returncode != 0:
        sys.stderr.write(run.stdout[-4000:] + run.stderr[-4000:])
        print(f"plan: snakemake -n {' '.join(a.targets)} failed (exit {run.returncode})",
              file=sys.stderr)
        return 1
    config = dict(config, results=config.get("results", "results"))
    costs = load_costs(f"{config['results']}/{config['scale']}")
    if planned is not None:
        jobs = [(rule, wc) for rule, wc in planned["jobs"]]
        deps = {int(i): ds for i, ds in planned["deps"].items()}
        costs["norun"] = set(planned.get("norun", ()))
    else:
        jobs, deps = parse_dry_run(run.stdout + run.stderr), None
    print("\n".join(summary(jobs, config, a.cores, costs, deps=deps)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
