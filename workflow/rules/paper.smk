# The report: paper/report.tex with its generated parts (results/<scale>/report/generated/*.tex,
# written by scripts/report_inputs.py from this scale's tables, and its parameters from the
# runs, job configs and packing records of this scale) and this scale's figures, built
# with pdflatex in results/<scale>/report/ into results/<scale>/report/report.pdf
# (scripts/build_pdf.py: temporary folder, atomic move, log on failure). Each scale has its own
# report folder, so a smoke report never touches the quick one.
# REPORT_FIGURES is the one list of the report's figures: name, whether it needs the DEM
# rules (config dem.enabled), caption (LaTeX, our words). \vb{...} values come from
# generated/macros.tex.
import os

from lib.seed_windows import study_runs as sw_study_runs
from lib.seed_windows_report import FILES as SW_REPORT_FILES

SPEED_TABLE = config.get("report", {}).get("speed_table", False)
# REPORT_CONVERGENCE (rules/common.smk): the study at the seed's windows the report shows.
SPEED_CSV = f"{RES}/speed/speed_vs_error.csv"
FIG3A = config.get("experiment", {}).get("fig3a", "reference/experiment/fig3a_eta_vs_gamma.csv")
FIG3A_TEX = FIG3A.replace("_", "\\_")
FIG3A_NOTE = (
    f"Panel (a) shows the measured series read from \\texttt{{{FIG3A_TEX}}}."
    if os.path.exists(FIG3A) else
    "Panel (a) of the seed's figure, the measured series of its experiment, is left out: those "
    "data are not available offline (config key \\texttt{experiment.fig3a} names the file that "
    "would add it); the panels keep the seed's letters.")

REPORT_FIGURES = [
    ("fig2_apparatus", True,
     "The in-silico vane rheometer: a snapshot of the grains in the funnel-floored container "
     "with the vane (blade of glued spheres) and the lid of glued spheres on top of the bed."),
    ("fig1_K_map", True,
     "Granular temperature $K$ of the bed without vane, over drive frequency $f$ and amplitude "
     "$A$ (grid in Table~\\ref{tab:grids}), at the lid pressure of the study."),
    ("fig3_eta_gamma", True,
     "Effective viscosity $\\eta = T/|\\langle\\Omega\\rangle|$ against $\\Gamma = A(2\\pi f)^2/g$. "
     f"{FIG3A_NOTE} (b) $\\eta$ of the vane runs, one series per amplitude (mean over seeds; "
     "bars: the seeds' range, or the run's standard error for one seed); (c) $K$ of the runs "
     "without vane against $\\Gamma$; (d) $\\eta$ against the $K$ of the same vane runs, with "
     "the guides $K^{-2}$ and $K^{-1.5}$."),
    ("fig4_eta_min", True,
     "(a) $\\eta(\\Gamma)$ for two (amplitude, pressure) pairs with the minimum $\\eta_{\\min}$ "
     "marked; (b) $\\eta_{\\min}$ against $A^2/p$, one series per lid pressure (open symbols: "
     "the minimum lies on the edge of the frequency grid), with the collapse spreads on $A/p$ "
     "and $A^2/p$; (c) $\\eta$ on the branch $\\Gamma \\geq \\Gamma_m$ against $A^2/p$; (d) the "
     "same against $\\bar K = K/(p\\pi r^3)$."),
    ("fig5_K_pressure", True,
     "Granular temperature $K$ against the lid pressure $p$ at one frequency, without vane, "
     "one series per amplitude; $K_p = p\\pi r^3$ is drawn for scale."),
    ("fig6_wall_power", True,
     "Power fed into the bed by the shaken walls, per grain and divided by $K$, against "
     "$\\Gamma$ (no lid, no vane, walls without tangential forces)."),
    ("convergence_seed", True,
     "Convergence of the windows at the seed's length (the committed study in "
     "\\texttt{" + (", ".join(REPORT_CONVERGENCE) or "(none)").replace("_", "\\_") + "}): running means from $t_0$ "
     "(thick) and means of sliding windows (thin) of $K$ without the vane, "
     "$\\langle\\Omega\\rangle$ with it and the lid height, for both preparations of the bed; "
     "bands: $\\pm1$ block standard error; dashed: $t_0$; grey: the quick scale's window."),
    ("speed_vs_error", True,
     "Cost of a run (CPU time) against the error it makes in $K$, $\\langle\\Omega\\rangle$ "
     "and the lid height, for each numerical knob: (a) the time step, against the finest; (b) "
     "the Verlet skin, against the production time step's run; (c) the plate lid against the "
     "glued spheres, and the fast mode (plate lid and the larger time step together) against "
     "the default mode; lid heights compared at the lid's underside; (d) restitution and peak stored energy of a two-grain impact against the "
     "finest time step (cost in steps). Bars: standard errors of the difference of two chaotic "
     "runs."),
    ("fig7_twoblock_mu", False,
     "Two-block model with Hertz springs: fraction of time in contact $\\langle\\mu\\rangle$ "
     "against $\\Gamma = A f^2/F_P$, one panel per top-plate load $F_P$ and one curve per "
     "amplitude $A$ (grid in Table~\\ref{tab:grids}); the minimum of each curve is marked."),
    ("fig8_twoblock_mumin", False,
     "Smallest contact fraction $\\mu_{\\min}$ of the two-block model against $A$ for the "
     "extreme loads $F_P$, with Hertz and Hooke springs, and the same data against $A/F_P$ "
     "(Hooke) and $A^2/F_P$ (Hertz); each panel prints the collapse spread."),
    ("fig9_twoblock_schematic", False,
     "Sketch of the two-block model: the shaken bottom plate, the particle between two "
     "one-sided springs and the loaded top plate; parameter values from the Figure~7 job."),
    ("one_particle_energy", False,
     "One-particle model: mean kinetic energy against $f$ for several cage dampings "
     "$\\gamma_0$, numerical (points) and closed form (lines), peaks marked."),
    ("crosscheck_lammps", False,
     "vibro against LAMMPS: deviation of each case and quantity relative to its tolerance "
     "(Table~\\ref{tab:crosscheck}); failures would be drawn in red."),
]
REPORT_FIGURE_WIDTH = {"fig9_twoblock_schematic": 0.45, "fig2_apparatus": 0.6,
                       "fig3_eta_gamma": 1.0}  # else 0.85 (Fig. 3: three panels in a row)
