# vibro rheometer packing: the geometry it was prepared in (scene.* keys, SI units)
# and the bodies' state; the grains are in pack.csv
geometry:
  count: 30
  radius: 0.002
  density: 8057
  container.disk_radius: 0.0050000000000000001
  container.cone_height: 0.0040000000000000001
  container.radius: 0.012
  container.height: 0.040000000000000001
  vane: 0
  blade.long: 10
  blade.high: 4
  blade.radius: 0.002
  blade.spacing: 0.0030000000000000001
  blade.center_z: 0.02
  lid.count: 9
  lid.radius: 0.002
  lid.model: spheres
prepared_with:
  pressure: 92
state:
  lid_z: 0.0088383932191682564
  lid_vz: -0.0056727491629626689
  vane_angle: 0
