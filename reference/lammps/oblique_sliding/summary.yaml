case: oblique_sliding
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 9000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 2001, last_step: 7026, n_steps_with_force: 5026, contiguous: true, duration_s: 0.0005026,
  resolution: '1 step (per-step |F| on atom 1, force1.txt); duration = (last - first + 1) * dt'}
max_normal_force_N: 0.060936641438116446
step_of_max_normal_force: 3790
overlap_at_max_force_m: 9.222680059119831e-06
normal_at_max_force: [-0.7122313425532971, -0.7019448088594488, 0.0]
relative_velocity_before: [0.1, 0.0, 0.0]
relative_velocity_after: [-0.0014218675920189606, -0.06090586659829595, 0.0]
restitution_normal: 0.6144808987886071
restitution_definition: '|(v1 - v2).n| after / before, n = unit(x1 - x2) at the dumped frame of max normal
  force; ''after'' = last dumped step'
incidence_angle_deg: 44.58324528965665
rebound_angle_deg: 44.07940871275003
angle_definition: atan(|v_t| / |v_n|) of the relative centre velocity v1 - v2 w.r.t. n (n at the frame
  of max normal force)
contact_slip_velocity_before: [0.0492726514684728, -0.04999470936122827, 0.0]
contact_slip_velocity_after: [-0.019056156747546637, 0.019335412033695713, 0.0]
spins_before:
  '1': [0.0, 0.0, 0.0]
  '2': [0.0, 0.0, 0.0]
spins_after:
  '1': [0.0, 0.0, 17.382162834726433]
  '2': [0.0, 0.0, 17.382162834726433]
velocities_after:
  '1': [-0.0007109337960094803, -0.030452933299147975, 0.0]
  '2': [0.0007109337960094803, 0.030452933299147975, 0.0]
max_Ft_over_Fn: 0.5000000000000003
Ft_over_Fn_first_contact_frame: 0.024935308053714675
Ft_over_Fn_first_frames: [0.024935308053714675, 0.041582989014718484, 0.057749293510458946, 0.07345791184012632,
  0.0887306004964389, 0.10358749969777784, 0.11804734052007204, 0.13212759882108166]
fraction_of_contact_frames_sliding: 0.5876494023904383
ratio_definition: F on grain 1 split along n = unit(x1 - x2); dumped frames (every dump_every steps) with
  nonzero force; sliding = |Ft| >= 0.999 mu |Fn|
csv: {file: trajectory.csv, rows: 1802, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per grain per dumped step (every 10 steps, step 0 included); forces/torques of that step,
    end-of-step velocities'}
