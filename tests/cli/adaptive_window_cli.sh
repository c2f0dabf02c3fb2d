#!/usr/bin/env bash
# time.adaptive in the run loop (docs/statistics.md, "Adaptive windows"; issue 21, item 2):
#   targets_reached  a shaken box (K) and a reduced rheometer (K and omega) stop before their cap
#                    at a check step; /summary's adaptive keys equal what lib/adaptive_window.py
#                    computes from the run's own stored series, and its window means are those
#                    of the series over [t0, t_stop];
#   cap              a target the run cannot reach runs to the cap and says "cap";
#   resume           killed before its stop, and killed at its stopping step (the checkpoint
#                    written there), a resumed run stops at the same step with the same bits as
#                    the uninterrupted one (tests/cli/compare_h5.py);
#   refusals         bad time.adaptive values exit 2 naming the key, writing nothing;
#   fixed_window     a run without time.adaptive has none of its keys.
# Usage: bash tests/cli/adaptive_window_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: adaptive_window_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
scripts=$(cd "$here/../../workflow/scripts" && pwd)
compare="/usr/bin/python3 $here/compare_h5.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
# fail and run: tests/cli/lib/expect_run.sh.
RUN_FRESH_OUT=1
source "$here/lib/expect_run.sh"
if ! /usr/bin/python3 -c 'import h5py, pymbar' 2>/dev/null; then
  echo "h5py or pymbar not available to /usr/bin/python3: cannot check the runs" >&2
  exit 1
fi

# 200 grains shaken at Gamma 2.5; K reaches 5 % at 0.85 s (check 16 of 29).
cat >box.yaml <<'YAML'
scene:
  kind: shaken_box
  count: 200
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.05}
  settle_time: 0.1
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time:
  dt: 1.0e-5
  adaptive: {targets: {K: 0.05}, min_time: 0.1, check_every: 0.05, cap: 1.5}
drive: {amplitude: 2.5e-4, frequency: 50}
output: {every: 1000, observe_every: 20}
seed: 5
YAML
# The reduced rheometer of checkpoint_cli.sh (vane and lid); K and omega stop it at 0.1 s.
cat >rheo.yaml <<'YAML'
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
time:
  dt: 1.0e-5
  adaptive: {targets: {K: 0.05, omega: 0.5}, min_time: 0.05, check_every: 0.025, cap: 0.5,
             min_n_eff: 20}
output: {every: 10000, observe_every: 50}
YAML

# check_run RUN.h5 EXPECTED_STOPPED_BY: the summary against the rule applied by the workflow's
# lib/adaptive_window.py to the run's own /observables (the rule's parameters from /parameters).
check_run() {
  (cd "$scripts" && /usr/bin/python3 - "$tmp/$1" "$2") <<'PY'
import math, sys
import numpy as np
from lib.adaptive_window import Rule, apply_rule, check_times
from lib.runfile import read_observable, read_parameters, read_summary
path, expected = sys.argv[1], sys.argv[2]
s, par = read_summary(path), read_parameters(path)
problems = []
def close(name, got, want, rel=1e-10):
    if not (abs(got - want) <= rel * abs(want)):
        problems.append(f"{name}: {got!r} in /summary, {want!r} from the stored series")
assert "time.transient" not in par and "time.measure" not in par, "fixed window in /parameters"
a = {k[len("time.adaptive."):]: v for k, v in par.items() if k.startswith("time.adaptive.")}
# The engine averages each quantity's interval means (NAME_interval_mean).
series = {"K": ("granular_temperature_interval_mean", "K"),
          "omega": ("vane_omega_interval_mean", "mean_omega_deg_s")}
targets = tuple((q, a[f"targets.{q}"]) for q in series if f"targets.{q}" in a)
rule = Rule(min_time=a["min_time"], check_every=a["check_every"], cap=a["cap"],
            min_n_eff=a["min_n_eff"], targets=targets,
            max_transient_fraction=a["max_transient_fraction"])
data = {q: read_observable(path, series[q][0]) for q, _ in targets}
final, checks = apply_rule(rule, data)
stopped_by = s["adaptive_stopped_by"]
stopped_by = stopped_by.decode() if isinstance(stopped_by, bytes) else stopped_by
if stopped_by != expected or stopped_by != ("cap" if final.at_cap else "targets"):
    problems.append(f"stopped by {stopped_by}, expected {expected}; the rule: {final.at_cap}")
dt = float(par["time.dt"])
# The stop is a check step (the nearest step of a check time), the cap's or an earlier one.
steps = [round(t / dt) for t in check_times(rule)]
if int(s["steps"]) not in steps:
    problems.append(f"stopped at step {s['steps']}, not a check step {steps}")
if (expected == "cap") != (int(s["steps"]) == round(rule.cap / dt)):
    problems.append(f"stopped at step {s['steps']}, the cap's is {round(rule.cap / dt)}")
close("adaptive_stop_time_s", s["adaptive_stop_time_s"], final.t_check, 1e-12)
close("time_s", s["time_s"], final.t_check, 1e-12)
if s["adaptive_t0_s"] != final.t0_s:
    problems.append(f"t0 {s['adaptive_t0_s']} in /summary, {final.t0_s} from the series")
if s["adaptive_checks"] != len(checks):
    problems.append(f"{s['adaptive_checks']} checks in /summary, {len(checks)} from the series")
for q in final.quantities:
    close(f"adaptive_{q.name}_mean", s[f"adaptive_{q.name}_mean"], q.window.mean)
    close(f"adaptive_{q.name}_stderr", s[f"adaptive_{q.name}_stderr"], q.window.stderr)
    close(f"adaptive_{q.name}_rel_err", s[f"adaptive_{q.name}_rel_err"], q.rel_err)
    close(f"adaptive_{q.name}_n_eff", s[f"adaptive_{q.name}_n_eff"], q.window.n_eff)
    # The window's summary mean (K, mean_omega_deg_s) is the series' over [t0, t_stop].
    t, v = data[q.name]
    keep = (t >= final.t0_s - 1e-9 * dt) & (t <= final.t_check + 1e-9 * dt)
    close(series[q.name][1], s[series[q.name][1]], float(np.mean(v[keep])), 1e-12)
if "measure_samples" in s and s["measure_samples"] != keep.sum():
    problems.append(f"measure_samples {s['measure_samples']}, the window has {keep.sum()}")
if problems:
    print("\n".join(problems))
sys.exit(1 if problems else 0)
PY
}

