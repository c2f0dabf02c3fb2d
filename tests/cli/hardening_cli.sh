#!/usr/bin/env bash
# Regression tests of issue 12 (hardening): one named case per defect class found by probing.
# Bad input exits 2 naming the key or file and the value; a runtime failure (instability, a failed
# write) exits 1 with a message; neither leaves an output (or its .partial) behind; a good run
# prints no "nan". Write failures are injected with a file-size limit (ulimit -f, SIGXFSZ
# ignored, so write(2) fails with EFBIG as on a full disk).
# Usage: bash tests/cli/hardening_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: hardening_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
# fail and run: tests/cli/lib/expect_run.sh.
RUN_FRESH_OUT=1 RUN_NO_NAN=1
source "$here/lib/expect_run.sh"

# --- seeds ------------------------------------------------------------------------------------
cat >two.yaml <<'EOF'
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles:
    - {id: 1, x: [0, 0, 0.0021]}
    - {id: 2, x: [0, 0, 0.0070], v: [0, 0, -0.1]}
time: {dt: 1.0e-5, steps: 200}
output: {every: 20, observe_every: 10}
EOF
cat >two.csv <<'EOF'
id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density
1,0,0,0.0021,0,0,0,0,0,0,0.002,8057
2,0,0,0.0070,0,0,-0.1,0,0,0,0.002,8057
EOF
cat >csv.yaml <<'EOF'
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles_file: grains.csv
time: {dt: 1.0e-5, steps: 50}
output: {every: 10, observe_every: 10}
EOF
cat >box.yaml <<'EOF'
scene:
  kind: shaken_box
  count: 20
  insert: {center: [0, 0], radius: 0.012, zmin: 0.0, zmax: 0.02}
  settle_time: 0.001
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.0125, moving: true}
time: {dt: 1.0e-5, steps: 100}
drive: {amplitude: 1.0e-5, frequency: 100}
output: {every: 50, observe_every: 10}
EOF
# A reduced rheometer (30 grains, no vane, 9-sphere lid, 0.11 s of preparation) that saves its
# packing (the grains are in contact: a blow-up needs contacts).
rheo_scene='scene:
  kind: rheometer
  count: 30
  amplitude: 1.0e-5
  frequency: 100
  vane: false
  container: {disk_radius: 0.005, cone_height: 0.004, radius: 0.012, height: 0.04}
  lid: {count: 9}
  prepare: {settle_time: 0.05, compact: {time: 0.0}, rest_time: 0.01, lid_settle_time: 0.15}'
printf '%s\n  save_packing: pack.csv\ntime: {dt: 1.0e-5, transient: 0.0002, measure: 0.0002}\n' \
  "$rheo_scene" >rheo_save.yaml
"$vibro" dem rheo_save.yaml --out rheo_save.h5 2>rheo_save.err ||
  fail "seed: reduced rheometer run: $(cat rheo_save.err)"
[ -s pack.csv ] && [ -s pack.csv.geometry.yaml ] || fail "seed: packing not saved"
rheo_with() {  # rheo_with PACKING [TIME_LINE]
  printf '%s\n  packing: %s\n%s\noutput: {every: 100, observe_every: 10}\n' "$rheo_scene" "$1" \
    "${2:-time: {dt: 1.0e-5, transient: 0.0005, measure: 0.0005\}}"
}
rheo_with pack.csv >rheo.yaml
run rheometer_from_packing 0 "" -- "$vibro" dem rheo.yaml --out rheo.h5

