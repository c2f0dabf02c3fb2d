# The workflow's cost model (lib/plan.py reads it for every plan and the progress log's
# ETA), written by the target cost_measure (scripts/cost_measure.py) from a finished
# run: DEM and speed runs per step (CPU as vibro records it; wall time of the step loop,
# plus wall_s_per_run_start a run), packings per step of their preparation (wall time
# from the benchmark files; CPU estimated as wall time x dem_cpu_share, the share of a
# core the run's DEM runs had), every other job per job of its rule (wall seconds from
# .snakemake/metadata). Wall times are the measured run's, on its machine under its
# load (measured_at, note, dem_cpu_share). Regenerate with
#   snakemake -s workflow/Snakefile -c2 cost_measure --forcerun cost_measure \
#       --configfile <the scale's config>
measured_at: smoke scale, commit 99144cc-dirty, 2026-12-22 05:17 UTC, Debian GNU/Linux 12 (bookworm),
  2 cores, the DEM jobs had 20 % of a core each; the 2-core Debian 12 VM shared with a background DEM
  study and other engineers' jobs (load average 5.4-6.6 during the run), the workflow at nice 10
source: 'results/smoke: 23 run, 8 speed-run and 5 packing benchmark files with their result files and
  configs; 74 other jobs'' times from .snakemake/metadata (scripts/cost_measure.py, target cost_measure)'
machine:
  host: vm
  os: Debian GNU/Linux 12 (bookworm)
  cores: 2
  cpu: AMD EPYC
date: 2026-12-22 05:17 UTC
load_average_at_measurement: 5.46
note: the 2-core Debian 12 VM shared with a background DEM study and other engineers' jobs (load average
  5.4-6.6 during the run), the workflow at nice 10
cpu_ms_per_step:
  novane: 0.1432
  speed: 0.1159
  vane: 0.1458
  wallpower: 0.1301
wall_ms_per_step:
  novane: 0.7271
  speed: 0.5231
  vane: 0.7539
  wallpower: 0.6296
wall_s_per_run_start: 0.6761
cpu_ms_per_packing_step: 0.1037
wall_ms_per_packing_step: 0.5212
cpu_s_per_packing: 7.78
wall_s_per_packing: 39.09
sampled_cpu_s_per_packing: 3.292
packing_steps: 75000.0
wall_s_per_job:
  claims: 2.571
  crosscheck_figure: 7.735
  crosscheck_table: 3.546
  crosscheck_test: 17.62
  dem_cost: 4.184
  dem_eta_analysis: 2.884
  dem_pack_config: 0.4458
  dem_run_config: 0.497
  dem_summarize: 6.038
  dem_thread_choice: 10.39
  fig1_K_map: 8.658
  fig2_apparatus: 8.668
  fig3_eta_gamma: 10.15
  fig4_eta_min: 9.778
  fig5_K_pressure: 7.682
  fig6_wall_power: 11.43
  fig7_twoblock_mu: 7.616
  fig8_twoblock_mumin: 11.53
  fig9_twoblock_schematic: 5.138
  one_particle_energy_figure: 6.672
  paper: 2.372
  report_inputs: 1.504
  speed_impact: 4.659
  speed_run_config: 0.4641
  speed_table: 4.776
  speed_vs_error_figure: 14.29
  twoblock_collapse: 2.336
  twoblock_config: 0.4436
  twoblock_run: 4.379
wall_s_other_job: 3.469
jobs_measured:
  dem_run: 23
  speed_run: 8
  dem_pack: 5
  other: 74
dem_cpu_share: 0.199
