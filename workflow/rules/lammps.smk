# LAMMPS cross-check references (reference/lammps/<case>/).
# `snakemake -s workflow/Snakefile -c1 crosscheck` reruns every case with the installed
# `lmp` (Debian LAMMPS 29Sep2021, one process) and rewrites the reference folders; the runner's
# messages go to results/<scale>/logs/lammps/.
LAMMPS_SMALL = ["head_on_slow", "head_on_mid", "head_on_fast", "oblique_sliding",
                "oblique_sticking", "wall_plane_static", "wall_plane_moving",
                "wall_cylinder_static", "wall_cylinder_moving", "wall_cone_static",
                "wall_cone_moving"]
LAMMPS_CASES = LAMMPS_SMALL + ["shaken_bed_500", "energy_shaken_bed"]
# The runner and the reduction it calls (lib/lammps/; lammps_reduce.py, which redoes only the
# reduction from existing raw output, shares that code), and the two files the reduction takes
# the grains and the contact law from (lib/material.py).
LAMMPS_SCRIPTS = (["workflow/scripts/lammps_run.py"] + lib_modules("workflow/scripts/lammps_run.py")
                  + ["workflow/config/dem/rheometer.yaml", "reference/parameters.yaml"])
LAMMPS_PARTS = glob_wildcards("workflow/lammps/parts/{part}.lmp").part
LAMMPS_BIN = config.get("lmp", "lmp")


rule lammps_small_case:
    input:
        template="workflow/lammps/{case}.in",
        parts=expand("workflow/lammps/parts/{part}.lmp", part=LAMMPS_PARTS),
        scripts=LAMMPS_SCRIPTS,
    output:
        summary="reference/lammps/{case}/summary.yaml",
        csv="reference/lammps/{case}/trajectory.csv",
        config="reference/lammps/vibro_configs/{case}.yaml",
    log:
        f"{RES}/logs/lammps/{{case}}.log",
    wildcard_constraints:
        case="|".join(LAMMPS_SMALL),
    params:
        py=unrecorded(PY),
        lmp=unrecorded(LAMMPS_BIN),
    resources:
        runtime=5,
    shell:
        "{params.py:q} workflow/scripts/lammps_run.py {wildcards.case:q} --lmp {params.lmp:q}"
        " 2> {log:q}"


rule lammps_shaken_bed:
    input:
        "workflow/lammps/shaken_bed_500_settle.in",
        "workflow/lammps/shaken_bed_500.in",
        expand("workflow/lammps/parts/{part}.lmp", part=LAMMPS_PARTS),
        LAMMPS_SCRIPTS,
    output:
        "reference/lammps/shaken_bed_500/summary.yaml",
        "reference/lammps/shaken_bed_500/initial.data",
        "reference/lammps/shaken_bed_500/initial_state.csv",
        "reference/lammps/shaken_bed_500/statistics.csv",
        "reference/lammps/vibro_configs/shaken_bed_500.yaml",
    log:
        f"{RES}/logs/lammps/shaken_bed_500.log",
    params:
        py=unrecorded(PY),
        lmp=unrecorded(LAMMPS_BIN),
    resources:
        runtime=15,
    shell:
        "{params.py:q} workflow/scripts/lammps_run.py shaken_bed_500 --lmp {params.lmp:q}"
        " 2> {log:q}"


rule lammps_energy:
    input:
        "workflow/lammps/energy_shaken_bed.in",
        "reference/lammps/shaken_bed_500/initial.data",
        expand("workflow/lammps/parts/{part}.lmp", part=LAMMPS_PARTS),
        LAMMPS_SCRIPTS,
    output:
        "reference/lammps/energy_shaken_bed/summary.yaml",
        "reference/lammps/energy_shaken_bed/energy.csv",
        "reference/lammps/vibro_configs/energy_shaken_bed.yaml",
    log:
        f"{RES}/logs/lammps/energy_shaken_bed.log",
    params:
        py=unrecorded(PY),
        lmp=unrecorded(LAMMPS_BIN),
    resources:
        runtime=5,
    shell:
        "{params.py:q} workflow/scripts/lammps_run.py energy_shaken_bed --lmp {params.lmp:q}"
        " 2> {log:q}"


rule crosscheck:
    """Every LAMMPS reference case (reference/lammps/README.md indexes them)."""
    input:
        expand("reference/lammps/{case}/summary.yaml", case=LAMMPS_CASES),
