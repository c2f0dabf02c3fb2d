# Quick scale: the default main job, sized for one workstation (77 minutes on 2 cores, measured
# on the development machine). Two-block model: the example configs in workflow/config/twoblock/
# as they are. DEM (Figures 1-6): shortened windows, one seed, thinned grids.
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
  threads: 1
  checkpoint_every: 50000   # steps; a killed run resumes from its last checkpoint
  # Shortened windows (the seed: 13 + 33 s), one seed, six frequencies; 138 runs.
  time: {dt: 1.0e-5, transient: 0.5, measure: 1.5}
  snapshot: {variant: vane, amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  studies:
    fig1_K_map: {variant: novane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700], pressures_Pa: [92]}
    fig3_eta_gamma: {variant: vane, amplitudes_m: [14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700], pressures_Pa: [92], seeds: 1}
    fig3_K_gamma: {variant: novane, amplitudes_m: [14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700], pressures_Pa: [92]}
    fig4_eta_pressure: {variant: vane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700], pressures_Pa: [31, 92, 308, 924]}
    fig5_K_pressure: {variant: novane, amplitudes_m: [6.0e-6, 14.0e-6, 26.0e-6, 58.0e-6], frequencies_Hz: [400], pressures_Pa: [31, 92, 308, 924]}
    fig6_wall_power: {variant: wallpower, amplitudes_m: [26.0e-6], frequencies_Hz: [30, 50, 100, 200, 400, 700], pressures_Pa: [92]}

report:
  speed_table: true    # true: the report includes {RES}/speed/speed_vs_error.csv (knob, value, cost_s, quantity, error)

# Speed against error (rules/speed.smk): one rheometer point from the first vane packing,
# rerun with each shortcut; the first dt is the reference of the dt runs.
speed:
  point: {amplitude_m: 58.0e-6, frequency_Hz: 100, pressure_Pa: 92}
  time: {transient: 0.2, measure: 1.0}
  dt_s: [5.0e-6, 1.0e-5, 2.0e-5]
  skin_m: [5.0e-4, 1.0e-3, 2.0e-3]
  lid: [spheres, plate]
  impact_speeds_m_s: [0.1, 1.0]
