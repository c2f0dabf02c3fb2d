# DEM chain of the vane rheometer (docs/rheometer.md): pack -> run -> summarize.
# One packing per (kind, p, seed), kind = grains poured around the vane or without it; one run
# per (variant, p, seed, A, f); one tidy table per study (config dem.studies). File names carry
# A in micrometres, f in Hz and p in Pa, so a run shared by two studies is made once.
# The helpers (dem_run_file, dem_threads, ...), DEM (config dem) and DEM_LID are in
# rules/common.smk.


wildcard_constraints:
    variant="vane|novane|wallpower|plate",
    kind="|".join(PACKING_KINDS),
    A="[0-9.]+",
    f="[0-9.]+",
    p="[0-9.]+",
    seed="[0-9]+",


localrules: dem_pack_config, dem_run_config, dem_summarize, dem_cost


rule dem_pack_config:
    input:
        base=DEM["base"],
        script="workflow/scripts/make_dem_config.py",
        lib=lib_modules("workflow/scripts/make_dem_config.py"),
    output:
        f"{RES}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.yaml",
    log:
        f"{RES}/logs/dem/pack_config_{{kind}}_p{{p}}_s{{seed}}.log",
    params:
        py=unrecorded(PY),
        vane=lambda w: int(PACKING_KINDS[w.kind][0]),
        lid=lambda w: PACKING_KINDS[w.kind][1],
        packing=lambda w: f"{RES}/dem/packings/{w.kind}_p{w.p}_s{w.seed}.csv",
        # The scale's preparation of the bed (config dem.pack_overrides; reference/convergence).
        overrides=set_args(scale_pack_overrides(DEM)),
    shell:
        "{params.py:q} {input.script:q} pack {input.base:q} --pressure {wildcards.p:q}"
        " --seed {wildcards.seed:q} --vane {params.vane:q} --lid {params.lid:q}"
        " --packing {params.packing:q} {params.overrides} --out {output:q} 2> {log:q}"


rule dem_pack:
    """Pour, compact, drop the lid (seeded); the packing CSV and its geometry sidecar."""
    input:
        config=f"{RES}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.yaml",
        vibro=ancient(VIBRO),
    output:
        csv=f"{RES}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.csv",
        geometry=f"{RES}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.csv.geometry.yaml",
    log:
        f"{RES}/logs/dem/pack_{{kind}}_p{{p}}_s{{seed}}.log",
    benchmark:
        f"{RES}/dem/packings/{{kind}}_p{{p}}_s{{seed}}.benchmark.tsv"
    params:
        vibro_sha256=file_digest(VIBRO),
        scratch=lambda w: f"{RES}/dem/packings/.{w.kind}_p{w.p}_s{w.seed}.h5",
    threads: dem_pack_threads()
    resources:
        runtime=30,
        mem_mb=1000,
    shell:
        "echo packing: kind {wildcards.kind:q}, p = {wildcards.p:q} Pa, seed {wildcards.seed:q}"
        " > {log:q} && "
        "{input.vibro:q} dem {input.config:q} --out {params.scratch:q} --threads {threads} 2>> {log:q} && "
        "rm -f {params.scratch:q}"


rule dem_run_config:
    input:
        base=DEM["base"],
        packing=lambda w: f"{RES}/dem/packings/{dem_packing_kind(w.variant)}_p{w.p}_s{w.seed}.csv",
        script="workflow/scripts/make_dem_config.py",
        lib=lib_modules("workflow/scripts/make_dem_config.py"),
    output:
        f"{RES}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.yaml",
    log:
        f"{RES}/logs/dem/config_{{variant}}_p{{p}}_s{{seed}}_A{{A}}um_f{{f}}Hz.log",
    params:
        py=unrecorded(PY),
        t0=DEM["time"]["transient"],
        T=DEM["time"]["measure"],
        overrides=set_args(scale_run_overrides(DEM)),
        # dem.lid = plate: the plate replaces the glued lid of the variants that have one.
        lid=DEM_LID,
    shell:
        "{params.py:q} {input.script:q} run {input.base:q} --variant {wildcards.variant:q}"
        " --lid {params.lid:q} --amplitude-um {wildcards.A:q} --frequency {wildcards.f:q}"
        " --pressure {wildcards.p:q} --seed {wildcards.seed:q} --packing {input.packing:q}"
        " --transient {params.t0:q} --measure {params.T:q} {params.overrides} --out {output:q}"
        " 2> {log:q}"