# --- 1. non-finite values at parse time (were: SIGSEGV on NaN, hang on inf) -----------------
sed 's/0.0021\]/.nan]/' two.yaml >nan_position.yaml
run nan_position_yaml 2 "scene.particles[0].x" out.h5 -- "$vibro" dem nan_position.yaml --out out.h5
sed 's/0.0021\]/-.inf]/' two.yaml >inf_position.yaml
run inf_position_yaml 2 "expected a finite number" out.h5 -- "$vibro" dem inf_position.yaml --out out.h5
sed 's/0.0021,/nan,/' two.csv >grains.csv
run nan_position_csv 2 "grains.csv' row 2 column 4 (z)" out.h5 -- "$vibro" dem csv.yaml --out out.h5
sed 's/0.0021,/inf,/' two.csv >grains.csv
run inf_position_csv 2 "expected a finite number" out.h5 -- "$vibro" dem csv.yaml --out out.h5
sed 's/^1,0,0,0.0021,/1,0,0,1e300,/' two.csv >grains.csv
run huge_position_csv 2 "within +-1000 m" out.h5 -- "$vibro" dem csv.yaml --out out.h5
sed 's/center: \[0, 0\]/center: [.nan, 0]/' box.yaml >nan_insert.yaml
run nan_insert_center 2 "scene.insert.center" out.h5 -- "$vibro" dem nan_insert.yaml --out out.h5
sed 's/center: \[0, 0\]/center: [0, .inf]/' box.yaml >inf_insert.yaml
run inf_insert_center 2 "scene.insert.center" out.h5 -- "$vibro" dem inf_insert.yaml --out out.h5
# An absurdly large insertion region is refused by its size (its cell grid would not fit), not a
# failed allocation (exit 1, "cannot create std::vector larger than max_size()", found by the
# fuzzer's adaptive suite).
sed 's/zmin: 0.0, zmax: 0.02/zmin: -1.0e+20, zmax: 0.02/' box.yaml >huge_insert.yaml
run huge_insert_region 2 "config key 'scene.insert': the insertion region" out.h5 -- \
  "$vibro" dem huge_insert.yaml --out out.h5
sed 's/radius: 0.012, zmin/radius: 1.0e+6, zmin/' box.yaml >wide_insert.yaml
run wide_insert_region 2 "expected at most 1e+07" out.h5 -- "$vibro" dem wide_insert.yaml --out out.h5
# The rheometer's pour over a container 100 km wide (was: exit 1, std::bad_alloc).
printf '%s\ntime: {dt: 1.0e-5, transient: 0.0002, measure: 0.0002}\n' "$rheo_scene" |
  sed 's/radius: 0.012, height: 0.04/radius: 1.0e+5, height: 0.04/' >wide_pour.yaml
run wide_pour_region 2 "config key 'scene.container': the insertion region above the funnel" \
  out.h5 -- "$vibro" dem wide_pour.yaml --out out.h5
printf 'drive: {amplitude: 1.0e-5, frequency: 10, phase: .nan}\n' | cat two.yaml - >nan_phase.yaml
run nan_drive_phase 2 "drive.phase" out.h5 -- "$vibro" dem nan_phase.yaml --out out.h5
printf 'drive: {amplitude: .inf, frequency: 10}\n' | cat two.yaml - >inf_amplitude.yaml
run inf_drive_amplitude 2 "drive.amplitude" out.h5 -- "$vibro" dem inf_amplitude.yaml --out out.h5
sed 's/steps: 200}/steps: 20, max_impact_velocity: .inf}/' two.yaml >inf_miv.yaml
run inf_max_impact_velocity 2 "time.max_impact_velocity" out.h5 -- "$vibro" dem inf_miv.yaml --out out.h5
# Packing CSV and its sidecar.
mkdir -p bad
cp pack.csv.geometry.yaml bad/
awk -F, 'NR == 2 {$4 = "nan"} 1' OFS=, pack.csv >bad/nan.csv
cp pack.csv.geometry.yaml bad/nan.csv.geometry.yaml
rheo_with bad/nan.csv >rheo_nan.yaml
run nan_packing_csv 2 "bad/nan.csv' row 2" out.h5 -- "$vibro" dem rheo_nan.yaml --out out.h5
awk -F, 'NR == 2 {$11 = "-0.002"} 1' OFS=, pack.csv >bad/negr.csv
cp pack.csv.geometry.yaml bad/negr.csv.geometry.yaml
rheo_with bad/negr.csv >rheo_negr.yaml
run negative_radius_packing 2 "(radius): '-0.002', expected a positive number" out.h5 -- \
  "$vibro" dem rheo_negr.yaml --out out.h5
