# Fuzz seed: two-block model, Hooke, two frequencies, short windows.
model: {kind: two_block, beta: 1, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive: {A: 0.037, F_P: 0.0123}
sweep: {f: [0.45, 0.83]}
transient_periods: 10
measure_periods: 10
tolerance: 1.0e-6
