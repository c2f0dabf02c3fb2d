# Quick scale: the default main job, sized for one workstation (its cost: the plan each run
# prints, and workflow/README.md, "Cost of the scales", for what was measured when and where).
# Two-block model: the example configs in workflow/config/twoblock/ as they are.
# DEM (Figures 1-6): shortened windows, one seed, thinned grids.
scale: quick
vibro: build/vibro
results: results

twoblock:
  fig7:
    base: workflow/config/twoblock/fig7.yaml
    mu_min: false
    override: {}
  fig8_hertz:
    base: workflow/config/twoblock/fig8_hertz.yaml
    mu_min: true
    override: {}
  fig8_hooke:
    base: workflow/config/twoblock/fig8_hooke.yaml
    mu_min: true
    override: {}
  one_particle_energy:
    base: workflow/config/twoblock/one_particle_energy.yaml
    mu_min: false
    override: {}

crosscheck:
  tests:
    two_body: build/tests/lammps_two_body_test
    shaken_bed: build/tests/lammps_shaken_bed_test

experiment:
  fig3a: reference/experiment/fig3a_eta_vs_gamma.csv

dem:
  enabled: true
  base: workflow/config/dem/rheometer.yaml
  # Threads per run from timings on the machine that runs the workflow (rule dem_thread_choice:
  # the snapshot run with 1 .. max threads, at most cores // runs per run of the sweep).
  threads: auto
  thread_probe: {steps: 2000, rounds: 3}
  checkpoint_every: 50000   # steps; a killed run resumes from its last checkpoint
  # Shortened windows (the seed: 13 + 33 s), one seed, seven frequencies up to 1000 Hz (so that
  # K(f) can turn over at A = 6 um, as the paper grid lets it); 159 runs.
  # The preparation: the compacting shaken pour (1 mm at 50 Hz for 0.5 s, tapered off over 8 s;
  # solid fraction 0.57 against 0.54-0.55 without it). Chosen from the convergence study at the
  # seed's windows (reference/convergence/README.md): K differs by 15 % (26 um, 300 Hz) and
  # 7.5 % (26 um, 1000 Hz) between the two preparations after 46 s, and the seed
  # compacts its bed by shaking while pouring. A compacted packing costs about 100 s of CPU
  # (about 8 s without the shaking): the cost model's 925 000 preparation steps at 0.104 ms, and
  # 65-86 s sampled (low by up to 30 s) by the sensitivity study's on 22 Dec 2026, on the 2-core
  # Debian 12 VM (shared); 150-160 s before the engine changes of 18 Dec.
  pack_overrides:
    scene.prepare.pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.5, taper: 8.0}
  time: {dt: 1.0e-5, transient: 0.5, measure: 1.5}
  snapshot: {variant: vane, amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  studies:
    fig1_K_map: {variant: novane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700, 1000], pressures_Pa: [92]}
    fig3_eta_gamma: {variant: vane, amplitudes_m: [14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700, 1000], pressures_Pa: [92], seeds: 1}
    fig3_K_gamma: {variant: novane, amplitudes_m: [14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700, 1000], pressures_Pa: [92]}
    fig4_eta_pressure: {variant: vane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700, 1000], pressures_Pa: [31, 92, 308, 924]}
    fig5_K_pressure: {variant: novane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [400], pressures_Pa: [31, 92, 308, 924]}
    fig6_wall_power: {variant: wallpower, amplitudes_m: [26.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700, 1000], pressures_Pa: [92]}

report:
  speed_table: true    # true: the report includes {RES}/speed/speed_vs_error.csv (knob, value, cost_s, quantity, error)
  # The study at the seed's windows the report shows and Figures 1 and 3 mark (all 12 runs).
  convergence: reference/convergence/seed_windows

# Speed against error (rules/speed.smk): one rheometer point from the first vane packing,
# rerun with each shortcut; the first dt is the reference of the dt runs.
speed:
  point: {amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  time: {transient: 0.2, measure: 1.0}
  dt_s: [5.0e-6, 1.0e-5, 2.0e-5, 2.5e-5]
  skin_m: [5.0e-4, 1.0e-3, 2.0e-3]
  lid: [spheres, plate]
  # The fast mode: the plate lid and the largest dt the engine admits (10 steps per Hertz contact
  # at 1 m/s: dt <= 2.8e-5 s) together, against the default mode (production dt, glued lid).
  fast: {dt_s: 2.5e-5, lid: plate}
  impact_speeds_m_s: [0.1, 1.0]

# Convergence of the windows (rules/convergence.smk, target `convergence`; issue 10): one run
# per (preparation, variant, point) over the seed's full window, t = 0 to t0 + T; the quick
# scale's 0.5 + 1.5 s is the compared window. The same study at every scale but smoke.
convergence:
  base: workflow/config/dem/rheometer.yaml
  threads: 1
  seed: 1
  checkpoint_every: 500000
  pressure_Pa: 92
  points: [[26.0e-6, 1000], [26.0e-6, 300], [58.0e-6, 100]]
  variants: [vane, novane]
  time: {dt: 1.0e-5, transient: 13.0, measure: 33.0}
  compare_window: {transient: 0.5, measure: 1.5}
  window_s: 1.0
  grid_points: 66
  targets: {K: 0.05, omega: 0.10}
  preparations:
    # loose: today's protocol (vibro's defaults, no shaken pour; solid fraction 0.541 measured).
    # compacted: the densest shaken pour measured (docs/packing.md: 1 mm at 50 Hz, Gamma = 10,
    # for 0.5 s, then tapered off over 8 s; solid fraction 0.570; a 4 s taper gave 0.562 and
    # 0.569 for two seeds, so beyond 4 s the gain is within the seed-to-seed spread).
    loose: {pour_shake: {amplitude: 0.0, frequency: 50, duration: 0.0, taper: 0.0}}
    compacted: {pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.5, taper: 8.0}}