for key in lid_z vane_angle lid_vz; do
  for value in .nan .inf; do
    cp pack.csv "bad/$key$value.csv"
    sed "s/^  $key: .*/  $key: $value/" pack.csv.geometry.yaml >"bad/$key$value.csv.geometry.yaml"
    rheo_with "bad/$key$value.csv" >"rheo_$key$value.yaml"
    run "sidecar_${key}_${value#.}" 2 "key '$key'" out.h5 -- "$vibro" dem "rheo_$key$value.yaml" --out out.h5
  done
done
cp pack.csv bad/far.csv
sed 's/^  lid_z: .*/  lid_z: 17/' pack.csv.geometry.yaml >bad/far.csv.geometry.yaml
rheo_with bad/far.csv >rheo_far.yaml
run sidecar_lid_outside 2 "expected a height inside the container" out.h5 -- "$vibro" dem rheo_far.yaml --out out.h5

# Found by the fuzzer: a packing row spinning at 1e300 rad/s overflowed the energies to inf.
awk -F, 'NR == 20 {$8 = "1e300"} 1' OFS=, pack.csv >bad/spin.csv
cp pack.csv.geometry.yaml bad/spin.csv.geometry.yaml
rheo_with bad/spin.csv >rheo_spin.yaml
run packing_speed_above_max_impact 2 "of packing './bad/spin.csv' starts at speed" out.h5 -- \
  "$vibro" dem rheo_spin.yaml --out out.h5

# --- strict CSV readers -------------------------------------------------------------------------
sed 's/^2,0,0,0.0070,/2,0,0,0.0070,,/' two.csv >grains.csv
run csv_extra_field 2 "13 fields, expected 12" out.h5 -- "$vibro" dem csv.yaml --out out.h5
sed 's/,0.002,8057$/,0,8057/' two.csv >grains.csv
run csv_zero_radius 2 "(radius): '0', expected a positive number" out.h5 -- "$vibro" dem csv.yaml --out out.h5
sed 's/^1,0,0,0.0021,/1,0,0,0.0021x,/' two.csv >grains.csv
run csv_trailing_junk 2 "is not a number" out.h5 -- "$vibro" dem csv.yaml --out out.h5
awk -F, 'NR == 3 {$1 = $1 ",1"} 1' OFS=, pack.csv >bad/extra.csv
cp pack.csv.geometry.yaml bad/extra.csv.geometry.yaml
rheo_with bad/extra.csv >rheo_extra.yaml
run packing_extra_field 2 "13 fields" out.h5 -- "$vibro" dem rheo_extra.yaml --out out.h5

# --- bounded step counts ------------------------------------------------------------------------
sed 's/steps: 200/duration: 1.0e14/' two.yaml >huge_duration.yaml
run huge_duration 2 "expected at most 1e+10 steps" out.h5 -- "$vibro" dem huge_duration.yaml --out out.h5
sed 's/steps: 200/steps: 100000000000000/' two.yaml >huge_steps.yaml
run huge_steps 2 "time.steps" out.h5 -- "$vibro" dem huge_steps.yaml --out out.h5
rheo_with pack.csv 'time: {dt: 1.0e-5, transient: 1.0e20, measure: 0.0002}' >huge_transient.yaml
run huge_transient 2 "time.transient" out.h5 -- "$vibro" dem huge_transient.yaml --out out.h5
rheo_with pack.csv 'time: {dt: 1.0e-5, transient: .inf, measure: 0.0002}' >inf_transient.yaml
run inf_transient 2 "time.transient" out.h5 -- "$vibro" dem inf_transient.yaml --out out.h5
sed 's/settle_time: 0.001/settle_time: .inf/' box.yaml >inf_settle.yaml
run inf_settle_time 2 "scene.settle_time" out.h5 -- "$vibro" dem inf_settle.yaml --out out.h5
sed 's/settle_time: 0.001/settle_time: 1.0e9/' box.yaml >huge_settle.yaml
run huge_settle_time 2 "scene.settle_time" out.h5 -- "$vibro" dem huge_settle.yaml --out out.h5
sed 's/count: 20/count: 1000000000000/' box.yaml >huge_count.yaml
run huge_count 2 "scene.count" out.h5 -- "$vibro" dem huge_count.yaml --out out.h5

