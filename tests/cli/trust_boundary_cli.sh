#!/usr/bin/env bash
# Regression tests of issue 24 (the trust boundary), items 2, 3 and 6: outputs created safely
# (temporary names never followed, outputs that are not regular files refused, one writer per
# output, output names apart from the inputs and from each other), work bounded and refused
# early (YAML aliases, config size, grains that cannot fit, two-block frequencies and steps), and
# the smaller ones (a full stdout, dump's checks before writing, a deep working directory); a
# resume reads back only regular files (a FIFO, device, directory or link at RUN.h5.ckpt or
# RUN.h5.spool is refused before the scene is built).
# Usage: bash tests/cli/trust_boundary_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: trust_boundary_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
# fail and run: tests/cli/lib/expect_run.sh.
source "$here/lib/expect_run.sh"
# victim_intact NAME OUTPUT: the planted link's target is unchanged, OUTPUT is a regular file.
victim_intact() {
  [ "$(cat victim)" = "precious" ] || fail "$1: the symlink's target was written"
  if [ -n "${2:-}" ]; then
    [ -f "$2" ] && [ ! -L "$2" ] || fail "$1: $2 is not a regular file"
  fi
}
plant() {  # plant LINK: a symlink at LINK pointing to the victim file
  echo precious >victim
  rm -f "$1"
  ln -s victim "$1"
}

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
cat >tb.yaml <<'EOF'
model: {beta: 1, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive: {A: 0.037, F_P: 0.0123}
sweep: {f: [0.45, 0.83]}
transient_periods: 10
measure_periods: 10
tolerance: 1.0e-6
EOF
"$vibro" dem two.yaml --out run.h5 2>seed.err || fail "seed run: $(cat seed.err)"

# --- item 2a: temporary names are created exclusively, never through a link -------------------
plant out.h5.partial
run partial_symlink_dem 0 "" -- "$vibro" dem two.yaml --out out.h5
victim_intact partial_symlink_dem out.h5
plant out2.h5.spool
run spool_symlink_dem 0 "" -- "$vibro" dem two.yaml --out out2.h5 --checkpoint-every 50
victim_intact spool_symlink_dem out2.h5
plant out3.h5.ckpt.partial
run ckpt_partial_symlink_dem 0 "" -- "$vibro" dem two.yaml --out out3.h5 --checkpoint-every 50
victim_intact ckpt_partial_symlink_dem out3.h5
plant fs.csv.partial
run final_state_partial_symlink 0 "" -- "$vibro" dem two.yaml --out out4.h5 --final-state fs.csv
victim_intact final_state_partial_symlink fs.csv
plant tb.csv.partial
run partial_symlink_twoblock_csv 0 "" -- "$vibro" twoblock tb.yaml --out tb.csv
victim_intact partial_symlink_twoblock_csv tb.csv
plant tb.h5.partial
run partial_symlink_twoblock_h5 0 "" -- "$vibro" twoblock tb.yaml --out tb.h5
victim_intact partial_symlink_twoblock_h5 tb.h5
plant run.dump.partial
run partial_symlink_dump 0 "" -- "$vibro" dump run.h5 --out run.dump
victim_intact partial_symlink_dump run.dump
plant run.xdmf.partial
run partial_symlink_xdmf 0 "" -- "$vibro" dump run.h5 --xdmf run.xdmf
victim_intact partial_symlink_xdmf run.xdmf

# --- item 2b: an existing output that is not a regular file is refused before any work --------
# Never the real /dev/null: a binary with the defect, run as root, replaces it with a regular
# file. A private node (root only) or a link (which the old binaries replaced, not followed).
mkfifo fifo.csv fifo.h5 fifo.vtk
mkdir dir.h5 dir.dump
ln -s /dev/null null_link.xdmf
ln -s /dev/null null_link.h5
if mknod dev_null c 1 3 2>/dev/null; then
  run out_dev_null 2 "--out 'dev_null' exists and is a character device" -- \
    "$vibro" dem two.yaml --out dev_null
  run final_state_dev_null 2 "--final-state 'dev_null' exists and is a character device" new.h5 \
    -- "$vibro" dem two.yaml --out new.h5 --final-state dev_null
  [ ! -e new.h5 ] || fail "final_state_dev_null: the run was made"
  [ -c dev_null ] || fail "out_dev_null: the device node was replaced"
fi
run out_link_to_device 2 "--out 'null_link.h5' exists and is a link to a character device" -- \
  "$vibro" dem two.yaml --out null_link.h5
run out_fifo 2 "--out 'fifo.h5' exists and is a FIFO" -- "$vibro" dem two.yaml --out fifo.h5
run out_directory 2 "--out 'dir.h5' exists and is a directory" -- "$vibro" dem two.yaml --out dir.h5
run twoblock_out_fifo 2 "twoblock --out 'fifo.csv' exists and is a FIFO" -- \
  "$vibro" twoblock tb.yaml --out fifo.csv
run dump_out_directory 2 "dump --out 'dir.dump' exists and is a directory" -- \
  "$vibro" dump run.h5 --out dir.dump
run xdmf_link_to_device 2 "--xdmf 'null_link.xdmf' exists and is a link to a character device" \
  -- "$vibro" dump run.h5 --xdmf null_link.xdmf
run container_fifo 2 "--container 'fifo.vtk' exists and is a FIFO" -- \
  "$vibro" dump run.h5 --container fifo.vtk
mkdir dd.h5.partial
run partial_is_directory 2 "--out 'dd.h5': its temporary name 'dd.h5.partial' is a directory" -- \
  "$vibro" dem two.yaml --out dd.h5
[ ! -e dd.h5 ] || fail "partial_is_directory: the run was made"
[ -p fifo.csv ] && [ -p fifo.vtk ] && [ -L null_link.h5 ] && [ -L null_link.xdmf ] ||
  fail "a refused output was replaced"

# --- item 2c: one writer per output -------------------------------------------------------------
sed 's/steps: 200}/steps: 5000000}/; s/every: 20, observe_every: 10/every: 1000000, observe_every: 1000/' \
  two.yaml >slow.yaml
for mode in plain checkpointed; do
  extra=()
  [ "$mode" = checkpointed ] && extra=(--checkpoint-every 100000)
  rm -f busy.h5 busy.h5.*
  "$vibro" dem slow.yaml --out busy.h5 "${extra[@]}" 2>first.err &
  first=$!
  for _ in $(seq 100); do [ -e busy.h5.lock ] && break; sleep 0.05; done
  start=$(date +%s%N)
  run "second_writer_$mode" 2 "another vibro is writing busy.h5" -- \
    "$vibro" dem two.yaml --out busy.h5 "${extra[@]}"
  elapsed_ms=$((($(date +%s%N) - start) / 1000000))
  [ "$elapsed_ms" -lt 2000 ] || fail "second_writer_$mode: refused after $elapsed_ms ms"
  kill -0 "$first" 2>/dev/null || fail "second_writer_$mode: the first run ended too early"
  wait "$first" || fail "second_writer_$mode: the first run failed: $(cat first.err)"
  /usr/bin/python3 - busy.h5 <<'EOF' || fail "second_writer_$mode: busy.h5 is not the first run's"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f["/parameters"].attrs["time.steps"] == 5000000
    steps = f["/observables/kinetic_energy/step"][:]
    assert steps[-1] == 5000000 and len(steps) == 5001, (steps[-1], len(steps))
EOF
  [ ! -e busy.h5.lock ] || fail "second_writer_$mode: the lock file was left behind"
done
# Any holder of the lock (here flock(1)) keeps every command off the output.
if command -v flock >/dev/null; then
  flock held.lock sleep 5 &
  holder=$!
  for _ in $(seq 100); do [ -e held.lock ] && break; sleep 0.05; done
  sleep 0.2
  run lammps_export_second_writer 2 "another vibro is writing held (--dir" held -- \
    "$vibro" lammps-export two.yaml --dir held
  kill "$holder" 2>/dev/null
  wait "$holder" 2>/dev/null
fi
: >stale.h5.lock  # a lock file left by a killed run: nobody holds it
run stale_lock 0 "" -- "$vibro" dem two.yaml --out stale.h5
[ -f stale.h5 ] || fail "stale_lock: no output"

# --- item 2d: output names apart from inputs and from each other ------------------------------
run final_state_is_checkpoint 2 "the temporary name 'x.h5.ckpt' of --out 'x.h5'" x.h5 -- \
  "$vibro" dem two.yaml --out x.h5 --checkpoint-every 50 --final-state x.h5.ckpt
run final_state_is_spool 2 "the temporary name 'x.h5.spool' of --out 'x.h5'" x.h5 -- \
  "$vibro" dem two.yaml --out x.h5 --final-state x.h5.spool
cat >csvin.yaml <<'EOF'
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles_file: grains.csv
time: {dt: 1.0e-5, steps: 50}
output: {every: 10, observe_every: 10}
EOF
printf 'id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density\n1,0,0,0.0021,0,0,0,0,0,0,0.002,8057\n' >grains.csv
cp grains.csv grains_copy.csv
run final_state_is_particles_file 2 "--final-state 'grains.csv' is the particles file" x.h5 -- \
  "$vibro" dem csvin.yaml --out x.h5 --final-state grains.csv
cmp -s grains.csv grains_copy.csv || fail "final_state_is_particles_file: the input was changed"
run final_state_is_digest 2 "the temporary name 'x.h5.sha256' of --out 'x.h5'" x.h5 -- \
  "$vibro" dem two.yaml --out x.h5 --final-state x.h5.sha256
rheo_scene='scene:
  kind: rheometer
  count: 30
  vane: false
  container: {disk_radius: 0.005, cone_height: 0.004, radius: 0.012, height: 0.04}
  lid: {count: 9}
  prepare: {settle_time: 0.05, compact: {time: 0.0}, rest_time: 0.01, lid_settle_time: 0.05}'
printf '%s\n  save_packing: self.yaml\ntime: {dt: 1.0e-5, transient: 0.0002, measure: 0.0002}\n' \
  "$rheo_scene" >self.yaml
cp self.yaml self_copy.yaml
run save_packing_is_config 2 "scene.save_packing './self.yaml' is the config file" refused.h5 -- \
  "$vibro" dem self.yaml --out refused.h5
cmp -s self.yaml self_copy.yaml || fail "save_packing_is_config: the config was changed"
printf '%s\n  save_packing: out5.h5\ntime: {dt: 1.0e-5, transient: 0.0002, measure: 0.0002}\n' \
  "$rheo_scene" >save_out.yaml
run save_packing_is_out 2 "--out 'out5.h5' is the scene.save_packing './out5.h5'" out5.h5 -- \
  "$vibro" dem save_out.yaml --out out5.h5
echo "id,x" >pk.csv
printf '%s\n  packing: pk.csv\n  save_packing: pk2.csv\ntime: {dt: 1.0e-5, transient: 0.0002, measure: 0.0002}\n' \
  "$rheo_scene" >both.yaml
run save_packing_with_packing 2 "config key 'scene.save_packing': is given together with 'scene.packing'" \
  refused.h5 pk2.csv -- "$vibro" dem both.yaml --out refused.h5

# --- item 2e: --resume reads back only regular files, refused before the scene is built -------
# Killed after step 120 (the test hook): its checkpoint and spool. The subshell keeps the shell's
# "Killed" report off the log.
("$vibro" dem two.yaml --out res.h5 --checkpoint-every 50 --test-stop-after-step 120 2>res.err
  true) 2>res.shell
[ -f res.h5.ckpt ] && [ -f res.h5.spool ] || fail "resume seed: no checkpoint/spool: $(cat res.err)"
mv res.h5.ckpt good.ckpt
mv res.h5.spool good.spool
rm -f res.h5.lock
mkfifo planted.fifo
mkdir planted.dir
# plant_resume NAME KIND: a valid checkpoint and spool of two.yaml, then KIND planted at NAME.
plant_resume() {
  rm -rf res.h5 res.h5.sha256 res.h5.ckpt res.h5.spool
  cp good.ckpt res.h5.ckpt
  cp good.spool res.h5.spool
  rm -f "$1"
  case $2 in
    fifo) mkfifo "$1" ;;
    device) mknod "$1" c 1 5 ;;
    directory) mkdir "$1" ;;
    link) ln -s "good.${1##*.}" "$1" ;;
    dangling) ln -s nothing "$1" ;;
    link_fifo) ln -s planted.fifo "$1" ;;
    link_directory) ln -s planted.dir "$1" ;;
  esac
}
expected=", expected a regular file written by vibro"
declare -A resume_says=([fifo]="is a FIFO$expected" [device]="is a character device$expected"
  [directory]="is a directory" [link]="is a symbolic link (to 'good."
  [dangling]="is a symbolic link (to 'nothing')$expected"
  [link_fifo]="is a symbolic link (to 'planted.fifo')$expected"
  [link_directory]="is a symbolic link (to 'planted.dir')$expected")
