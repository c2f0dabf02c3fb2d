# Fuzz seed: one-particle energy model, Hertz.
model: {kind: one_particle, beta: 1.5, k1: 1, gamma0: 5, alpha: 0.67, mass: 1}
drive: {A: 0.1}
sweep: {f: {min: 0.5, max: 1.0, n: 2}}
transient_periods: 5
measure_periods: 5
