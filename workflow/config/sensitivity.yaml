# The sensitivity study (issue 21, item 4; target `sensitivity`, rules/sensitivity.smk;
# reference/sensitivity/README.md): what the values the seed does not give do to the Figure 4(d)
# results, at the quick scale's windows. Not a --configfile: rules/sensitivity.smk reads this
# file whatever scale the workflow runs, and workflow/scripts/make_sensitivity_config.py writes
# one workflow config per variant from it (`base`: quick.yaml, with `scale` = the variant's
# name, `results` = RESULTS/SCALE below, its own dem.studies, dem.pack_overrides and
# dem.overrides), so that each variant's jobs are the workflow's jobs of that config, byte for
# byte: `snakemake --configfile results/sensitivity/V/scale.yaml ...` makes the same files.
#   snakemake -s workflow/Snakefile sensitivity -c1
scale: sensitivity
results: results            # everything under results/sensitivity/<variant>/
base: workflow/config/quick.yaml   # windows 0.5 + 1.5 s, dt 1e-5 s, checkpoints, base config
# The binary of every run: the checkout's build (scene.prepare.insertion, which the lattice bed
# needs, is in it since c9b1901). The committed tables were made with a private build of the
# same sources (build-h4), so that rebuilds of build/ by others could not change a running study.
vibro: build/vibro
threads: 1                  # one thread per job (one DEM job at a time on the shared 2 cores)

# The runs of each variant, as two of its config's dem.studies: the Figure 4(d) set with the vane
# (fig4_eta_pressure), and the granular temperature without the vane at 92 Pa
# (fig5_K_pressure; the seed's Figures 1 and 5 measure K without the vane), made where
# `novane: true`. The workflow's schema asks for all six studies: make_sensitivity_config.py
# gives the other four the same runs (fig1_K_map and fig3_K_gamma: the no-vane set;
# fig3_eta_gamma: the vane set at its first pressure) and fig6_wall_power the no-vane set's
# points without lid and vane; the target makes only the two tables below.
studies:
  fig4_eta_pressure: {variant: vane, amplitudes_m: [26.0e-6, 58.0e-6], frequencies_Hz: [100, 200, 400, 700, 1000], pressures_Pa: [31, 924]}
  fig5_K_pressure: {variant: novane, amplitudes_m: [26.0e-6, 58.0e-6], frequencies_Hz: [100, 400, 1000], pressures_Pa: [92]}

# The bed states: dotted keys set in every packing config of the variant (its
# dem.pack_overrides), as quick.yaml's own `scene.prepare.pour_shake`.
beds:
  # today's quick and paper scales: the shaken pour, 1 mm at 50 Hz (Gamma 10) for 0.5 s, tapered
  # off over 8 s (reference/packing/pour_shake_study.csv: solid fraction 0.570, the densest of
  # that study).
  compacted:
    scene.prepare.pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.5, taper: 8.0}
  # vibro's default preparation: no shaking while pouring (0.541).
  loose:
    scene.prepare.pour_shake: {amplitude: 0.0, frequency: 50, duration: 0.0, taper: 0.0}
  # The densest shaken pour found (reference/sensitivity/pour_scan.csv, vane packings of seed 1
  # at 92 Pa): today's 1 mm at 50 Hz for 0.5 s with the taper 8 -> 16 -> 32 s gives solid
  # fractions 0.5696 -> 0.5762 -> 0.5779 (saturating); a gentler start (0.3 mm, Gamma 3, taper
  # 16 s) gives 0.5694. So the longest taper, at about 325 s of CPU a packing.
  densest:
    scene.prepare.pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.5, taper: 32.0}
  # Born on a simple cubic lattice of 4.2 mm (1.05 grain diameters; LAMMPS `lattice sc` +
  # `create_atoms`) above the funnel and settled under gravity with the walls at rest, no
  # shaking at all (compact.time 0), then the lid as every bed. The whole scene.prepare section
  # is set: lib/demkeys.py does not list scene.prepare.insertion (vibro reads it).
  lattice:
    scene.prepare:
      settle_time: 0.3
      insertion: {kind: lattice, spacing: 0.0042}
      pour_shake: {amplitude: 0.0, frequency: 50, duration: 0.0, taper: 0.0}
      compact: {amplitude: 3.0e-4, frequency: 50, time: 0.0}
      rest_time: 0.1
      lid_settle_time: 0.15

# The variants: a bed and the height of the blade's centre. `blade_center_z` [m] fixes it;
# `blade_top_below_bed_top` places the blade's top that far under the bed top (the top of the
# highest grain, packing.bed_top of the sidecar) of `reference`'s vane packing at `pressure_Pa`
# (the pour before the lid is the same at every pressure; the lid presses the bed a little, so
# the lowest pressure's bed top is the nearest to the one vibro checks). vibro refuses a blade
# whose top is less than a grain diameter (4 mm) under the bed top before the lid drops
# (scenes/rheometer.cpp, check_immersion), so 4.3 mm is "just under": one layer of grains over
# the blade, and 0.3 mm for the new pour's bed top lying lower than the reference's.
# `novane: false` leaves out the runs without the vane (their bed does not depend on the blade:
# the table takes them from `K_from`).
baseline: compacted_z20
variants:
  compacted_z20: {bed: compacted, blade_center_z: 0.020, novane: true}
  compacted_top:
    bed: compacted
    blade_top_below_bed_top: {m: 0.0043, reference: compacted_z20, pressure_Pa: 31}
    novane: false
    K_from: compacted_z20
  loose_z20: {bed: loose, blade_center_z: 0.020, novane: true}
  densest_z20: {bed: densest, blade_center_z: 0.020, novane: true}
  lattice_z20: {bed: lattice, blade_center_z: 0.020, novane: true}

# Tables made from groups of variants (results/sensitivity/tables/GROUP.csv; the target
# `sensitivity` makes `all`).
groups:
  depth: [compacted_z20, compacted_top]
  beds: [compacted_z20, loose_z20, densest_z20, lattice_z20]
  all: [compacted_z20, compacted_top, loose_z20, densest_z20, lattice_z20]
