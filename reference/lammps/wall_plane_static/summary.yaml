case: wall_plane_static
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 36000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
wall: plane
moving: false
drive: null
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 25001, last_step: 30796, n_steps_with_force: 5796, contiguous: true, duration_s: 0.0005796,
  resolution: '1 step (per-step |F| on the grain, force1.txt)'}
max_normal_force_N: 0.1507934203714962
step_of_max_normal_force: 26460
overlap_at_max_force_m: 1.1188981421424247e-05
normal_at_max_force: [0.0, 0.0, 1.0]
velocity_before: [0.05, 0.0, -0.1]
velocity_after: [0.05300433599113369, -0.0030043359911334326, 0.040755811492692015]
spin_before: [5.0, 30.0, 10.0]
spin_after: [1.2445800110831517, 26.24458001108343, 10.0]
wall_velocity_at_first_contact_step: [0.0, 0.0, 0.0]
wall_velocity_at_last_contact_step: [0.0, 0.0, 0.0]
restitution_normal: 0.4075581149269201
restitution_definition: '|(v - v_wall).n| after / before; v_wall at the first / last contact step; n at
  the dumped frame of max normal force'
max_Ft_over_Fn: 0.5000000000000001
fraction_of_contact_frames_sliding: 0.1070811744386874
curvature_check:
  method: R* = (Fn / (kn delta - m gamma_n v_n))^2 / delta on dumped contact frames with delta > 0.2 delta_max;
    v_n from the half-step velocity v - dt/2 F/m (the one LAMMPS used) minus the wall velocity
  frames_used: 503
  R_star_inferred_median_m: 0.002
  R_star_inferred_min_max_m: [0.001999999999999153, 0.0020000000000001015]
  rwall_lammps_m: 0.0
  R_star_lammps_formula_m: 0.002
  R_star_true_geometry_m: 0.002
  rwall_true_geometry_m: null
  rel_diff_inferred_vs_lammps_formula: 0.0
  rel_diff_inferred_vs_true_geometry: 0.0
  max_rel_diff_per_frame_vs_lammps_formula: 4.2348936857283803e-13
csv: {file: trajectory.csv, rows: 3601, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per dumped step (every 10 steps, step 0 included)'}
