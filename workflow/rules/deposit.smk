# The data deposit (what a Zenodo record of this scale holds): `snakemake ... deposit` assembles
# results/<scale>/deposit/ with scripts/deposit.py and writes MANIFEST.sha256 last (sha256sum format,
# every file; check with `cd results/<scale>/deposit && sha256sum -c MANIFEST.sha256`).
#   data/     the tables of this scale (two-block, cross-check, claims; tables/*.csv of the DEM
#             rules and speed/*.csv when they exist)
#   runs/     logs and the verification programs' output
#   dem/      each DEM job's vibro config, the packings (CSV + geometry sidecar), CPU times
#   speed/    the speed-against-error job configs
#   figures/  PNG, PDF and provenance sidecar of every figure of the report
#   config/   the scale's config file, the resolved config, the job configs (two-block, DEM)
#   paper/    report.pdf (this scale's, from results/<scale>/report/)
#   top level .zenodo.json, CITATION.cff, LICENSE, parameters.yaml, claims.yaml, README.txt
# Files named here are inputs (a change reruns the deposit). The DEPOSIT_GLOBS are collected
# when the job runs: their files are made by rules upstream of the figures and the report,
# which are inputs, so they exist by then. The rule's own log is results/<scale>/deposit.log,
# outside the logs/ folder the deposit copies, so the deposit never holds a log still written.
import os

import yaml

DEPOSIT_CONFIGFILES = [os.path.relpath(c) for c in workflow.overwrite_configfiles] or [
    "workflow/config/quick.yaml"]
DEPOSIT_FILES = {
    "data/twoblock/": [f"{RES}/twoblock/{j}.csv" for j in sorted(TWOBLOCK)]
    + [f"{RES}/twoblock/fig8_collapse.csv"],
    "data/crosscheck/": [f"{RES}/crosscheck/table.csv"],
    "data/verify/": [f"{RES}/verify/claims.csv"],
    "figures/": [f"{FIG}/{n}.{ext}" for n in REPORT_ACTIVE for ext in ("png", "pdf", "json")],
    "paper/": [f"{REPORT}/report.pdf"],
    "config/": DEPOSIT_CONFIGFILES + [f"{RES}/twoblock/{j}.yaml" for j in sorted(TWOBLOCK)],
    "config/twoblock_base/": sorted({TWOBLOCK[j]["base"] for j in TWOBLOCK}),
    "config/dem_base/": [config["dem"]["base"]] if config["dem"]["enabled"] and "base" in config["dem"]
    else [],
    "./": [".zenodo.json", "CITATION.cff", "LICENSE", "reference/parameters.yaml",
           "reference/claims.yaml"],
}
# (destination folder, pattern): a list, since one folder takes several patterns. The dem/ and
# speed/ trees keep their layout, so the packing paths in the job configs (relative to each
# config's folder, scripts/make_dem_config.py) resolve inside the deposit.
DEPOSIT_GLOBS = [
    ("data/tables", f"{RES}/tables/*.csv"),     # per study; *_runs.csv holds every run's /summary
    ("data/speed", f"{RES}/speed/*.csv"),
    ("runs/logs", f"{RES}/logs/**/*.log"),
    ("runs/crosscheck", f"{RES}/crosscheck/*.txt"),
    ("runs/crosscheck_json", f"{RES}/crosscheck/*.json"),
    ("dem", f"{RES}/dem/**/*.yaml"),           # job configs, packing geometry sidecars
    ("dem", f"{RES}/dem/**/*.benchmark.tsv"),  # CPU time and memory of each job
    ("dem/packings", f"{RES}/dem/packings/*.csv"),
    ("speed/runs", f"{RES}/speed/runs/*.yaml"),
]
DEPOSIT_README = f"""vibro data deposit, {SCALE} scale.
Made by `snakemake -s workflow/Snakefile deposit --configfile {' '.join(DEPOSIT_CONFIGFILES)}`.
data/: tables (CSV) of this scale (tables/*_runs.csv: every DEM run's summary); runs/: logs;
dem/: every DEM job's vibro config with the packing it starts from (paths relative to the
config, so `vibro dem dem/runs/.../X.yaml --out X.h5` reruns a point here); figures/: each figure
as PNG and PDF with a JSON sidecar (sha256 of its inputs and code, git revision, scale, config);
config/: the configuration files used and config_resolved.yaml; paper/report.pdf: the report.
parameters.yaml lists the model parameters with their source (seed or assumed); claims.yaml the
checks of the claims. MANIFEST.sha256 lists every file: `sha256sum -c MANIFEST.sha256`.
Cite as described in CITATION.cff; license in LICENSE.
"""


# deposit.py's arguments: every file, every glob and the two texts, each item one shell word.
_DEPOSIT_FILE_ITEMS = [f"{dest}={src}" for dest, srcs in DEPOSIT_FILES.items() for src in srcs]
_DEPOSIT_GLOB_ITEMS = [f"{dest}={pattern}" for dest, pattern in DEPOSIT_GLOBS]
_DEPOSIT_TEXTS = [f"README.txt={DEPOSIT_README}",
                  f"config/config_resolved.yaml={yaml.safe_dump(dict(config), sort_keys=True)}"]
DEPOSIT_ARGS = (f"--file {words(_DEPOSIT_FILE_ITEMS)} --glob {words(_DEPOSIT_GLOB_ITEMS)}"
                f" --text {words(_DEPOSIT_TEXTS)}")


localrules: deposit


rule deposit:
    """Target: results/<scale>/deposit/ with MANIFEST.sha256 (not part of `all`)."""
    input:
        files=[src for srcs in DEPOSIT_FILES.values() for src in srcs],
        script="workflow/scripts/deposit.py",
        lib=lib_modules("workflow/scripts/deposit.py"),
    output:
        # The manifest stands for the folder (a directory() output would get Snakemake's
        # .snakemake_timestamp, a file the manifest cannot list); deposit.py replaces the
        # whole folder atomically.
        f"{RES}/deposit/MANIFEST.sha256",
    log:
        f"{RES}/deposit.log",
    params:
        py=unrecorded(PY),
        deposit=unrecorded(f"{RES}/deposit"),
        args=DEPOSIT_ARGS,
    shell:
        "{params.py:q} {input.script:q} --out {params.deposit:q} {params.args} 2> {log:q} && "
        "{params.py:q} {input.script:q} --check {params.deposit:q} 2>> {log:q}"
