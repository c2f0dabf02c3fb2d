# Viewing the scene (docs/viewing.md): the snapshot point of Figure 2 rerun with a trajectory of
# VIEW_FRAMES frames (same config, packing and seed, so the same run as Figure 2's, only
# written more often), an OVITO/ParaView bundle of it (LAMMPS dump, XDMF, container surface,
# README) and a GIF movie beside Figure 2. Target: `viewing`.
VIEW = f"{RES}/viewing"
VIEW_FRAMES = 40
# The trajectory interval [steps] that gives VIEW_FRAMES frames after the first one.
VIEW_EVERY = max(1, round((DEM["time"]["transient"] + DEM["time"]["measure"])
                          / DEM["time"]["dt"]) // VIEW_FRAMES)


localrules: viewing_run_config, viewing_bundle, fig2_movie, viewing


rule viewing_run_config:
    input:
        base=DEM["base"],
        packing=lambda w: dem_snapshot_packing(),
        script="workflow/scripts/make_dem_config.py",
        lib=lib_modules("workflow/scripts/make_dem_config.py"),
    output:
        f"{VIEW}/run.yaml",
    log:
        f"{RES}/logs/viewing_run_config.log",
    params:
        py=unrecorded(PY),
        pt=dem_snapshot_point(),
        t0=DEM["time"]["transient"],
        T=DEM["time"]["measure"],
        overrides=set_args({**scale_run_overrides(DEM), "output.every": VIEW_EVERY}),
    shell:
        "{params.py:q} {input.script:q} run {input.base:q} --variant {params.pt[variant]:q}"
        " --amplitude-um {params.pt[A]:q} --frequency {params.pt[f]:q} --pressure {params.pt[p]:q}"
        " --seed {params.pt[seed]:q} --packing {input.packing:q} --transient {params.t0:q}"
        " --measure {params.T:q} {params.overrides} --out {output:q} 2> {log:q}"


rule viewing_run:
    """The snapshot point with VIEW_FRAMES trajectory frames (vane and lid members included)."""
    input:
        config=f"{VIEW}/run.yaml",
        packing=rules.viewing_run_config.input.packing,
        vibro=ancient(VIBRO),
        thread_choice=dem_thread_choice_input,
    output:
        f"{VIEW}/run.h5",
    log:
        f"{RES}/logs/viewing_run.log",
    params:
        vibro_sha256=file_digest(VIBRO),
    threads: dem_threads_alone
    resources:
        runtime=dem_runtime_min(),
        mem_mb=1000,
    shell:
        "{input.vibro:q} dem {input.config:q} --out {output:q} --threads {threads} 2> {log:q}"


rule viewing_bundle:
    """OVITO / ParaView bundle: the trajectory dump, the XDMF view, the container, a README."""
    input:
        run=f"{VIEW}/run.h5",
        vibro=ancient(VIBRO),
        script="workflow/scripts/viewing_bundle.py",
        lib=lib_modules("workflow/scripts/viewing_bundle.py"),
    output:
        dump=f"{VIEW}/run.dump",
        xdmf=f"{VIEW}/run.xdmf",
        vtk=f"{VIEW}/container.vtk",
        stl=f"{VIEW}/container.stl",
        readme=f"{VIEW}/README.txt",
    log:
        f"{RES}/logs/viewing_bundle.log",
    params:
        py=unrecorded(PY),
        bundle=unrecorded(VIEW),
        scale=unrecorded(SCALE),
    shell:
        "{input.vibro:q} dump {input.run:q} --out {output.dump:q} --xdmf {output.xdmf:q}"
        " --container {output.vtk:q} 2> {log:q} &&"
        " {input.vibro:q} dump {input.run:q} --container {output.stl:q} 2>> {log:q} &&"
        " {params.py:q} {input.script:q} --bundle {params.bundle:q} --scale {params.scale:q}"
        " 2>> {log:q}"


rule fig2_movie:
    """GIF of the viewing run beside Figure 2 (side view and the section through the vane)."""
    input:
        run=f"{VIEW}/run.h5",
        script="workflow/scripts/render_movie.py",
        lib=lib_modules("workflow/scripts/render_movie.py"),
    output:
        gif=f"{FIG}/fig2_movie.gif",
        png=f"{FIG}/fig2_movie.png",
        sidecar=f"{FIG}/fig2_movie.json",
    log:
        f"{RES}/logs/figures/fig2_movie.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig2_movie", "fig2_movie", DEM["snapshot"]),
    shell:
        "{params.py:q} {input.script:q} --run {input.run:q} {params.args} 2> {log:q}"


rule viewing:
    input:
        rules.viewing_bundle.output,
        rules.fig2_movie.output,
