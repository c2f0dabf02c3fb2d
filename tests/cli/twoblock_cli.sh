#!/usr/bin/env bash
# `vibro twoblock`: exit codes, no output left behind on bad input, contract columns on a good run.
# Usage: bash tests/cli/twoblock_cli.sh PATH_TO_VIBRO
set -uo pipefail
vibro=${1:?usage: twoblock_cli.sh PATH_TO_VIBRO}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

good='model: {beta: 1, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive: {A: 0.037, F_P: 0.0123}
sweep: {f: [0.45, 0.83]}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-9'

# expect_bad NAME YAML_TEXT MESSAGE_FRAGMENT: exit 2, message names the key, no file written.
expect_bad() {
  local name=$1 text=$2 fragment=$3
  printf '%s\n' "$text" >"$work/$name.yaml"
  "$vibro" twoblock "$work/$name.yaml" --out "$work/$name.csv" >"$work/$name.log" 2>&1
  local rc=$?
  if [ $rc -ne 2 ]; then
    echo "FAIL $name: exit $rc, expected 2"; cat "$work/$name.log"; failures=$((failures + 1))
  elif ! grep -qF -- "$fragment" "$work/$name.log"; then
    echo "FAIL $name: message lacks '$fragment':"; cat "$work/$name.log"; failures=$((failures + 1))
  fi
  if ls "$work/$name".csv* >/dev/null 2>&1; then
    echo "FAIL $name: output file left behind"; failures=$((failures + 1))
  fi
}

sub() { printf '%s\n' "$good" | sed "$1"; }

expect_bad neg_k "$(sub 's/k1: 1,/k1: -1,/')" "model.k1"
expect_bad zero_k2 "$(sub 's/k2: 1,/k2: 0,/')" "model.k2"
expect_bad zero_gamma "$(sub 's/gamma: 5/gamma: 0/')" "model.gamma"
expect_bad neg_fp "$(sub 's/F_P: 0.0123/F_P: -0.0123/')" "drive.F_P"
expect_bad zero_f "$(sub 's/f: \[0.45, 0.83\]/f: [0.45, 0]/')" "sweep.f[1]"
expect_bad beta2 "$(sub 's/beta: 1,/beta: 2,/')" "model.beta"
expect_bad bad_spring "$(sub 's/beta: 1,/beta: 1, spring: rubber,/')" "model.spring"
expect_bad empty_sweep "$(sub 's/f: \[0.45, 0.83\]/f: []/')" "sweep.f"
expect_bad unknown_top "$(printf '%s\nextra_key: 3' "$good")" "extra_key"
expect_bad unknown_model "$(sub 's/mass: 1}/mass: 1, colour: red}/')" "model.colour"
expect_bad wrong_type "$(sub 's/gamma: 5/gamma: five/')" "model.gamma"
expect_bad wrong_periods "$(sub 's/measure_periods: 40/measure_periods: 2.5/')" "measure_periods"
expect_bad no_sweep "$(printf '%s\n' "$good" | grep -v '^sweep')" "sweep"
expect_bad bad_kind "$(sub 's/beta: 1,/kind: three_block, beta: 1,/')" "model.kind"

# A bad --out extension and a missing config file are input errors too.
printf '%s\n' "$good" >"$work/good.yaml"
"$vibro" twoblock "$work/good.yaml" --out "$work/out.txt" >/dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL: .txt output should exit 2"; failures=$((failures + 1)); }
[ -e "$work/out.txt" ] && { echo "FAIL: out.txt written"; failures=$((failures + 1)); }
"$vibro" twoblock "$work/missing.yaml" --out "$work/m.csv" >/dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL: missing config should exit 2"; failures=$((failures + 1)); }

# A good run: exit 0, the contract columns, one row per frequency, no temporary file left.
if ! "$vibro" twoblock "$work/good.yaml" --out "$work/good.csv" >"$work/good.log" 2>&1; then
  echo "FAIL good run:"; cat "$work/good.log"; failures=$((failures + 1))
else
  header=$(head -1 "$work/good.csv")
  for col in f Gamma mu mu_err regime converged; do
    echo ",$header," | grep -q ",$col," || { echo "FAIL: column $col missing in '$header'"; failures=$((failures + 1)); }
  done
  rows=$(($(wc -l <"$work/good.csv") - 1))
  [ "$rows" -eq 2 ] || { echo "FAIL: $rows rows, expected 2"; failures=$((failures + 1)); }
  ls "$work"/good.csv.tmp* >/dev/null 2>&1 && { echo "FAIL: temporary file left"; failures=$((failures + 1)); }
fi

# --mu-min: the contract columns.
mm='model: {beta: 1.5}
drive: {A: [0.001, 0.1], F_P: 0.1}
sweep: {f: {min: 0.05, max: 0.5, n: 8, log: true}}
tolerance: 1.0e-8'
printf '%s\n' "$mm" >"$work/mm.yaml"
if "$vibro" twoblock "$work/mm.yaml" --mu-min --out "$work/mm.csv" >"$work/mm.log" 2>&1; then
  header=$(head -1 "$work/mm.csv")
  for col in A F_P f_min Gamma_min mu_min mu_err regime; do
    echo ",$header," | grep -q ",$col," || { echo "FAIL: mu-min column $col missing"; failures=$((failures + 1)); }
  done
else
  echo "FAIL mu-min run:"; cat "$work/mm.log"; failures=$((failures + 1))
fi

# one_particle model from the CLI.
op='model: {kind: one_particle, beta: 1, gamma0: [1, 4]}
drive: {A: 0.01}
sweep: {f: [0.1, 0.3]}'
printf '%s\n' "$op" >"$work/op.yaml"
if "$vibro" twoblock "$work/op.yaml" --out "$work/op.csv" >"$work/op.log" 2>&1; then
  head -1 "$work/op.csv" | grep -q "energy" || { echo "FAIL: one_particle has no energy column"; failures=$((failures + 1)); }
else
  echo "FAIL one_particle run:"; cat "$work/op.log"; failures=$((failures + 1))
fi

[ $failures -eq 0 ] && echo "twoblock_cli: all checks passed"
exit $failures
