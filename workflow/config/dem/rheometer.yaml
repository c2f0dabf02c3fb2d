# Base vibro config of every DEM job of the workflow (the seed's apparatus, the defaults of
# docs/model.md; SI units). workflow/scripts/make_dem_config.py fills in, per job: the variant
# (vane, lid, wall friction), A, f, p, the seed, the packing, t0 and T from the scale's config
# (section dem).
scene:
  kind: rheometer
  torque: 0.006
  lid: {model: spheres}
  prepare: {settle_time: 0.3, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.2},
            rest_time: 0.1, lid_settle_time: 0.15}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5, tangential_damping: true}
time: {dt: 1.0e-5}
gravity: [0, 0, -9.81]
neighbor: {skin: 0.001}
output: {every: 1000000000, observe_every: 100}
