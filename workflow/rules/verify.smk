# The paper's claims (reference/claims.yaml) evaluated on this scale's tables. Verdicts come
# from the data: holds, fails, or insufficient data when a table is missing.
#   claims  results/<scale>/verify/claims.csv from every table of the scale (what `all`, the
#           report and the deposit use): it makes the tables, DEM runs included.
#   verify  (target) evaluates the tables that exist now, starts nothing, prints the verdicts
#           and the claims that lack data: results/<scale>/verify/claims_existing.csv. With
#           `--config verify_runs=true` it first makes every table (the full `claims` chain).
localrules: claims, verify

VERIFY_TABLES = [
    f"{RES}/twoblock/fig7.csv",
    f"{RES}/twoblock/fig8_hertz.csv",
    f"{RES}/twoblock/fig8_collapse.csv",
    f"{RES}/twoblock/one_particle_energy.csv",
]
VERIFY_DEM_TABLES = ([f"{RES}/tables/{s}.csv" for s in sorted(DEM["studies"])]
                     + [f"{RES}/tables/{t}.csv" for t in ("fig4_eta_min", "fig4_collapse", "eta_K_fit")]
                     if DEM_ENABLED else [])


rule claims:
    input:
        claims="reference/claims.yaml",
        tables=VERIFY_TABLES,
        dem_tables=VERIFY_DEM_TABLES,
        script="workflow/scripts/verify_claims.py",
        lib=lib_modules("workflow/scripts/verify_claims.py"),
    output:
        f"{RES}/verify/claims.csv",
    log:
        f"{RES}/logs/verify/claims.log",
    params:
        py=unrecorded(PY),
        results=unrecorded(RES),
    shell:
        "{params.py:q} {input.script:q} {input.claims:q} {params.results:q} {output:q} 2> {log:q}"


rule verify:
    """Target: the claims on the tables that exist (nothing is run unless verify_runs=true)."""
    input:
        claims="reference/claims.yaml",
        script="workflow/scripts/verify_existing.py",
        lib=lib_modules("workflow/scripts/verify_existing.py"),
        # --config verify_runs=true arrives as the text "true".
        full=f"{RES}/verify/claims.csv" if str(config.get("verify_runs")).lower() == "true" else [],
    # The verdicts and the script's messages go to the terminal. No log: Snakemake 7.21 counts a
    # log as a product, and this target must run whenever it is asked for.
    params:
        py=unrecorded(PY),
        results=unrecorded(RES),
        out=f"{RES}/verify/claims_existing.csv",
        hint=("make the missing tables with `snakemake -s workflow/Snakefile -c2 verify --configfile "
              f"{(list(workflow.overwrite_configfiles) or ['workflow/config/quick.yaml'])[0]} "
              "--config verify_runs=true` (DEM runs included; its plan prints the cost first)"),
    # No output file: the target always reevaluates what exists now.
    shell:
        "{params.py:q} {input.script:q} {input.claims:q} {params.results:q} {params.out:q}"
        " --hint {params.hint:q}"