kinds=(fifo directory link dangling link_fifo link_directory)
[ "$(id -u)" -eq 0 ] && kinds+=(device)
for name in res.h5.ckpt res.h5.spool; do
  for kind in "${kinds[@]}"; do
    plant_resume "$name" "$kind"
    # A FIFO's open blocked for ever before: run's timeout turns a regression into a failure.
    run "resume_${name##*.}_$kind" 2 "'$name' ${resume_says[$kind]}" res.h5 -- \
      "$vibro" dem two.yaml --out res.h5 --resume
    [ -L "$name" ] || [ -p "$name" ] || [ -c "$name" ] || [ -d "$name" ] ||
      fail "resume_${name##*.}_$kind: the planted $kind was replaced"
  done
done
[ -p planted.fifo ] && [ -d planted.dir ] || fail "resume: a planted link's target was replaced"
# Without a checkpoint a FIFO at the spool is refused too: --resume asked for these two files.
plant_resume res.h5.spool fifo
rm res.h5.ckpt
run resume_spool_fifo_no_checkpoint 2 "'res.h5.spool' is a FIFO" res.h5 -- \
  "$vibro" dem two.yaml --out res.h5 --resume
# Before the scene is built: this one's preparation (20 s of settling) takes far longer.
cat >slow_build.yaml <<'EOF'
scene:
  kind: shaken_box
  count: 400
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.05}
  settle_time: 20.0
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time: {dt: 1.0e-5, steps: 10}
drive: {amplitude: 2.5e-4, frequency: 50}
output: {every: 5, observe_every: 5}
EOF
rm -rf res.h5.*
ln -s nothing res.h5.ckpt
start=$(date +%s%N)
run resume_refused_before_the_build 2 "'res.h5.ckpt' is a symbolic link" res.h5 -- \
  "$vibro" dem slow_build.yaml --out res.h5 --resume
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$elapsed_ms" -lt 5000 ] || fail "resume_refused_before_the_build: refused after $elapsed_ms ms"
# Regular files or none keep the behaviour they had: without either the run starts from scratch,
# a checkpoint without its spool is refused, both resume.
rm -rf res.h5.*
run resume_nothing_to_resume 0 "" -- "$vibro" dem two.yaml --out res.h5 --resume
grep -qF "no checkpoint 'res.h5.ckpt' exists; starting from scratch" \
  resume_nothing_to_resume.stderr || fail "resume_nothing_to_resume: $(cat resume_nothing_to_resume.stderr)"
