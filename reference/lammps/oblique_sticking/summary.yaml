case: oblique_sticking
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
contact: {first_step: 2001, last_step: 6728, n_steps_with_force: 4728, contiguous: true, duration_s: 0.0004728,
  resolution: '1 step (per-step |F| on atom 1, force1.txt); duration = (last - first + 1) * dt'}
max_normal_force_N: 0.09021721114234468
step_of_max_normal_force: 3640
overlap_at_max_force_m: 1.1845765383459647e-05
normal_at_max_force: [-0.994920051258877, -0.10066815801375935, 0.00011646952484347543]
relative_velocity_before: [0.1, 0.0, 0.0]
relative_velocity_after: [-0.05654075115280075, -0.02905621617080094, 0.005889965996154867]
restitution_normal: 0.5948141131801012
restitution_definition: '|(v1 - v2).n| after / before, n = unit(x1 - x2) at the dumped frame of max normal
  force; ''after'' = last dumped step'
incidence_angle_deg: 5.777651153736226
rebound_angle_deg: 22.03376143232443
angle_definition: atan(|v_t| / |v_n|) of the relative centre velocity v1 - v2 w.r.t. n (n at the frame
  of max normal force)
contact_slip_velocity_before: [-0.004022328130881463, 0.0397326550603221, -0.01787345007833962]
contact_slip_velocity_after: [0.00060591619757739, -0.005985304493314098, 0.002649584595676817]
spins_before:
  '1': [15.0, -10.0, 25.0]
  '2': [-5.0, 20.0, 0.0]
spins_after:
  '1': [15.365917120012003, -13.644565263116009, 16.79957809762903]
  '2': [-4.63408287998805, 16.355434736883836, -8.200421902370817]
velocities_after:
  '1': [-0.028270375576400376, -0.01452810808540047, 0.0029449829980774337]
  '2': [0.028270375576400376, 0.01452810808540047, -0.0029449829980774337]
max_Ft_over_Fn: 0.5000000000000003
Ft_over_Fn_first_contact_frame: 0.011204107537895773
Ft_over_Fn_first_frames: [0.011204107537895773, 0.018684738797529157, 0.02594975895130945, 0.03300999055020945,
  0.03987533112404337, 0.04655491442796517, 0.053057213731536955, 0.05939011742878452]
fraction_of_contact_frames_sliding: 0.22245762711864406
ratio_definition: F on grain 1 split along n = unit(x1 - x2); dumped frames (every dump_every steps) with
  nonzero force; sliding = |Ft| >= 0.999 mu |Fn|
csv: {file: trajectory.csv, rows: 1802, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per grain per dumped step (every 10 steps, step 0 included); forces/torques of that step,
    end-of-step velocities'}
