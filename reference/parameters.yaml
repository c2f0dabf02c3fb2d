# Reference values of the model parameters: the seed's, or where the seed is silent our choice,
# with unit, meaning and where the value comes from. They are NOT what a run used: the report's
# Table 1 and its text take the values that ran from the runs themselves (their /parameters and
# job configs, the packings' records, the two-block job configs; workflow/scripts/
# lib/ran_parameters.py) and show these beside them, in bold where the two differ.
#   source: seed     - stated by the seed paper (docs/model.md)
#           assumed  - our choice where the seed is silent (docs/rheometer.md marks these)
# To change what the workflow runs, edit its base job config workflow/config/dem/rheometer.yaml
# or a scale's dem.overrides / dem.pack_overrides (workflow/config/<scale>.yaml), not this file.
# Rows come from docs/rheometer.md's table, src/contact/material.hpp, docs/twoblock.md and the
# seed's windows (t0, T). Where docs/rheometer.md leaves a row unmarked, physical quantities are
# counted as seed and the preparation protocol (pour, compaction, rests, lid gap) as assumed,
# because that protocol is ours. tests/workflow/test_report_parameters.py checks that every value
# the base job config sets is the reference value here (so the two cannot drift apart unseen)
# and that every row says where its value in the runs is (lib/ran_parameters.SPECS).
# Keys are the config keys (vibro dem / vibro twoblock) where one exists. Units are plain text;
# '^' marks an exponent. Values are numbers or short texts.
# README's "Parameters" section is generated from this file:
#   /usr/bin/python3 workflow/scripts/parameters.py --update-readme README.md
# and tests/workflow/test_parameters.py checks that the two agree.
parameters:
  # grains
  - {group: grains, key: scene.count, value: 2600, unit: "-", meaning: number of free grains, source: seed}
  - {group: grains, key: scene.radius, value: 0.002, unit: m, meaning: grain radius r, source: seed}
  - {group: grains, key: scene.density, value: 8057, unit: kg/m^3, meaning: grain density, source: seed}
  # contact law (LAMMPS gran/hertz/history)
  - {group: contact, key: material.kn, value: 6.1e+7, unit: Pa, meaning: normal stiffness, source: seed}
  - {group: contact, key: material.kt, value: 7.0e+7, unit: Pa, meaning: tangential stiffness, source: seed}
  - {group: contact, key: material.gamma_n, value: 2.9e+7, unit: 1/(m s), meaning: normal damping, source: seed}
  - {group: contact, key: material.gamma_t, value: 2.3e+5, unit: 1/(m s), meaning: tangential damping, source: seed}
  - {group: contact, key: material.mu, value: 0.5, unit: "-", meaning: Coulomb friction coefficient, source: seed}
  - {group: contact, key: material.tangential_damping, value: "on", unit: "-", meaning: "tangential damping active (LAMMPS dampflag 1)", source: assumed}
  - {group: contact, key: gravity, value: 9.81, unit: m/s^2, meaning: gravitational acceleration g (downward), source: assumed}
  # container
  - {group: container, key: scene.container.radius, value: 0.045, unit: m, meaning: cylinder radius R, source: seed}
  - {group: container, key: scene.container.height, value: 0.100, unit: m, meaning: height of the cylinder's top, source: assumed}
  - {group: container, key: scene.container.disk_radius, value: 0.010, unit: m, meaning: radius of the flat floor at z = 0, source: assumed}
  - {group: container, key: scene.container.cone_height, value: 0.015, unit: m, meaning: height of the funnel from the floor's rim to the cylinder, source: assumed}
  - {group: container, key: scene.container.friction, value: "on", unit: "-", meaning: "tangential wall forces (off only for the wall-power runs)", source: seed}
  # vane
  - {group: vane, key: scene.blade.long x high, value: 10 x 4, unit: "-", meaning: spheres of the blade along its length and its height, source: seed}
  - {group: vane, key: blade orientation, value: horizontal, unit: "-", meaning: "blade in the x-z plane, turning about the vertical axis", source: assumed}
  - {group: vane, key: scene.blade.radius, value: 0.002, unit: m, meaning: radius of a blade sphere (the grain radius), source: seed}
  - {group: vane, key: scene.blade.spacing, value: 0.003, unit: m, meaning: "distance between neighbouring blade spheres (1.5 r)", source: seed}
  - {group: vane, key: scene.blade.center_z, value: 0.020, unit: m, meaning: height of the blade's centre on the axis, source: assumed}
  - {group: vane, key: scene.torque, value: 0.006, unit: N m, meaning: constant torque on the vane, source: seed}
  # lid
  - {group: lid, key: scene.lid.model, value: spheres, unit: "-", meaning: "lid of glued spheres (plate: the analytic plate of the fast mode; none: the wall-power runs)", source: seed}
  - {group: lid, key: scene.lid.count, value: 1773, unit: "-", meaning: "spheres of the lid (target; the square lattice gives 1780)", source: seed}
  - {group: lid, key: scene.lid.radius, value: 0.002, unit: m, meaning: radius of a lid sphere (the grain radius), source: seed}
  - {group: lid, key: scene.lid.gap, value: 2.0e-4, unit: m, meaning: clearance above the bed when the lid is placed, source: assumed}
  - {group: lid, key: scene.pressure, value: 92, unit: Pa, meaning: "confining pressure p; lid mass M = p pi R^2 / g", source: seed}
  - {group: lid, key: scene.lid.mass, value: 0.0596614, unit: kg, meaning: "lid mass M = p pi R^2 / g (at 92 Pa)", source: seed}
  # time integration and measurement
  - {group: run, key: time.dt, value: 1.0e-5, unit: s, meaning: time step (velocity Verlet), source: assumed}
  - {group: run, key: neighbor.skin, value: 0.001, unit: m, meaning: Verlet-list skin, source: assumed}
  - {group: run, key: time.transient, value: 13, unit: s, meaning: "transient t0 before measuring (paper scale)", source: seed}
  - {group: run, key: time.measure, value: 33, unit: s, meaning: "measuring window T (paper scale)", source: seed}
  # preparation
  - {group: preparation, key: scene.prepare.insertion, value: random, unit: "-", meaning: "where the grains start: at random without overlap, or on a lattice", source: assumed}
  - {group: preparation, key: scene.prepare.pour_shake.amplitude, value: 0, unit: m, meaning: "shaking while the grains are poured (0: none; the seed shakes, without numbers)", source: assumed}
  - {group: preparation, key: scene.prepare.pour_shake.frequency, value: 50, unit: Hz, meaning: frequency of the shaken pour, source: assumed}
  - {group: preparation, key: scene.prepare.pour_shake.duration, value: 0, unit: s, meaning: shaken pour at full amplitude, source: assumed}
  - {group: preparation, key: scene.prepare.pour_shake.taper, value: 0, unit: s, meaning: "shaken pour, amplitude stepping down to zero", source: assumed}
  - {group: preparation, key: scene.prepare.settle_time, value: 0.3, unit: s, meaning: settling of the poured grains, source: assumed}
  - {group: preparation, key: scene.prepare.compact.amplitude, value: 3.0e-4, unit: m, meaning: amplitude of the compaction shaking, source: assumed}
  - {group: preparation, key: scene.prepare.compact.frequency, value: 50, unit: Hz, meaning: frequency of the compaction shaking, source: assumed}
  - {group: preparation, key: scene.prepare.compact.time, value: 0.2, unit: s, meaning: duration of the compaction shaking, source: assumed}
  - {group: preparation, key: scene.prepare.rest_time, value: 0.1, unit: s, meaning: rest after compaction, source: assumed}
  - {group: preparation, key: scene.prepare.lid_settle_time, value: 0.15, unit: s, meaning: settling of the lid on the bed, source: assumed}
  # two-block and one-particle models (dimensionless)
  - {group: two-block, key: model.k1 = model.k2, value: 1, unit: "-", meaning: spring constants, source: seed}
  - {group: two-block, key: model.gamma, value: 5, unit: "-", meaning: damping of the particle relative to the plate, source: seed}
  - {group: two-block, key: model.mass, value: 1, unit: "-", meaning: mass of the particle and of the top plate, source: seed}
  - {group: two-block, key: model.l0, value: 1, unit: "-", meaning: rest length of the springs, source: assumed}
  - {group: two-block, key: model.beta, value: 1.5, unit: "-", meaning: "force exponent (Hertz; 1 for Hooke)", source: seed}
  - {group: two-block, key: model.alpha, value: 0.67, unit: "-", meaning: "one particle: gamma = gamma0 f^alpha", source: assumed}