rm -f res.h5 res.h5.sha256
cp good.ckpt res.h5.ckpt
run resume_checkpoint_without_spool 2 \
  "output spool 'res.h5.spool' (the run's output up to its checkpoint) is missing" res.h5 -- \
  "$vibro" dem two.yaml --out res.h5 --resume
cp good.spool res.h5.spool
run resume_regular_files 0 "" -- "$vibro" dem two.yaml --out res.h5 --resume
[ -f res.h5 ] && [ ! -e res.h5.ckpt ] && [ ! -e res.h5.spool ] ||
  fail "resume_regular_files: no res.h5, or its checkpoint/spool left"

# --- item 3: bounded work, refused early -------------------------------------------------------
{
  echo 'a: &a ["x","x","x","x","x","x","x","x","x"]'
  prev=a
  for n in b c d e f g h i; do
    echo "$n: &$n [*$prev,*$prev,*$prev,*$prev,*$prev,*$prev,*$prev,*$prev,*$prev]"
    prev=$n
  done
  cat two.yaml
} >bomb.yaml
start=$(date +%s%N)
run yaml_alias_bomb 2 "holds an anchor ('&name'), expected plain YAML without anchors and aliases" \
  refused.h5 -- "$vibro" dem bomb.yaml --out refused.h5
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$elapsed_ms" -lt 1000 ] || fail "yaml_alias_bomb: refused after $elapsed_ms ms"
sed 's/^drive: {A: 0.037, F_P: 0.0123}/drive: {A: \&amp 0.037, F_P: *amp}/' tb.yaml >tb_alias.yaml
run twoblock_yaml_alias 2 "line 2 holds an anchor" -- "$vibro" twoblock tb_alias.yaml
{
  cat two.yaml
  head -c 5000000 /dev/zero | tr '\0' '#' | fold -w 100
} >huge.yaml
run config_too_large 2 "config file 'huge.yaml' is 5050256 bytes, expected at most 4194304" \
  refused.h5 -- "$vibro" dem huge.yaml --out refused.h5
