#!/usr/bin/env bash
# SLURM for real: a private single-node cluster on this machine (MariaDB for the accounting,
# slurmdbd, slurmctld, slurmd, munge; every config, socket, database and log in a temporary
# folder; as root), the smoke scale of the workflow submitted through
# `--profile workflow/profiles/slurm`, then:
#   - sacct lists every submitted job with the account, partition, CPUs, memory and time limit
#     the rule declares (dem_run, dem_pack, ...);
#   - a DEM job cancelled with scancel after its first checkpoint leaves no RUN.h5, and
#     rerunning the workflow resumes it to the bits of the uninterrupted run.
# Installs Debian's slurm-wlm, slurmdbd, munge and mariadb-server when missing.
# Usage: bash tests/slurm/slurm_smoke.sh PATH/TO/build/vibro     (ctest label `slurm`)
set -euo pipefail
vibro=$(readlink -f "$1")
build=$(dirname "$vibro")
root=$(cd "$(dirname "$0")/../.." && pwd)
fail() { echo "slurm_smoke: FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (it starts slurmctld, slurmd, munged and mysqld)"
SECONDS=0

packages=(slurm-wlm slurmdbd munge mariadb-server)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "slurm_smoke: installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >/dev/null || fail "apt-get install ${missing[*]}"
fi

T=$(mktemp -d /tmp/vibro-slurm.XXXXXX)
pids=()
cleanup() {
  if [ -n "${smpid:-}" ]; then kill "$smpid" 2>/dev/null || true; fi
  scancel --user="${USER:-root}" 2>/dev/null && sleep 2 || true   # job steps go with their jobs
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  sleep 1
  for pid in "${pids[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  [ -n "${KEEP_SLURM_TMP:-}" ] || rm -rf "$T"
}
trap cleanup EXIT
free_port() { /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
wait_for() {  # wait_for TRIES WHAT COMMAND...: retry COMMAND (10 s each) once a second
  local n=$1 what=$2; shift 2
  for _ in $(seq 1 "$n"); do timeout 10 "$@" >"$T/log/wait.out" 2>&1 && return 0; sleep 1; done
  cat "$T/log/wait.out" >&2
  fail "$what did not come up (logs in $T; KEEP_SLURM_TMP=1 keeps them)"
}
host=$(hostname -s)
db_port=$(free_port); dbd_port=$(free_port); ctld_port=$(free_port); slurmd_port=$(free_port)
mkdir -p "$T"/{db,state,spool,log,run}

# munge: a private key, on munge's standard socket (sacctmgr and srun use that one whatever
# AuthInfo says), which must be free: this test does not share a machine's own munged.
sock=/run/munge/munge.socket.2
[ ! -S "$sock" ] || fail "$sock exists: a munged runs here already; stop it for this test"
mkdir -p /run/munge
dd if=/dev/urandom of="$T/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge.key"
munged --force --key-file="$T/munge.key" --socket="$sock" \
  --pid-file="$T/run/munged.pid" --log-file="$T/log/munged.log" --seed-file="$T/run/munge.seed"
pids+=("$(cat "$T/run/munged.pid")")

# MariaDB for slurmdbd, on a free local port.
mariadb-install-db --datadir="$T/db" --user=root --auth-root-authentication-method=socket \
  >"$T/log/mysql_install.log" 2>&1 || { cat "$T/log/mysql_install.log"; fail "mariadb-install-db"; }
mariadbd --no-defaults --datadir="$T/db" --socket="$T/run/mysql.sock" --port="$db_port" \
  --bind-address=127.0.0.1 --user=root --pid-file="$T/run/mysql.pid" \
  --log-error="$T/log/mysql.log" &
pids+=($!)
wait_for 60 mariadb mariadb --socket="$T/run/mysql.sock" -e "select 1"
mariadb --socket="$T/run/mysql.sock" -e "CREATE USER 'slurm'@'127.0.0.1' IDENTIFIED BY 'vibro';
  GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1'; FLUSH PRIVILEGES;"

cat >"$T/slurm.conf" <<EOF
ClusterName=vibrotest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$sock
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/linux
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=$dbd_port
AccountingStorageEnforce=associations
NodeName=$host CPUs=$(nproc) RealMemory=8000 State=UNKNOWN
PartitionName=vibro Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
cat >"$T/slurmdbd.conf" <<EOF
AuthType=auth/munge
AuthInfo=socket=$sock
DbdHost=localhost
DbdPort=$dbd_port
SlurmUser=root
LogFile=$T/log/slurmdbd.log
PidFile=$T/run/slurmdbd.pid
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$db_port
StorageUser=slurm
StoragePass=vibro
StorageLoc=slurm_acct_db
EOF
chmod 600 "$T/slurmdbd.conf"
export SLURM_CONF=$T/slurm.conf   # slurmdbd reads slurmdbd.conf from the same folder
export USER=${USER:-root}

slurmdbd -D >"$T/log/slurmdbd.out" 2>&1 &
pids+=($!)
wait_for 20 slurmdbd sacctmgr -n list cluster
sacctmgr -i add cluster vibrotest >/dev/null
sacctmgr -i add account vibroacct Description=vibro Organization=vibro >/dev/null
sacctmgr -i add user "$USER" account=vibroacct >/dev/null
slurmctld -D >"$T/log/slurmctld.out" 2>&1 &
pids+=($!)
wait_for 60 slurmctld scontrol ping
slurmd -D >"$T/log/slurmd.out" 2>&1 &
pids+=($!)
wait_for 60 "slurmd (node idle)" bash -c "sinfo -h -N -o %T | grep -q idle"
echo "slurm_smoke: cluster up in ${SECONDS} s (node $host, $(nproc) CPUs, partition vibro)"

# The workflow in a copy of the checkout (as workflow_smoke does), through the profile.
work="$build/slurm-tree"
rm -rf "$work"; mkdir -p "$work"
(cd "$root" && git ls-files -z --cached --others --exclude-standard) |
  (cd "$root" && tar --null -T - -cf - 2>/dev/null) | tar -xf - -C "$work"
ln -s "$build" "$work/build"
cd "$work"
sm=(/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml
    --profile workflow/profiles/slurm)

# Without an account and partition the profile stops before submitting anything.
if env -u VIBRO_SLURM_ACCOUNT -u VIBRO_SLURM_PARTITION "${sm[@]}" all >noacct.log 2>&1; then
  fail "a run without VIBRO_SLURM_ACCOUNT / VIBRO_SLURM_PARTITION did not stop"
fi
grep -q "VIBRO_SLURM_ACCOUNT and VIBRO_SLURM_PARTITION not set" noacct.log || { cat noacct.log; fail "no clear error"; }
[ -z "$(squeue -h)" ] || fail "a job was submitted without an account"

export VIBRO_SLURM_ACCOUNT=vibroacct VIBRO_SLURM_PARTITION=vibro
t0=$SECONDS
"${sm[@]}" all --retries 0 >all.log 2>&1 &
smpid=$!
wait $smpid || { tail -60 all.log; fail "snakemake all through SLURM failed"; }
smpid=""
echo "slurm_smoke: smoke scale through SLURM in $((SECONDS - t0)) s"

# Every submitted job, with what the rule asked for: the rule from Snakemake's per-rule log folder.
sacct -X -n -P -a --format=JobID,Account,Partition,AllocCPUS,ReqMem,Timelimit,State >sacct.txt
/usr/bin/python3 - <<'PY' || fail "sacct does not show the rules' resources"
import glob, os, re, sys
sys.path.insert(0, "workflow/scripts")
import yaml
from dem_points import all_points
cfg = yaml.safe_load(open("workflow/config/smoke.yaml"))
rule_of = {os.path.basename(p)[:-4]: os.path.basename(os.path.dirname(p))[5:]
           for p in glob.glob(".snakemake/slurm_logs/rule_*/*.log")}
rows = [ln.split("|") for ln in open("sacct.txt").read().splitlines() if ln]
assert rows, "sacct lists no job"
t = cfg["dem"]["time"]
steps = (t["transient"] + t["measure"]) / t["dt"]
want = {"dem_run": (cfg["dem"]["threads"], "1000M", int(10 + 2 * steps / 2000.0 / 60)),
        "dem_pack": (cfg["dem"]["threads"], "1000M", 30)}
seen = {}
print(f"{'JobID':>6} {'rule':<18} {'Account':<10} {'Partition':<9} CPUs ReqMem Timelimit State")
for jobid, account, part, cpus, mem, limit, state in rows:
    rule = rule_of.get(jobid, "?")
    print(f"{jobid:>6} {rule:<18} {account:<10} {part:<9} {cpus:>4} {mem:>6} {limit:>9} {state}")
    assert account == "vibroacct" and part == "vibro", (jobid, account, part)
    seen[rule] = seen.get(rule, 0) + 1
    if rule in want:
        threads, wmem, minutes = want[rule]
        h, m, s = (int(x) for x in re.sub(r"^\d+-", "", limit).split(":"))
        assert (int(cpus), mem, h * 60 + m) == (threads, wmem, minutes), (rule, cpus, mem, limit)
n_runs = len(all_points(cfg["dem"]))
assert seen.get("dem_run", 0) >= n_runs, (seen, n_runs)
assert seen.get("dem_pack", 0) >= 1, seen
print("slurm_smoke: jobs per rule:", dict(sorted(seen.items())))
PY

# scancel after the first checkpoint, then rerun: the run resumes and equals the uninterrupted one.
run=results/smoke/dem/runs/vane/p92_s1/A58um_f150Hz.h5
cp "$run" ref.h5
rm -f "$run"
"${sm[@]}" "$run" --retries 0 >cancel.log 2>&1 &
smpid=$!
# The job id as soon as it is queued; scancel the moment the first checkpoint exists (a smoke
# run lasts seconds).
jobid=""
for _ in $(seq 1 1200); do jobid=$(squeue -h -o %i | head -n1); [ -n "$jobid" ] && break; sleep 0.1; done
[ -n "$jobid" ] || fail "no job was queued"
for _ in $(seq 1 3000); do [ -e "$run.ckpt" ] && break; sleep 0.02; done
[ -e "$run.ckpt" ] || fail "no checkpoint appeared"
scancel "$jobid"
for _ in $(seq 1 60); do
  sacct -X -n -P -j "$jobid" --format=State | grep -q CANCELLED && break; sleep 1
done
# Snakemake 7.21's SLURM executor reads the state "CANCELLED by UID" as still running (it
# compares with "CANCELLED" exactly) and waits forever, through SIGINT and SIGTERM too (it
# waits for the job to end): give it 30 s, then kill it, as a user would end a hung process,
# and unlock the folder. The point is the rerun.
for _ in $(seq 1 30); do kill -0 $smpid 2>/dev/null || break; sleep 1; done
if kill -0 $smpid 2>/dev/null; then
  echo "slurm_smoke: Snakemake still waits on cancelled job $jobid (7.21 reads 'CANCELLED by 0' as running); killing it and unlocking"
  kill -9 $smpid
fi
wait $smpid && fail "snakemake did not see the cancelled job fail" || true
smpid=""
"${sm[@]}" --unlock >unlock.log 2>&1 || { cat unlock.log; fail "snakemake --unlock"; }
[ ! -e "$run" ] || fail "a cancelled run left $run"
[ -e "$run.ckpt" ] || fail "the cancelled run left no checkpoint"
sacct -X -n -P -j "$jobid" --format=State | grep -q CANCELLED || fail "sacct: job $jobid not CANCELLED"
"${sm[@]}" "$run" --retries 0 >resume.log 2>&1 || { tail -40 resume.log; fail "rerun failed"; }
/usr/bin/python3 - "$run" <<'PY' || fail "the resumed run differs from the uninterrupted one"
import sys, h5py, numpy as np
a, b = h5py.File("ref.h5", "r"), h5py.File(sys.argv[1], "r")
for k in ("K", "eta", "mean_omega_deg_s", "lid_z_mean"):
    assert a["summary"].attrs[k] == b["summary"].attrs[k], k
assert np.array_equal(a["observables/vane_omega/value"][:], b["observables/vane_omega/value"][:])
assert b["provenance"].attrs["resumed_from_step"] > 0, "the rerun did not resume"
PY
echo "slurm_smoke: job $jobid cancelled after its checkpoint, resumed by the rerun: same bits"
echo "slurm_smoke: sacct of the whole test:"
sacct -X -a --format=JobID,Account,Partition,AllocCPUS,ReqMem,Timelimit,State,Elapsed
echo "slurm_smoke: OK in ${SECONDS} s"
