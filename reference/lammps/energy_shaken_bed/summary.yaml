case: energy_shaken_bed
source: LAMMPS (see lmp_version.txt), input.in, command.txt; reduced by workflow/scripts/lammps_reduce.py
initial_state: ../shaken_bed_500/initial.data (= initial_state.csv)
dt_s: 1.0e-05
steps: 20000
skin_m: 0.001
newton: 'off'
drive: {A_m: 0.00025, period_s: 0.02, z_wall: 'A (1 - cos(2 pi t/period)), v_wall = A w sin(w t), t =
    step*dt'}
definitions: {W_walls: 'trapezoid sum over every step of P = (Fz_floor + Fz_side) * v_wall; Fz_* = sum
    over grains of the z force of that wall (fix wall/gran ''contacts'' column 4), computed with the wall
    velocity of that step', KE_trans: 'compute ke (sum 1/2 m v^2, end-of-step velocities)', KE_rot: compute
    erotate/sphere (sum 1/2 (2/5 m r^2) w^2), PE_grav: sum m g z (z = 0 at the floor's rest position),
  E_el_wall: 'sum 2/5 kn sqrt(R*) delta^(5/2) over wall contacts, R* = r (floor), r rw/(rw + r) with rw
    = -2 R (cylinder, LAMMPS convention)', E_el_pair: 'the same over grain-grain contacts, R* = r/2 (from
    a local dump of pair distances every 10 steps)', dissipation: 'W_walls - [(KE_trans + KE_rot + PE_grav
    + E_el) - same at t=0]; tangential spring energy is not included'}
final: {time_s: 0.2, W_walls_J: 0.01429637888107763, W_floor_J: 0.014094639156783278, W_side_J: 0.0002017397242943518,
  dissipation_J: 0.014519120397207732}
dissipation_decreasing_intervals_fraction: 0.0005
dissipation_min_J: 3.469446951953614e-18
max_E_el_J: 0.0003705815286324125
csv: {file: energy.csv, columns: 'step,time,z_wall,v_wall,W_walls,W_floor,W_side,KE_trans,KE_rot,PE_grav,E_el_wall,E_el_pair,dissipation',
  rows_are: every 10 steps}
