#!/usr/bin/env bash
# `vibro dem --checkpoint-every N` / `--resume`: a run killed with SIGKILL (by the test hook
# --test-stop-after-step, and by an external `kill -9`) leaves no RUN.h5, only its checkpoint
# and spool; resumed, it writes a file equal bit for bit to an uninterrupted run's in every
# dataset and attribute except the wall-clock/provenance ones (tests/cli/compare_h5.py). A
# resume with another config or a corrupt checkpoint exits 2 naming what differs; one with
# another thread count continues the same bits. The reduced rheometer (vane and lid) is checked
# the same way, with its snapshots.
# Usage: bash tests/cli/checkpoint_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: checkpoint_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
compare="/usr/bin/python3 $here/compare_h5.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
if ! /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  echo "h5py not available to /usr/bin/python3: cannot compare outputs" >&2
  exit 1
fi

# 200 grains shaken for 6000 steps; snapshots at three times (0.0333 s: the nearest step 3330).
cat >"$tmp/box.yaml" <<'YAML'
scene:
  kind: shaken_box
  count: 200
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.05}
  settle_time: 0.02
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time: {dt: 1.0e-5, steps: 6000}
drive: {amplitude: 2.5e-4, frequency: 50}
output: {every: 500, observe_every: 50, snapshots: [0.01, 0.0333, 0.06]}
seed: 5
YAML

# no_output NAME OUT: neither the file nor its .partial exists.
no_output() {
  [ ! -e "$2" ] || fail "$1: $2 exists"
  [ ! -e "$2.partial" ] || fail "$1: $2.partial exists"
}

"$vibro" dem "$tmp/box.yaml" --out "$tmp/straight.h5" 2>"$tmp/straight.err" ||
  fail "uninterrupted run: $(cat "$tmp/straight.err")"

# 1. Killed after step 3500 (checkpoints at 1000, 2000, 3000): the spool holds records past the
#    checkpoint, which the resume must drop.
"$vibro" dem "$tmp/box.yaml" --out "$tmp/run.h5" --test-stop-after-step 3500 \
  --checkpoint-every 1000 2>"$tmp/killed.err"
rc=$?
[ "$rc" -eq 137 ] || fail "hooked kill: exit code $rc, expected 137 (SIGKILL)"
no_output "killed run" "$tmp/run.h5"
[ -s "$tmp/run.h5.ckpt" ] && [ -s "$tmp/run.h5.spool" ] || fail "killed run: no checkpoint/spool"
cp "$tmp/run.h5.ckpt" "$tmp/saved.ckpt"
cp "$tmp/run.h5.spool" "$tmp/saved.spool"
"$vibro" dem "$tmp/box.yaml" --out "$tmp/run.h5" --resume 2>"$tmp/resume.err" ||
  fail "resume: $(cat "$tmp/resume.err")"
$compare "$tmp/straight.h5" "$tmp/run.h5" || fail "resumed run differs from the uninterrupted one"
[ ! -e "$tmp/run.h5.ckpt" ] && [ ! -e "$tmp/run.h5.spool" ] ||
  fail "completed run left its checkpoint or spool"
/usr/bin/python3 - "$tmp/run.h5" <<'PY' || fail "resumed run: provenance/snapshot content"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert f["provenance"].attrs["resumed_from_step"] == 3000, f["provenance"].attrs["resumed_from_step"]
    steps = list(f["particles/snapshots/position/step"][()])
    assert steps == [1000, 3330, 6000], steps
    assert f["particles/snapshots/position/value"].shape == (3, 200, 3)
    assert (f["particles/snapshots/body"][()] == -1).all()
PY
# The comparison must be able to fail: a run with another seed differs.
sed 's/^seed: 5/seed: 6/' "$tmp/box.yaml" >"$tmp/seed6.yaml"
"$vibro" dem "$tmp/seed6.yaml" --out "$tmp/seed6.h5" 2>/dev/null
$compare "$tmp/straight.h5" "$tmp/seed6.h5" >/dev/null 2>&1 && fail "compare_h5 found no difference between seeds"

