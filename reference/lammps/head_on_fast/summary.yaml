case: head_on_fast
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 6000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 1001, last_step: 4136, n_steps_with_force: 3136, contiguous: true, duration_s: 0.0003136,
  resolution: '1 step (per-step |F| on atom 1, force1.txt); duration = (last - first + 1) * dt'}
max_normal_force_N: 1.3780407367447083
step_of_max_normal_force: 1850
overlap_at_max_force_m: 6.430218025941722e-05
normal_at_max_force: [-1.0, 0.0, 0.0]
relative_velocity_before: [1.0, 0.0, 0.0]
relative_velocity_after: [-0.44154180867015225, 0.0, 0.0]
restitution_normal: 0.44154180867015225
restitution_definition: '|(v1 - v2).n| after / before, n = unit(x1 - x2) at the dumped frame of max normal
  force; ''after'' = last dumped step'
csv: {file: trajectory.csv, rows: 1202, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per grain per dumped step (every 10 steps, step 0 included); forces/torques of that step,
    end-of-step velocities'}