cat >crowded_box.yaml <<'EOF'
scene:
  kind: shaken_box
  count: 2000
  radius: 0.001
  insert: {center: [0, 0], radius: 0.005, zmin: 0.0, zmax: 0.02}
  settle_time: 0.001
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.0125, moving: true}
time: {dt: 1.0e-5, steps: 100}
drive: {amplitude: 1.0e-5, frequency: 100}
output: {every: 50, observe_every: 10}
EOF
start=$(date +%s%N)
run box_count_beyond_packing 2 "expected at most 0.64 (random close packing)" refused.h5 -- \
  "$vibro" dem crowded_box.yaml --out refused.h5
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$elapsed_ms" -lt 2000 ] || fail "box_count_beyond_packing: refused after $elapsed_ms ms"
printf '%s\ntime: {dt: 1.0e-5, transient: 0.0002, measure: 0.0002}\n' \
  "${rheo_scene/count: 30/count: 100000}" >crowded_rheo.yaml
run rheometer_count_beyond_packing 2 "config key 'scene.count' is 100000" refused.h5 -- \
  "$vibro" dem crowded_rheo.yaml --out refused.h5
sed 's/^sweep: .*/sweep: {f: 1.0e-10}/' tb.yaml >tb_slow.yaml
run twoblock_tiny_frequency 2 "config key 'sweep.f' is 1e-10" -- "$vibro" twoblock tb_slow.yaml
sed 's/^sweep: .*/sweep: {f: 1.0e-300}/' tb.yaml >tb_underflow.yaml
run twoblock_underflowing_frequency 2 "config key 'sweep.f' is 1e-300" -- \
  "$vibro" twoblock tb_underflow.yaml
