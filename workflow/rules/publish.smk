# The committed figures/ is a copy of the quick scale's figures (README shows them) with the
# tables behind them in figures/data/ (same paths as under results/quick/): only this target
# writes there, and only at the quick scale from a clean commit (scripts/publish.py).
#   snakemake -s workflow/Snakefile -c2 publish        (quick: runs `all` first if needed)
PUBLISH_TABLES = (
    [f"{RES}/verify/claims.csv", f"{RES}/crosscheck/table.csv", f"{RES}/twoblock/fig8_collapse.csv"]
    + [f"{RES}/twoblock/{j}.csv" for j in sorted(TWOBLOCK)]
    + ([f"{RES}/tables/{s}.csv" for s in sorted(DEM["studies"])]
       + [f"{RES}/tables/{s}_runs.csv" for s in sorted(DEM["studies"])]
       + [f"{RES}/tables/{t}.csv" for t in ("fig4_eta_min", "fig4_collapse", "eta_K_fit")]
       + [SPEED_CSV, f"{RES}/cost/scales.csv"] if DEM_ENABLED else []))
PUBLISH_FIGURES = [f"{FIG}/{n}.{ext}" for n in REPORT_ACTIVE for ext in ("png", "pdf", "json")]
# publish.py's --file items (NAME=SOURCE under figures/), each one shell word.
PUBLISH_FILES = words([f"{os.path.basename(f)}={f}" for f in PUBLISH_FIGURES]
                      + [f"data/{os.path.relpath(t, RES)}={t}" for t in PUBLISH_TABLES])


localrules: publish


rule publish:
    """Target: copy the quick scale's figures and tables into the committed figures/."""
    input:
        # At another scale nothing is made: the script refuses at once.
        figures=PUBLISH_FIGURES if SCALE == "quick" else [],
        tables=PUBLISH_TABLES if SCALE == "quick" else [],
        script="workflow/scripts/publish.py",
        lib=lib_modules("workflow/scripts/publish.py"),
    # No output file and no log (Snakemake 7.21 counts a log as a product: the target would not run
    # again once it exists); its messages go to the terminal.
    params:
        py=unrecorded(PY),
        scale=unrecorded(SCALE),
        files=PUBLISH_FILES,
    shell:
        "{params.py:q} {input.script:q} --scale {params.scale:q} --to figures --file {params.files}"
