#!/usr/bin/env bash
# The convergence study's chain at CI size (workflow target `convergence`, smoke config: the
# reduced apparatus, one drive point, windows of 0.03 + 0.06 s): packings of both preparations
# record their solid fraction, every run and table is made, the answers table has a row per
# variant and quantity, the figure and its sidecar exist, and a second invocation finds nothing
# to do. Runs in a copy of the source tree next to the build, so the checkout stays as it is.
# Usage: bash tests/cli/convergence_smoke.sh PATH/TO/build/vibro
set -euo pipefail
vibro=$(readlink -f "$1")
build=$(dirname "$vibro")
root=$(cd "$(dirname "$0")/../.." && pwd)
work="$build/convergence-tree"
source "$root/tests/checkout_copy.sh"
checkout_copy "$root" "$work" "$build"
cd "$work"
fail() { echo "convergence_smoke: FAIL: $*" >&2; exit 1; }
SECONDS=0
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -c2 convergence \
  >conv.log 2>&1 || { tail -60 conv.log; fail "snakemake convergence failed (log above)"; }
echo "convergence_smoke: target in ${SECONDS} s"
for ext in png pdf json; do [ -s "results/smoke/figures/convergence.$ext" ] || fail "results/smoke/figures/convergence.$ext"; done
/usr/bin/python3 - <<'PY' || fail "tables incomplete"
import pandas as pd, yaml
d = "results/smoke/convergence"
for prep in ("loose", "compacted"):
    side = yaml.safe_load(open(f"{d}/packings/{prep}_vane.csv.geometry.yaml"))
    phi = side["packing"]["solid_fraction"]
    assert 0.3 < phi < 0.75, (prep, phi)   # a packing of spheres, not an empty or overfull box
    print(f"{prep}: solid fraction {phi:.4f}")
t = pd.read_csv(f"{d}/table.csv")
assert len(t) == 2 * (3 + 2), len(t)        # 2 preparations x (vane: K, Omega, lid; novane: K, lid)
assert t["value_seed"].notna().all() and t["solid_fraction"].notna().all(), t.to_string()
a = pd.read_csv(f"{d}/answers.csv")
assert set(a["quantity"]) == {"K", "omega_deg_s", "lid_z"} and len(a) == 5, a.to_string()
assert a["preparations_compared"].isin(["loose vs compacted", "compacted vs loose"]).all()
s = pd.read_csv(f"{d}/running_means.csv")
assert set(s["kind"]) == {"running", "window"}
print(a.to_string(index=False))
PY
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -n convergence \
  >again.log 2>&1 || { cat again.log; fail "dry run failed"; }
grep -q "Nothing to be done" again.log || { cat again.log; fail "a rerun would run jobs"; }
echo "convergence_smoke: OK"
