# The paper's claims (reference/claims.yaml) evaluated on this scale's tables. Verdicts come
# from the data: holds, fails, or insufficient data when a table is missing.
localrules: verify


rule verify:
    input:
        claims="reference/claims.yaml",
        tables=[
            f"{RES}/twoblock/fig7.csv",
            f"{RES}/twoblock/fig8_hertz.csv",
            f"{RES}/twoblock/fig8_collapse.csv",
            f"{RES}/twoblock/one_particle_energy.csv",
        ],
        script="workflow/scripts/verify_claims.py",
        lib="workflow/scripts/claims.py",
    output:
        f"{RES}/verify/claims.csv",
    shell:
        "{PY} {input.script} {input.claims} {RES} {output}"
