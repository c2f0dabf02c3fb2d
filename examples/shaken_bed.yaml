# Demo: 2600 grains poured into the rheometer's container (funnel base, cylinder), settled, then
# shaken vertically at A = 58 um, f = 100 Hz (Gamma = 2.3). SI units throughout.
scene:
  kind: shaken_box
  count: 2600
  radius: 0.002
  density: 8057
  insert: {center: [0, 0], radius: 0.042, zmin: 0.017, zmax: 0.125}
  settle_time: 0.3
  walls:
    - {type: disk, center: [0, 0, 0], radius: 0.010, normal: [0, 0, 1], moving: true}
    - {type: cone, axis: z, r_bottom: 0.010, r_top: 0.045, z_bottom: 0.0, z_top: 0.015, moving: true}
    - {type: cylinder, axis: z, radius: 0.045, zmin: 0.015, zmax: 0.2, moving: true}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
time: {dt: 1.0e-5, duration: 0.1}
gravity: [0, 0, -9.81]
drive: {amplitude: 5.8e-5, frequency: 100}
neighbor: {skin: 0.001}
output: {every: 2000, observe_every: 100}
seed: 1
