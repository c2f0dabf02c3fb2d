"""The workflow's shared Python code: one module a concept.

Entry scripts live one folder up, in workflow/scripts/, and do argument parsing plus calls into
this package. How they find it: Python puts the folder of the script it runs first on sys.path,
so `python3 workflow/scripts/X.py` (a Snakemake rule, or a user at the repository root) imports
`lib` from beside X.py with no path setting. The Snakefile (rules/common.smk) and the tests
(tests/workflow/conftest.py) put workflow/scripts on sys.path once, in one documented place.
Modules here import each other relatively (`from .wfio import ...`).

  runfile        the one reader of vibro's HDF5 run files (/summary, /parameters, /observables,
                 /particles)
  wfio           atomic writes, sha256, git describe, a job's CPU time
  figlib         figure house style, arguments and provenance sidecars
  latex          LaTeX text, numbers, units and tables
  report         the report's generated tables and macros (report_inputs.py)
  points         the DEM runs and packings a scale's config asks for
  jobconfig      the vibro job configs the workflow writes (DEM pack/run, two-block, convergence)
  material       grain and contact constants, read from the workflow's configs
  stats          standard errors from the autocorrelation (pymbar), seeds combined with their
                 errors, block errors, power-law fits, curve extrema (docs/statistics.md)
  run_errors     a run file's windowed series: time means and their autocorrelation errors
  dem_analysis   eta_min, collapse and power-law analysis of the DEM tables
  twoblock_analysis  mu_min and collapse metrics of the two-block tables
  convergence    the convergence study's arithmetic and tables
  seed_windows   the study at the seed's windows: its runs, long tables, seeds against errors
  sensitivity    the sensitivity study's variants and analysis (sensitivity_rules: its rules'
                 helpers)
  ran_parameters the parameters the scale's runs used, for the report (job configs, /parameters,
                 packing records)
  movie          frames of a run for a movie (make_movie.py, render_movie.py)
  adaptive_window  the adaptive-window rule applied to a finished run's series
  claims         the checks of reference/claims.yaml
  crosscheck     parsing of the LAMMPS verification binaries' output
  speed          speed-against-error: the impact runs and the table
  threads        threads per DEM job from a measurement
  plan           what a target runs and costs
  ruleparams     values for rules' params: that format into shell commands but trigger no rerun
  deposit        the data deposit and its check
  parameters     the parameter table (reference/parameters.yaml)
  errorbar_marks, seed_window_marks   figure marks for Figures 1, 3 and 4
  lammps/        the LAMMPS cross-check cases: runs and reduction of their raw output
"""
