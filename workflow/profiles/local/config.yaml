# Snakemake 7.21 profile for one workstation:
#   snakemake -s workflow/Snakefile all --configfile workflow/config/quick.yaml --profile workflow/profiles/local
cores: 2
printshellcmds: true
rerun-incomplete: true
keep-going: false
latency-wait: 5
show-failed-logs: true
# The jobs done, the time left and the running jobs with their logs as each job finishes
# (workflow/scripts/progress_log.py; VIBRO_PROGRESS_EVERY=0 turns its repeats off).
log-handler-script: workflow/scripts/progress_log.py
