case: head_on_mid
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
dt_s: 1.0e-07
steps: 8000
dump_every: 10
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, 0.0]
mass_kg_lammps: 0.00026999266143971164
radius_m: 0.002
density_kg_m3: 8057.0
contact: {first_step: 1001, last_step: 5725, n_steps_with_force: 4725, contiguous: true, duration_s: 0.0004725,
  resolution: '1 step (per-step |F| on atom 1, force1.txt); duration = (last - first + 1) * dt'}
max_normal_force_N: 0.09076138824725102
step_of_max_normal_force: 2640
overlap_at_max_force_m: 1.1896918261928256e-05
normal_at_max_force: [-1.0, 0.0, 0.0]
relative_velocity_before: [0.1, 0.0, 0.0]
relative_velocity_after: [-0.05947585144106212, 0.0, 0.0]
restitution_normal: 0.5947585144106212
restitution_definition: '|(v1 - v2).n| after / before, n = unit(x1 - x2) at the dumped frame of max normal
  force; ''after'' = last dumped step'
csv: {file: trajectory.csv, rows: 1602, columns: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz',
  rows_are: 'one per grain per dumped step (every 10 steps, step 0 included); forces/torques of that step,
    end-of-step velocities'}