sed 's/^sweep: .*/sweep: {Gamma: 1.0e-300}/' tb.yaml >tb_gamma.yaml
run twoblock_underflowing_gamma 2 "config key 'sweep.Gamma' is 1e-300" -- \
  "$vibro" twoblock tb_gamma.yaml
sed 's/^sweep: .*/sweep: {f: 1.0e+300}/' tb.yaml >tb_overflow.yaml
run twoblock_overflowing_frequency 2 "config key 'sweep.f' is 1e+300" -- \
  "$vibro" twoblock tb_overflow.yaml

# --- item 6 (smaller) ---------------------------------------------------------------------------
if [ -w /dev/full ]; then
  "$vibro" twoblock tb.yaml >/dev/full 2>full.err
  rc=$?
  [ "$rc" -eq 1 ] || fail "twoblock_full_stdout: exit code $rc, expected 1"
  grep -qF "writing the CSV table to standard output failed" full.err ||
    fail "twoblock_full_stdout: message: $(cat full.err)"
fi
run dump_container_checked_first 2 "expected 'rheometer' for a container surface" run.dump2 \
  run.xdmf2 -- "$vibro" dump run.h5 --out run.dump2 --xdmf run.xdmf2 --container c.vtk
run dump_container_extension_first 2 "expected .vtk (legacy VTK polydata) or .stl" run.dump3 -- \
  "$vibro" dump run.h5 --out run.dump3 --container c.txt
# A working directory deeper than PATH_MAX (getcwd fails): names compare as given.
deep=$tmp/deep
mkdir -p "$deep"
(
  cd "$deep" || exit 1
  for _ in $(seq 45); do
    d=$(printf 'd%.0s' $(seq 100))
    mkdir "$d" && cd "$d" || exit 1
  done
  cp "$tmp/two.yaml" .
  "$vibro" dem two.yaml --out out.h5 >deep.out 2>deep.err
  rc=$?
  [ "$rc" -eq 0 ] || { echo "exit code $rc: $(cat deep.err)"; exit 1; }
  [ -f out.h5 ] || { echo "no out.h5"; exit 1; }
  "$vibro" dem two.yaml --out two.yaml 2>deep_self.err
  rc=$?
  [ "$rc" -eq 2 ] && grep -qF "is the config file" deep_self.err ||
    { echo "--out two.yaml: exit $rc: $(cat deep_self.err)"; exit 1; }
) >deep.log 2>&1 || fail "deep_working_directory: $(cat deep.log)"
rm -rf "$deep"

if [ "$failures" -ne 0 ]; then
  echo "trust_boundary_cli: $failures failure(s)" >&2
  exit 1
fi
echo "trust_boundary_cli: all cases passed"
