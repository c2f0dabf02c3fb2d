# Fuzz seed: 20 grains inserted, settled 1 ms, shaken 100 steps.
scene:
  kind: shaken_box
  count: 20
  radius: 0.002
  density: 8057
  insert: {center: [0, 0], radius: 0.012, zmin: 0.0, zmax: 0.02}
  settle_time: 0.001
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.0125, moving: true}
time: {dt: 1.0e-5, steps: 100}
drive: {amplitude: 1.0e-5, frequency: 100}
output: {every: 50, observe_every: 10}
seed: 2