# 2. Refusals (exit 2, the message names what differs, nothing is written).
restore_ckpt() {
  cp "$tmp/saved.ckpt" "$tmp/run.h5.ckpt"
  cp "$tmp/saved.spool" "$tmp/run.h5.spool"
  rm -f "$tmp/run.h5"
}
# expect_refusal NAME PATTERN ARGS...: exit 2, stderr matches PATTERN, no output.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  "$vibro" dem "$@" --out "$tmp/run.h5" --resume 2>"$tmp/$name.err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit code $rc, expected 2 ($(cat "$tmp/$name.err"))"
  grep -q -- "$pattern" "$tmp/$name.err" || fail "$name: message lacks '$pattern': $(cat "$tmp/$name.err")"
  no_output "$name" "$tmp/run.h5"
}
restore_ckpt
sed 's/amplitude: 2.5e-4/amplitude: 3.0e-4/' "$tmp/box.yaml" >"$tmp/changed.yaml"
expect_refusal changed_config "drive.amplitude is '0.00025' in the checkpoint, '3e-04' in the config" "$tmp/changed.yaml"
sed 's/^seed: 5/seed: 5  # a comment/' "$tmp/box.yaml" >"$tmp/comment.yaml"
expect_refusal changed_text "config text differs at line 12" "$tmp/comment.yaml"
/usr/bin/python3 - "$tmp/run.h5.ckpt" <<'PY'
import sys
p = sys.argv[1]
b = bytearray(open(p, "rb").read())
b[len(b) // 2] ^= 0x10
open(p, "wb").write(b)
PY
expect_refusal corrupt_checkpoint "corrupt: checksum mismatch" "$tmp/box.yaml"
restore_ckpt
head -c 1000 "$tmp/saved.spool" >"$tmp/run.h5.spool"
expect_refusal truncated_spool "spool.*bytes, the checkpoint records" "$tmp/box.yaml"
# The refusals left the checkpoint alone: it still resumes.
restore_ckpt
"$vibro" dem "$tmp/box.yaml" --out "$tmp/run.h5" --resume 2>/dev/null || fail "resume after refusals"
$compare "$tmp/straight.h5" "$tmp/run.h5" >/dev/null || fail "resume after refusals differs"

# 2b. resume_other_threads: a run gives the same bits for any thread count
#     (tests/unit/engine/simulation_threads_test.cpp), so the checkpoint of a --threads 1 run resumes with
#     --threads 2 --fixed-threads (really two threads for the rest of the run, the preparation
#     repeated with two) and equals the uninterrupted one-thread run bit for bit; only
#     /provenance@threads records the resuming process's count. The reverse direction too.
restore_ckpt
"$vibro" dem "$tmp/box.yaml" --out "$tmp/run.h5" --resume --threads 2 --fixed-threads \
  2>"$tmp/threads2.err" || fail "resume_other_threads: $(cat "$tmp/threads2.err")"
$compare "$tmp/straight.h5" "$tmp/run.h5" --ignore /provenance@threads ||
  fail "resume_other_threads: resumed with 2 threads differs from the 1-thread run"
/usr/bin/python3 - "$tmp/straight.h5" "$tmp/run.h5" <<'PY' || fail "resume_other_threads: provenance threads"
import sys, h5py
for path, want in zip(sys.argv[1:], (1, 2)):
    with h5py.File(path, "r") as f:
        assert f["provenance"].attrs["threads"] == want, (path, f["provenance"].attrs["threads"])
PY
rm -f "$tmp/run.h5"
"$vibro" dem "$tmp/box.yaml" --out "$tmp/run.h5" --test-stop-after-step 3500 --threads 2 \
  --fixed-threads --checkpoint-every 1000 2>/dev/null
[ -s "$tmp/run.h5.ckpt" ] || fail "resume_other_threads: the 2-thread run left no checkpoint"
"$vibro" dem "$tmp/box.yaml" --out "$tmp/run.h5" --resume --threads 1 2>"$tmp/threads1.err" ||
  fail "resume_other_threads (2 -> 1): $(cat "$tmp/threads1.err")"
$compare "$tmp/straight.h5" "$tmp/run.h5" ||
  fail "resume_other_threads: checkpointed with 2 threads, resumed with 1, differs"

# 3. --resume without a checkpoint starts from scratch and says so.
rm -f "$tmp/fresh.h5"
"$vibro" dem "$tmp/box.yaml" --out "$tmp/fresh.h5" --resume 2>"$tmp/fresh.err" || fail "fresh --resume"
grep -q "starting from scratch" "$tmp/fresh.err" || fail "fresh --resume: no notice on stderr"
$compare "$tmp/straight.h5" "$tmp/fresh.h5" >/dev/null || fail "fresh --resume differs"

# 4. An external kill -9 after the first checkpoint (a longer run: ~1e5 steps).
sed -e 's/steps: 6000/steps: 100000/' -e 's/every: 500,/every: 20000,/' \
  -e 's/observe_every: 50/observe_every: 500/' -e 's/0.0333, 0.06/0.5, 1.0/' \
  "$tmp/box.yaml" >"$tmp/long.yaml"
"$vibro" dem "$tmp/long.yaml" --out "$tmp/long_straight.h5" 2>/dev/null || fail "long run"
"$vibro" dem "$tmp/long.yaml" --out "$tmp/long.h5" --checkpoint-every 2000 2>/dev/null &
pid=$!
for _ in $(seq 1 400); do
  [ -e "$tmp/long.h5.ckpt" ] && break
  sleep 0.01
done
kill -KILL "$pid" 2>/dev/null
wait "$pid"
rc=$?
if [ "$rc" -eq 137 ]; then
  no_output "externally killed run" "$tmp/long.h5"
  [ -s "$tmp/long.h5.ckpt" ] || fail "externally killed run: no checkpoint"
else
  echo "note: the long run ended (exit $rc) before the kill; resuming checks the no-op path"
fi
"$vibro" dem "$tmp/long.yaml" --out "$tmp/long.h5" --resume 2>"$tmp/long.err" ||
  fail "resume after kill -9: $(cat "$tmp/long.err")"
$compare "$tmp/long_straight.h5" "$tmp/long.h5" || fail "resume after kill -9 differs"

# 5. The reduced rheometer (vane, lid, preparation before the measuring run): killed and
#    resumed, with snapshots of the whole apparatus.
cat >"$tmp/rheo.yaml" <<'YAML'
scene:
  kind: rheometer
  count: 600
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.012}
  lid: {count: 383}
  amplitude: 5.8e-5
  frequency: 100
  prepare: {settle_time: 0.1, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.02},
            rest_time: 0.02, lid_settle_time: 0.05}
