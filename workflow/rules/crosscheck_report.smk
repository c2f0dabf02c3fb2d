# Summary of vibro against the LAMMPS references: runs the verification binaries of
# tests/verification (built by tools/setup.sh), collects the deviations they print into
# results/<scale>/crosscheck/table.csv and draws figures/crosscheck_lammps.{png,pdf}.
# The references themselves are not inputs (that would tie this report to the LAMMPS reruns of
# rules/lammps.smk); their content digest is a parameter instead, so regenerated references
# rerun the binaries. The binaries are ancient() inputs with their digest as a parameter
# (see file_digest and tree_digest in common.smk).
#
# A build without the binaries (configured with -DVIBRO_CROSSCHECK=OFF, or without GoogleTest;
# docs/install.md) still makes `all`: a binary that is not there when the workflow starts is
# "not built". Its cases are left out of the table (a table with none has its header only), the
# figure is made only when some binary is built, the report names the binaries that were not
# (rules/paper.smk passes CROSSCHECK_NOT_BUILT), and the plan says so before anything runs.
# Building them later changes this rule's inputs, so the next run remakes the table.
CROSSCHECK_TESTS = config["crosscheck"]["tests"]
CROSSCHECK_BUILT = {k: p for k, p in sorted(CROSSCHECK_TESTS.items()) if os.path.isfile(p)}
CROSSCHECK_NOT_BUILT = {k: p for k, p in sorted(CROSSCHECK_TESTS.items())
                        if k not in CROSSCHECK_BUILT}
CROSSCHECK_FIGURE = bool(CROSSCHECK_BUILT)
CROSSCHECK_COLUMNS = "case,quantity,deviation,tolerance,unit,within_tolerance,test_passed,detail"
CROSSCHECK_NOTE = (
    "crosscheck: not built, left out of the LAMMPS cross-check (table, figure, report): "
    + ", ".join(CROSSCHECK_NOT_BUILT.values())
    + "; configure with -DVIBRO_CROSSCHECK=ON (needs GoogleTest), build, and rerun"
    " (docs/install.md)") if CROSSCHECK_NOT_BUILT else ""
_CROSSCHECK_SHOWN = []

from snakemake.logging import logger as _xc_logger  # noqa: E402

# Says which binaries are not built, once, where Snakemake reports its job stats (a dry run too),
# as rules/plan.smk prints the plan (a lambda: no functions beside rules, `snakemake --lint`).
_xc_logger.log_handler.append(
    lambda msg: _CROSSCHECK_SHOWN.append(print(CROSSCHECK_NOTE, file=sys.stderr))
    if (CROSSCHECK_NOTE and not _CROSSCHECK_SHOWN and msg.get("level") == "run_info"
        and str(msg.get("msg", "")).startswith("Job stats")) else None)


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
        kind="|".join(CROSSCHECK_BUILT) or "(?!)",   # none built: no job matches
    threads: 1
    resources:
        runtime=10,
        mem_mb=1000,
    shell:
        "{params.py:q} {input.script:q} {input.binary:q} --json {output.json:q}"
        " --stdout {output.stdout:q} 2> {log:q}"


rule crosscheck_table:
    """The deviations of the binaries that are built; with none, the header only."""
    input:
        runs=expand(f"{RES}/crosscheck/{{kind}}.{{ext}}", kind=sorted(CROSSCHECK_BUILT),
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
                      for k in sorted(CROSSCHECK_BUILT)),
        # Which binaries were built is a rerun trigger: building one later remakes the table.
        not_built=" ".join(sorted(CROSSCHECK_NOT_BUILT)) or "none",
        note=CROSSCHECK_NOTE or "crosscheck: every binary built",
        header=CROSSCHECK_COLUMNS,
    shell:
        "echo {params.note:q} > {log:q} && "
        + ("{params.py:q} {input.script:q} --out {output:q} {params.runs} 2>> {log:q}"
           if CROSSCHECK_BUILT else
           "(echo {params.header:q} > {output:q}.partial && mv {output:q}.partial {output:q})"
           " 2>> {log:q}")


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
    """Target: the deviation table and its figure (the figure only when a binary is built)."""
    input:
        rules.crosscheck_table.output,
        rules.crosscheck_figure.output if CROSSCHECK_FIGURE else [],
