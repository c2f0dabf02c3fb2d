# Summary of vibro against the LAMMPS references: runs the verification binaries of
# tests/verification (built by tools/setup.sh), collects the deviations they print into
# results/<scale>/crosscheck/table.csv and draws figures/crosscheck_lammps.{png,pdf}.
# The references themselves are not inputs (that would tie this report to the LAMMPS reruns of
# rules/lammps.smk); their content digest is a parameter instead, so regenerated references
# rerun the binaries. The binaries are ancient() inputs with their digest as a parameter
# (see file_digest and tree_digest in common.smk).
CROSSCHECK_TESTS = config["crosscheck"]["tests"]


localrules: crosscheck_table, crosscheck_figure, crosscheck_report


rule crosscheck_test:
    """One verification binary with --gtest_output=json; its stdout carries the deviations."""
    input:
        binary=lambda w: ancient(CROSSCHECK_TESTS[w.kind]),
        script="workflow/scripts/crosscheck_run.py",
        lib=lib_modules("workflow/scripts/crosscheck_run.py"),
    output:
        json=f"{RES}/crosscheck/{{kind}}.json",
        stdout=f"{RES}/crosscheck/{{kind}}.txt",
    log:
        f"{RES}/logs/crosscheck/{{kind}}.log",
    params:
        py=unrecorded(PY),
        references=tree_digest("reference/lammps"),
        binary_sha256=lambda w: file_digest(CROSSCHECK_TESTS[w.kind]),
    wildcard_constraints:
        kind="|".join(sorted(CROSSCHECK_TESTS)),
    threads: 1
    resources:
        runtime=10,
        mem_mb=1000,
    shell:
        "{params.py:q} {input.script:q} {input.binary:q} --json {output.json:q}"
        " --stdout {output.stdout:q} 2> {log:q}"


rule crosscheck_table:
    input:
        runs=expand(f"{RES}/crosscheck/{{kind}}.{{ext}}", kind=sorted(CROSSCHECK_TESTS),
                    ext=["txt", "json"]),
        script="workflow/scripts/crosscheck_table.py",
        lib=lib_modules("workflow/scripts/crosscheck_table.py"),
    output:
        f"{RES}/crosscheck/table.csv",
    log:
        f"{RES}/logs/crosscheck/table.log",
    params:
        py=unrecorded(PY),
        runs=words(f"{k}:{RES}/crosscheck/{k}.txt:{RES}/crosscheck/{k}.json"
                      for k in sorted(CROSSCHECK_TESTS)),
    shell:
        "{params.py:q} {input.script:q} --out {output:q} {params.runs} 2> {log:q}"


rule crosscheck_figure:
    input:
        table=f"{RES}/crosscheck/table.csv",
        script="workflow/scripts/crosscheck_figure.py",
        lib=lib_modules("workflow/scripts/crosscheck_figure.py"),
    output:
        **figure_files("crosscheck_lammps"),
    log:
        f"{RES}/logs/figures/crosscheck_lammps.log",
    params:
        py=unrecorded(PY),
        args=figure_args("crosscheck_lammps", "crosscheck_figure", config["crosscheck"]),
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} {params.args} 2> {log:q}"


rule crosscheck_report:
    """Target: the deviation table and its figure."""
    input:
        rules.crosscheck_table.output,
        rules.crosscheck_figure.output,
