# Measured cost of the DEM jobs: what scripts/plan.py multiplies by the steps a target asks for
# before it starts. CPU time per step of one `vibro dem` run (one thread) per variant and CPU time
# per packing, from the Snakemake benchmark files of the quick scale's 138 runs (rule dem_cost,
# results/quick/cost/scales.csv, commit ebeccb5), on a 2-core Debian 12 VM, shared. When this
# scale's own results/<scale>/cost/scales.csv exists, plan.py uses that instead.
measured_at: "quick scale, commit ebeccb5, 2-core Debian 12 VM (shared)"
cpu_ms_per_step:
  vane: 0.217       # vane and glued lid (also the plate and the speed runs: an upper bound)
  novane: 0.221     # glued lid, no vane
  wallpower: 0.100  # no lid, no vane
cpu_s_per_packing: 8.0
