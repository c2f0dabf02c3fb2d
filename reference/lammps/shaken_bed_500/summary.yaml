case: shaken_bed_500
source: LAMMPS (see lmp_version.txt); settle.in then input.in (command.txt); reduced by workflow/scripts/lammps_reduce.py
n_grains: 500
dt_s: 1.0e-05
steps: 100000
skin_m: 0.001
newton: 'off'
gravity: [0.0, 0.0, -9.81]
cylinder_radius_m: 0.02
drive: {z_wall: 'A (1 - cos(2 pi t / period)) for floor and cylinder (fix wall/gran wiggle z), t = step
    * dt', A_m: 0.00025, period_s: 0.02, frequency_Hz: 50.0, Gamma: 2.5151897046608966}
initial_state: initial.data (write_data after 0.4 s of settling, v = omega = 0) = initial_state.csv; every
  contact starts with empty tangential history
mass_kg_lammps_formula: 4/3 pi r^3 density (read_data)
perturbations:
  seed0: {perturb_m_per_s: '0.0', seed: '1', steps: 100000}
  perturb1: {perturb_m_per_s: 1e-9, seed: '1', steps: 100000}
  perturb2: {perturb_m_per_s: 1e-9, seed: '2', steps: 100000}
  perturb3: {perturb_m_per_s: 1e-9, seed: '3', steps: 100000}
  perturb4: {perturb_m_per_s: 1e-9, seed: '4', steps: 100000}
  roundoff: {perturb_m_per_s: 1e-15, seed: '11', steps: 2000}
perturbation_definition: each velocity component += perturb * U(-1, 1) at t = 0 (LAMMPS random(), seeded)
statistics_window_s: [0.2, 1.0]
spread:
  ke_trans_per_grain:
    window_mean_per_run: {seed0: 5.981417222463744e-07, perturb1: 6.014833782297952e-07, perturb2: 6.038261416561236e-07,
      perturb3: 6.034919310079653e-07, perturb4: 6.0284246361578e-07}
    mean: 6.019571273512076e-07
    std_across_runs: 2.3137853931474604e-09
    rel_std_across_runs: 0.003843771072748672
    std_of_mean_estimate: 1.0347562848847594e-09
  ke_rot_per_grain:
    window_mean_per_run: {seed0: 9.383162932597902e-08, perturb1: 9.519267544662835e-08, perturb2: 9.371234658448643e-08,
      perturb3: 9.048188220564712e-08, perturb4: 9.227660517689098e-08}
    mean: 9.309902774792637e-08
    std_across_runs: 1.7903948886031626e-09
    rel_std_across_runs: 0.019231080408818133
    std_of_mean_estimate: 8.00688935496967e-10
  n_contacts_pair:
    window_mean_per_run: {seed0: 277.3083645443196, perturb1: 283.37453183520597, perturb2: 278.29463171036207,
      perturb3: 278.8689138576779, perturb4: 271.0}
    mean: 277.7692883895131
    std_across_runs: 4.442398900142383
    rel_std_across_runs: 0.015993124819158735
    std_of_mean_estimate: 1.9867011847777334
  n_contacts_floor:
    window_mean_per_run: {seed0: 17.971285892634207, perturb1: 18.29712858926342, perturb2: 17.67665418227216,
      perturb3: 18.84394506866417, perturb4: 18.109862671660423}
    mean: 18.179775280898873
    std_across_runs: 0.43485047539273697
    rel_std_across_runs: 0.02391946372679456
    std_of_mean_estimate: 0.19447104460525189
  n_contacts_side:
    window_mean_per_run: {seed0: 34.5518102372035, perturb1: 36.059925093632955, perturb2: 34.77902621722846,
      perturb3: 35.644194756554306, perturb4: 34.12734082397004}
    mean: 35.032459425717846
    std_across_runs: 0.7975583882313051
    rel_std_across_runs: 0.022766268806288997
    std_of_mean_estimate: 0.35667895442207326
  z_cm:
    window_mean_per_run: {seed0: 0.012319926605450754, perturb1: 0.012289457882911843, perturb2: 0.012301787281005878,
      perturb3: 0.012303935986070429, perturb4: 0.012252765843952474}
    mean: 0.012293574719878277
    std_across_runs: 2.5256368362948956e-05
    rel_std_across_runs: 0.0020544364790910084
    std_of_mean_estimate: 1.1294991304865789e-05
divergence_from_seed0_at:
  perturb1: {'10': 1.486114155986419e-13, '100': 9.608884606111006e-13, '500': 6.900876829425901e-12,
    '1000': 5.815252760373157e-11, '2000': 2.471203736864104e-10}
  perturb2: {'10': 1.445174090336729e-13, '100': 8.877149712802673e-13, '500': 4.154654630468766e-12,
    '1000': 8.857634405602406e-12, '2000': 3.406096606319323e-11}
  perturb3: {'10': 1.4091271276781765e-13, '100': 9.33977593586721e-13, '500': 7.494754026683138e-12,
    '1000': 5.949496652897625e-11, '2000': 2.5591714472430446e-10}
  perturb4: {'10': 1.4429908890196419e-13, '100': 6.200693488609989e-13, '500': 2.9055955207921297e-12,
    '1000': 1.3893414627818767e-11, '2000': 7.665453791403854e-11}
  roundoff: {'10': 3.878959614448864e-18, '100': 6.992893892674703e-18, '500': 2.1926245970700588e-16,
    '1000': 1.918082823702386e-15, '2000': 8.805534154579753e-15}
files: {initial_state.csv: 'id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density', trajectory_all.csv: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz;
    all grains at steps 0..10 and every 200 steps to 2000 (10500 rows)', trajectory_tracked.csv: 'step,time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz;
    ids 1, 26, ..., 476 at steps 0..10 and every 10 steps to 2000 (4200 rows)', statistics.csv: 'every
    100 steps per run: instantaneous KE per grain, contacts', divergence.csv: 'max/rms |x_run - x_seed0|
    and max |v_run - v_seed0| per dumped step (m, m/s)'}