# --- YAML documents and input files -------------------------------------------------------------
printf 'seed: 1\nseed: 2\n' | cat two.yaml - >duplicate_key.yaml
run duplicate_yaml_key 2 "key 'seed' is given twice" out.h5 -- "$vibro" dem duplicate_key.yaml --out out.h5
sed 's/time: {dt: 1.0e-5, steps: 200}/time: {dt: 1.0e-5, steps: 200, dt: 1.0e-3}/' two.yaml >dup_nested.yaml
run duplicate_nested_key 2 "time.dt' is given twice" out.h5 -- "$vibro" dem dup_nested.yaml --out out.h5
printf -- '---\njunk: 1\n' | cat two.yaml - >two_docs.yaml
run extra_yaml_document 2 "2 YAML documents" out.h5 -- "$vibro" dem two_docs.yaml --out out.h5
run urandom_config 2 "not a regular file" out.h5 -- "$vibro" dem /dev/urandom --out out.h5
# A FIFO nobody writes to reads as empty (not a blocked open); a pipe is read to its end.
mkfifo fifo.yaml
run fifo_config 2 "config key 'scene.kind'" out.h5 -- "$vibro" dem fifo.yaml --out out.h5
run pipe_config 0 "" -- "$vibro" dem <(cat two.yaml) --out piped.h5
mkdir dir.yaml
run directory_config 2 "not a regular file" out.h5 -- "$vibro" dem dir.yaml --out out.h5
printf 'model: {beta: 1}\nmodel: {beta: 1.5}\ndrive: {A: 0.03, F_P: 0.01}\nsweep: {f: [0.5]}\n' >tb_dup.yaml
run twoblock_duplicate_key 2 "key 'model' is given twice" out.csv -- "$vibro" twoblock tb_dup.yaml --out out.csv
run twoblock_urandom 2 "not a regular file" out.csv -- "$vibro" twoblock /dev/urandom --out out.csv

# --- initial speeds and drives the time step does not resolve -----------------------------------
sed 's/v: \[0, 0, -0.1\]/v: [0, 0, -500]/' two.yaml >fast_grain.yaml
run initial_speed_above_max_impact 2 "time.max_impact_velocity = 1 m/s" out.h5 -- \
  "$vibro" dem fast_grain.yaml --out out.h5
rheo_with pack.csv | sed 's/amplitude: 1.0e-5/amplitude: 1.0e6/' >huge_amplitude.yaml
run rheometer_huge_amplitude 2 "scene.amplitude" out.h5 -- "$vibro" dem huge_amplitude.yaml --out out.h5

# --- runtime blow-ups end with exit 1 (were: exit 0 with K = 1e9 J, lid at 17 m) ---------------
sed 's/steps: 200/steps: 2000/; s/^output:/material: {gamma_n: 1.0e20}\noutput:/' two.yaml >damping.yaml
run huge_damping_particles 1 "unstable" out.h5 -- "$vibro" dem damping.yaml --out out.h5
rheo_with pack.csv | sed 's/^time:/material: {gamma_n: 1.0e20}\ntime:/' >rheo_damping.yaml
run huge_damping_rheometer 1 "unstable" out.h5 -- "$vibro" dem rheo_damping.yaml --out out.h5

# --- summaries without NaN ----------------------------------------------------------------------
sed 's/steps: 200/steps: 20/; s/observe_every: 10/observe_every: 10/' two.yaml >few_samples.yaml
run few_samples_no_nan 0 "" -- "$vibro" dem few_samples.yaml --out few.h5
/usr/bin/python3 - few.h5 <<'EOF' || fail "few_samples_no_nan: summary check"
import math, sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    s = dict(f["summary"].attrs)
    assert "K_stderr" not in s, s.get("K_stderr")
    assert all(math.isfinite(float(v)) for v in s.values() if not isinstance(v, bytes)), s
