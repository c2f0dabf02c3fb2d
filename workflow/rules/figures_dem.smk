# DEM analysis and Figures 1-6 (tables from rules/dem.smk). Plotting reads tables only, so a
# change to a figure script reruns that figure and nothing upstream.
import os

TAB = f"{RES}/tables"
DEM_FIGURES = ["fig1_K_map", "fig2_apparatus", "fig3_eta_gamma", "fig4_eta_min", "fig5_K_pressure",
               "fig6_wall_power"]


localrules: dem_eta_analysis, fig1_K_map, fig2_apparatus, fig3_eta_gamma, fig4_eta_min,
    fig5_K_pressure, fig6_wall_power, dem_figures


rule dem_eta_analysis:
    """eta_min and Gamma_m per (A, p), the eta_min collapse metric, the eta ~ K^alpha fits."""
    input:
        table=f"{TAB}/fig4_eta_pressure.csv",
        fig3_eta=f"{TAB}/fig3_eta_gamma.csv",
        fig3_K=f"{TAB}/fig3_K_gamma.csv",
        script="workflow/scripts/dem_eta_analysis.py",
        lib=lib_modules("workflow/scripts/dem_eta_analysis.py"),
    output:
        eta_min=f"{TAB}/fig4_eta_min.csv",
        collapse=f"{TAB}/fig4_collapse.csv",
        fit=f"{TAB}/eta_K_fit.csv",
    log:
        f"{RES}/logs/dem/eta_analysis.log",
    params:
        py=unrecorded(PY),
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} --eta-min {output.eta_min:q}"
        " --collapse {output.collapse:q} --fit {output.fit:q}"
        " --fig3-eta {input.fig3_eta:q} --fig3-K {input.fig3_K:q} 2> {log:q}"


rule fig1_K_map:
    input:
        table=f"{TAB}/fig1_K_map.csv",
        seed_window=SEED_WINDOW_TABLE,
        script="workflow/scripts/fig1_K_map.py",
        lib=lib_modules("workflow/scripts/fig1_K_map.py"),
    output:
        **figure_files("fig1_K_map"),
    log:
        f"{RES}/logs/figures/fig1_K_map.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig1_K_map", "fig1_K_map", DEM["studies"]["fig1_K_map"]),
        seed_window=SEED_WINDOW_ARG,
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} {params.seed_window} {params.args}"
        " 2> {log:q}"


rule fig2_apparatus:
    input:
        run=dem_run_file(dem_snapshot_point()),
        script="workflow/scripts/fig2_apparatus.py",
        lib=lib_modules("workflow/scripts/fig2_apparatus.py"),
    output:
        **figure_files("fig2_apparatus"),
    log:
        f"{RES}/logs/figures/fig2_apparatus.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig2_apparatus", "fig2_apparatus", DEM["snapshot"]),
    shell:
        "{params.py:q} {input.script:q} --run {input.run:q} {params.args} 2> {log:q}"


rule fig3_eta_gamma:
    input:
        eta=f"{TAB}/fig3_eta_gamma.csv",
        K=f"{TAB}/fig3_K_gamma.csv",
        fit=f"{TAB}/eta_K_fit.csv",
        # The experimental file is optional: an input when it exists, so adding it (a changed
        # set of inputs) reruns the figure.
        experiment=lambda w: [p for p in [config["experiment"]["fig3a"]] if os.path.isfile(p)],
        seed_window=SEED_WINDOW_TABLE,
        script="workflow/scripts/fig3_eta_gamma.py",
        lib=lib_modules("workflow/scripts/fig3_eta_gamma.py"),
    output:
        **figure_files("fig3_eta_gamma"),
    log:
        f"{RES}/logs/figures/fig3_eta_gamma.log",
    params:
        py=unrecorded(PY),
        experiment=config["experiment"]["fig3a"],
        seed_window=SEED_WINDOW_ARG,
        args=figure_args("fig3_eta_gamma", "fig3_eta_gamma",
                         {k: DEM["studies"][k] for k in ("fig3_eta_gamma", "fig3_K_gamma")}),
    shell:
        "{params.py:q} {input.script:q} --eta {input.eta:q} --K {input.K:q} --fit {input.fit:q}"
        " --experiment {params.experiment:q} {params.seed_window} {params.args} 2> {log:q}"


rule fig4_eta_min:
    input:
        table=f"{TAB}/fig4_eta_pressure.csv",
        eta_min=f"{TAB}/fig4_eta_min.csv",
        collapse=f"{TAB}/fig4_collapse.csv",
        fit=f"{TAB}/eta_K_fit.csv",
        script="workflow/scripts/fig4_eta_min.py",
        lib=lib_modules("workflow/scripts/fig4_eta_min.py"),
    output:
        **figure_files("fig4_eta_min"),
    log:
        f"{RES}/logs/figures/fig4_eta_min.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig4_eta_min", "fig4_eta_min", DEM["studies"]["fig4_eta_pressure"]),
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} --eta-min {input.eta_min:q}"
        " --collapse {input.collapse:q} --fit {input.fit:q} {params.args} 2> {log:q}"


rule fig5_K_pressure:
    input:
        table=f"{TAB}/fig5_K_pressure.csv",
        script="workflow/scripts/fig5_K_pressure.py",
        lib=lib_modules("workflow/scripts/fig5_K_pressure.py"),
    output:
        **figure_files("fig5_K_pressure"),
    log:
        f"{RES}/logs/figures/fig5_K_pressure.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig5_K_pressure", "fig5_K_pressure", DEM["studies"]["fig5_K_pressure"]),
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} {params.args} 2> {log:q}"


rule fig6_wall_power:
    input:
        table=f"{TAB}/fig6_wall_power.csv",
        script="workflow/scripts/fig6_wall_power.py",
        lib=lib_modules("workflow/scripts/fig6_wall_power.py"),
    output:
        **figure_files("fig6_wall_power"),
    log:
        f"{RES}/logs/figures/fig6_wall_power.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig6_wall_power", "fig6_wall_power", DEM["studies"]["fig6_wall_power"]),
    shell:
        "{params.py:q} {input.script:q} --table {input.table:q} {params.args} 2> {log:q}"


rule dem_figures:
    input:
        [figure_files(name)["sidecar"] for name in DEM_FIGURES],
