# Speed against error (docs/model.md, Speed against error): one rheometer point rerun with each shortcut the engine
# offers (time step, Verlet skin, plate lid instead of glued spheres) from the same packing, the
# fast mode (speed.fast: the plate lid and a larger dt together) against the default mode, and
# two-grain impacts at several time steps; errors against the finest/full setting, cost = the
# job's CPU time (benchmark files). Config section `speed`.
import yaml

SPEED = config["speed"]


def speed_cases():
    """(knob, value text) of every scene run. References: the first (finest) dt for the dt
    runs, the production dt's run for the skin runs, the first lid model for the lid runs, the
    production setting (the default mode) for the fast mode's run."""
    return ([("dt", f"{v:g}") for v in SPEED["dt_s"]] + [("skin", f"{v:g}") for v in SPEED["skin_m"]]
            + [("lid", v) for v in SPEED["lid"]] + ([("mode", "fast")] if "fast" in SPEED else []))


# A case changes one knob; the others keep the production setting (the workflow's dt, the base
# config's skin, the glued lid). Runs are named by their whole setting, so cases that come to
# the same setting (the production dt, the production skin, the glued lid) share one run.
SPEED_BASE_SKIN = float(yaml.safe_load(open(DEM["base"]))["neighbor"]["skin"])


def speed_run_file(knob, value, ext="h5"):
    if knob == "mode":  # the fast mode: its shortcuts together (config speed.fast)
        dt, skin, lid = float(SPEED["fast"]["dt_s"]), SPEED_BASE_SKIN, SPEED["fast"]["lid"]
        return f"{RES}/speed/runs/dt{dt:g}_skin{skin:g}_{lid}.{ext}"
    dt = float(value) if knob == "dt" else float(DEM["time"]["dt"])
    skin = float(value) if knob == "skin" else SPEED_BASE_SKIN
    lid = value if knob == "lid" else "spheres"
    return f"{RES}/speed/runs/dt{dt:g}_skin{skin:g}_{lid}.{ext}"


def fast_mode_runs():
    """Result files of the default mode's and the fast mode's speed runs (same point, same
    simulated window; their /summary holds the CPU time), or none without speed.fast."""
    if "fast" not in SPEED:
        return []
    return [speed_run_file("dt", f"{float(DEM['time']['dt']):g}"), speed_run_file("mode", "fast")]


def speed_packing(lid):
    """The first seed's packing at the point's p, settled under the run's lid model."""
    kind = "plate" if lid == "plate" else "vane"
    return f"{RES}/dem/packings/{kind}_p{dem_num(SPEED['point']['pressure_Pa'])}_s1.csv"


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
    params:
        variant=lambda w: "plate" if w.lid == "plate" else "vane",
        overrides=lambda w: (f"--set time.dt={json_arg(float(w.dt))}"
                             f" --set neighbor.skin={json_arg(float(w.skin))}"),
        A=dem_num(SPEED["point"]["amplitude_m"] * 1e6),
        f=dem_num(SPEED["point"]["frequency_Hz"]),
        p=dem_num(SPEED["point"]["pressure_Pa"]),
        t0=SPEED["time"]["transient"],
        T=SPEED["time"]["measure"],
    shell:
        "{PY:q} {input.script:q} run {input.base:q} --variant {params.variant:q} --amplitude-um {params.A:q}"
        " --frequency {params.f:q} --pressure {params.p:q} --seed 1 --packing {input.packing:q}"
        " --transient {params.t0:q} --measure {params.T:q} {params.overrides} --out {output:q}"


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
    params:
        speeds=" ".join(f"{v:g}" for v in SPEED["impact_speeds_m_s"]),
        dts=" ".join(f"{v:g}" for v in SPEED["dt_s"]),
        vibro_sha256=file_digest(VIBRO),
    threads: 1
    shell:
        "{PY:q} {input.script:q} --vibro {input.vibro:q} --material {input.base:q} --speeds {params.speeds}"
        " --dts {params.dts} --out {output:q}"


rule speed_table:
    input:
        runs=sorted({speed_run_file(k, v) for k, v in speed_cases()}),
        impact=f"{RES}/speed/impact.csv",
        script="workflow/scripts/speed_table.py",
        lib=lib_modules("workflow/scripts/speed_table.py"),
    output:
        f"{RES}/speed/speed_vs_error.csv",
    params:
        runs=words(f"{k}:{v}:{speed_run_file(k, v)}:{speed_run_file(k, v, 'benchmark.tsv')}"
                      for k, v in speed_cases()),
        dt=f"{DEM['time']['dt']:g}",
    shell:
        "{PY:q} {input.script:q} --impact {input.impact:q} --production-dt {params.dt:q} --out {output:q}"
        " {params.runs}"


rule speed_vs_error_figure:
    input:
        table=f"{RES}/speed/speed_vs_error.csv",
        script="workflow/scripts/speed_vs_error_figure.py",
        lib=lib_modules("workflow/scripts/speed_vs_error_figure.py"),
    output:
        **figure_files("speed_vs_error"),
    params:
        args=figure_args("speed_vs_error", "speed_vs_error_figure", SPEED),
    shell:
        "{PY:q} {input.script:q} --table {input.table:q} {params.args}"
