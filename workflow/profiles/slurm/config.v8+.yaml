# Snakemake >= 8 twin of config.yaml (needs the snakemake-executor-plugin-slurm package); the
# account and partition come from VIBRO_SLURM_ACCOUNT / VIBRO_SLURM_PARTITION or the config's
# `slurm` section, as with config.yaml (rules/slurm.smk).
#   snakemake -s workflow/Snakefile all --configfile workflow/config/paper.yaml --profile workflow/profiles/slurm
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
retries: 1
max-jobs-per-second: 5
max-status-checks-per-second: 1
default-resources:
  runtime: 30
  mem_mb: 2000
