case: wall_cone_moving
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 36000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
wall: cone
moving: true
drive: {z_wall: 'A (1 - cos(2 pi t / period)), t = step * dt', A_m: 0.0001, period_s: 0.01, wall_velocity: 'backward
    difference (dz(t_n) - dz(t_n-1)) / dt, 0 at step 0'}
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 19122, last_step: 24512, n_steps_with_force: 5391, contiguous: true, duration_s: 0.0005390999999999999,
  resolution: '1 step (per-step |F| on the grain, force1.txt)'}
max_normal_force_N: 0.2580468459719238
step_of_max_normal_force: 20380
overlap_at_max_force_m: 1.5040363234493283e-05
normal_at_max_force: [-0.39391584615291503, -0.0016492248894711657, 0.919145030018058]
velocity_before: [0.0669662807585, 0.04, -0.0800969240444]
velocity_after: [-0.0279285932320943, 0.001184348877610935, 0.11280435302928508]
spin_before: [20.0, -10.0, 15.0]
spin_after: [-24.201741570706858, 4.044090562635532, -3.9182085247296055]
wall_velocity_at_first_contact_step: [0.0, 0.0, 0.058594451160515336]
wall_velocity_at_last_contact_step: [0.0, 0.0, 0.06280225899464283]
restitution_normal: 0.370048075758464
restitution_definition: '|(v - v_wall).n| after / before; v_wall at the first / last contact step; n at
  the dumped frame of max normal force'
max_Ft_over_Fn: 0.5000000000000009
fraction_of_contact_frames_sliding: 0.46382189239332094
curvature_check:
  method: R* = (Fn / (kn delta - m gamma_n v_n))^2 / delta on dumped contact frames with delta > 0.2 delta_max;
    v_n from the half-step velocity v - dt/2 F/m (the one LAMMPS used) minus the wall velocity
  frames_used: 468
  R_star_inferred_median_m: 0.002105100393817845
  R_star_inferred_min_max_m: [0.0021050958891531083, 0.002105109619909603]
  rwall_lammps_m: -0.04006047632468408
  R_star_lammps_formula_m: 0.0021050958996381717
  R_star_true_geometry_m: 0.002081885691489726
  rwall_true_geometry_m: -0.05084858303360448
  rel_diff_inferred_vs_lammps_formula: 2.1349049580812877e-06
  rel_diff_inferred_vs_true_geometry: 0.011150805456329991
  max_rel_diff_per_frame_vs_lammps_formula: 4.004666767813732e-09
  max_rel_diff_per_frame_if_wall_velocity_were_analytic: 0.0033915829560795018
  note: 'the region''s wall velocity is the backward difference: with it the inferred R* matches per frame,
    with the analytic A w sin(w t) it does not'
csv: {file: trajectory.csv, rows: 3601, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per dumped step (every 10 steps, step 0 included)'}
