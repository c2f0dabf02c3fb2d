# The sensitivity study (issue 21, item 4; target `sensitivity`; reference/sensitivity/README.md):
# the Figure 4(d) set at the quick scale's windows for each variant of workflow/config/
# sensitivity.yaml (a bed state and a height of the vane blade), whatever scale the workflow
# runs. Each variant has a workflow config of its own (rule sens_scale_config,
# make_sensitivity_config.py: quick.yaml with its scale name, bed and blade), and its jobs are
# made by make_dem_config.py --scale from it, so they are the jobs rules/dem.smk makes under
# that config, file for file and byte for byte: results/sensitivity/<variant>/ is that config's
# results/<scale>/. Then dem_summarize.py per study, and sensitivity_analysis.py: alpha of
# eta ~ Kbar^alpha (the claims' fit), eta(924 Pa)/eta(31 Pa), K without the vane.
# Paths and arguments: workflow/scripts/lib/sensitivity_rules.py.
#   snakemake -s workflow/Snakefile sensitivity -c1
#   snakemake -s workflow/Snakefile results/sensitivity/tables/depth.csv -c1   (a group)
from lib.points import PACKING_KINDS as SENS_PACKING_KINDS
from lib.sensitivity_rules import ShellWord as SensShellWord
from lib.sensitivity_rules import Study as SensStudy

SENS = SensStudy("workflow/config/sensitivity.yaml")
SENS_ROOT = SENS.root
SENS_PY = SensShellWord(sys.executable)


localrules: sens_scale_config, sens_pack_config, sens_run_config, sens_summarize,
    sensitivity_table, sensitivity


# Under a variant's own config (--configfile results/sensitivity/V/scale.yaml) rules/dem.smk
# makes the same files: its rules come first (the two write the same bytes).
ruleorder: dem_pack_config > sens_pack_config
ruleorder: dem_pack > sens_pack
ruleorder: dem_run_config > sens_run_config
ruleorder: dem_run > sens_run
ruleorder: dem_summarize > sens_summarize


rule sens_scale_config:
    """The workflow config of one variant (make_sensitivity_config.py)."""
    input:
        reference=lambda w: SENS.reference_inputs(w.sv),
    output:
        f"{SENS_ROOT}/{{sv}}/scale.yaml",
    wildcard_constraints:
        sv=SENS.variant_re,
    log:
        f"{SENS_ROOT}/{{sv}}/logs/scale_config.log",
    params:
        py=SENS_PY,
        study=SENS.path,
        script="workflow/scripts/make_sensitivity_config.py",
        digest=lambda w: SENS.config_digest(w.sv),
        args=lambda w: words(SENS.reference_args(w.sv)),
    shell:
        "{params.py:q} {params.script:q} --study {params.study:q} --variant {wildcards.sv:q}"
        " {params.args} --out {output:q} 2> {log:q}"


rule sens_pack_config:
    input:
        scale=f"{SENS_ROOT}/{{sv}}/scale.yaml",
        base=SENS.dem["base"],
        script="workflow/scripts/make_dem_config.py",
        lib=lib_modules("workflow/scripts/make_dem_config.py"),
    output:
        f"{SENS_ROOT}/{{sv}}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.yaml",
    wildcard_constraints:
        sv=SENS.variant_re,
    log:
        f"{SENS_ROOT}/{{sv}}/logs/config/pack_{{kind}}_p{{p}}_s{{seed}}.log",
    params:
        py=SENS_PY,
        vane=lambda w: int(SENS_PACKING_KINDS[w.kind][0]),
        lid=lambda w: SENS_PACKING_KINDS[w.kind][1],
        packing=lambda w: SENS.packing_file(w.sv, w.kind, w.p, w.seed),
    shell:
        "{params.py:q} {input.script:q} pack {input.base:q} --scale {input.scale:q}"
        " --pressure {wildcards.p:q} --seed {wildcards.seed:q} --vane {params.vane:q}"
        " --lid {params.lid:q} --packing {params.packing:q} --out {output:q} 2> {log:q}"


rule sens_pack:
    """Pour (or lattice), shaking, lid drop: the variant's packing and its geometry sidecar."""
    input:
        config=f"{SENS_ROOT}/{{sv}}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.yaml",
        vibro=ancient(SENS.vibro),
    output:
        csv=f"{SENS_ROOT}/{{sv}}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.csv",
        geometry=f"{SENS_ROOT}/{{sv}}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.csv.geometry.yaml",
    wildcard_constraints:
        sv=SENS.variant_re,
    log:
        f"{SENS_ROOT}/{{sv}}/logs/dem/pack_{{kind}}_p{{p}}_s{{seed}}.log",
    benchmark:
        f"{SENS_ROOT}/{{sv}}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.benchmark.tsv"
    params:
        vibro_sha256=file_digest(SENS.vibro),
        scratch=lambda w: f"{SENS.dir(w.sv)}/dem/packings/.{w.kind}_p{w.p}_s{w.seed}.h5",
    threads: SENS.threads
    resources:
        runtime=60,
        mem_mb=1000,
    shell:
        "echo packing: {wildcards.sv:q}, kind {wildcards.kind:q}, p = {wildcards.p:q} Pa,"
        " seed {wildcards.seed:q} > {log:q} && "
        "{input.vibro:q} dem {input.config:q} --out {params.scratch:q} --threads {threads}"
        " 2>> {log:q} && rm -f {params.scratch:q}"


