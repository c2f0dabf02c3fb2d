# Benchmark packing: the demo container filled with 2600 grains and settled for 0.4 s.
scene:
  kind: shaken_box
  count: 2600
  radius: 0.002
  density: 8057
  insert: {center: [0, 0], radius: 0.042, zmin: 0.017, zmax: 0.125}
  settle_time: 0.4
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {type: cone, axis: z, r_bottom: 0.010, r_top: 0.045, z_bottom: 0.0, z_top: 0.015}
    - {type: cylinder, axis: z, radius: 0.045}
time: {dt: 1.0e-5, steps: 0}
output: {every: 1000, energy: false, trajectory: false}
seed: 7
