# Snakemake 7.21 profile for a SLURM cluster (built-in executor, `--slurm`).
#   snakemake -s workflow/Snakefile all --configfile workflow/config/paper.yaml --profile workflow/profiles/slurm
# Site details live only here: set your account and partition below. Rules carry their own
# threads, runtime (minutes) and mem_mb; light rules (configs, tables, figures) run on the
# submitting node (localrules). Snakemake 8 and later read config.v8+.yaml in this folder instead.
slurm: true
jobs: 100
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
retries: 1
max-jobs-per-second: 5
default-resources:
  - "slurm_account='CHANGE_ME'"
  - "slurm_partition='CHANGE_ME'"
  - runtime=30
  - mem_mb=2000
# Per-rule overrides, e.g. a longer queue for the DEM runs once rules/dem.smk exists:
# set-resources:
#   - dem_run:runtime=720
#   - dem_run:slurm_partition='long'
