# Snakemake 7.21 profile for one workstation:
#   snakemake -s workflow/Snakefile all --configfile workflow/config/quick.yaml --profile workflow/profiles/local
cores: 2
printshellcmds: true
rerun-incomplete: true
keep-going: false
latency-wait: 5
show-failed-logs: true