# --- targets_reached ------------------------------------------------------------------------------
"$vibro" dem box.yaml --out box.h5 2>box.err || fail "box run: $(cat box.err)"
grep -q "adaptive window: stopped by the targets at t = 0.85 s" box.err ||
  fail "box run: no stop line at 0.85 s: $(cat box.err)"
check_run box.h5 targets || fail "box run: /summary differs from the rule on its series"
"$vibro" dem rheo.yaml --out rheo.h5 2>rheo.err || fail "rheometer run: $(cat rheo.err)"
[ "$(grep -c "adaptive window: stopped by the targets" rheo.err)" -eq 1 ] ||
  fail "rheometer run: not one stop line: $(cat rheo.err)"
grep -q "adaptive window \[t0, t_stop\]" rheo.err || fail "rheometer run: no window line"
check_run rheo.h5 targets || fail "rheometer run: /summary differs from the rule on its series"
# The check must be able to fail: another run's series give another answer.
sed 's/^seed: 5/seed: 6/' box.yaml >seed6.yaml
"$vibro" dem seed6.yaml --out seed6.h5 2>/dev/null || fail "seed 6 run"
cp box.h5 swapped.h5
/usr/bin/python3 - <<'PY' || fail "could not swap the series"
import h5py
with h5py.File("seed6.h5", "r") as a, h5py.File("swapped.h5", "r+") as b:
    k = b["observables/granular_temperature_interval_mean/value"]
    k[...] = a["observables/granular_temperature_interval_mean/value"][:k.shape[0]]
PY
check_run swapped.h5 targets >/dev/null && fail "check_run found no difference with another run's series"

# --- cap ------------------------------------------------------------------------------------------
sed 's/targets: {K: 0.05}/targets: {K: 0.001}/; s/cap: 1.5/cap: 0.4/' box.yaml >cap.yaml
"$vibro" dem cap.yaml --out cap.h5 2>cap.err || fail "cap run: $(cat cap.err)"
grep -q "adaptive window: stopped by the cap at t = 0.4 s.*not reached" cap.err ||
  fail "cap run: no cap line: $(cat cap.err)"
check_run cap.h5 cap || fail "cap run: /summary differs from the rule on its series"