# The cross-check figure exists only when a verification binary is built
# (CROSSCHECK_FIGURE, rules/crosscheck_report.smk).
REPORT_AVAILABLE = {"convergence_seed": REPORT_HAS_CONVERGENCE,
                    "crosscheck_lammps": CROSSCHECK_FIGURE}
REPORT_ACTIVE = [name for name, dem, _ in REPORT_FIGURES
                 if (config["dem"]["enabled"] or not dem) and REPORT_AVAILABLE.get(name, True)]
REPORT_FIGURE_PDFS = [f"{FIG}/{n}.pdf" for n in REPORT_ACTIVE]
REPORT_FIGURE_SIDECARS = [f"{FIG}/{n}.json" for n in REPORT_ACTIVE]
REPORT_GENERATED = expand(f"{REPORT}/generated/{{part}}.tex",
                          part=["macros", "parameters", "preparation", "grids", "claims",
                                "crosscheck", "speed", "cost", "figures", "packings",
                                "convergence", "seed_windows"])
REPORT_RUN_TABLES = ([f"{RES}/tables/{s}_runs.csv" for s in sorted(config["dem"]["studies"])]
                     if config["dem"]["enabled"] else [])
# What ran, for the parameters of the text and of Table 1 (lib/ran_parameters.py): every study
# run (its /parameters, and its job config for the walls' friction) and the records of the
# packings they started from (PACKING.csv.geometry.yaml: the preparation, pack_overrides
# included). reference/parameters.yaml gives the reference values shown beside them.
REPORT_POINTS = all_points(DEM) if config["dem"]["enabled"] else []
REPORT_RUNS = [dem_run_file(pt) for pt in REPORT_POINTS]
REPORT_RUN_ITEMS = [f"{pt['variant']}={dem_run_file(pt)}" for pt in REPORT_POINTS]  # VARIANT=RUN
REPORT_RUN_CONFIGS = [dem_run_file(pt, "yaml") for pt in REPORT_POINTS]
REPORT_PACKING_RECORDS = ([f"{RES}/dem/packings/{k}_p{p}_s{s}.csv.geometry.yaml"
                           for k, p, s in packings(DEM)] if config["dem"]["enabled"] else [])
REPORT_CONVERGENCE_USED = (REPORT_CONVERGENCE_FILES if config["dem"]["enabled"]
                           and REPORT_HAS_CONVERGENCE else {})
# The study at the seed's windows whose verdicts the report states (reference/seed_windows/
# README.md; config report.seed_windows, null leaves it out; every scale, as it is a committed
# study of its own, not this scale's runs). Its tables and reasons.yaml are inputs where they
# exist, so a recommitted table regenerates the report, and a missing folder or file is a
# sentence in the report (lib/seed_windows_report.py), not a missing input. The study's number
# of runs comes from the config's seed_windows section, else from the paper config's, with which
# the committed tables were made.
REPORT_SEED_WINDOWS = config.get("report", {}).get("seed_windows", "reference/seed_windows")
REPORT_SEED_WINDOWS_INPUTS = [f"{REPORT_SEED_WINDOWS}/{n}" for n in SW_REPORT_FILES
                              if REPORT_SEED_WINDOWS
                              and os.path.exists(f"{REPORT_SEED_WINDOWS}/{n}")]