EOF
# Measured only at step 0, before t0: K is absent, printed as n/a.
rheo_with pack.csv | sed 's/observe_every: 10/observe_every: 1000/' >rheo_few.yaml
run rheometer_few_samples_no_nan 0 "" -- "$vibro" dem rheo_few.yaml --out rheo2.h5
grep -q "K = n/a" rheometer_few_samples_no_nan.stderr || fail "rheometer_few_samples_no_nan: K not n/a"

# A packing job's run (workflow/scripts/make_dem_config.py: transient = measure = dt, 2 steps):
# nothing is measured, every summary value is printed as n/a, and /summary holds no NaN.
rheo_with pack.csv 'time: {dt: 1.0e-5, transient: 1.0e-5, measure: 1.0e-5}' >rheo_two_steps.yaml
run packing_run_two_steps_no_nan 0 "" -- "$vibro" dem rheo_two_steps.yaml --out rheo3.h5
grep -q "K = n/a +- n/a J (container frame n/a J), Kbar = n/a" packing_run_two_steps_no_nan.stderr ||
  fail "packing_run_two_steps_no_nan: summary line: $(cat packing_run_two_steps_no_nan.stderr)"
/usr/bin/python3 - rheo3.h5 <<'EOF' || fail "packing_run_two_steps_no_nan: non-finite value in the file"
import sys, h5py, numpy as np
bad = []
def visit(name, obj):
    for k, v in obj.attrs.items():
        a = np.asarray(v)
        if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
            bad.append(f"{name}@{k}")
    if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f" and not np.all(np.isfinite(obj[()])):
        bad.append(name)
with h5py.File(sys.argv[1], "r") as f:
    visit("/", f)
    f.visititems(visit)
assert not bad, bad
EOF

# A one-particle Hertz job has no closed-form energy: its energy_analytic cells are empty, not
# the text "nan" (which a CSV reader cannot tell from a failed computation).
printf 'model: {kind: one_particle, beta: 1.5, gamma0: 5}\ndrive: {A: 0.1}\nsweep: {f: [0.5, 1.0]}\ntransient_periods: 5\nmeasure_periods: 5\n' >tb_hertz.yaml
run twoblock_hertz_no_nan_text 0 "" -- "$vibro" twoblock tb_hertz.yaml --out hertz.csv
if grep -qiw -e nan -e inf hertz.csv; then
  fail "twoblock_hertz_no_nan_text: hertz.csv has nan/inf text: $(head -3 hertz.csv)"
fi
awk -F, 'NR > 1 && $7 != "" {bad = 1} END {exit bad}' hertz.csv ||
  fail "twoblock_hertz_no_nan_text: energy_analytic is not empty: $(head -3 hertz.csv)"

# --- outputs that clobber their inputs ----------------------------------------------------------
cp two.yaml self.yaml
run out_is_config 2 "is the config file" -- "$vibro" dem self.yaml --out self.yaml
cmp -s self.yaml two.yaml || fail "out_is_config: the config was changed"
run final_state_is_out 2 "is the --out file" same.h5 -- "$vibro" dem two.yaml --out same.h5 --final-state same.h5
run final_state_is_config 2 "is the config file" out.h5 -- "$vibro" dem self.yaml --out out.h5 --final-state self.yaml
cmp -s self.yaml two.yaml || fail "final_state_is_config: the config was changed"
run good_run 0 "" -- "$vibro" dem two.yaml --out run.h5
cp run.h5 run_copy.h5
run dump_out_is_input 2 "is the run file" -- "$vibro" dump run.h5 --out run.h5
cmp -s run.h5 run_copy.h5 || fail "dump_out_is_input: the run file was changed"
run dump_from_nan 2 "--from is nan" run.dump -- "$vibro" dump run.h5 --out run.dump --from nan
run dump_from_after_to 2 "expected from <= to" run.dump -- "$vibro" dump run.h5 --out run.dump --from 2 --to 1
/usr/bin/python3 - run.h5 short.h5 <<'EOF' || fail "dump_short_dataset: could not build the input"
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    g = f["particles/grains/position"]
    t = g["time"][:3]
    del g["time"]
    g["time"] = t