# --- resume ---------------------------------------------------------------------------------------
# Killed at step 50000 (checkpoints every 20000), and killed at its stopping step 85000 (the
# checkpoint written at the stop, as one killed while its file is written).
"$vibro" dem box.yaml --out run.h5 --checkpoint-every 20000 --test-stop-after-step 50000 2>/dev/null
rc=$?
[ "$rc" -eq 137 ] || fail "resume: the hooked kill at 50000 exited $rc, expected 137"
"$vibro" dem box.yaml --out run.h5 --resume 2>resume.err || fail "resume: $(cat resume.err)"
grep -q "stopped by the targets at t = 0.85 s" resume.err || fail "resume: no stop line"
$compare box.h5 run.h5 || fail "resume: killed at 50000 and resumed, the run differs"
rm -f run.h5
"$vibro" dem box.yaml --out run.h5 --checkpoint-every 30000 --test-stop-after-step 85000 2>/dev/null
rc=$?
[ "$rc" -eq 137 ] || fail "resume: the hooked kill at the stop exited $rc, expected 137"
[ -s run.h5.ckpt ] && [ ! -e run.h5 ] || fail "resume: killed at the stop, no checkpoint (or a file)"
"$vibro" dem box.yaml --out run.h5 --resume 2>resume_stop.err || fail "resume at the stop: $(cat resume_stop.err)"
grep -q "stopped by the targets at t = 0.85 s" resume_stop.err || fail "resume at the stop: no stop line"
$compare box.h5 run.h5 || fail "resume: killed at its stopping step and resumed, the run differs"
/usr/bin/python3 - <<'PY' || fail "resume: provenance"
import h5py
with h5py.File("run.h5", "r") as f:
    assert f["provenance"].attrs["resumed_from_step"] == 85000, f["provenance"].attrs["resumed_from_step"]
PY
# The rheometer (vane, lid, its preparation repeated on the resume).
"$vibro" dem rheo.yaml --out rrun.h5 --checkpoint-every 2000 --test-stop-after-step 7000 2>/dev/null
rc=$?
[ "$rc" -eq 137 ] || fail "rheometer resume: the hooked kill exited $rc, expected 137"
"$vibro" dem rheo.yaml --out rrun.h5 --resume 2>/dev/null || fail "rheometer resume"
$compare rheo.h5 rrun.h5 || fail "rheometer resume: the resumed run differs"

# --- refusals -------------------------------------------------------------------------------------
# refuse NAME KEY SED: box.yaml edited by SED exits 2 naming KEY.
refuse() {
  sed "$3" box.yaml >"$1.yaml"
  run "$1" 2 "$2" out.h5 out.h5.ckpt -- "$vibro" dem "$1.yaml" --out out.h5
}
refuse min_time_zero "config key 'time.adaptive.min_time': is 0" 's/min_time: 0.1/min_time: 0/'
refuse check_every_negative "config key 'time.adaptive.check_every': is -1" 's/check_every: 0.05/check_every: -1/'
refuse cap_below_min_time "config key 'time.adaptive.cap': is 0.05 s, expected at least time.adaptive.min_time" 's/cap: 1.5/cap: 0.05/'
refuse fraction_above_one "config key 'time.adaptive.max_transient_fraction': is 2" 's/cap: 1.5/cap: 1.5, max_transient_fraction: 2/'
refuse n_eff_negative "config key 'time.adaptive.min_n_eff': is -1" 's/cap: 1.5/cap: 1.5, min_n_eff: -1/'
refuse unknown_target "config key 'time.adaptive.targets.eta' is not a known key" 's/targets: {K: 0.05}/targets: {eta: 0.05}/'
refuse zero_target "config key 'time.adaptive.targets.K': is 0" 's/targets: {K: 0.05}/targets: {K: 0}/'
refuse omega_without_vane "config key 'time.adaptive.targets': has only omega" 's/targets: {K: 0.05}/targets: {omega: 0.1}/'
refuse unknown_key "config key 'time.adaptive.min_neff' is not a known key" 's/cap: 1.5/cap: 1.5, min_neff: 50/'
refuse not_a_map "'time.adaptive' is 'yes', expected a map" 's/adaptive: {.*}/adaptive: yes/'
refuse steps_beside "config key 'time.steps': is given together with time.adaptive" 's/dt: 1.0e-5/dt: 1.0e-5\n  steps: 100/'
sed 's/  dt: 1.0e-5/  dt: 1.0e-5\n  transient: 0.1/' rheo.yaml >transient_beside.yaml
run transient_beside 2 "config key 'time.transient': is given together with time.adaptive" out.h5 -- \
  "$vibro" dem transient_beside.yaml --out out.h5

# --- fixed_window ---------------------------------------------------------------------------------
sed 's/  adaptive: .*/  duration: 0.1/' box.yaml >fixed.yaml
"$vibro" dem fixed.yaml --out fixed.h5 2>fixed.err || fail "fixed run: $(cat fixed.err)"
grep -q "adaptive window" fixed.err && fail "fixed run: an adaptive line on stderr"
/usr/bin/python3 - <<'PY' || fail "fixed run: adaptive keys"
import h5py
with h5py.File("fixed.h5", "r") as f:
    bad = [k for k in f["summary"].attrs if k.startswith("adaptive")]
    bad += [k for k in f["parameters"].attrs if k.startswith("time.adaptive")]
    assert not bad, bad
    assert f["summary"].attrs["steps"] == 10000
PY

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "adaptive window CLI: all passed"
