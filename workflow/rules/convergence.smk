# Convergence of the windows (target `convergence`; reference/convergence/README.md): at a few
# drive points, with and without the vane, from two preparations (config convergence), one long
# run each from t = 0 to t0 + T; the running means of K, <Omega> and the lid height with block
# standard errors, and the answers (agreement time of the preparations, T for a target error,
# the compared window's bias) computed from the series by convergence_analysis.py.
# CONV (config convergence), CONV_DIR and the helpers (conv_points, conv_run_file, conv_runs)
# are in rules/common.smk. The section goes to the scripts as one shell word of JSON.
CONV_SECTION = json_arg(CONV)
CONV_LIB = (["workflow/scripts/make_convergence_config.py"]
            + lib_modules("workflow/scripts/make_convergence_config.py"))


localrules: conv_pack_config, conv_run_config, conv_analysis, conv_figure, conv_report_figure,
    convergence


rule conv_pack_config:
    input:
        base=CONV.get("base", "workflow/config/dem/rheometer.yaml"),
        lib=CONV_LIB,
    output:
        f"{CONV_DIR}/packings/{{prep}}_{{ckind}}.yaml",
    wildcard_constraints:
        ckind="vane|novane",
        prep="[A-Za-z0-9]+",
    log:
        f"{RES}/logs/convergence/pack_config_{{prep}}_{{ckind}}.log",
    params:
        py=unrecorded(PY),
        section=unrecorded(CONV_SECTION),
        packing=lambda w: f"{CONV_DIR}/packings/{w.prep}_{w.ckind}.csv",
    shell:
        "{params.py:q} workflow/scripts/make_convergence_config.py pack {input.base:q}"
        " --section {params.section} --prep {wildcards.prep:q} --kind {wildcards.ckind:q}"
        " --packing {params.packing:q} --out {output:q} 2> {log:q}"


rule conv_pack:
    """The preparation's packing (pour, shaking, lid drop), with its solid fraction recorded."""
    input:
        config=f"{CONV_DIR}/packings/{{prep}}_{{ckind}}.yaml",
        vibro=ancient(VIBRO),
    output:
        csv=f"{CONV_DIR}/packings/{{prep}}_{{ckind}}.csv",
        geometry=f"{CONV_DIR}/packings/{{prep}}_{{ckind}}.csv.geometry.yaml",
    wildcard_constraints:
        ckind="vane|novane",
        prep="[A-Za-z0-9]+",
    log:
        f"{RES}/logs/convergence/pack_{{prep}}_{{ckind}}.log",
    benchmark:
        f"{CONV_DIR}/packings/{{prep}}_{{ckind}}.benchmark.tsv"
    params:
        vibro_sha256=file_digest(VIBRO),
        scratch=lambda w: f"{CONV_DIR}/packings/.{w.prep}_{w.ckind}.h5",
    threads: CONV.get("threads", 1)
    resources:
        runtime=30,
        mem_mb=1000,
    shell:
        "{input.vibro:q} dem {input.config:q} --out {params.scratch:q} --threads {threads} 2> {log:q} && "
        "rm -f {params.scratch:q}"


rule conv_run_config:
    input:
        base=CONV.get("base", "workflow/config/dem/rheometer.yaml"),
        packing=f"{CONV_DIR}/packings/{{prep}}_{{cvariant}}.csv",
        lib=CONV_LIB,
    output:
        f"{CONV_DIR}/runs/{{prep}}/{{cvariant}}/A{{A}}um_f{{f}}Hz.yaml",
    wildcard_constraints:
        cvariant="vane|novane",
        prep="[A-Za-z0-9]+",
    log:
        f"{RES}/logs/convergence/config_{{prep}}_{{cvariant}}_A{{A}}um_f{{f}}Hz.log",
    params:
        py=unrecorded(PY),
        section=unrecorded(CONV_SECTION),
    shell:
        "{params.py:q} workflow/scripts/make_convergence_config.py run {input.base:q}"
        " --section {params.section} --prep {wildcards.prep:q} --variant {wildcards.cvariant:q}"
        " --amplitude-um {wildcards.A:q} --frequency {wildcards.f:q} --packing {input.packing:q}"
        " --out {output:q} 2> {log:q}"


