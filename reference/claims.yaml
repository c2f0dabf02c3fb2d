# The seed paper's claims as checks (SPEC section 6). Each check names its data table, the
# measured quantity and the tolerance; workflow/scripts/verify_claims.py evaluates them and
# writes the verdict: holds, fails, or insufficient data (the table is missing or too small).
# Nothing here states a verdict. DEM claims wait for the DEM tables of the workflow.
claims:
  - id: twoblock_mu_minimum_beyond_gamma_1
    text: "<mu>(Gamma) has its minimum at Gamma > 1 (two-block, Hertz, Gamma = A f^2 / F_P)"
    table: twoblock/fig7.csv
    check: min_location_above
    x: Gamma
    y: mu
    group: [A, F_P]
    threshold: 1.0
    min_fraction: 1.0        # every curve must have its minimum beyond the threshold
  - id: twoblock_mu_min_one_at_small_A
    text: "mu_min -> 1 at small A (two-block, Hertz)"
    table: twoblock/fig8_hertz.csv
    check: smallest_x_value_near
    x: A
    y: mu_min
    group: [F_P]
    target: 1.0
    tolerance: 0.01
  - id: twoblock_threshold_grows_with_pressure
    text: "mu_min leaves 1 beyond a threshold in A that grows with F_P (two-block, Hertz)"
    table: twoblock/fig8_hertz.csv
    check: threshold_grows
    x: A
    y: mu_min
    group: F_P
    level: 0.9
  - id: twoblock_hooke_collapse_a_over_fp
    text: "Hooke: mu_min collapses on A/F_P (exact invariance)"
    table: twoblock/fig8_collapse.csv
    check: collapse_spread_below
    model: hooke
    variable: A/F_P
    tolerance: 0.05          # irregular points alone leave ~0.01
  - id: twoblock_hertz_collapse_a2_over_fp
    text: "Hertz: mu_min collapses better on A^2/F_P than on A/F_P"
    table: twoblock/fig8_collapse.csv
    check: collapse_better
    model: hertz
    variable: A^2/F_P
    than: A/F_P
    margin: 0.03             # spreads must differ by more than the irregular points' noise
  - id: one_particle_energy_interior_maximum
    text: "One-particle model: the energy has an interior maximum in f for every gamma0"
    table: twoblock/one_particle_energy.csv
    check: interior_maximum
    x: f
    y: energy
    group: [gamma0]
