#!/usr/bin/env bash
# `vibro dem` shows a live progress line (step, simulated time, steps/s, ETA) only when stderr is
# a terminal; piped, it prints just the final summary.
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
# Piped: exactly one line, the summary.
"$vibro" dem "$dir/run.yaml" --out "$dir/piped.h5" 2> "$dir/piped.err"
lines=$(wc -l < "$dir/piped.err")
[ "$lines" -eq 1 ] || { echo "piped stderr has $lines lines:"; cat "$dir/piped.err"; exit 1; }
grep -q "^vibro dem: particles" "$dir/piped.err" || { cat "$dir/piped.err"; exit 1; }
grep -q "ETA" "$dir/piped.err" && { echo "progress line on a pipe"; exit 1; }
# On a terminal (script(1) gives the command a pseudo-terminal): progress with ETA, then summary.
if command -v script > /dev/null; then
  script -qec "'$vibro' dem '$dir/run.yaml' --out '$dir/tty.h5'" /dev/null > "$dir/tty.out" 2>&1
  grep -q "step .*/400000 .*t = .* s .*steps/s .*ETA" "$dir/tty.out" ||
    { echo "no progress line on a terminal:"; cat -v "$dir/tty.out"; exit 1; }
  grep -q "vibro dem: particles" "$dir/tty.out" || { echo "no summary on a terminal"; exit 1; }
fi
echo "progress line: ok"