rule conv_run:
    """One long run from t = 0 to t0 + T (checkpointed: a killed job resumes bit for bit)."""
    input:
        config=f"{CONV_DIR}/runs/{{prep}}/{{cvariant}}/A{{A}}um_f{{f}}Hz.yaml",
        packing=f"{CONV_DIR}/packings/{{prep}}_{{cvariant}}.csv",
        vibro=ancient(VIBRO),
    output:
        f"{CONV_DIR}/runs/{{prep}}/{{cvariant}}/A{{A}}um_f{{f}}Hz.h5",
    wildcard_constraints:
        cvariant="vane|novane",
        prep="[A-Za-z0-9]+",
    log:
        f"{RES}/logs/convergence/{{prep}}_{{cvariant}}_A{{A}}um_f{{f}}Hz.log",
    benchmark:
        f"{CONV_DIR}/runs/{{prep}}/{{cvariant}}/A{{A}}um_f{{f}}Hz.benchmark.tsv"
    params:
        vibro_sha256=file_digest(VIBRO),
        checkpoint=(f"--checkpoint-every {CONV['checkpoint_every']} --resume"
                    if CONV.get("checkpoint_every", 0) > 0 else ""),
    threads: CONV.get("threads", 1)
    resources:
        # 46 s of simulated time at a conservative 2000 steps/s, plus the load.
        runtime=int(10 + 2 * (CONV.get("time", {}).get("transient", 0)
                              + CONV.get("time", {}).get("measure", 0))
                    / CONV.get("time", {}).get("dt", 1.0) / 2000.0 / 60),
        mem_mb=2000,
    shell:
        "if [ -e {output:q}.ckpt ] && [ {output:q}.ckpt -ot {input.config:q} ]; then"
        " rm -f {output:q}.ckpt {output:q}.spool; fi && "
        "{input.vibro:q} dem {input.config:q} --out {output:q} --threads {threads} {params.checkpoint}"
        " 2> {log:q}"


rule conv_analysis:
    input:
        runs=[conv_run_file(p, v, pt) for p, v, pt in conv_runs()],
        script="workflow/scripts/convergence_analysis.py",
        lib=lib_modules("workflow/scripts/convergence_analysis.py"),
    output:
        series=f"{CONV_DIR}/running_means.csv",
        table=f"{CONV_DIR}/table.csv",
        answers=f"{CONV_DIR}/answers.csv",
    log:
        f"{RES}/logs/convergence/analysis.log",
    params:
        py=unrecorded(PY),
        section=unrecorded(CONV_SECTION),
        runs=words(f"{p}:{v}:{pt['A']}:{pt['f']}:{conv_run_file(p, v, pt)}"
                      for p, v, pt in conv_runs()),
    shell:
        "{params.py:q} {input.script:q} --section {params.section} --series-out {output.series:q}"
        " --table-out {output.table:q} --answers-out {output.answers:q} {params.runs} 2> {log:q}"


rule conv_figure:
    input:
        series=f"{CONV_DIR}/running_means.csv",
        table=f"{CONV_DIR}/table.csv",
        script="workflow/scripts/convergence_figure.py",
        lib=lib_modules("workflow/scripts/convergence_figure.py"),
    output:
        **figure_files("convergence"),
    log:
        f"{RES}/logs/figures/convergence.log",
    params:
        py=unrecorded(PY),
        args=figure_args("convergence", "conv_figure", CONV),
    shell:
        "{params.py:q} {input.script:q} --series {input.series:q} --table {input.table:q}"
        " {params.args} 2> {log:q}"


rule conv_report_figure:
    """The report's convergence figure, from the study at the seed's windows committed in
    REPORT_CONVERGENCE (config report.convergence; by default reference/convergence), so that
    every scale's report shows how far its windows sit from the seed's without rerunning it."""
    input:
        series=REPORT_CONVERGENCE_FILES["running_means"],
        table=REPORT_CONVERGENCE_FILES["table"],
        script="workflow/scripts/convergence_figure.py",
        lib=lib_modules("workflow/scripts/convergence_figure.py"),
    output:
        **figure_files("convergence_seed"),
    log:
        f"{RES}/logs/figures/convergence_seed.log",
    params:
        py=unrecorded(PY),
        args=figure_args("convergence_seed", "conv_report_figure", {"source": REPORT_CONVERGENCE}),
    shell:
        "{params.py:q} {input.script:q} --series {input.series:q} --table {input.table:q}"
        " {params.args} 2> {log:q}"


rule convergence:
    """The whole study: runs, tables and the figure."""
    input:
        rules.conv_analysis.output,
        rules.conv_figure.output,
