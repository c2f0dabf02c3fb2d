# Fuzz seed: the reduced rheometer (30 grains, 9-sphere lid, no vane) from the committed packing
# pack.csv, 100 steps; without the packing it would pour (too slow for one case).
scene:
  kind: rheometer
  count: 30
  amplitude: 1.0e-5
  frequency: 100
  pressure: 92
  torque: 0.006
  vane: false
  container: {disk_radius: 0.005, cone_height: 0.004, radius: 0.012, height: 0.04}
  lid: {model: spheres, count: 9}
  prepare: {settle_time: 0.05, compact: {time: 0.0}, rest_time: 0.01, lid_settle_time: 0.15}
  packing: pack.csv
time: {dt: 1.0e-5, transient: 0.0005, measure: 0.0005}
output: {every: 50, observe_every: 10}
seed: 1
