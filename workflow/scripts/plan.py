"""What a workflow target will run and what it will cost, before it starts.

    plan.py TARGET ... [--configfile CONFIG.yaml] [--cores N] [--config KEY=VALUE ...] [--forceall]

runs `snakemake -n` for the targets (nothing is executed), counts the jobs per rule and
estimates the CPU time of the DEM jobs (lib/plan.py: the costs, their sources and the summary,
which the Snakefile's `onstart` prints too).
"""
import argparse
import subprocess
import sys
from pathlib import Path

import yaml

from lib.plan import REPO, parse_dry_run, summary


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
    run = subprocess.run([a.snakemake, "-s", "workflow/Snakefile", *a.targets, "-n", "--nolock",
                          "--configfile", a.configfile]
                         + (["--forceall"] if a.forceall else [])
                         + (["--config", *a.config] if a.config else []),
                         cwd=REPO, capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        sys.stderr.write(run.stdout[-4000:] + run.stderr[-4000:])
        print(f"plan: snakemake -n {' '.join(a.targets)} failed (exit {run.returncode})",
              file=sys.stderr)
        return 1
    jobs = parse_dry_run(run.stdout + run.stderr)
    print("\n".join(summary(jobs, dict(config, results=config.get("results", "results")),
                            a.cores)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
