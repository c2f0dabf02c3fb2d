# A study of one's own (README "One point by hand"; workflow/README.md, "A study of one's own"):
# a workflow config with a scale name of its own, so its results go to results/mystudy/ and
# never mix with a shipped scale's. Copied from smoke.yaml; change what the study changes (the
# grids under dem.studies, the window dem.time, the preparation dem.pack_overrides) and run
#   snakemake -s workflow/Snakefile -c2 all --configfile workflow/config/examples/mystudy.yaml
# A scale name is letters, digits, _ and - (the schema refuses others). One point of it by hand:
#   make_dem_config.py pack|run --scale workflow/config/examples/mystudy.yaml ...
scale: mystudy
vibro: build/vibro
results: results

twoblock:
  fig7:
    base: workflow/config/twoblock/fig7.yaml
    mu_min: false
    override:
      drive: {A: [0.03, 0.3], F_P: [0.01, 0.1]}
      sweep: {Gamma: {min: 0.003, max: 30.0, n: 24, log: true}}
  fig8_hertz:
    base: workflow/config/twoblock/fig8_hertz.yaml
    mu_min: true
    override:
      drive: {A: {min: 0.001, max: 1.0, n: 7, log: true}, F_P: [0.1, 0.001]}
      sweep: {f: {min: 0.03, max: 3.0, n: 16, log: true}}
      irregular_periods: 100
  fig8_hooke:
    base: workflow/config/twoblock/fig8_hooke.yaml
    mu_min: true
    override:
      drive: {A: {min: 0.001, max: 1.0, n: 7, log: true}, F_P: [0.1, 0.001]}
      sweep: {f: {min: 0.03, max: 3.0, n: 16, log: true}}
      irregular_periods: 100
  one_particle_energy:
    base: workflow/config/twoblock/one_particle_energy.yaml
    mu_min: false
    override:
      model: {gamma0: [1, 4, 16]}
      sweep: {f: {min: 0.01, max: 3.0, n: 30, log: true}}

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
  thread_probe: {steps: 600, rounds: 3}
  checkpoint_every: 3000   # steps; a killed run resumes from its last checkpoint
  # Tiny windows: every figure and claim runs, most verdicts are "insufficient data" or noise.
  time: {dt: 1.0e-5, transient: 0.02, measure: 0.05}
  snapshot: {variant: vane, amplitude_m: 58.0e-6, frequency_Hz: 150, pressure_Pa: 92}
  studies:
    fig1_K_map: {variant: novane, amplitudes_m: [14.0e-6, 58.0e-6], frequencies_Hz: [50, 150, 400], pressures_Pa: [92]}
    fig3_eta_gamma: {variant: vane, amplitudes_m: [14.0e-6, 58.0e-6], frequencies_Hz: [50, 150, 400], pressures_Pa: [92], seeds: 1}
    fig3_K_gamma: {variant: novane, amplitudes_m: [14.0e-6, 58.0e-6], frequencies_Hz: [50, 150, 400], pressures_Pa: [92]}
    fig4_eta_pressure: {variant: vane, amplitudes_m: [14.0e-6, 58.0e-6], frequencies_Hz: [50, 150, 400], pressures_Pa: [31, 92]}
    fig5_K_pressure: {variant: novane, amplitudes_m: [14.0e-6, 58.0e-6], frequencies_Hz: [400], pressures_Pa: [31, 92]}
    fig6_wall_power: {variant: wallpower, amplitudes_m: [26.0e-6], frequencies_Hz: [50, 150, 400], pressures_Pa: [92]}

report:
  speed_table: true    # true: the report includes {RES}/speed/speed_vs_error.csv (knob, value, cost_s, quantity, error)
  convergence: null    # the seed-window study (reference/convergence) is of the full apparatus, not this one

# Speed against error (rules/speed.smk): one rheometer point from the first vane packing,
# rerun with each shortcut; the first dt is the reference of the dt runs.
speed:
  point: {amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  time: {transient: 0.01, measure: 0.03}
  dt_s: [5.0e-6, 1.0e-5, 2.0e-5, 2.5e-5]
  skin_m: [5.0e-4, 1.0e-3, 2.0e-3]
  lid: [spheres, plate]
  # The fast mode: the plate lid and the largest dt the engine admits (10 steps per Hertz contact
  # at 1 m/s: dt <= 2.8e-5 s) together, against the default mode (production dt, glued lid).
  fast: {dt_s: 2.5e-5, lid: plate}
  impact_speeds_m_s: [0.1, 1.0]

# Convergence of the windows, CI-sized (rules/convergence.smk): the reduced apparatus of the
# rheometer tests (600 grains, R = 22 mm), short preparations and windows; it checks the chain,
# not the physics.
convergence:
  base: workflow/config/dem/rheometer.yaml
  threads: 1
  seed: 1
  checkpoint_every: 0
  observe_every: 20
  pressure_Pa: 92
  points: [[58.0e-6, 100]]
  variants: [vane, novane]
  time: {dt: 1.0e-5, transient: 0.03, measure: 0.06}
  compare_window: {transient: 0.01, measure: 0.02}
  window_s: 0.01
  grid_points: 6
  targets: {K: 0.05, omega: 0.10}
  scene:
    count: 600
    container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
    blade: {center_z: 0.014}
    lid: {count: 383}
  preparations:
    loose:
      settle_time: 0.12
      pour_shake: {amplitude: 0.0, frequency: 50, duration: 0.0}
      compact: {time: 0.0}
      rest_time: 0.02
      lid_settle_time: 0.06
    compacted:
      settle_time: 0.12
      pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.05, taper: 0.05}
      compact: {time: 0.0}
      rest_time: 0.02
      lid_settle_time: 0.06
