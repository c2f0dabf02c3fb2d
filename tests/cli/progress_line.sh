#!/usr/bin/env bash
# `vibro dem` shows a live progress line (step, simulated time, steps/s, ETA) only when stderr is
# a terminal; piped (a job's log), a progress line every 60 s of wall time (--progress-every S:
# every S; 0: none) before the final summary, so a run shorter than a minute prints just that.
set -euo pipefail
vibro=$(realpath "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/run.yaml" <<'YAML'
scene:
  kind: particles
  particles:
    - {x: [0, 0, 0.01], v: [0, 0, -0.1]}
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
time: {dt: 1.0e-6, steps: 400000}
gravity: [0, 0, -9.81]
output: {every: 400000, observe_every: 10000, trajectory: false}
YAML
# Piped, shorter than a minute, and with --progress-every 0: exactly one line, the summary.
for every in "" "--progress-every 0"; do
  # shellcheck disable=SC2086  # the option's two words
  "$vibro" dem "$dir/run.yaml" --out "$dir/piped.h5" $every 2> "$dir/piped.err"
  lines=$(wc -l < "$dir/piped.err")
  [ "$lines" -eq 1 ] || { echo "piped stderr has $lines lines:"; cat "$dir/piped.err"; exit 1; }
  grep -q "^vibro dem: particles" "$dir/piped.err" || { cat "$dir/piped.err"; exit 1; }
  grep -q "ETA" "$dir/piped.err" && { echo "progress line on a pipe"; exit 1; }
  rm "$dir/piped.h5"
done
# On a terminal (script(1) gives the command a pseudo-terminal): progress with ETA, then summary.
if command -v script > /dev/null; then
  script -qec "'$vibro' dem '$dir/run.yaml' --out '$dir/tty.h5'" /dev/null > "$dir/tty.out" 2>&1
  grep -q "step .*/400000 .*t = .* s .*steps/s .*ETA" "$dir/tty.out" ||
    { echo "no progress line on a terminal:"; cat -v "$dir/tty.out"; exit 1; }
  grep -q "vibro dem: particles" "$dir/tty.out" || { echo "no summary on a terminal"; exit 1; }
fi
# In a log (--progress-every): full lines "vibro dem: step K of N (P %), t = T s, R steps/s,
# about L s left", K rising and below N, P = 100 K / N, T = K dt; the summary is the last line.
check_log() {  # FILE FIRST_STEP [RATE]: the progress lines of FILE, all after step FIRST_STEP;
  # prints their median rate; with RATE, each line's rate within 3x of it (a resumed run's rate
  # counts its own steps only: counting the ones before it would inflate its first lines' rate
  # by (K - 200000) / K, over 10x at its first line; 3x leaves room for the machine's drift)
  /usr/bin/python3 - "$1" "$2" "${3:-0}" <<'PY'
import re, statistics, sys
lines = open(sys.argv[1]).read().splitlines()
pat = re.compile(r"vibro dem: step (\d+) of 400000 \(([0-9.]+) %\), t = ([0-9.e+-]+) s, "
                 r"([0-9.e+-]+) steps/s, about ([0-9.e+-]+) s left$")
prog = [pat.match(x) for x in lines[:-1]]
assert all(prog), f"not progress lines: {[x for x, m in zip(lines, prog) if not m]}"
assert len(prog) >= 2, f"{len(prog)} progress lines"     # ~0.4 s of steps at 0.02 s
steps = [int(m.group(1)) for m in prog]
assert steps == sorted(set(steps)) and steps[0] > int(sys.argv[2]) and steps[-1] < 400000, steps
for m, k in zip(prog, steps):
    assert abs(float(m.group(2)) - 100 * k / 400000) <= 0.05, m.group(0)
    assert abs(float(m.group(3)) - k * 1e-6) <= 1e-9 * k, m.group(0)   # 6 digits of t = K dt
    assert float(m.group(4)) > 0, m.group(0)
assert lines[-1].startswith("vibro dem: particles"), lines[-1]
rates = [float(m.group(4)) for m in prog]
ref = float(sys.argv[3])
assert ref == 0 or all(ref / 3 < r < 3 * ref for r in rates), (ref, rates)
print(statistics.median(rates))
PY
}
"$vibro" dem "$dir/run.yaml" --out "$dir/log.h5" --progress-every 0.02 2> "$dir/log.err"
rate=$(check_log "$dir/log.err" 0) || { cat "$dir/log.err"; exit 1; }
# Resumed (killed after step 200000, checkpointed every 100000): the lines count from there.
{ "$vibro" dem "$dir/run.yaml" --out "$dir/res.h5" --checkpoint-every 100000 \
  --test-stop-after-step 200000; } 2> /dev/null && { echo "the killed run exited 0"; exit 1; }
"$vibro" dem "$dir/run.yaml" --out "$dir/res.h5" --resume --progress-every 0.02 2> "$dir/res.err"
check_log "$dir/res.err" 200000 "$rate" > /dev/null || { cat "$dir/res.err"; exit 1; }
# The preparation in a log: a line "vibro dem: preparing: PHASE P %" every interval, P rising;
# none within the default minute.
cat > "$dir/box.yaml" <<'YAML'
scene:
  kind: shaken_box
  count: 600
  radius: 0.002
  density: 8057
  insert: {center: [0, 0], radius: 0.03, zmin: 0.01, zmax: 0.08}
  settle_time: 0.3
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, axis: z, radius: 0.035, zmin: 0.0, zmax: 0.2, moving: true}
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5}
time: {dt: 1.0e-5, duration: 0.001}
gravity: [0, 0, -9.81]
drive: {amplitude: 5.8e-5, frequency: 100}
output: {every: 100000, observe_every: 100, trajectory: false}
YAML
"$vibro" dem "$dir/box.yaml" --out "$dir/box.h5" --progress-every 0.02 2> "$dir/box.err"
/usr/bin/python3 - "$dir/box.err" <<'PY' || { cat "$dir/box.err"; exit 1; }
import re, sys
prep = [re.match(r"vibro dem: preparing: settling ([0-9.]+) %$", x)
        for x in open(sys.argv[1]).read().splitlines() if "preparing" in x]
assert all(prep) and len(prep) >= 2, prep          # 0.15-0.3 s of settling at 0.02 s
share = [float(m.group(1)) for m in prep]
assert share == sorted(share) and 0 < share[0] and share[-1] <= 100, share
PY
"$vibro" dem "$dir/box.yaml" --out "$dir/box2.h5" 2> "$dir/box2.err"
grep -q "preparing" "$dir/box2.err" && { echo "preparation lines by default"; exit 1; }
# A negative interval is refused, naming the option, and nothing is written.
for bad in -1 -0.5; do
  set +e
  "$vibro" dem "$dir/run.yaml" --out "$dir/bad.h5" --progress-every "$bad" 2> "$dir/bad.err"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] && grep -q -- "--progress-every" "$dir/bad.err" && [ ! -e "$dir/bad.h5" ] ||
    { echo "--progress-every $bad: exit $rc"; cat "$dir/bad.err"; exit 1; }
done
echo "progress line: ok"
