# Snakemake 7.21 profile for a SLURM cluster (built-in executor, `--slurm`).
#   export VIBRO_SLURM_ACCOUNT=myaccount VIBRO_SLURM_PARTITION=mypartition
#   snakemake -s workflow/Snakefile all --configfile workflow/config/paper.yaml --profile workflow/profiles/slurm
# The account and partition come from those variables or from the workflow config
# (`slurm: {account: ..., partition: ...}`); rules/slurm.smk stops with an error naming both
# when neither gives them. Rules carry their own threads, runtime (minutes) and mem_mb; light
# rules (configs, tables, figures) run on the submitting node (localrules). Snakemake 8 and
# later read config.v8+.yaml in this folder instead (tests/workflow/test_slurm_profile.py keeps
# the two the same). Per-rule overrides, e.g. a longer queue for the DEM runs:
#   set-resources: ["dem_run:runtime=720", "dem_run:slurm_partition='long'"]
slurm: true
jobs: 100
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
retries: 1
max-jobs-per-second: 5
# Snakemake 7.21 asks sacct about one job at a time, and turns any rate above 1 per second
# into one per 33 s: in the SLURM test (41 jobs) a finished job was noticed up to 16 min late.
max-status-checks-per-second: 1
default-resources:
  - runtime=30
  - mem_mb=2000