time: {dt: 1.0e-5, transient: 0.01, measure: 0.02}
output: {every: 1000, observe_every: 100, snapshots: [0.01, 0.03]}
YAML
"$vibro" dem "$tmp/rheo.yaml" --out "$tmp/rheo_straight.h5" 2>"$tmp/rheo.err" ||
  fail "rheometer run: $(cat "$tmp/rheo.err")"
"$vibro" dem "$tmp/rheo.yaml" --out "$tmp/rheo.h5" --test-stop-after-step 1700 \
  --checkpoint-every 500 2>/dev/null
rc=$?
[ "$rc" -eq 137 ] || fail "rheometer kill: exit code $rc, expected 137"
no_output "killed rheometer run" "$tmp/rheo.h5"
"$vibro" dem "$tmp/rheo.yaml" --out "$tmp/rheo.h5" --resume 2>/dev/null || fail "rheometer resume"
$compare "$tmp/rheo_straight.h5" "$tmp/rheo.h5" || fail "resumed rheometer differs"
"$vibro" dump "$tmp/rheo.h5" --snapshots --out "$tmp/rheo.dump" --xdmf "$tmp/rheo.xdmf" 2>/dev/null ||
  fail "vibro dump --snapshots"
/usr/bin/python3 - "$tmp" <<'PY' || fail "rheometer snapshots / dump / xdmf content"
import sys, math, xml.etree.ElementTree as ET
import h5py, numpy as np
d = sys.argv[1]
with h5py.File(f"{d}/rheo.h5", "r") as f:
    s = f["particles/snapshots"]
    body = s["body"][()]
    names = [n.decode() for n in s["body"].attrs["names"]]
    assert names == ["vane", "lid"], names
    vane_idx, lid_idx = names.index("vane"), names.index("lid")
    assert (body == vane_idx).sum() == 40, (body == vane_idx).sum()   # 10 x 4 blade spheres
    lid_members = int(f["parameters"].attrs["scene.lid.members"])
    assert (body == lid_idx).sum() == lid_members
    assert (body == -1).sum() == 600
    assert list(s["position/step"][()]) == [1000, 3000], list(s["position/step"][()])
    pos = s["position/value"][()]
    snaps = f["observables/snapshots"]
    for k, step in enumerate(s["position/step"][()]):
        # The scalars agree with the observables sampled at the same step (deg in both).
        obs = f["observables/vane_angle"]
        j = list(obs["step"][()]).index(step)
        assert snaps["vane_angle/value"][k] == obs["value"][j]
        lz = f["observables/lid_z"]
        assert snaps["lid_z/value"][k] == lz["value"][list(lz["step"][()]).index(step)]
        # Lid members sit at the lid's height (same z to round-off: z_member = z_lid exactly
        # or within one ulp of 0.05 m).
        assert np.allclose(pos[k, body == lid_idx, 2], snaps["lid_z/value"][k], rtol=0, atol=1e-15)
        # Vane members keep their distance from the axis (rigid rotation about z).
        r = np.hypot(pos[k, body == vane_idx, 0], pos[k, body == vane_idx, 1])
        r0 = np.hypot(pos[0, body == vane_idx, 0], pos[0, body == vane_idx, 1])
        assert np.allclose(r, r0, rtol=1e-12, atol=1e-15)
    radius = s["radius"][()]
