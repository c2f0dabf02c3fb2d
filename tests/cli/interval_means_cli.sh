#!/usr/bin/env bash
# Time means over every step (docs/statistics.md, "Interval means"): a shaken box driven at
# 1000 Hz and sampled every 100 steps of 1e-5 s sees the drive at one phase only.
#   every_step   /summary's K, K_container and wall power (drive and grains) equal the means of
#                the same run's every-step values (a run sampled every step; identical states),
#                and the samples of the run sampled every 100 steps do not (K_container and
#                the walls' power, which depend on the walls' velocity: the check can fail);
#   series       NAME_interval_mean at a sample is the mean of the every-step values of its
#                interval, the sample's step included; the samples NAME are unchanged, bit
#                for bit, by the sampling interval;
#   resume       killed between two samples (a checkpoint mid-interval) and resumed, the run's
#                file equals the uninterrupted run's (tests/cli/compare_h5.py).
# Usage: bash tests/cli/interval_means_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: interval_means_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
compare="/usr/bin/python3 $here/compare_h5.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
# fail: tests/cli/lib/expect_run.sh.
source "$here/lib/expect_run.sh"
if ! /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  echo "h5py not available to /usr/bin/python3: cannot check the runs" >&2
  exit 1
fi

# 200 grains in a cylinder shaken at 1000 Hz (Gamma = 2.5e-5 (2 pi 1000)^2 / 9.81 = 100): every
# 100th step is the same phase of the drive.
box() {  # OBSERVE_EVERY
  cat <<YAML
scene:
  kind: shaken_box
  count: 200
  insert: {radius: 0.018, zmin: 0.0, zmax: 0.05}
  settle_time: 0.05
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], moving: true}
    - {type: cylinder, radius: 0.02, moving: true}
time: {dt: 1.0e-5, duration: 0.06}
drive: {amplitude: 2.5e-5, frequency: 1000}
output: {every: 100000, observe_every: $1}
seed: 3
YAML
}
box 1 >every1.yaml
box 100 >every100.yaml
"$vibro" dem every1.yaml --out every1.h5 2>every1.err || fail "every-step run: $(cat every1.err)"
"$vibro" dem every100.yaml --out every100.h5 2>every100.err ||
  fail "sampled run: $(cat every100.err)"

/usr/bin/python3 - <<'PY' || fail "the interval means are not the every-step means"
import sys
import h5py
import numpy as np
a, b = h5py.File("every1.h5", "r"), h5py.File("every100.h5", "r")
problems = []
def series(f, name):
    g = f["observables"][name]
    return g["step"][:], g["value"][:]
# The states are the same (sampling changes no bit): the samples agree where both have them.
for name in ("granular_temperature", "wall_power", "contact_count"):
    sa, va = series(a, name)
    sb, vb = series(b, name)
    if not np.array_equal(va[np.isin(sa, sb)], vb):
        problems.append(f"{name}: the samples differ between the two runs")
# Each interval mean is the mean of its interval's every-step values (a box averages from t = 0;
# its first sample, at step 0, has no interval before it and is that step's value).
# Relative 1e-12: the every-step values are summed in another order for the interval.
for name, key in (("granular_temperature", "K"), ("granular_temperature_container", "K_container"),
                  ("wall_power", "wall_power_mean"), ("wall_power_grains", "wall_power_grains_mean")):
    sa, va = series(a, name)
    sb, vb = series(b, name + "_interval_mean")
    want = np.array([va[sa == 0][0]] + [va[(sa > s - 100) & (sa <= s)].mean() for s in sb[1:]])
    scale = np.abs(va).max()
    if not np.allclose(vb, want, rtol=1e-12, atol=1e-12 * scale):
        problems.append(f"{name}_interval_mean: not the means of the every-step values")
    summary = float(b["summary"].attrs[key])
    every_step = float(np.concatenate([va[sa == 0], va[sa > 0]]).mean())
    # The box's window is the whole run: step 0's value and every step after it.
    mean_intervals = float(np.mean(want))
    if abs(summary - mean_intervals) > 1e-12 * scale:
        problems.append(f"{key}: /summary {summary!r}, the interval means average {mean_intervals!r}")
    # The walls' velocity is the same at every sample (one phase), so the container-frame K
    # and the walls' power must differ from their time means (measured: +94 % and +264 %).
    samples = float(series(b, name)[1].mean())
    if name in ("granular_temperature_container", "wall_power") and \
            abs(samples - every_step) < 0.2 * abs(every_step):
        problems.append(f"{name}: the samples' mean {samples!r} is within 20 % of the every-step "
                        f"mean {every_step!r}: this drive does not test the phase")
print("\n".join(problems))
sys.exit(1 if problems else 0)
PY

# A checkpoint between two samples: killed at step 250, 50 steps into an interval.
"$vibro" dem every100.yaml --out resumed.h5 --checkpoint-every 250 --test-stop-after-step 250 \
  >/dev/null 2>kill.err
[ -f resumed.h5.ckpt ] || fail "no checkpoint after the kill: $(cat kill.err)"
"$vibro" dem every100.yaml --out resumed.h5 --checkpoint-every 250 --resume 2>resume.err ||
  fail "resume: $(cat resume.err)"
$compare every100.h5 resumed.h5 >compare.out 2>&1 ||
  fail "the resumed run differs from the uninterrupted one: $(head -5 compare.out)"

[ "$failures" -eq 0 ] && echo "interval_means_cli: all checks passed"
exit $((failures > 0))
