case: wall_cylinder_moving
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 36000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
wall: cylinder
moving: true
drive: {z_wall: 'A (1 - cos(2 pi t / period)), t = step * dt', A_m: 0.0001, period_s: 0.01, wall_velocity: analytic
    A w sin(w t)}
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 24904, last_step: 30591, n_steps_with_force: 5688, contiguous: true, duration_s: 0.0005688,
  resolution: '1 step (per-step |F| on the grain, force1.txt)'}
max_normal_force_N: 0.155390265580017
step_of_max_normal_force: 26320
overlap_at_max_force_m: 1.0941301687871288e-05
normal_at_max_force: [-0.9998674430807274, -0.01628177715142007, -0.0]
velocity_before: [0.1, 0.05, 0.0]
velocity_after: [-0.040343756091722915, 0.005641442948666279, 0.03173231587327119]
spin_before: [0.0, 10.0, 30.0]
spin_after: [0.6431048971139384, -29.660180322553884, -22.587652971825378]
wall_velocity_at_first_contact_step: [0.0, 0.0, 0.06283071005987788]
wall_velocity_at_last_contact_step: [0.0, 0.0, 0.05899462374794498]
restitution_normal: 0.3992680840709383
restitution_definition: '|(v - v_wall).n| after / before; v_wall at the first / last contact step; n at
  the dumped frame of max normal force'
max_Ft_over_Fn: 0.5000000000000002
fraction_of_contact_frames_sliding: 0.6854130052724078
curvature_check:
  method: R* = (Fn / (kn delta - m gamma_n v_n))^2 / delta on dumped contact frames with delta > 0.2 delta_max;
    v_n from the half-step velocity v - dt/2 F/m (the one LAMMPS used) minus the wall velocity
  frames_used: 494
  R_star_inferred_median_m: 0.0022222222222222222
  R_star_inferred_min_max_m: [0.0022222222221317677, 0.0022222222222732673]
  rwall_lammps_m: -0.02
  R_star_lammps_formula_m: 0.0022222222222222222
  R_star_true_geometry_m: 0.0025
  rwall_true_geometry_m: -0.01
  rel_diff_inferred_vs_lammps_formula: 0.0
  rel_diff_inferred_vs_true_geometry: 0.11111111111111113
  max_rel_diff_per_frame_vs_lammps_formula: 4.070454910631849e-11
csv: {file: trajectory.csv, rows: 3601, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per dumped step (every 10 steps, step 0 included)'}
