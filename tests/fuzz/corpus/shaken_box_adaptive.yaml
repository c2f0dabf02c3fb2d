# Fuzz seed: the shaken box of shaken_box.yaml with the adaptive window (time.adaptive): checks
# every 0.5 ms from 0.5 ms, K to 100 %, at most 5 ms.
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
time:
  dt: 1.0e-5
  adaptive:
    targets: {K: 1.0}
    min_time: 0.0005
    check_every: 0.0005
    cap: 0.005
    min_n_eff: 2
    max_transient_fraction: 0.5
drive: {amplitude: 1.0e-5, frequency: 100}
output: {every: 50, observe_every: 1}
seed: 2
