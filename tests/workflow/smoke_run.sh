#!/usr/bin/env bash
# The workflow's smoke scale end to end, as CI runs it: every figure (PNG, PDF, provenance
# sidecar), the claims table with a verdict for every claim, the report PDF; then a second
# invocation must find nothing to do. Runs in a copy of the source tree (next to the build) so
# the checkout's figures/, results/ and paper/ stay as they are. A few minutes on 2 cores.
# Usage: bash tests/workflow/smoke_run.sh PATH/TO/build/vibro
set -euo pipefail
vibro=$(readlink -f "$1")
build=$(dirname "$vibro")
root=$(cd "$(dirname "$0")/../.." && pwd)
work="$build/smoke-tree"
source "$root/tests/checkout_copy.sh"
checkout_copy "$root" "$work" "$build"
cd "$work"
fail() { echo "smoke_run: FAIL: $*" >&2; exit 1; }

# The committed figures (the quick scale's) must come out of a smoke run untouched.
find figures -type f | sort | xargs sha256sum > committed_figures.sha256
SECONDS=0
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -c2 all \
  >smoke.log 2>&1 || { tail -60 smoke.log; fail "snakemake all failed (log above)"; }
echo "smoke_run: workflow all in ${SECONDS} s"
grep -q "^plan: scale smoke, [0-9]* jobs" smoke.log || fail "the run printed no plan before it started"
grep "^plan:" smoke.log
sha256sum --quiet -c committed_figures.sha256 || fail "the smoke run changed the committed figures/"

for fig in fig1_K_map fig2_apparatus fig3_eta_gamma fig4_eta_min fig5_K_pressure fig6_wall_power \
           fig7_twoblock_mu fig8_twoblock_mumin fig9_twoblock_schematic one_particle_energy \
           crosscheck_lammps speed_vs_error; do
  for ext in png pdf json; do
    [ -s "results/smoke/figures/$fig.$ext" ] || fail "results/smoke/figures/$fig.$ext missing or empty"
  done
done
head -c 5 results/smoke/report/report.pdf | grep -q '%PDF-' || fail "results/smoke/report/report.pdf is not a PDF"

# The deposit: relative paths only, the packings in it, every manifest entry resolving (the
# rule runs deposit.py --check itself; rerun it here so a rule change cannot drop it).
SECONDS=0
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -c2 deposit \
  >deposit.log 2>&1 || { tail -40 deposit.log; fail "snakemake deposit failed"; }
/usr/bin/python3 workflow/scripts/deposit.py --check results/smoke/deposit || fail "deposit check"
ls results/smoke/deposit/dem/packings/*.csv >/dev/null || fail "no packing in the deposit"
echo "smoke_run: deposit in ${SECONDS} s"
# verify evaluates the tables that exist and runs no job.
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -c2 verify \
  >verify.log 2>&1 || { tail -40 verify.log; fail "snakemake verify failed"; }
grep -q "claims evaluated from the tables" verify.log || { cat verify.log; fail "verify printed no summary"; }

/usr/bin/python3 - <<'PY' || fail "claims table incomplete"
import pandas as pd, yaml
claims = [c["id"] for c in yaml.safe_load(open("reference/claims.yaml"))["claims"]]
t = pd.read_csv("results/smoke/verify/claims.csv")
missing = set(claims) - set(t["claim"])
assert not missing, f"claims without a verdict: {sorted(missing)}"
bad = set(t["verdict"]) - {"holds", "fails", "insufficient data"}
assert not bad, f"unknown verdicts {bad}"
dem = t[t["claim"].str.startswith("dem_")]
# At the smoke scale every DEM table exists: "table ... not produced" would mean a broken chain.
assert not dem["measured"].str.contains("not produced").any(), dem.to_string()
print(t[["claim", "verdict"]].to_string(index=False))
PY

# A DEM job killed after its first checkpoint leaves no RUN.h5; --rerun-incomplete resumes it
# and the result equals the uninterrupted run's.
run=results/smoke/dem/runs/vane/p92_s1/A58um_f150Hz.h5
cp "$run" ref.h5
rm -f "$run"
/usr/bin/snakemake -s workflow/Snakefile "$run" --configfile workflow/config/smoke.yaml -c1 \
  >kill.log 2>&1 &
sm=$!
for _ in $(seq 1 600); do [ -e "$run.ckpt" ] && break; sleep 0.2; done
[ -e "$run.ckpt" ] || fail "no checkpoint appeared"
# Only this test's vibro (a descendant of its Snakemake): every copy of the tree (other
# worktrees' smoke runs, the SLURM test's jobs, CI clones) runs the same relative command line,
# and a `pkill -f` on it killed a SLURM test job on the same machine (2026-12-15).
victims=$(ps -e -o pid=,ppid=,comm= | awk -v root="$sm" '
  { parent[$1] = $2; name[$1] = $3 }
  END { for (p in name) if (name[p] == "vibro") {
          q = p; while ((q in parent) && q != root && q > 1) q = parent[q]
          if (q == root) print p } }')
[ -n "$victims" ] || fail "no vibro under this test's Snakemake (pid $sm) to kill"
kill -9 $victims
wait $sm || true
[ ! -e "$run" ] || fail "a killed run left $run"
/usr/bin/snakemake -s workflow/Snakefile "$run" --configfile workflow/config/smoke.yaml -c1 \
  --rerun-incomplete >resume.log 2>&1 || { cat resume.log; fail "resume failed"; }
/usr/bin/python3 - "$run" <<'PY' || fail "the resumed run differs from the uninterrupted one"
import sys, h5py, numpy as np
a, b = h5py.File("ref.h5", "r"), h5py.File(sys.argv[1], "r")
for k in ("K", "eta", "mean_omega_deg_s", "lid_z_mean"):
    assert a["summary"].attrs[k] == b["summary"].attrs[k], k
assert np.array_equal(a["observables/vane_omega/value"][:], b["observables/vane_omega/value"][:])
PY
# The resumed file is new: what depends on it is redone once, then nothing is left to do.
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -c2 all \
  >after.log 2>&1 || { tail -40 after.log; fail "snakemake all after the resume failed"; }
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml -n all >again.log 2>&1 ||
  { cat again.log; fail "dry run after the run failed"; }
grep -q "Nothing to be done" again.log || { cat again.log; fail "a rerun with nothing changed would run jobs"; }
echo "smoke_run: OK"
