case: wall_plane_moving
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 36000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
wall: plane
moving: true
drive: {z_wall: 'A (1 - cos(2 pi t / period)), t = step * dt', A_m: 0.0001, period_s: 0.01, wall_velocity: analytic
    A w sin(w t)}
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 18799, last_step: 24216, n_steps_with_force: 5418, contiguous: true, duration_s: 0.0005417999999999999,
  resolution: '1 step (per-step |F| on the grain, force1.txt)'}
max_normal_force_N: 0.2641567766764679
step_of_max_normal_force: 20070
overlap_at_max_force_m: 1.5592172119035207e-05
normal_at_max_force: [0.0, 0.0, 1.0]
velocity_before: [0.05, 0.0, -0.1]
velocity_after: [0.052849362593860555, -0.0028493625938607195, 0.12141236505980237]
spin_before: [5.0, 30.0, 10.0]
spin_after: [1.4382967576740846, 26.43829675767398, 10.0]
wall_velocity_at_first_contact_step: [0.0, 0.0, 0.05812281571738513]
wall_velocity_at_last_contact_step: [0.0, 0.0, 0.06275563570986534]
restitution_normal: 0.3709567723280044
restitution_definition: '|(v - v_wall).n| after / before; v_wall at the first / last contact step; n at
  the dumped frame of max normal force'
max_Ft_over_Fn: 0.5000000000000001
fraction_of_contact_frames_sliding: 0.07564575645756458
curvature_check:
  method: R* = (Fn / (kn delta - m gamma_n v_n))^2 / delta on dumped contact frames with delta > 0.2 delta_max;
    v_n from the half-step velocity v - dt/2 F/m (the one LAMMPS used) minus the wall velocity
  frames_used: 470
  R_star_inferred_median_m: 0.002
  R_star_inferred_min_max_m: [0.001999999999993807, 0.002000000000000162]
  rwall_lammps_m: 0.0
  R_star_lammps_formula_m: 0.002
  R_star_true_geometry_m: 0.002
  rwall_true_geometry_m: null
  rel_diff_inferred_vs_lammps_formula: 0.0
  rel_diff_inferred_vs_true_geometry: 0.0
  max_rel_diff_per_frame_vs_lammps_formula: 3.0964814046186007e-12
csv: {file: trajectory.csv, rows: 3601, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per dumped step (every 10 steps, step 0 included)'}
