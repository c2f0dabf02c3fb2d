# One-particle model: kinetic energy against f for several gamma0 (gamma = gamma0 f^0.67).
# Run: vibro twoblock workflow/config/twoblock/one_particle_energy.yaml --out one_particle.csv
model: {kind: one_particle, beta: 1, k1: 1, gamma0: [1, 2, 4, 8, 16], alpha: 0.67, mass: 1}
drive: {A: 0.01}
sweep:
  f: {min: 0.01, max: 3.0, n: 60, log: true}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-9
