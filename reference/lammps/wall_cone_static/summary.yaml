case: wall_cone_static
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 36000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
wall: cone
moving: false
drive: null
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 24991, last_step: 30736, n_steps_with_force: 5746, contiguous: true, duration_s: 0.0005746,
  resolution: '1 step (per-step |F| on the grain, force1.txt)'}
max_normal_force_N: 0.15245744250457655
step_of_max_normal_force: 26430
overlap_at_max_force_m: 1.104479838903629e-05
normal_at_max_force: [-0.39391350463320596, -0.0021365066553960003, 0.919145030018058]
velocity_before: [0.0669662807585, 0.04, -0.0800969240444]
velocity_after: [-0.007488819460948081, 0.0028728762735632683, 0.04076229514938731]
spin_before: [20.0, -10.0, 15.0]
spin_after: [-22.334911912571865, 16.033689705347307, -3.083050898548014]
wall_velocity_at_first_contact_step: [0.0, 0.0, 0.0]
wall_velocity_at_last_contact_step: [0.0, 0.0, 0.0]
restitution_normal: 0.403759214870287
restitution_definition: '|(v - v_wall).n| after / before; v_wall at the first / last contact step; n at
  the dumped frame of max normal force'
max_Ft_over_Fn: 0.5000000000000014
fraction_of_contact_frames_sliding: 0.6202090592334495
curvature_check:
  method: R* = (Fn / (kn delta - m gamma_n v_n))^2 / delta on dumped contact frames with delta > 0.2 delta_max;
    v_n from the half-step velocity v - dt/2 F/m (the one LAMMPS used) minus the wall velocity
  frames_used: 499
  R_star_inferred_median_m: 0.002104856459251173
  R_star_inferred_min_max_m: [0.00210484770635436, 0.0021048780666674417]
  rwall_lammps_m: -0.04014509958388572
  R_star_lammps_formula_m: 0.00210486274891493
  R_star_true_geometry_m: 0.0020817060301500812
  rwall_true_geometry_m: -0.05095599495719755
  rel_diff_inferred_vs_lammps_formula: 2.9881586151287917e-06
  rel_diff_inferred_vs_true_geometry: 0.011120892559177942
  max_rel_diff_per_frame_vs_lammps_formula: 1.9471277797313766e-11
csv: {file: trajectory.csv, rows: 3601, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per dumped step (every 10 steps, step 0 included)'}
