#!/usr/bin/env bash
# Installs, builds and runs vibro's main job (the README's first command): the Snakemake
# workflow at the quick scale (every figure, the claims table and the report, all under
# results/quick/; it prints its plan, the jobs and their estimated cost, before it starts, and
# as each job finishes the jobs done, the time left and the running jobs with their logs:
# workflow/scripts/progress_log.py, Snakemake's --log-handler-script).
# Usage: bash tools/run.sh [smoke|quick|paper] [extra snakemake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
scale=${1:-quick}
shift || true
case "$scale" in smoke|quick|paper) ;; *) echo "run.sh: scale '$scale' is not smoke, quick or paper" >&2; exit 2;; esac
bash tools/setup.sh
exec /usr/bin/snakemake -s workflow/Snakefile all --configfile "workflow/config/$scale.yaml" \
  -c"$(nproc)" --rerun-incomplete --log-handler-script workflow/scripts/progress_log.py "$@"
