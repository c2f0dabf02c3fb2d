# Snakemake >= 8 twin of config.yaml (needs the snakemake-executor-plugin-slurm package).
#   snakemake -s workflow/Snakefile all --configfile workflow/config/paper.yaml --profile workflow/profiles/slurm
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
retries: 1
max-jobs-per-second: 5
default-resources:
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
  runtime: 30
  mem_mb: 2000
# set-resources:
#   dem_run:
#     runtime: 720
#     slurm_partition: "long"
