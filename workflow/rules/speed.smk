# Speed against error (docs/model.md, Speed against error): one rheometer point rerun with each shortcut the engine
# offers (time step, Verlet skin, plate lid instead of glued spheres) from the same packing, the
# fast mode (speed.fast: the plate lid and a larger dt together) against the default mode, and
# two-grain impacts at several time steps; errors against the finest/full setting, cost = the
# job's CPU time (benchmark files). Config section `speed`.
# SPEED (config speed) and the helpers (speed_cases, speed_run_file, speed_packing,
# fast_mode_runs) are in rules/common.smk.


localrules: speed_run_config, speed_table, speed_vs_error_figure


wildcard_constraints:
    dt="[0-9.e+-]+",
    skin="[0-9.e+-]+",
    lid="spheres|plate",


rule speed_run_config:
    input:
        base=DEM["base"],
        packing=lambda w: speed_packing(w.lid),
        script="workflow/scripts/make_dem_config.py",
        lib=lib_modules("workflow/scripts/make_dem_config.py"),
    output:
        f"{RES}/speed/runs/dt{{dt}}_skin{{skin}}_{{lid}}.yaml",
    log:
        f"{RES}/logs/speed/config_dt{{dt}}_skin{{skin}}_{{lid}}.log",
    params:
        py=unrecorded(PY),
        variant=lambda w: "plate" if w.lid == "plate" else "vane",
        overrides=lambda w: (f"--set time.dt={json_arg(float(w.dt))}"
                             f" --set neighbor.skin={json_arg(float(w.skin))}"),
        A=dem_num(SPEED["point"]["amplitude_m"] * 1e6),
        f=dem_num(SPEED["point"]["frequency_Hz"]),
        p=dem_num(SPEED["point"]["pressure_Pa"]),
        t0=SPEED["time"]["transient"],
        T=SPEED["time"]["measure"],
    shell:
        "{params.py:q} {input.script:q} run {input.base:q} --variant {params.variant:q}"
        " --amplitude-um {params.A:q} --frequency {params.f:q} --pressure {params.p:q} --seed 1"
        " --packing {input.packing:q} --transient {params.t0:q} --measure {params.T:q}"
        " {params.overrides} --out {output:q} 2> {log:q}"


rule speed_run:
    input:
        config=f"{RES}/speed/runs/dt{{dt}}_skin{{skin}}_{{lid}}.yaml",
        vibro=ancient(VIBRO),
    output:
        f"{RES}/speed/runs/dt{{dt}}_skin{{skin}}_{{lid}}.h5",
    log:
        f"{RES}/logs/speed/dt{{dt}}_skin{{skin}}_{{lid}}.log",
    # CPU seconds of the job (Snakemake's benchmark file): a cost that parallel jobs on the
    # same machine disturb less than wall time.
    benchmark:
        f"{RES}/speed/runs/dt{{dt}}_skin{{skin}}_{{lid}}.benchmark.tsv"
    params:
        vibro_sha256=file_digest(VIBRO),
    threads: 1  # cost is compared between runs: one thread each
    resources:
        runtime=60,
        mem_mb=1000,
    shell:
        "echo speed run: dt = {wildcards.dt:q} s, skin = {wildcards.skin:q} m, lid {wildcards.lid:q}"
        " > {log:q} && {input.vibro:q} dem {input.config:q} --out {output:q} 2>> {log:q}"


rule speed_impact:
    input:
        base=DEM["base"],
        vibro=ancient(VIBRO),
        script="workflow/scripts/speed_impact.py",
        lib=lib_modules("workflow/scripts/speed_impact.py"),
    output:
        f"{RES}/speed/impact.csv",
    log:
        f"{RES}/logs/speed/impact.log",
    params:
        py=unrecorded(PY),
        speeds=" ".join(f"{v:g}" for v in SPEED["impact_speeds_m_s"]),
        dts=" ".join(f"{v:g}" for v in SPEED["dt_s"]),
        vibro_sha256=file_digest(VIBRO),
    threads: 1
    shell:
        "{params.py:q} {input.script:q} --vibro {input.vibro:q} --material {input.base:q}"
        " --speeds {params.speeds} --dts {params.dts} --out {output:q} 2> {log:q}"


rule speed_table:
    input:
        runs=sorted({speed_run_file(k, v) for k, v in speed_cases()}),
        impact=f"{RES}/speed/impact.csv",
        script="workflow/scripts/speed_table.py",
        lib=lib_modules("workflow/scripts/speed_table.py"),
    output:
        f"{RES}/speed/speed_vs_error.csv",
    log:
        f"{RES}/logs/speed/table.log",
    params:
        py=unrecorded(PY),
        runs=words(f"{k}:{v}:{speed_run_file(k, v)}:{speed_run_file(k, v, 'benchmark.tsv')}"
                      for k, v in speed_cases()),
        dt=f"{DEM['time']['dt']:g}",
    shell:
        "{params.py:q} {input.script:q} --impact {input.impact:q} --production-dt {params.dt:q}"
        " --out {output:q} {params.runs} 2> {log:q}"


rule speed_vs_error_figure:
    input:
        table=f"{RES}/speed/speed_vs_error.csv",
        script="workflow/scripts/speed_vs_error_figure.py",
        lib=lib_modules("workflow/scripts/speed_vs_error_figure.py"),
    output:
        **figure_files("speed_vs_error"),
    log:
        f"{RES}/logs/figures/speed_vs_error.log",
    params:
        py=unrecorded(PY),
        args=figure_args("speed_vs_error", "speed_vs_error_figure", SPEED),
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} {params.args} 2> {log:q}"
