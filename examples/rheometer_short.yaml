# A short vane-rheometer run in the seed's apparatus (docs/model.md, Apparatus; every dimension
# at its default): 2600 grains poured above the funnel around the vane, settled, compacted by strong
# shaking, the lid (p = 92 Pa) dropped on the bed; then the container is shaken at A = 58 um,
# f = 100 Hz (Gamma = 2.3) with the torque T = 0.006 N m on the vane for t0 + T = 0.1 + 0.4 s
# (the seed runs 13 + 33 s). SI units throughout.
scene:
  kind: rheometer
  amplitude: 5.8e-5
  frequency: 100
  pressure: 92
  torque: 0.006
  vane: true
  lid: {model: spheres}
  prepare: {settle_time: 0.3, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.2},
            rest_time: 0.1, lid_settle_time: 0.15}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
time: {dt: 1.0e-5, transient: 0.1, measure: 0.4}
gravity: [0, 0, -9.81]
neighbor: {skin: 0.001}
# Snapshots (every particle, vane and lid members included) at the end of the transient and of
# the run, for `vibro dump RUN.h5 --snapshots`; the trajectory holds every particle too.
output: {every: 5000, observe_every: 100, snapshots: [0.1, 0.5]}
seed: 1