EOF
run dump_short_dataset 2 "expected 11 (the frames" short.dump -- "$vibro" dump short.h5 --out short.dump
/usr/bin/python3 - run.h5 fewradii.h5 <<'EOF' || fail "dump_short_radius: could not build the input"
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    del f["particles/grains/radius"]
    f["particles/grains/radius"] = [0.002]
EOF
/usr/bin/python3 - run.h5 nanpos.h5 <<'EOF' || fail "dump_nan_position: could not build the input"
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    f["particles/grains/position/value"][2, 1, 0] = float("nan")
EOF
run dump_nan_position 2 "expected finite numbers" n.dump -- "$vibro" dump nanpos.h5 --out n.dump
# Found by the fuzzer: the dump was written, then the XDMF sidecar failed (exit 2) and the
# complete-looking dump stayed.
sed 's/observe_every: 10}/observe_every: 10, snapshots: [0.001]}/' two.yaml >snap.yaml
"$vibro" dem snap.yaml --out snap.h5 2>/dev/null || fail "dump_xdmf_failure: seed run"
/usr/bin/python3 -c 'import h5py, sys; f = h5py.File(sys.argv[1], "r+"); del f["particles/grains/radius"]' snap.h5
run dump_xdmf_failure_leaves_no_dump 2 "radius" s.dump s.xdmf -- \
  "$vibro" dump snap.h5 --out s.dump --xdmf s.xdmf --snapshots
run dump_short_radius 2 "radius' has 1 entries, expected 2" r.dump -- "$vibro" dump fewradii.h5 --out r.dump

