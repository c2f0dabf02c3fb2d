# Seed Figure 7: <mu> against Gamma = A f^2 / F_P (Hertz), one curve per (A, F_P).
# Run: vibro twoblock workflow/config/twoblock/fig7.yaml --out fig7.csv
model: {kind: two_block, beta: 1.5, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive:
  A: [0.03, 0.1, 0.3]
  F_P: [0.01, 0.1]
sweep:
  Gamma: {min: 0.003, max: 30.0, n: 60, log: true}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-9
irregular_periods: 400
