#!/usr/bin/env bash
# A run knows when it measured nothing (issue 24.4), each on a small scene:
# - a rheometer whose lid still falls when the window starts: exit 1 naming the lid's z, the force,
#   the weight and what to do (these small beds leave the lid in free fall: contact force 0);
# - a vane spinning up without bound: exit 1 naming its tip speed and time.max_impact_velocity;
# - grains released 20 m above the floor: exit 2 naming sqrt(2 g h) and the limit;
# - <Omega> still growing through the window (a free vane): exit 1, "spins up"; a healthy run's
#   /summary carries omega_drift_sigma.
# Usage: bash tests/cli/measured_nothing_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: measured_nothing_cli.sh PATH_TO_VIBRO}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# expect NAME RC PATTERN CONFIG: the run exits RC, stderr matches PATTERN, no output is left.
expect() {
  "$vibro" dem "$tmp/$4" --out "$tmp/$1.h5" >/dev/null 2>"$tmp/$1.err"
  local rc=$?
  [ "$rc" -eq "$2" ] || fail "$1: exit code $rc, expected $2: $(cat "$tmp/$1.err")"
  grep -q -- "$3" "$tmp/$1.err" || fail "$1: message does not say '$3': $(cat "$tmp/$1.err")"
  [ ! -e "$tmp/$1.h5" ] || fail "$1: an output was written"
}

# A bed of 300 grains, far below the container's funnel top: the lid dropped on it falls freely.
small() {  # small LID VANE TORQUE TRANSIENT MEASURE
  cat <<YAML
scene:
  kind: rheometer
  count: 300
  vane: $2
  torque: $3
  lid: {model: $1}
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.02},
            rest_time: 0.02, lid_settle_time: 0.03}
time: {dt: 1.0e-5, transient: $4, measure: $5}
output: {every: 1000, observe_every: 100}
YAML
}

small spheres false 0 0.01 0.01 >"$tmp/lid.yaml"
expect lid 1 "the lid does not rest on the grains" lid.yaml
grep -q "lid_settle_time" "$tmp/lid.err" || fail "lid: no remedy named: $(cat "$tmp/lid.err")"
grep -q "weight" "$tmp/lid.err" || fail "lid: weight not named: $(cat "$tmp/lid.err")"
small plate false 0 0.01 0.01 >"$tmp/plate.yaml"
expect plate 1 "the lid does not rest on the grains" plate.yaml

small none true 0.006 0.01 0.01 >"$tmp/vane.yaml"
expect vane 1 "the vane's tip speed" vane.yaml
grep -q "time.max_impact_velocity = 1 m/s" "$tmp/vane.err" || fail "vane: limit not named"

small none true 0.001 0.001 0.02 >"$tmp/spin.yaml"
expect spin 1 "spins up without bound" spin.yaml
grep -q "standard errors apart" "$tmp/spin.err" || fail "spin: drift not named"

cat >"$tmp/fall.yaml" <<'YAML'
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles:
    - {id: 1, x: [0, 0, 20.0]}
time: {dt: 1.0e-5, steps: 100}
output: {every: 50, observe_every: 10}
YAML
expect fall 2 "falls onto it at sqrt(2 |g| h) = 19.8" fall.yaml
grep -q "time.max_impact_velocity = 1 m/s" "$tmp/fall.err" || fail "fall: limit not named"
# 4.9 cm above the floor: 0.98 m/s, allowed.
sed 's/20.0\]/0.051]/' "$tmp/fall.yaml" >"$tmp/low.yaml"
"$vibro" dem "$tmp/low.yaml" --out "$tmp/low.h5" >/dev/null 2>"$tmp/low.err" ||
  fail "a grain 4.9 cm up: $(cat "$tmp/low.err")"

# A slow torque on a free vane with the lid off: <Omega> grows through the window, but stays far
# below the tip-speed bound; with a longer transient the halves differ less than twice: a warning.
small none true 0.0005 0.01 0.02 >"$tmp/warn.yaml"
"$vibro" dem "$tmp/warn.yaml" --out "$tmp/warn.h5" >/dev/null 2>"$tmp/warn.err" ||
  fail "drifting run: $(cat "$tmp/warn.err")"
grep -q "warning: the vane's rate drifts over the window" "$tmp/warn.err" ||
  fail "drifting run: no warning: $(cat "$tmp/warn.err")"
/usr/bin/python3 - "$tmp/warn.h5" <<'PY' || fail "drifting run: omega_drift_sigma missing or small"
import sys, h5py
s = h5py.File(sys.argv[1])["summary"].attrs
sys.exit(0 if s["omega_drift_sigma"] > 5 else 1)
PY

[ "$failures" -eq 0 ] && echo "measured_nothing_cli: all checks passed"
exit $((failures > 0))
