#!/usr/bin/env bash
# Inputs pinned by content (issue 24.5): /provenance holds the SHA-256 of the config text, the
# particles file, the packing CSV and its sidecar (config_sha256, particles_sha256,
# packing_sha256, packing_sidecar_sha256), so does the checkpoint, and a --resume after one of
# them changed is refused with exit 2 naming the file. Each run file gets RUN.h5.sha256 beside it
# (the format of sha256sum, `sha256sum -c` passes).
# Usage: bash tests/cli/input_digests_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: input_digests_cli.sh PATH_TO_VIBRO}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
cd "$tmp" || exit 1
# attr FILE NAME: the /provenance attribute NAME of a run file ("" if absent).
attr() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import sys, h5py
v = h5py.File(sys.argv[1])["provenance"].attrs.get(sys.argv[2], b"")
print(v.decode() if isinstance(v, bytes) else v)
PY
}
sha() { sha256sum "$1" | cut -d' ' -f1; }

cat >grains.csv <<'EOF2'
id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density
1,0,0,0.0021,0,0,0,0,0,0,0.002,8057
2,0,0,0.0070,0,0,-0.1,0,0,0,0.002,8057
EOF2
cat >csv.yaml <<'EOF2'
scene:
  kind: particles
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
  particles_file: grains.csv
time: {dt: 1.0e-5, steps: 400}
output: {every: 100, observe_every: 10}
EOF2
"$vibro" dem csv.yaml --out run.h5 2>run.err || fail "csv run: $(cat run.err)"
[ "$(attr run.h5 config_sha256)" = "$(sha csv.yaml)" ] || fail "config_sha256 is not the config's"
[ "$(attr run.h5 particles_sha256)" = "$(sha grains.csv)" ] || fail "particles_sha256 is wrong"
[ -s run.h5.sha256 ] || fail "no run.h5.sha256 beside run.h5"
sha256sum -c run.h5.sha256 >/dev/null 2>&1 || fail "sha256sum -c run.h5.sha256 fails"
[ ! -e run.h5.sha256.partial ] || fail "run.h5.sha256.partial left behind"

# Killed after step 250 with checkpoints every 100; the particles file then rewritten with the
# same values in other digits (2.1e-3 for 0.0021): the parsed config is the same, the file is not.
"$vibro" dem csv.yaml --out k.h5 --checkpoint-every 100 --test-stop-after-step 250 2>/dev/null
[ -s k.h5.ckpt ] || fail "killed run: no checkpoint"
cp grains.csv grains.orig
sed -i 's/,0.0021,/,2.1e-3,/' grains.csv
"$vibro" dem csv.yaml --out k.h5 --resume 2>resume.err
rc=$?
[ "$rc" -eq 2 ] || fail "resume after the particles file changed: exit $rc, expected 2"
grep -q "grains.csv' has changed since (particles_sha256" resume.err ||
  fail "resume refusal does not name the file: $(cat resume.err)"
cp grains.orig grains.csv
"$vibro" dem csv.yaml --out k.h5 --resume 2>resume2.err || fail "resume with the file restored: $(cat resume2.err)"
sha256sum -c k.h5.sha256 >/dev/null 2>&1 || fail "resumed run: sha256sum -c fails"

# A rheometer from a packing: the packing's CSV and sidecar pinned the same way.
cat >prep.yaml <<'EOF2'
scene:
  kind: rheometer
  count: 300
  vane: false
  lid: {model: none}
  save_packing: pack.csv
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.02},
            rest_time: 0.02, lid_settle_time: 0.03}
time: {dt: 1.0e-5, transient: 0.002, measure: 0.004, max_impact_velocity: 2.0}
output: {every: 1000, observe_every: 100}
EOF2
"$vibro" dem prep.yaml --out prep.h5 2>prep.err || fail "packing preparation: $(cat prep.err)"
sed 's/  save_packing: pack.csv/  packing: pack.csv/' prep.yaml >from.yaml
"$vibro" dem from.yaml --out from.h5 --checkpoint-every 100 --test-stop-after-step 450 2>/dev/null
[ -s from.h5.ckpt ] || fail "killed packing run: no checkpoint"
cp pack.csv pack.orig
# One digit of the last grain's row (the first character of its last field) changed.
/usr/bin/python3 - <<'PY'
lines = open("pack.csv").read().splitlines(True)
row = lines[-1].rstrip("\n").split(",")
row[-1] = ("9" if row[-1][0] != "9" else "8") + row[-1][1:]
lines[-1] = ",".join(row) + "\n"
open("pack.csv", "w").write("".join(lines))
PY
"$vibro" dem from.yaml --out from.h5 --resume 2>from.err
rc=$?
[ "$rc" -eq 2 ] || fail "resume after the packing changed: exit $rc, expected 2: $(cat from.err)"
grep -q "pack.csv' has changed since (packing_sha256" from.err ||
  fail "packing refusal does not name the file: $(cat from.err)"
cp pack.orig pack.csv
echo "# edited" >>pack.csv.geometry.yaml
"$vibro" dem from.yaml --out from.h5 --resume 2>side.err
rc=$?
[ "$rc" -eq 2 ] || fail "resume after the sidecar changed: exit $rc, expected 2: $(cat side.err)"
grep -q "pack.csv.geometry.yaml' has changed since (packing_sidecar_sha256" side.err ||
  fail "sidecar refusal does not name the file: $(cat side.err)"

# A packing prepared at another pressure (92 Pa, the default) is used with a warning naming both
# pressures (issue 25.7); at its own pressure there is none.
cp pack.orig pack.csv
sidecar=$(grep -v '^# edited' pack.csv.geometry.yaml)
printf '%s\n' "$sidecar" >pack.csv.geometry.yaml
"$vibro" dem from.yaml --out same_p.h5 2>same_p.err || fail "run at the packing's pressure: $(cat same_p.err)"
grep -q "prepared under a lid pressure" same_p.err && fail "warning at the packing's own pressure"
sed 's/  packing: pack.csv/  packing: pack.csv\n  pressure: 308/' from.yaml >from308.yaml
"$vibro" dem from308.yaml --out p308.h5 2>p308.err || fail "run at 308 Pa: $(cat p308.err)"
grep -q "was prepared under a lid pressure of 92 Pa, this run's scene.pressure is 308 Pa" p308.err ||
  fail "no pressure warning: $(cat p308.err)"

[ "$failures" -eq 0 ] && echo "input_digests_cli: all checks passed"
exit $((failures > 0))