lines = open(f"{d}/rheo.dump").read().splitlines()
starts = [i for i, l in enumerate(lines) if l == "ITEM: TIMESTEP"]
assert len(starts) == 2, len(starts)
header = "ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz"
for k, start in enumerate(starts):
    first = lines.index(header, start) + 1
    rows = [l.split() for l in lines[first:first + len(body)]]
    types = np.array([int(r[1]) for r in rows])
    assert (types == np.where(body < 0, 1, body + 2)).all()
    xyz = np.array([[float(c) for c in r[3:6]] for r in rows])
    assert np.array_equal(xyz, pos[k]), "dump positions differ from the HDF5 file"
    assert np.array_equal(np.array([float(r[2]) for r in rows]), radius)
root = ET.parse(f"{d}/rheo.xdmf").getroot()
collections = {g.get("Name"): g for g in root.find("Domain").findall("Grid")}
assert set(collections) == {"grains", "vane", "lid", "snapshots"}, set(collections)
assert len(collections["snapshots"].findall("Grid")) == 2
with h5py.File(f"{d}/rheo.h5", "r") as f:
    for item in root.iter("DataItem"):
        if item.get("Format") == "HDF":
            name, path = item.text.strip().split(":")
            assert name == "rheo.h5" and path in f, item.text
print("rheometer snapshots, dump and xdmf: ok")
PY

# 6. Bad snapshot times: exit 2 naming output.snapshots and the value, nothing written.
for bad in "[-0.01]" "[0.02, 0.01]" "[0.07]" "[0.01, 0.010001]" "[]" "[a]"; do
  sed "s/snapshots: \[0.01, 0.0333, 0.06\]/snapshots: $bad/" "$tmp/box.yaml" >"$tmp/bad.yaml"
  grep -qF "snapshots: $bad" "$tmp/bad.yaml" || fail "setup: snapshot edit $bad"
  "$vibro" dem "$tmp/bad.yaml" --out "$tmp/bad.h5" 2>"$tmp/bad.err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "snapshots $bad: exit code $rc, expected 2"
  grep -q "output.snapshots" "$tmp/bad.err" || fail "snapshots $bad: message lacks the key: $(cat "$tmp/bad.err")"
  no_output "snapshots $bad" "$tmp/bad.h5"
done
"$vibro" dem <(sed "s/snapshots: \[0.01, 0.0333, 0.06\]/snapshots: [0.07]/" "$tmp/box.yaml") \
  --out "$tmp/bad.h5" 2>&1 | grep -q "0.07 s, expected a time within the run (it lasts 0.06" ||
  fail "snapshots beyond the run: message does not name the value and the run's length"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "checkpoint_cli: all checks passed"
