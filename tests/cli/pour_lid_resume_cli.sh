#!/usr/bin/env bash
# Leftovers of issue 24, each on a small scene:
# - a pour's free fall enters the time-step check (the shaken box's insertion region, the
#   rheometer's pour above the funnel): a pour from far too high for dt is refused at once, exit 2,
#   naming the key that sets its height (scene.insert.zmax, scene.container.height); the default
#   heights are accepted at the same dt;
# - a resumed run's check that the lid carries its weight at t0 averages over the whole transient,
#   not only the resumed part (the run state of the checkpoint carries the lid's load so far):
#   killed mid-transient and resumed, the run ends with the uninterrupted run's verdict, message
#   for message. Before, a run killed after the transient's last observation resumed with no
#   sample of its own and exited 0 with a lid in free fall. A checkpoint of an older run state
#   (version 3: without the observing interval's sums) is refused, naming its version.
# Usage: bash tests/cli/pour_lid_resume_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: pour_lid_resume_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
# fail and run: tests/cli/lib/expect_run.sh.
source "$here/lib/expect_run.sh"

# --- the pour's fall in the dt check ---------------------------------------------------------
# dt = 2.5e-5 s, the fast mode's (10 steps per Hertz contact at 1 m/s): a 2 m pour hits the floor
# at 6.3 m/s, 7.7 steps per contact.
rheometer() {  # rheometer CONTAINER
  cat <<YAML
scene:
  kind: rheometer
  count: 300
  vane: false
  lid: {model: none}
  container: $1
  prepare: {settle_time: 0.02, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.02},
            rest_time: 0.01, lid_settle_time: 0.01}
time: {dt: 2.5e-5, transient: 0.005, measure: 0.005}
output: {every: 100, observe_every: 20}
YAML
}
box() {  # box ZMAX
  cat <<YAML
scene:
  kind: shaken_box
  count: 50
  radius: 0.002
  insert: {center: [0, 0], radius: 0.02, zmin: 0.005, zmax: $1}
  settle_time: 0.01
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    - {type: cylinder, axis: z, radius: 0.025, zmin: 0.0, zmax: 3.0}
time: {dt: 2.5e-5, duration: 0.005}
output: {every: 100, observe_every: 20}
YAML
}
rheometer "{height: 2.0}" >tall.yaml
start=$(date +%s%N)
run rheometer_pour_too_high 2 "config key 'scene.container.height' is 2 m: the pour releases grains up to 1.996 m above the lowest floor (z = 0 m), which they hit at sqrt(2 |g| h) = 6.25792 m/s" tall.h5 \
  -- "$vibro" dem tall.yaml --out tall.h5
elapsed_ms=$((($(date +%s%N) - start) / 1000000))
[ "$elapsed_ms" -lt 5000 ] || fail "rheometer_pour_too_high: refused after $elapsed_ms ms"
grep -qF "expected at least 10" rheometer_pour_too_high.stderr ||
  fail "rheometer_pour_too_high: the dt verdict is missing: $(cat rheometer_pour_too_high.stderr)"
rheometer "{}" >default.yaml
run rheometer_default_pour 0 "" -- "$vibro" dem default.yaml --out default.h5
[ -f default.h5 ] || fail "rheometer_default_pour: no output"

box 2.0 >high.yaml
run box_pour_too_high 2 "config key 'scene.insert.zmax' is 2 m: the pour releases grains up to 1.996 m above the lowest floor" high.h5 \
  -- "$vibro" dem high.yaml --out high.h5
box 0.1 >low.yaml
run box_default_pour 0 "" -- "$vibro" dem low.yaml --out low.h5
[ -f low.h5 ] || fail "box_default_pour: no output"

# --- the lid check over the whole transient on a resume ---------------------------------------
# 300 grains far below the funnel's top: the lid dropped on them falls freely through the whole
# transient (1000 steps, observed every 100: 10 samples of force 0).
cat >lid.yaml <<'YAML'
scene:
  kind: rheometer
  count: 300
  vane: false
  lid: {model: spheres}
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.02},
            rest_time: 0.02, lid_settle_time: 0.03}
time: {dt: 1.0e-5, transient: 0.01, measure: 0.01}
output: {every: 1000, observe_every: 100}
YAML
verdict="the lid does not rest on the grains when the measuring window starts"
run lid_whole 1 "$verdict" whole.h5 -- "$vibro" dem lid.yaml --out whole.h5
grep -qF "the mean of 10 samples from t = 0 s on" lid_whole.stderr ||
  fail "lid_whole: not the whole transient's 10 samples: $(cat lid_whole.stderr)"
# Killed (SIGKILL, --test-stop-after-step) at step 500 (mid-transient) and at step 900 (after the
# transient's last observation: the resumed part has none of its own), each resumed.
for stop in 500 900; do
  "$vibro" dem lid.yaml --out "part$stop.h5" --checkpoint-every "$stop" \
    --test-stop-after-step "$stop" >/dev/null 2>"kill$stop.stderr"
  rc=$?
  [ "$rc" -eq 137 ] || fail "lid_resume_$stop: the killed run exited $rc: $(cat "kill$stop.stderr")"
  [ -f "part$stop.h5.ckpt" ] || fail "lid_resume_$stop: no checkpoint"
  run "lid_resume_$stop" 1 "$verdict" "part$stop.h5" -- \
    "$vibro" dem lid.yaml --out "part$stop.h5" --resume
  # The same verdict, word for word: force, weight, sample count, the lid's z and vz at t0.
  grep -F "$verdict" lid_whole.stderr >whole.line
  grep -F "$verdict" "lid_resume_$stop.stderr" >"resume$stop.line"
  cmp -s whole.line "resume$stop.line" ||
    fail "lid_resume_$stop: the resumed verdict differs from the whole run's:
  whole:   $(cat whole.line)
  resumed: $(cat "resume$stop.line")"
done

# A version 3 checkpoint (vibro before the observing interval's sums were carried: its averages
# are of single samples) is refused before anything runs, naming the version.
"$vibro" dem lid.yaml --out v3.h5 --checkpoint-every 500 --test-stop-after-step 500 \
  >/dev/null 2>kill_v3.stderr
/usr/bin/python3 - v3.h5.ckpt <<'PY' || fail "v3_checkpoint: could not rewrite the checkpoint"
import struct, sys
path = sys.argv[1]
b = bytearray(open(path, "rb").read())
end = len(b) - 8  # the FNV-1a checksum of everything before it closes the file
# The run state is the last vector (u64 length, bytes), its first 4 bytes the version (4).
k = next(k for k in range(end - 12, 0, -1)
         if struct.unpack_from("<Q", b, k)[0] == end - k - 8 and b[k + 8:k + 12] == b"\x04\0\0\0")
b[k + 8] = 3
h = 1469598103934665603
for x in b[:end]:
    h = ((h ^ x) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
open(path, "wb").write(b[:end] + struct.pack("<Q", h))
PY
run v3_checkpoint 2 "holds a run state of version 3, expected 4" v3.h5 -- \
  "$vibro" dem lid.yaml --out v3.h5 --resume

[ "$failures" -eq 0 ] && echo "pour_lid_resume_cli: all checks passed"
exit $((failures > 0))
