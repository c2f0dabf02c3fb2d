# The seed-window study (issue 21, item 5; target `seed_windows`; reference/seed_windows/README.md):
# paper-scale DEM runs at the seed's windows (the scale's dem.time, 3 seeds, the compacted
# packings) at the points of config `seed_windows` (the convergence study extended to Gamma < 1
# and p != 92 Pa, and the Figure 4(d) set), with and without the vane, and their tables:
# runs.csv (one row per run and quantity), points.csv (the seeds combined), seeds_vs_stderr.csv
# (the seeds' spread against their in-run errors), fits.csv (alpha), claims.csv, cost.csv,
# adaptive.csv (the adaptive window's rule on each run's series).
# The runs are rules/dem.smk's files, so the target makes the missing ones (on a cluster); with
# seed_windows.complete_only only the runs complete now are inputs (a partial table while the
# study runs). Paths and the run list: workflow/scripts/lib/seed_windows.py.
#   snakemake -s workflow/Snakefile seed_windows --configfile workflow/config/paper.yaml -c2
#   snakemake -s workflow/Snakefile seed_windows --configfile workflow/config/paper.yaml -c2 \
#       --config 'seed_windows={complete_only: true}'
from lib.seed_windows import run_arg as sw_run_arg
from lib.seed_windows import target_runs as sw_target_runs

SW = config.get("seed_windows")
SW_ROOT = (SW or {}).get("runs_root", RES)
SW_DIR = f"{RES}/seed_windows"


localrules: seed_windows_tables, seed_windows


rule seed_windows_tables:
    """The study's tables from its runs (seed_windows_tables.py)."""
    input:
        runs=lambda w: [r["path"] for r in sw_target_runs(SW, SW_ROOT, RES)],
        claims="reference/claims.yaml",
        script="workflow/scripts/seed_windows_tables.py",
        # It reads the runs through dem_summarize.py's read_run and combines the seeds with its
        # seed_columns, so that script and its lib modules are inputs too.
        summarize="workflow/scripts/dem_summarize.py",
        adaptive="workflow/scripts/adaptive_window_check.py",
        lib=sorted(set(lib_modules("workflow/scripts/seed_windows_tables.py"))
                   | set(lib_modules("workflow/scripts/dem_summarize.py"))
                   | set(lib_modules("workflow/scripts/adaptive_window_check.py"))),
    output:
        runs=f"{SW_DIR}/runs.csv",
        points=f"{SW_DIR}/points.csv",
        spread=f"{SW_DIR}/seeds_vs_stderr.csv",
        fits=f"{SW_DIR}/fits.csv",
        claims=f"{SW_DIR}/claims.csv",
        cost=f"{SW_DIR}/cost.csv",
        adaptive=f"{SW_DIR}/adaptive.csv",
    log:
        f"{RES}/logs/seed_windows/tables.log",
    params:
        py=unrecorded(PY),
        out_dir=unrecorded(SW_DIR),
        runs=lambda w: words(sw_run_arg(r) for r in sw_target_runs(SW, SW_ROOT, RES)),
    resources:
        runtime=30,
        mem_mb=2000,
    shell:
        "{params.py:q} {input.script:q} --claims {input.claims:q} --out-dir {params.out_dir:q}"
        " {params.runs} 2> {log:q}"


rule seed_windows:
    """Target: the seed-window study's tables (and, without complete_only, its runs)."""
    input:
        rules.seed_windows_tables.output,
