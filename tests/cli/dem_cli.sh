#!/usr/bin/env bash
# `vibro dem` exit codes and outputs: bad input exits 2 and leaves nothing behind (neither the
# file nor its .partial); a tiny good run exits 0 and writes a complete H5MD file.
# Usage: bash tests/cli/dem_cli.sh PATH_TO_VIBRO
set -u
vibro=${1:?usage: dem_cli.sh PATH_TO_VIBRO}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

good_config() {
  cat <<'EOF'
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles:
    - {id: 1, x: [0, 0, 0.0021]}
    - {id: 2, x: [0, 0, 0.0070], v: [0, 0, -0.1]}
time: {dt: 1.0e-5, steps: 100}
output: {every: 50, observe_every: 10}
EOF
}

# expect_input_error NAME CONFIG_PATH OUT_PATH: exit code 2, no output, no partial file.
expect_input_error() {
  local name=$1 config=$2 out=$3
  "$vibro" dem "$config" --out "$out" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit code $rc, expected 2 ($(cat "$tmp/$name.stderr"))"
  [ ! -e "$out" ] || fail "$name: output file $out was left behind"
  [ ! -e "$out.partial" ] || fail "$name: partial file $out.partial was left behind"
  [ -s "$tmp/$name.stderr" ] || fail "$name: no error message on stderr"
}

# Bad configs, each derived from the good one by one edit.
good_config >"$tmp/good.yaml"
sed 's/^time:/colour: blue\ntime:/' "$tmp/good.yaml" >"$tmp/unknown_key.yaml"
sed 's/{id: 1, x: \[0, 0, 0.0021\]}/{id: 1, x: [0, 0, 0.0021], radius: -0.002}/' \
  "$tmp/good.yaml" >"$tmp/negative_radius.yaml"
sed 's/dt: 1.0e-5/dt: 0/' "$tmp/good.yaml" >"$tmp/dt_zero.yaml"
sed 's/dt: 1.0e-5/dt: -1.0e-5/' "$tmp/good.yaml" >"$tmp/dt_negative.yaml"
# The edits must have happened, or the checks below would test the good config.
grep -q colour "$tmp/unknown_key.yaml" || fail "setup: unknown_key edit"
grep -q 'radius: -0.002' "$tmp/negative_radius.yaml" || fail "setup: radius edit"
grep -q 'dt: 0,' "$tmp/dt_zero.yaml" || fail "setup: dt edit"

expect_input_error unknown_key "$tmp/unknown_key.yaml" "$tmp/unknown_key.h5"
grep -q colour "$tmp/unknown_key.stderr" || fail "unknown_key: message does not name the key"
expect_input_error negative_radius "$tmp/negative_radius.yaml" "$tmp/negative_radius.h5"
grep -q 'radius' "$tmp/negative_radius.stderr" || fail "negative_radius: message lacks the key"
expect_input_error dt_zero "$tmp/dt_zero.yaml" "$tmp/dt_zero.h5"
expect_input_error dt_negative "$tmp/dt_negative.yaml" "$tmp/dt_negative.h5"
grep -q 'time.dt' "$tmp/dt_negative.stderr" || fail "dt_negative: message lacks time.dt"
expect_input_error unwritable_out "$tmp/good.yaml" /nonexistent/dir/run.h5
expect_input_error missing_config "$tmp/does_not_exist.yaml" "$tmp/missing_config.h5"
# An existing directory as the output path is bad input too.
mkdir "$tmp/a_dir.h5"
"$vibro" dem "$tmp/good.yaml" --out "$tmp/a_dir.h5" >/dev/null 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "directory as --out: exit code $rc, expected 2"

# A tiny good run.
out="$tmp/run.h5"
"$vibro" dem "$tmp/good.yaml" --out "$out" >"$tmp/good.stdout" 2>"$tmp/good.stderr"
rc=$?
[ "$rc" -eq 0 ] || fail "good run: exit code $rc ($(cat "$tmp/good.stderr"))"
[ -s "$out" ] || fail "good run: $out missing or empty"
[ ! -e "$out.partial" ] || fail "good run: partial file left behind"
if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  /usr/bin/python3 - "$out" <<'EOF' || fail "good run: H5MD content check"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert "K" in f["summary"].attrs, "no /summary attribute K"
    assert f["summary"].attrs["steps"] == 100, f["summary"].attrs["steps"]
    # CPU time of one thread: positive and at most its wall time (plus the two clocks'
    # granularity, 10 ms: the kernel accounts CPU time per tick on some systems).
    for part in ("loop", "prepare"):
        cpu = f["summary"].attrs[f"{part}_cpu_time_s"]
        wall = f["summary"].attrs[f"{part}_wall_time_s"]
        assert 0.0 <= cpu <= wall + 0.01, (part, cpu, wall)
    ke = f["observables/kinetic_energy"]
    assert ke is not None
    # observe_every = 10 over 100 steps: 11 samples (step 0 included).
    values = ke["value"][()] if isinstance(ke, h5py.Group) else ke[()]
    assert len(values) == 11, len(values)
    assert all(v >= 0 for v in values)
EOF
else
  echo "note: h5py not available to /usr/bin/python3; H5MD content not checked"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "dem_cli: all checks passed"
