# Seed Figure 8 (hertz contacts): mu_min over A for several F_P.
# Run: vibro twoblock workflow/config/twoblock/fig8_hertz.yaml --mu-min --out fig8_hertz.csv
model: {kind: two_block, beta: 1.5, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive:
  A: {min: 0.001, max: 1.0, n: 10, log: true}
  F_P: [0.1, 0.01, 0.001]
# The minimum sits at a resonance dip of the top plate (f ~ 0.1-0.25 for these A, F_P); a log grid
# in f resolves it, then a Brent search refines it where the motion is periodic.
sweep:
  f: {min: 0.03, max: 3.0, n: 30, log: true}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-8
irregular_periods: 200
