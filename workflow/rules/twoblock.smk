# Two-block and one-particle models (seed appendix C; docs/twoblock.md): Figures 7, 8, 9 and the
# one-particle energy. Each job is a base config from workflow/config/twoblock/ with the scale's
# overrides (config twoblock.<job>), run by `vibro twoblock`.
TWOBLOCK = config["twoblock"]


wildcard_constraints:
    job="|".join(sorted(TWOBLOCK)),


localrules: twoblock_config, twoblock_collapse, fig7_twoblock_mu, fig8_twoblock_mumin,
    fig9_twoblock_schematic, one_particle_energy_figure, twoblock_figures


rule twoblock_config:
    """The vibro config of one job: base config + the scale's overrides."""
    input:
        base=lambda w: TWOBLOCK[w.job]["base"],
        script="workflow/scripts/make_twoblock_config.py",
        lib=lib_modules("workflow/scripts/make_twoblock_config.py"),
    output:
        f"{RES}/twoblock/{{job}}.yaml",
    log:
        f"{RES}/logs/twoblock/config_{{job}}.log",
    params:
        py=unrecorded(PY),
        override=lambda w: json_arg(TWOBLOCK[w.job].get("override", {})),
    shell:
        "{params.py:q} {input.script:q} {input.base:q} --override {params.override}"
        " --out {output:q} 2> {log:q}"


rule twoblock_run:
    """`vibro twoblock` (sweep, or --mu-min); vibro writes OUT.tmp.<pid> and renames it."""
    input:
        config=f"{RES}/twoblock/{{job}}.yaml",
        vibro=ancient(VIBRO),
    output:
        f"{RES}/twoblock/{{job}}.csv",
    log:
        f"{RES}/logs/twoblock/{{job}}.log",
    params:
        mode=lambda w: "--mu-min" if TWOBLOCK[w.job]["mu_min"] else "",
        vibro_sha256=file_digest(VIBRO),
    threads: 1
    resources:
        runtime=60,
        mem_mb=1000,
    shell:
        "{input.vibro:q} --version > {log:q} && "
        "{input.vibro:q} twoblock {input.config:q} {params.mode} --out {output:q} 2>> {log:q}"


rule twoblock_collapse:
    """How well mu_min(A) collapses over A/F_P, A^1.5/F_P and A^2/F_P (Hertz and Hooke)."""
    input:
        hertz=f"{RES}/twoblock/fig8_hertz.csv",
        hooke=f"{RES}/twoblock/fig8_hooke.csv",
        script="workflow/scripts/twoblock_collapse.py",
        lib=lib_modules("workflow/scripts/twoblock_collapse.py"),
    output:
        f"{RES}/twoblock/fig8_collapse.csv",
    log:
        f"{RES}/logs/twoblock/fig8_collapse.log",
    params:
        py=unrecorded(PY),
    shell:
        "{params.py:q} {input.script:q} --hertz {input.hertz:q} --hooke {input.hooke:q}"
        " --out {output:q} 2> {log:q}"


rule fig7_twoblock_mu:
    input:
        data=f"{RES}/twoblock/fig7.csv",
        config=f"{RES}/twoblock/fig7.yaml",
        script="workflow/scripts/fig7_twoblock_mu.py",
        lib=lib_modules("workflow/scripts/fig7_twoblock_mu.py"),
    output:
        **figure_files("fig7_twoblock_mu"),
    log:
        f"{RES}/logs/figures/fig7_twoblock_mu.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig7_twoblock_mu", "fig7_twoblock_mu", TWOBLOCK["fig7"]),
    shell:
        "{params.py:q} {input.script:q} --data {input.data:q} --config {input.config:q}"
        " {params.args} 2> {log:q}"


rule fig8_twoblock_mumin:
    input:
        hertz=f"{RES}/twoblock/fig8_hertz.csv",
        hooke=f"{RES}/twoblock/fig8_hooke.csv",
        collapse=f"{RES}/twoblock/fig8_collapse.csv",
        configs=[f"{RES}/twoblock/fig8_hertz.yaml", f"{RES}/twoblock/fig8_hooke.yaml"],
        script="workflow/scripts/fig8_twoblock_mumin.py",
        lib=lib_modules("workflow/scripts/fig8_twoblock_mumin.py"),
    output:
        **figure_files("fig8_twoblock_mumin"),
    log:
        f"{RES}/logs/figures/fig8_twoblock_mumin.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig8_twoblock_mumin", "fig8_twoblock_mumin",
                         {k: TWOBLOCK[k] for k in ("fig8_hertz", "fig8_hooke")}),
    shell:
        "{params.py:q} {input.script:q} --hertz {input.hertz:q} --hooke {input.hooke:q}"
        " --collapse {input.collapse:q} --configs {input.configs:q} {params.args} 2> {log:q}"


rule fig9_twoblock_schematic:
    """A drawing of the model; the parameter values shown are read from the Figure 7 config."""
    input:
        config=f"{RES}/twoblock/fig7.yaml",
        script="workflow/scripts/fig9_twoblock_schematic.py",
        lib=lib_modules("workflow/scripts/fig9_twoblock_schematic.py"),
    output:
        **figure_files("fig9_twoblock_schematic"),
    log:
        f"{RES}/logs/figures/fig9_twoblock_schematic.log",
    params:
        py=unrecorded(PY),
        args=figure_args("fig9_twoblock_schematic", "fig9_twoblock_schematic", TWOBLOCK["fig7"]),
    shell:
        "{params.py:q} {input.script:q} --config {input.config:q} {params.args} 2> {log:q}"


rule one_particle_energy_figure:
    input:
        data=f"{RES}/twoblock/one_particle_energy.csv",
        config=f"{RES}/twoblock/one_particle_energy.yaml",
        script="workflow/scripts/one_particle_energy.py",
        lib=lib_modules("workflow/scripts/one_particle_energy.py"),
    output:
        **figure_files("one_particle_energy"),
    log:
        f"{RES}/logs/figures/one_particle_energy.log",
    params:
        py=unrecorded(PY),
        args=figure_args("one_particle_energy", "one_particle_energy_figure",
                         TWOBLOCK["one_particle_energy"]),
    shell:
        "{params.py:q} {input.script:q} --data {input.data:q} --config {input.config:q}"
        " {params.args} 2> {log:q}"


rule twoblock_figures:
    """Target: every two-block figure (7, 8, 9, one-particle energy) and the collapse table."""
    input:
        rules.fig7_twoblock_mu.output,
        rules.fig8_twoblock_mumin.output,
        rules.fig9_twoblock_schematic.output,
        rules.one_particle_energy_figure.output,
        rules.twoblock_collapse.output,