rule sens_run_config:
    input:
        scale=f"{SENS_ROOT}/{{sv}}/scale.yaml",
        base=SENS.dem["base"],
        packing=lambda w: SENS.packing_file(w.sv, SENS.kind(w.variant), w.p, w.seed),
        script="workflow/scripts/make_dem_config.py",
        lib=lib_modules("workflow/scripts/make_dem_config.py"),
    output:
        f"{SENS_ROOT}/{{sv}}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.yaml",
    wildcard_constraints:
        sv=SENS.variant_re,
    log:
        f"{SENS_ROOT}/{{sv}}/logs/config/{{variant}}_p{{p}}_s{{seed}}_A{{A}}um_f{{f}}Hz.log",
    params:
        py=SENS_PY,
        t0=SENS.dem["time"]["transient"],
        T=SENS.dem["time"]["measure"],
        lid=SENS.lid,
    shell:
        "{params.py:q} {input.script:q} run {input.base:q} --scale {input.scale:q}"
        " --variant {wildcards.variant:q} --lid {params.lid:q}"
        " --amplitude-um {wildcards.A:q} --frequency {wildcards.f:q} --pressure {wildcards.p:q}"
        " --seed {wildcards.seed:q} --packing {input.packing:q} --transient {params.t0:q}"
        " --measure {params.T:q} --out {output:q} 2> {log:q}"


rule sens_run:
    """One measuring run of a variant (vibro writes RUN.h5 only when the run completed)."""
    input:
        config=f"{SENS_ROOT}/{{sv}}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.yaml",
        packing=lambda w: SENS.packing_file(w.sv, SENS.kind(w.variant), w.p, w.seed),
        vibro=ancient(SENS.vibro),
    output:
        f"{SENS_ROOT}/{{sv}}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.h5",
    wildcard_constraints:
        sv=SENS.variant_re,
    log:
        f"{SENS_ROOT}/{{sv}}/logs/dem/{{variant}}_p{{p}}_s{{seed}}_A{{A}}um_f{{f}}Hz.log",
    benchmark:
        f"{SENS_ROOT}/{{sv}}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.benchmark.tsv"
    params:
        vibro_sha256=file_digest(SENS.vibro),
        checkpoint=(f"--checkpoint-every {SENS.dem['checkpoint_every']} --resume"
                    if SENS.dem.get("checkpoint_every", 0) > 0 else ""),
    threads: SENS.threads
    resources:
        runtime=60,
        mem_mb=1000,
    shell:
        "echo run: {wildcards.sv:q}, variant {wildcards.variant:q}, A = {wildcards.A:q} um,"
        " f = {wildcards.f:q} Hz, p = {wildcards.p:q} Pa, seed {wildcards.seed:q} > {log:q} && "
        "if [ -e {output:q}.ckpt ] && [ {output:q}.ckpt -ot {input.config:q} ]; then"
        " rm -f {output:q}.ckpt {output:q}.spool; fi && "
        "{input.vibro:q} dem {input.config:q} --out {output:q} --threads {threads}"
        " {params.checkpoint} 2>> {log:q}"


rule sens_summarize:
    """A variant's study as the workflow's tables (dem_summarize.py)."""
    input:
        runs=lambda w: SENS.run_files(w.sv, w.study),
        script="workflow/scripts/dem_summarize.py",
        lib=lib_modules("workflow/scripts/dem_summarize.py"),
    output:
        runs=f"{SENS_ROOT}/{{sv}}/tables/{{study}}_runs.csv",
        mean=f"{SENS_ROOT}/{{sv}}/tables/{{study}}.csv",
    wildcard_constraints:
        sv=SENS.variant_re,
        study=SENS.study_re,
    log:
        f"{SENS_ROOT}/{{sv}}/logs/tables/{{study}}.log",
    params:
        py=SENS_PY,
        points=lambda w: words(SENS.summarize_points(w.sv, w.study)),
    shell:
        "{params.py:q} {input.script:q} --study {wildcards.study:q} --runs-out {output.runs:q}"
        " --out {output.mean:q} {params.points} 2> {log:q}"


rule sensitivity_table:
    """One row per variant of a group: alpha (weighted, unweighted), eta ratios, K."""
    input:
        variants=lambda w: SENS.table_inputs(w.group),
        claims="reference/claims.yaml",
        script="workflow/scripts/sensitivity_analysis.py",
        lib=lib_modules("workflow/scripts/sensitivity_analysis.py"),
    output:
        table=f"{SENS_ROOT}/tables/{{group}}.csv",
        points=f"{SENS_ROOT}/tables/{{group}}_points.csv",
    wildcard_constraints:
        group=SENS.group_re,
    log:
        f"{SENS_ROOT}/logs/table_{{group}}.log",
    params:
        py=SENS_PY,
        args=lambda w: words(SENS.table_args(w.group)),
        baseline=SENS.baseline,
    shell:
        "{params.py:q} {input.script:q} {params.args} --baseline {params.baseline:q}"
        " --claims {input.claims:q} --out {output.table:q} --points-out {output.points:q}"
        " > {log:q} 2>&1"


rule sensitivity:
    """Every variant of workflow/config/sensitivity.yaml (group `all`)."""
    input:
        f"{SENS_ROOT}/tables/all.csv",
