# Fuzz seed: the grains of grains.csv on a moving cone and disk, 100 steps.
scene:
  kind: particles
  walls:
    - {type: disk, center: [0, 0, 0], radius: 0.01, normal: [0, 0, 1], moving: true}
    - {type: cone, axis: z, r_bottom: 0.01, r_top: 0.03, z_bottom: 0.0, z_top: 0.01, moving: true}
  particles_file: grains.csv
time: {dt: 1.0e-5, duration: 0.001}
drive: {amplitude: 1.0e-5, frequency: 100}
output: {every: 20, observe_every: 10}
