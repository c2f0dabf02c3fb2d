# Fuzz seed: two grains on a plane (explicit list), 200 steps.
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {type: cylinder, axis: z, radius: 0.01, center: [0, 0], zmin: -0.01, zmax: 0.05}
  particles:
    - {id: 1, x: [0, 0, 0.0021], v: [0, 0, 0], omega: [0, 0, 0], radius: 0.002, density: 8057}
    - {id: 2, x: [0, 0, 0.0070], v: [0, 0, -0.1], omega: [0, 1, 0], radius: 0.002, density: 8057}
  overlap_tolerance: 0.02
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
time: {dt: 1.0e-5, steps: 200, max_impact_velocity: 1.0}
gravity: [0, 0, -9.81]
drive: {amplitude: 1.0e-5, frequency: 100, phase: 0.0, offset: 0.0, velocity: analytic}
neighbor: {skin: 0.001}
output: {every: 50, observe_every: 10, energy: true, trajectory: true, snapshots: [0.001]}
stability: {max_overlap_ratio: 0.5}
seed: 3