_sw_section = config.get("seed_windows") or yaml.safe_load(
    Path("workflow/config/paper.yaml").read_text()).get("seed_windows")
REPORT_SEED_WINDOWS_PLANNED = len(sw_study_runs(_sw_section)) if _sw_section else 0
# Every figure of the list, for report_inputs.py (one shell word of JSON).
REPORT_FIGURES_JSON = json_arg([dict(name=n, active=n in REPORT_ACTIVE, caption=c,
                                     pdf=f"{FIG}/{n}.pdf", sidecar=f"{FIG}/{n}.json",
                                     width=REPORT_FIGURE_WIDTH.get(n, 0.85))
                                for n, _, c in REPORT_FIGURES])


localrules: report_inputs, paper


rule report_inputs:
    """The generated parts of the report: macros and tables from this scale's CSVs."""
    input:
        claims=f"{RES}/verify/claims.csv",
        crosscheck=f"{RES}/crosscheck/table.csv",
        speed=SPEED_CSV if SPEED_TABLE else [],
        cost=f"{RES}/cost/scales.csv" if config["dem"]["enabled"] else [],
        runs=REPORT_RUN_TABLES,
        convergence=[f for files in REPORT_CONVERGENCE_USED.values() for f in files],
        seed_windows=REPORT_SEED_WINDOWS_INPUTS,
        parameters="reference/parameters.yaml",
        dem_runs=REPORT_RUNS,
        dem_configs=REPORT_RUN_CONFIGS,
        packing_records=REPORT_PACKING_RECORDS,
        twoblock=expand(f"{RES}/twoblock/{{job}}.yaml", job=sorted(TWOBLOCK)),
        sidecars=REPORT_FIGURE_SIDECARS,
        script="workflow/scripts/report_inputs.py",
        lib=lib_modules("workflow/scripts/report_inputs.py"),
    output:
        REPORT_GENERATED,
    log:
        f"{RES}/logs/paper/report_inputs.log",
    params:
        py=unrecorded(PY),
        report=unrecorded(REPORT),
        figures=REPORT_FIGURES_JSON,
        section=json_arg({"scale": SCALE, "dem": config["dem"], "report": config.get("report", {}),
                          "experiment": config.get("experiment", {}),
                          "crosscheck_not_built": CROSSCHECK_NOT_BUILT}),
        speed=f"--speed {shlex.quote(SPEED_CSV)}" if SPEED_TABLE else "",
        cost=(f"--cost {shlex.quote(f'{RES}/cost/scales.csv')}" if config["dem"]["enabled"]
              else ""),
        twoblock=words(f"{j}={RES}/twoblock/{j}.yaml" for j in sorted(TWOBLOCK)),
        packings=(f"--packings {words(REPORT_RUN_TABLES)}" if REPORT_RUN_TABLES else ""),
        runs=f"--runs {words(REPORT_RUN_ITEMS)}" if REPORT_RUN_ITEMS else "",
        packs=(f"--packing-records {words(REPORT_PACKING_RECORDS)}"
               if REPORT_PACKING_RECORDS else ""),
        convergence=(f"--convergence-table {words(REPORT_CONVERGENCE_USED['table'])}"
                     f" --convergence-answers {words(REPORT_CONVERGENCE_USED['answers'])}"
                     if REPORT_CONVERGENCE_USED else ""),
        seed_windows=(f"--seed-windows {shlex.quote(REPORT_SEED_WINDOWS)}"
                      + (f" --seed-windows-planned {REPORT_SEED_WINDOWS_PLANNED}"
                         if REPORT_SEED_WINDOWS_PLANNED else "")
                      if REPORT_SEED_WINDOWS else ""),
    shell:
        "{params.py:q} {input.script:q} --outdir {params.report:q}/generated"
        " --tex-dir {params.report:q} --claims {input.claims:q} --crosscheck {input.crosscheck:q}"
        " {params.speed} {params.cost} --parameters {input.parameters:q}"
        " --figures {params.figures} --section {params.section} {params.packings}"
        " {params.convergence} --twoblock {params.twoblock} {params.runs} {params.packs}"
        " {params.seed_windows} 2> {log:q}"


rule paper:
    """Target: results/<scale>/report/report.pdf (pdflatex twice, run in the scale's report
    folder; the PDF appears only when the build succeeded)."""
    input:
        tex="paper/report.tex",
        generated=REPORT_GENERATED,
        figures=REPORT_FIGURE_PDFS,
        script="workflow/scripts/build_pdf.py",
        lib=lib_modules("workflow/scripts/build_pdf.py"),
    output:
        f"{REPORT}/report.pdf",
    log:
        f"{RES}/logs/paper/report.log",
    params:
        py=unrecorded(PY),
        workdir=unrecorded(REPORT),
    shell:
        "{params.py:q} {input.script:q} {input.tex:q} --workdir {params.workdir:q} --out {output:q}"
        " --log {log:q}"