rule dem_run:
    """One measuring run; vibro writes RUN.h5 only when the run completed."""
    input:
        config=f"{RES}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.yaml",
        packing=lambda w: f"{RES}/dem/packings/{dem_packing_kind(w.variant)}_p{w.p}_s{w.seed}.csv",
        vibro=ancient(VIBRO),
        thread_choice=dem_thread_choice_input,
    output:
        f"{RES}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.h5",
    log:
        f"{RES}/logs/dem/{{variant}}_p{{p}}_s{{seed}}_A{{A}}um_f{{f}}Hz.log",
    # CPU time and memory of the job, for the cost of the scales (scale_cost.py).
    benchmark:
        f"{RES}/dem/runs/{{variant}}/p{{p}}_s{{seed}}/A{{A}}um_f{{f}}Hz.benchmark.tsv"
    params:
        vibro_sha256=file_digest(VIBRO),
        # Long runs checkpoint (dem.checkpoint_every steps) and a rerun of a killed job (e.g. a
        # SLURM time limit, `--rerun-incomplete`) resumes bit for bit. A checkpoint older than
        # the run's config belongs to an earlier config and is discarded.
        checkpoint=(f"--checkpoint-every {DEM['checkpoint_every']} --resume"
                    if DEM.get("checkpoint_every", 0) > 0 else ""),
    threads: dem_threads
    resources:
        runtime=dem_runtime_min(),
        mem_mb=1000,
    shell:
        "echo run: variant {wildcards.variant:q}, A = {wildcards.A:q} um, f = {wildcards.f:q} Hz,"
        " p = {wildcards.p:q} Pa, seed {wildcards.seed:q} > {log:q} && "
        "if [ -e {output:q}.ckpt ] && [ {output:q}.ckpt -ot {input.config:q} ]; then"
        " rm -f {output:q}.ckpt {output:q}.spool; fi && "
        "{input.vibro:q} dem {input.config:q} --out {output:q} --threads {threads} {params.checkpoint}"
        " 2>> {log:q}"


checkpoint dem_thread_choice:
    """Threads per DEM job from timings of the snapshot run on this machine (dem.threads: auto)."""
    input:
        config=lambda w: dem_run_file(dem_snapshot_point(), "yaml"),
        packing=lambda w: dem_snapshot_packing(),
        vibro=ancient(VIBRO),
        script="workflow/scripts/thread_choice.py",
        lib=lib_modules("workflow/scripts/thread_choice.py"),
    output:
        DEM_THREAD_CHOICE,
    log:
        f"{RES}/logs/dem/thread_choice.log",
    params:
        py=unrecorded(PY),
        vibro_sha256=file_digest(VIBRO),
        jobs=len(all_points(DEM)),
        steps=DEM.get("thread_probe", {}).get("steps", 2000),
        rounds=DEM.get("thread_probe", {}).get("rounds", 3),
    # Every core it times: no other job runs beside the timings. The cores are a resource, not a
    # param: a dry run without --cores must not find the choice out of date.
    threads: min(int(DEM.get("max_threads", dem_cores())), dem_cores())
    resources:
        runtime=30,
        mem_mb=1000,
        choice_cores=dem_cores(),
    shell:
        "{params.py:q} {input.script:q} --vibro {input.vibro:q} --config {input.config:q}"
        " --max-threads {threads} --jobs {params.jobs:q} --cores {resources.choice_cores}"
        " --steps {params.steps:q} --rounds {params.rounds:q} --out {output:q} 2> {log:q}"


rule dem_summarize:
    """One tidy table per study: a row per run and, in STUDY.csv, the mean over seeds."""
    input:
        runs=lambda w: [dem_run_file(pt) for pt in dem_study_points(w.study)],
        script="workflow/scripts/dem_summarize.py",
        lib=lib_modules("workflow/scripts/dem_summarize.py"),
    output:
        runs=f"{RES}/tables/{{study}}_runs.csv",
        mean=f"{RES}/tables/{{study}}.csv",
    log:
        f"{RES}/logs/dem/summarize_{{study}}.log",
    wildcard_constraints:
        study="|".join(sorted(DEM["studies"])),
    params:
        py=unrecorded(PY),
        points=lambda w: words(
            f"{pt['variant']}:{pt['A']}:{pt['f']}:{pt['p']}:{pt['seed']}:{dem_run_file(pt)}"
            for pt in dem_study_points(w.study)),
    shell:
        "{params.py:q} {input.script:q} --study {wildcards.study:q} --runs-out {output.runs:q}"
        " --out {output.mean:q} {params.points} 2> {log:q}"


rule dem_cost:
    """Cost of every scale in core-hours, from this scale's measured CPU time per step."""
    input:
        runs=[dem_run_file(pt) for pt in all_points(DEM)],
        packs=[f"{RES}/dem/packings/{k}_p{p}_s{s}.benchmark.tsv" for k, p, s in packings(DEM)],
        configs=[f"workflow/config/{s}.yaml" for s in ("smoke", "quick", "paper")],
        # The fast mode's cost against the default mode's: the speed study's pair of runs
        # (rules/speed.smk).
        modes=fast_mode_runs(),
        script="workflow/scripts/scale_cost.py",
        lib=lib_modules("workflow/scripts/scale_cost.py"),
    output:
        f"{RES}/cost/scales.csv",
    log:
        f"{RES}/logs/dem/cost.log",
    params:
        py=unrecorded(PY),
        scale=unrecorded(SCALE),
        runs=words(f"{pt['variant']}:{dem_run_file(pt)}" for pt in all_points(DEM)),
        packs=words(f"{RES}/dem/packings/{k}_p{p}_s{s}.benchmark.tsv" for k, p, s in packings(DEM)),
        steps=int(round((DEM["time"]["transient"] + DEM["time"]["measure"]) / DEM["time"]["dt"])),
        modes=f"--mode-runs {words(fast_mode_runs())}" if fast_mode_runs() else "",
    shell:
        "{params.py:q} {input.script:q} --steps-per-run {params.steps:q} --runs {params.runs}"
        " --packs {params.packs} --configs {input.configs:q} --measured-scale {params.scale:q}"
        " {params.modes} --out {output:q} 2> {log:q}"
