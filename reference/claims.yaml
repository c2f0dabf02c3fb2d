# The seed paper's claims as checks (docs/model.md, Claims). Each check names its data table, the
# measured quantity and the tolerance; workflow/scripts/verify_claims.py evaluates them and
# writes the verdict: holds, fails, or insufficient data (the table is missing or too small).
# Nothing here states a verdict. DEM tables: results/<scale>/tables/ (rules/dem.smk, figures_dem.smk).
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
  # The same minima read with the angular frequency, Gamma_omega = A (2 pi f)^2 / F_P = (2 pi)^2
  # Gamma: the seed prints Gamma = A f^2 / F_P for the two-block model but (2 pi f)^2 A / g for
  # the DEM, so both readings are checked; the explanations give the minima under each.
  - id: twoblock_mu_minimum_beyond_gamma_1_angular
    text: "<mu>(Gamma) has its minimum at Gamma > 1, read as Gamma = A (2 pi f)^2 / F_P (two-block, Hertz)"
    table: twoblock/fig7.csv
    check: min_location_above
    x: Gamma
    x_factor: 39.47841760435743   # (2 pi)^2
    x_label: "A (2 pi f)^2 / F_P"
    y: mu
    group: [A, F_P]
    threshold: 1.0
    min_fraction: 1.0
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
  # --- DEM claims (vane rheometer; tables written by rules/dem.smk and rules/figures_dem.smk) ---
  - id: dem_eta_falls_with_amplitude
    text: "eta falls with A at fixed f (vane runs, p = 92 Pa)"
    table: tables/fig3_eta_gamma.csv
    check: monotonic
    direction: decreasing
    x: A_m
    y: eta
    y_err: eta_err
    group: [f_Hz]
    n_sigma: 2.0             # steps against the trend smaller than 2 s.e. are noise
    min_fraction: 0.8        # the seed's curves cross at the lowest f, where eta is ill-defined
  - id: dem_eta_rises_with_pressure
    text: "eta rises with p at fixed A and f"
    table: tables/fig4_eta_pressure.csv
    check: monotonic
    direction: increasing
    x: p_Pa
    y: eta
    y_err: eta_err
    group: [A_m, f_Hz]
    n_sigma: 2.0
    min_fraction: 0.8
  - id: dem_eta_minimum_beyond_gamma_1
    text: "eta(f) has an interior minimum beyond Gamma = 1 (Gamma = (2 pi f)^2 A / g)"
    table: tables/fig4_eta_pressure.csv
    check: min_location_above
    x: Gamma
    y: eta
    group: [A_m, p_Pa]
    threshold: 1.0
    min_fraction: 0.75       # curves whose minimum is on the grid's edge are not counted
  - id: dem_K_interior_maximum_in_f
    text: "K(f) has an interior maximum for every A (no vane)"
    table: tables/fig1_K_map.csv
    check: interior_maximum
    x: f_Hz
    y: K
    group: [A_m]
  - id: dem_K_grows_with_amplitude
    text: "K grows with A at fixed f (no vane)"
    table: tables/fig1_K_map.csv
    check: monotonic
    direction: increasing
    x: A_m
    y: K
    y_err: K_err
    group: [f_Hz]
    n_sigma: 2.0
    min_fraction: 1.0
  - id: dem_K_weak_in_pressure
    text: "K depends on p much less than on A (no vane, Figure 5's frequency)"
    table: tables/fig5_K_pressure.csv
    check: weaker_dependence
    y: K
    weak: p_Pa
    strong: A_m
    tolerance: 0.5           # "much less": under half the decades that A spans
  # Figure 3(d): the decreasing trend over every (A, f) point of Figure 3, eta from the vane
  # runs and K from the runs without the vane (dem_eta_analysis.py, row variable K).
  - id: dem_eta_power_law_in_K
    text: "eta ~ K^alpha with alpha in [-2, -1.5] (Figure 3: every (A, f); eta with vane, K without)"
    table: tables/eta_K_fit.csv
    check: value_in_range
    select: {variable: K}
    value: alpha
    error: alpha_err
    lo: -2.0
    hi: -1.5
    n_sigma: 2.0
    min_points: 4
  # Figure 4(d): the branch Gamma >= Gamma_m of every (A, p) curve (row variable Kbar).
  - id: dem_eta_power_law_in_Kbar
    text: "eta ~ Kbar^alpha with alpha in [-2, -1.5] (Figure 4: branch Gamma >= Gamma_m)"
    table: tables/eta_K_fit.csv
    check: value_in_range
    select: {variable: Kbar}
    value: alpha
    error: alpha_err
    lo: -2.0
    hi: -1.5
    n_sigma: 2.0
    min_points: 4
  - id: dem_eta_min_collapse_a2_over_p
    text: "eta_min collapses better on A^2/p than on A/p"
    table: tables/fig4_collapse.csv
    check: collapse_better
    model: dem
    variable: A^2/p
    than: A/p
    margin: 0.05             # decades of eta_min: below this the two are not told apart
  - id: dem_wall_power_over_K_grows_with_gamma
    text: "w_d / K grows monotonically with Gamma (no lid, no vane, frictionless walls)"
    table: tables/fig6_wall_power.csv
    check: monotonic
    direction: increasing
    x: Gamma
    y: w_d_over_K
    y_err: w_d_over_K_err
    group: [A_m]
    n_sigma: 2.0
    min_fraction: 1.0
