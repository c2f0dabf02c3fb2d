# Reduced convergence study run in this session (one point, 1 + 3 s): quick.yaml with its
# convergence section cut down; see reference/convergence/README.md.
# variants cut to the vane runs (K and <Omega> from the same runs) for the CPU left.
scale: quick
vibro: build/vibro
results: results
figures: figures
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
  checkpoint_every: 50000
  time:
    dt: 1.0e-05
    transient: 0.5
    measure: 1.5
  snapshot:
    variant: vane
    amplitude_m: 5.8e-05
    frequency_Hz: 100
    pressure_Pa: 92
  studies:
    fig1_K_map:
      variant: novane
      amplitudes_m:
      - 6.0e-06
      - 1.4e-05
      - 2.6e-05
      - 5.8e-05
      frequencies_Hz:
      - 30
      - 50
      - 100
      - 200
      - 400
      - 700
      - 1000
      pressures_Pa:
      - 92
    fig3_eta_gamma:
      variant: vane
      amplitudes_m:
      - 1.4e-05
      - 2.6e-05
      - 5.8e-05
      frequencies_Hz:
      - 30
      - 50
      - 100
      - 200
      - 400
      - 700
      - 1000
      pressures_Pa:
      - 92
      seeds: 1
    fig3_K_gamma:
      variant: novane
      amplitudes_m:
      - 1.4e-05
      - 2.6e-05
      - 5.8e-05
      frequencies_Hz:
      - 30
      - 50
      - 100
      - 200
      - 400
      - 700
      - 1000
      pressures_Pa:
      - 92
    fig4_eta_pressure:
      variant: vane
      amplitudes_m:
      - 6.0e-06
      - 1.4e-05
      - 2.6e-05
      - 5.8e-05
      frequencies_Hz:
      - 30
      - 50
      - 100
      - 200
      - 400
      - 700
      - 1000
      pressures_Pa:
      - 31
      - 92
      - 308
      - 924
    fig5_K_pressure:
      variant: novane
      amplitudes_m:
      - 6.0e-06
      - 1.4e-05
      - 2.6e-05
      - 5.8e-05
      frequencies_Hz:
      - 400
      pressures_Pa:
      - 31
      - 92
      - 308
      - 924
    fig6_wall_power:
      variant: wallpower
      amplitudes_m:
      - 2.6e-05
      frequencies_Hz:
      - 30
      - 50
      - 100
      - 200
      - 400
      - 700
      - 1000
      pressures_Pa:
      - 92
report:
  speed_table: true
speed:
  point:
    amplitude_m: 5.8e-05
    frequency_Hz: 100
    pressure_Pa: 92
  time:
    transient: 0.2
    measure: 1.0
  dt_s:
  - 5.0e-06
  - 1.0e-05
  - 2.0e-05
  skin_m:
  - 0.0005
  - 0.001
  - 0.002
  lid:
  - spheres
  - plate
  impact_speeds_m_s:
  - 0.1
  - 1.0
convergence:
  base: workflow/config/dem/rheometer.yaml
  threads: 1
  seed: 1
  checkpoint_every: 100000
  pressure_Pa: 92
  points:
  - - 2.6e-05
    - 1000
  variants:
  - vane
  time:
    dt: 1.0e-05
    transient: 1.0
    measure: 3.0
  compare_window:
    transient: 0.5
    measure: 1.5
  window_s: 0.25
  grid_points: 30
  targets:
    K: 0.05
    omega: 0.1
  preparations:
    loose:
      pour_shake:
        amplitude: 0.0
        frequency: 50
        duration: 0.0
        taper: 0.0
    compacted:
      pour_shake:
        amplitude: 0.001
        frequency: 50
        duration: 0.5
        taper: 4.0
