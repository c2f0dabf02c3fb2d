scene:
  kind: rheometer
  amplitude: 5.8e-05
  frequency: 100.0
  pressure: 92
  torque: 0.006
  packing: ../packing.csv
time: {dt: 1e-05, transient: 0.05, measure: 0.3}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
gravity: [0, 0, -9.81]
drive: {velocity: backward_difference}
neighbor: {skin: 0.001}
seed: 1
output: {every: 100000000, observe_every: 100, energy: false, trajectory: false}