# --- twoblock: writability before computing; non-finite results refused --------------------------
cat >tb.yaml <<'EOF'
model: {beta: 1, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive: {A: 0.037, F_P: 0.0123}
sweep: {f: [0.45, 0.83]}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-9
EOF
mkdir ro && chmod a-w ro
if [ ! -w ro ]; then  # root bypasses permission bits: then the case cannot be posed
  run twoblock_unwritable_out 2 "is not writable" ro/out.csv -- "$vibro" twoblock tb.yaml --out ro/out.csv
fi
# A directory that refuses file creation to root as well (procfs): was exit 1 after computing,
# because access(2) said yes to root; refused before computing since the check creates a probe.
run twoblock_uncreatable_out 2 "directory '/proc' is not writable" -- \
  "$vibro" twoblock tb.yaml --out /proc/vibro_out.csv
run dem_uncreatable_out 2 "directory '/proc' is not writable" -- \
  "$vibro" dem two.yaml --out /proc/vibro_out.h5
run twoblock_missing_dir 2 "does not exist" nodir/out.h5 -- "$vibro" twoblock tb.yaml --out nodir/out.h5
cat >tb_energy.yaml <<'EOF'
model: {kind: one_particle, beta: 1.5, gamma0: 1.0e300}
drive: {A: 0.1}
sweep: {f: [1.0]}
transient_periods: 2
measure_periods: 2
EOF
# gamma0 = 1e300 wrote energy = nan with exit 0; now refused as beyond 200 x critical damping.
run twoblock_huge_gamma0 2 "model.gamma0" e.csv -- "$vibro" twoblock tb_energy.yaml --out e.csv
# Found by the fuzzer: a stiffness of 1e-300 gave energy 0 and NaN relative changes (exit 0);
# critical damping 2 sqrt(k m) is then 2e-150, so gamma0 = 5 is refused the same way.
sed 's/gamma0: 1.0e300}/gamma0: 5, k1: 1.0e-300}/' tb_energy.yaml >tb_soft.yaml
run twoblock_soft_spring 2 "model.gamma0" s.csv -- "$vibro" twoblock tb_soft.yaml --out s.csv
# Found by the fuzzer: gamma0 = 5000 (1000 x critical damping) ran for minutes.
sed 's/gamma0: 1.0e300}/gamma0: 5000}/' tb_energy.yaml >tb_stiff.yaml
run twoblock_overdamped 2 "model.gamma0" st.csv -- "$vibro" twoblock tb_stiff.yaml --out st.csv

# Found by the 20000-case fuzz run (seed 1012): two-block gamma = 9.2e18 never finished (case
# 1239); now bounded like gamma0 of the one-particle model.
sed 's/gamma: 5,/gamma: 9.2e18,/' tb.yaml >tb_gamma.yaml
run twoblock_huge_gamma 2 "config key 'model.gamma' is 9.2e+18" g.csv -- "$vibro" twoblock tb_gamma.yaml --out g.csv

# Found by the 20000-case fuzz run (case 16276): a one-particle spring k1 = 1e20 (natural
# frequency 2e9 times the drive's) did not finish; refused beyond 1e4 times.
sed 's/gamma0: 1.0e300}/gamma0: 5, k1: 1.0e20}/' tb_energy.yaml >tb_stiffk.yaml
run twoblock_stiff_spring 2 "config key 'model.k1' is 1e+20" sk.csv -- "$vibro" twoblock tb_stiffk.yaml --out sk.csv

# The fuzzer's work budget for twoblock (src/apps/work_budget.hpp): case 4456 swept 2000
# frequencies, a valid job of 7 s CPU that the loaded VM stretched past the fuzzer's 30 s wall
# limit (a false hang); the budget refuses it before any work, and is off unless set.
printf 'model: {kind: one_particle, beta: 1.5, gamma0: 5}\ndrive: {A: 0.1}\nsweep: {f: {min: 0.5, max: 1.0, n: 2000}}\ntransient_periods: 5\nmeasure_periods: 5\n' >tb_long.yaml
run twoblock_work_budget 2 "the job needs 20000 drive periods" wb.csv -- \
  "$vibro" twoblock tb_long.yaml --out wb.csv --test-max-twoblock-periods 2000

# Found by the 20000-case fuzz run (case 635): gravity [1e300, 0, -9.81] overflowed |g|^2:
# lammps-export wrote "gravity inf" with exit 0, dem a NaN runaway bound. Gravity may add at
# most time.max_impact_velocity to a speed in one step.
sed 's/^time:/gravity: [1.0e300, 0, -9.81]\ntime:/' two.yaml >huge_gravity.yaml
run huge_gravity_lammps_export 2 "config key 'gravity': |g| dt = 1e+295 m/s" hg_lmp -- \
  "$vibro" lammps-export huge_gravity.yaml --dir hg_lmp
run huge_gravity_dem 2 "config key 'gravity'" out.h5 -- "$vibro" dem huge_gravity.yaml --out out.h5

# --- write failures: a file-size limit at each output stage --------------------------------------
# limited NAME KIB EXPECTED_FRAGMENT OUTPUT... -- COMMAND...: the command under ulimit -f KIB.
limited() {
  local name=$1 kib=$2
  shift 2
  (trap '' XFSZ; ulimit -f "$kib"; run "$name" 1 "$@"; exit "$failures")
  failures=$?
}
sed 's/steps: 200/steps: 20000/; s/every: 20,/every: 10,/' two.yaml >long.yaml
for kib in 1 16 64; do
  limited "efbig_trajectory_${kib}k" "$kib" "" big.h5 -- "$vibro" dem long.yaml --out big.h5
  limited "efbig_checkpointed_${kib}k" "$kib" "" ck.h5 -- "$vibro" dem long.yaml --out ck.h5 --checkpoint-every 5000
  # A spool is kept only with a checkpoint to resume it from.
  if [ -e ck.h5.spool ] && [ ! -e ck.h5.ckpt ]; then fail "efbig_checkpointed_${kib}k: orphan spool"; fi
  rm -f ck.h5.spool ck.h5.ckpt
done
# The final state is written after the trajectory: the CSV (16 KiB cap, 2 rows) fits, the HDF5
# file does not; neither may be left.
limited efbig_final_state 16 "" fs.h5 fs.csv -- "$vibro" dem long.yaml --out fs.h5 --final-state fs.csv
# The checkpoint itself (200 grains: 55 KB of state; the spool at the first checkpoint holds
# frame 0 and two observations, 17 KB, so a 32 KiB cap fails the checkpoint, not the spool).
sed 's/count: 20/count: 200/; s/radius: 0.012/radius: 0.03/; s/radius: 0.0125/radius: 0.031/; s/zmax: 0.02/zmax: 0.04/; s/every: 50,/every: 100000,/' \
  box.yaml >ckbox.yaml
limited efbig_checkpoint_file 32 "cannot write checkpoint 'cb.h5.ckpt.partial'" cb.h5 cb.h5.ckpt \
  cb.h5.spool -- "$vibro" dem ckbox.yaml --out cb.h5 --checkpoint-every 20
limited efbig_twoblock_h5 1 "" tb.h5 -- "$vibro" twoblock tb.yaml --out tb.h5
cat >tb_many.yaml <<'EOF'
model: {beta: 1, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive: {A: 0.037, F_P: 0.0123}
sweep: {f: {min: 0.3, max: 1.5, n: 60}}
transient_periods: 10
measure_periods: 10
tolerance: 1.0e-6
EOF
limited efbig_twoblock_csv 1 "" tb.csv -- "$vibro" twoblock tb_many.yaml --out tb.csv
sed 's/count: 20/count: 200/; s/radius: 0.012/radius: 0.03/; s/radius: 0.0125/radius: 0.031/; s/zmax: 0.02/zmax: 0.04/' box.yaml >box200.yaml
limited efbig_lammps_export 4 "cannot write" lmp -- "$vibro" lammps-export box200.yaml --dir lmp
[ ! -e lmp.partial ] || fail "efbig_lammps_export: lmp.partial left behind"

# --- the final rename fails (test hook --test-fail-rename NAME; no file-size limit can) ----------
run rename_fail_trajectory 1 "failure injected by --test-fail-rename" rn.h5 -- \
  "$vibro" dem two.yaml --out rn.h5 --test-fail-rename rn.h5
run rename_fail_final_state 1 "failure injected by --test-fail-rename" rn.h5 rn.csv -- \
  "$vibro" dem two.yaml --out rn.h5 --final-state rn.csv --test-fail-rename rn.csv
run rename_fail_checkpoint 1 "failure injected by --test-fail-rename" rc.h5 rc.h5.ckpt rc.h5.spool -- \
  "$vibro" dem ckbox.yaml --out rc.h5 --checkpoint-every 20 --test-fail-rename rc.h5.ckpt
# A checkpointed run whose final rename fails keeps checkpoint and spool; --resume completes it,
# equal bit for bit to an uninterrupted run.
run rename_fail_spooled_run 1 "failure injected by --test-fail-rename" rs.h5 -- \
  "$vibro" dem ckbox.yaml --out rs.h5 --checkpoint-every 20 --test-fail-rename rs.h5
if [ -s rs.h5.ckpt ] && [ -s rs.h5.spool ]; then
  run rename_fail_spooled_run_resumes 0 "" -- "$vibro" dem ckbox.yaml --out rs.h5 --resume
  run rename_fail_reference_run 0 "" -- "$vibro" dem ckbox.yaml --out rs_ref.h5
  /usr/bin/python3 "$here/compare_h5.py" rs_ref.h5 rs.h5 >/dev/null ||
    fail "rename_fail_spooled_run_resumes: the resumed file differs from an uninterrupted run"
else
  fail "rename_fail_spooled_run: checkpoint or spool was not kept for --resume"
fi
run rename_fail_twoblock_csv 1 "failure injected by --test-fail-rename" rn_tb.csv -- \
  "$vibro" twoblock tb.yaml --out rn_tb.csv --test-fail-rename rn_tb.csv
run rename_fail_twoblock_h5 1 "failure injected by --test-fail-rename" rn_tb.h5 -- \
  "$vibro" twoblock tb.yaml --out rn_tb.h5 --test-fail-rename rn_tb.h5
run rename_fail_lammps_export 1 "failure injected by --test-fail-rename" rn_lmp -- \
  "$vibro" lammps-export box.yaml --dir rn_lmp --test-fail-rename rn_lmp

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "hardening_cli: all checks passed"
