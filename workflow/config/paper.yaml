# Paper scale: the seed's full grids (docs/model.md, Sweeps; grids marked "assumed" there are ours).
# Two-block model: denser grids than the examples in workflow/config/twoblock/ (minutes on 2 cores).
# DEM (Figures 1-6): the full sweeps with t0 = 13 s and T = 33 s and 3 seeds: a cluster job
# (`--profile workflow/profiles/slurm`; cost in core-hours in workflow/README.md).
scale: paper
vibro: build/vibro
results: results

twoblock:
  fig7:
    base: workflow/config/twoblock/fig7.yaml
    mu_min: false
    override:
      drive: {A: [0.01, 0.03, 0.1, 0.3], F_P: [0.001, 0.01, 0.1]}
      sweep: {Gamma: {min: 0.003, max: 30.0, n: 120, log: true}}
  fig8_hertz:
    base: workflow/config/twoblock/fig8_hertz.yaml
    mu_min: true
    override:
      drive: {A: {min: 0.001, max: 1.0, n: 25, log: true}, F_P: [0.1, 0.01, 0.001]}
      sweep: {f: {min: 0.03, max: 3.0, n: 60, log: true}}
  fig8_hooke:
    base: workflow/config/twoblock/fig8_hooke.yaml
    mu_min: true
    override:
      drive: {A: {min: 0.001, max: 1.0, n: 25, log: true}, F_P: [0.1, 0.01, 0.001]}
      sweep: {f: {min: 0.03, max: 3.0, n: 60, log: true}}
  one_particle_energy:
    base: workflow/config/twoblock/one_particle_energy.yaml
    mu_min: false
    override:
      sweep: {f: {min: 0.01, max: 3.0, n: 200, log: true}}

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
  thread_probe: {steps: 4000, rounds: 3}
  checkpoint_every: 500000   # steps; a killed run resumes from its last checkpoint
  # The seed's t0 = 13 s and T = 33 s, 3 independent packings, the grids of docs/model.md, Sweeps.
  # The preparation: the compacting shaken pour (1 mm at 50 Hz for 0.5 s, tapered off over 8 s;
  # solid fraction 0.57 against 0.54-0.55 without it). Chosen from the convergence study at the
  # seed's windows (reference/convergence/README.md): K differs by 15 % (26 um, 300 Hz) and
  # 7.5 % (26 um, 1000 Hz) between the two preparations after 46 s, and the seed
  # compacts its bed by shaking while pouring. A compacted packing costs about 150-160 s of CPU
  # (7-12 s without the shaking), measured on the 2-core Debian 12 VM (shared).
  pack_overrides:
    scene.prepare.pour_shake: {amplitude: 1.0e-3, frequency: 50, duration: 0.5, taper: 8.0}
  time: {dt: 1.0e-5, transient: 13.0, measure: 33.0}
  snapshot: {variant: vane, amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  studies:
    fig1_K_map: {variant: novane, amplitudes_m: [6.0e-6, 10.0e-6, 14.0e-6, 20.0e-6, 26.0e-6, 40.0e-6, 58.0e-6], frequencies_Hz: [20, 30, 50, 70, 100, 150, 200, 300, 400, 500, 700, 1000], pressures_Pa: [92], seeds: 3}
    fig3_eta_gamma: {variant: vane, amplitudes_m: [14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [20, 30, 50, 70, 100, 150, 200, 300, 400, 500, 700, 1000], pressures_Pa: [92], seeds: 3}
    fig3_K_gamma: {variant: novane, amplitudes_m: [14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [20, 30, 50, 70, 100, 150, 200, 300, 400, 500, 700, 1000], pressures_Pa: [92], seeds: 3}
    fig4_eta_pressure: {variant: vane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [20, 30, 50, 70, 100, 150, 200, 300, 400, 500, 700, 1000], pressures_Pa: [31, 92, 308, 924], seeds: 3}
    fig5_K_pressure: {variant: novane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [400], pressures_Pa: [31, 92, 308, 924], seeds: 3}
    fig6_wall_power: {variant: wallpower, amplitudes_m: [26.0e-6], frequencies_Hz: [20, 30, 50, 70, 100, 150, 200, 300, 400, 500, 700, 1000], pressures_Pa: [92], seeds: 3}

report:
  speed_table: true    # true: the report includes {RES}/speed/speed_vs_error.csv (knob, value, cost_s, quantity, error)
  # The study at the seed's windows the report shows and Figures 1 and 3 mark (all 12 runs).
  convergence: reference/convergence/seed_windows

# Speed against error (rules/speed.smk): one rheometer point from the first vane packing,
# rerun with each shortcut; the first dt is the reference of the dt runs.
speed:
  point: {amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  time: {transient: 2.0, measure: 10.0}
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

# The seed-window study (issue 21, item 5; rules/seed_windows.smk, target `seed_windows`;
# reference/seed_windows/README.md): ordinary paper-scale DEM runs (dem.time 13 + 33 s, the
# compacted packings of dem.pack_overrides, seeds 1..3) at the points below, with and without the
# vane; the target's tables (runs, points, seeds against their errors, alpha, claims) from them.
# A point both parts name is one point, run once (24 + 96 runs listed, 108 distinct).
seed_windows:
  variants: [vane, novane]
  seeds: 3
  # true (or --config 'seed_windows={complete_only: true}'): the tables from the runs complete
  # now (RUN.h5 and RUN.h5.sha256, no .ckpt/.lock/.spool beside it), so a partial table can be
  # made while the study runs; false: every run is an input (rules/dem.smk makes the missing).
  complete_only: false
  # runs_root: the results/<scale> folder the runs are read from (default: this scale's,
  # results/paper); another one only with complete_only (its runs are never made here).
  parts:
    # (a) the convergence study extended to Gamma < 1 and p != 92 Pa: [A m, f Hz, p Pa]
    convergence:
      points: [[26.0e-6, 50, 92], [58.0e-6, 30, 92], [26.0e-6, 400, 924], [58.0e-6, 400, 31]]
    # (b) the Figure 4(d) set: vane runs and their no-vane twins
    fig4d:
      amplitudes_m: [26.0e-6, 58.0e-6]
      frequencies_Hz: [200, 400, 700, 1000]
      pressures_Pa: [31, 924]
