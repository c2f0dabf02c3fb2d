# The seed paper's claims as checks (docs/model.md, Claims). Each check names its data table, the
# measured quantity and the tolerance; workflow/scripts/verify_claims.py evaluates them and
# writes the verdict: holds, fails, or insufficient data (the table is missing or too small).
# Nothing here states a verdict. DEM tables: results/<scale>/tables/ (rules/dem.smk, figures_dem.smk).
# Decision rules of issue 21.3, fixed before the seed-window runs are read (docs/statistics.md,
# Claims): both alphas judged on the weighted AND the unweighted fit, the two-block minima
# counted on curves that dip, the Hertz collapse as the best exponent of A^n/F_P, "K weak in p"
# against the f-variation, the Fig. 6 inset and eta's span on the branch. Errors are the
# series' autocorrelation errors (lib/run_errors.py) wherever the tables carry them.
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
    dip_below: 0.99          # a curve whose mu never drops below 0.99 has no minimum to locate
  # The same minima read with the angular frequency, Gamma_omega = A (2 pi f)^2 / F_P = (2 pi)^2
  # Gamma: the seed prints Gamma = A f^2 / F_P for the two-block model but (2 pi f)^2 A / g for
  # the DEM, so both readings are checked; the explanations give the minima under each. The
  # printed convention is the seed's inconsistency: its drive is A cos(2 pi f t), so the plate's
  # acceleration is A (2 pi f)^2 and contact is lost from A (2 pi f)^2 / F_P ~ 1 (unit mass), the
  # angular reading. Only curves that dip (mu_min < 0.99) count: a flat curve (mu = 1 to
  # round-off, e.g. A = 0.03, F_P = 0.1) has a "minimum" set by round-off.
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
    dip_below: 0.99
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
  # The seed: the collapse is recovered only with A^2. So n = 2 must be the best exponent of
  # A^n / F_P: the spread of the mu_min(A) curves' decreasing branches (from mu_min < 0.99) is
  # scanned over n = 0.5 ... 3 (step 0.01); the best n's interval is where the spread stays
  # within one jackknife standard error (points left out one at a time) of its minimum.
  - id: twoblock_hertz_collapse_a2_over_fp
    text: "Hertz: mu_min collapses best on A^2/F_P (n = 2 the best exponent of A^n/F_P)"
    table: twoblock/fig8_hertz.csv
    check: best_collapse_exponent
    expected: 2.0
    branch_below: 0.99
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
  # As the seed compares it: the variation of K over p (Figure 5, at its frequency) against
  # its variation over f (Figure 1, p = 92 Pa), at the same amplitudes.
  - id: dem_K_weak_in_pressure
    text: "K depends on p much less than on f (no vane; p at Figure 5's frequency, f in Figure 1)"
    table: tables/fig5_K_pressure.csv
    check: weaker_dependence_than
    strong_table: tables/fig1_K_map.csv
    y: K
    weak: p_Pa
    strong: f_Hz
    fixed: A_m
    tolerance: 0.5           # "much less": under half the decades that f spans
  # Figure 3(d): the decreasing trend over every (A, f) point of Figure 3, eta from the vane
  # runs and K from the runs without the vane (dem_eta_analysis.py, row variable K).
  # Decision rule (issue 21.3, both alphas): the claim holds when BOTH the fit weighted by the
  # points' errors (alpha, alpha_err) AND the unweighted fit (alpha_unweighted,
  # alpha_unweighted_err) reach [lo, hi] within n_sigma of their own standard errors; it fails
  # when either does not (the weighting must not decide the verdict).
  - id: dem_eta_power_law_in_K
    text: "eta ~ K^alpha with alpha in [-2, -1.5], weighted and unweighted fits (Figure 3: every (A, f); eta with vane, K without)"
    table: tables/eta_K_fit.csv
    check: power_law_both_fits
    select: {variable: K}
    value: alpha
    error: alpha_err
    lo: -2.0
    hi: -1.5
    n_sigma: 2.0
    min_points: 4
  # Figure 4(d): the branch Gamma >= Gamma_m of every (A, p) curve (row variable Kbar).
  - id: dem_eta_power_law_in_Kbar
    text: "eta ~ Kbar^alpha with alpha in [-2, -1.5], weighted and unweighted fits (Figure 4: branch Gamma >= Gamma_m)"
    table: tables/eta_K_fit.csv
    check: power_law_both_fits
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
  # Figure 6's inset: the seed's w_d (Appendix B: the grains' displacement under the wall force;
  # column w_d, from /observables/wall_power_grains) decreases at large f: over f >= 400 Hz, no
  # step up beyond 2 s.e. and a fall beyond 2 s.e. overall. Runs without the series: "no data".
  - id: dem_wall_power_decreasing_at_large_f
    text: "w_d decreases at large f (Figure 6 inset; the seed's w_d, no lid, no vane)"
    table: tables/fig6_wall_power.csv
    check: monotonic
    direction: decreasing
    x: f_Hz
    x_from: 400.0
    y: w_d
    y_err: w_d_err
    group: [A_m]
    n_sigma: 2.0
    min_fraction: 1.0
  # "eta varies over orders of magnitude" on the branch Gamma >= Gamma_m at fixed (A, p): at
  # least 2 decades between the branch's largest and smallest eta once each is moved 2 s.e.
  # toward the other, in at least 75 % of the branches with 3 points or more.
  - id: dem_eta_branch_spans_decades
    text: "eta varies over orders of magnitude on the branch Gamma >= Gamma_m at fixed (A, p)"
    table: tables/fig4_eta_pressure.csv
    check: branch_span_decades
    decades: 2.0
    n_sigma: 2.0
    min_points: 3
    min_fraction: 0.75
