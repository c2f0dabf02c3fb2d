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
# A process that has not exited (an exited child stays a zombie until waited for).
running() { local st; st=$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null) && [ "$st" != Z ]; }
cleanup() {
  if [ -n "${smpid:-}" ]; then kill "$smpid" 2>/dev/null || true; fi
  scancel --user="${USER:-root}" 2>/dev/null && sleep 2 || true   # job steps go with their jobs
  # SIGTERM to every daemon, 20 s in all to exit (slurmctld saves its state, which takes a few
  # seconds), then SIGKILL; then any job step left in the test's folders (slurmstepd survives
  # its slurmd). A ctest timeout kills this script, so the whole cleanup stays under a minute.
  local pid p left t_term=$SECONDS
  cd /   # out of the test's folders, which the last step below clears of processes
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  while [ $((SECONDS - t_term)) -lt 20 ]; do
    left=0; for pid in "${pids[@]}"; do running "$pid" && left=1; done
    [ $left = 1 ] || break; sleep 0.2
  done
  for pid in "${pids[@]}"; do
    if running "$pid"; then echo "slurm_smoke: pid $pid runs 20 s after SIGTERM: SIGKILL" >&2; kill -9 "$pid"; fi
  done
  for p in /proc/[0-9]*; do
    case "$(readlink "$p/cwd" 2>/dev/null)" in
      "${work:-/nonexistent}"*|"$T"*) [ "${p#/proc/}" = $$ ] || kill -9 "${p#/proc/}" 2>/dev/null || true ;;
    esac
  done
  # The daemons' logs outlive the cluster, next to the job logs in $work/.snakemake/slurm_logs.
  rm -rf "$build/slurm-logs"; cp -r "$T/log" "$build/slurm-logs" 2>/dev/null || true
  [ -n "${KEEP_SLURM_TMP:-}" ] || rm -rf "$T"
}
trap cleanup EXIT
# Every job sacct does not list as COMPLETED, with its exit code (STATUS:SIGNAL), its Snakemake
# log and the log of the rule's command, so that a failure can be read after the cluster is gone.
failed_jobs() {
  local id name state code
  sacct -X -n -P -a --format=JobID,JobName,State,ExitCode,DerivedExitCode 2>/dev/null |
    while IFS='|' read -r id name state code dcode; do
      [ "$state" = COMPLETED ] && continue
      echo "--- job $id ($name): $state, exit code $code, derived $dcode" >&2
      for f in .snakemake/slurm_logs/*/"$id".log; do
        [ -e "$f" ] || continue
        tail -25 "$f" >&2
        sed -n 's/^    log: \([^ ,]*\).*/\1/p' "$f" | sort -u | while read -r log; do
          [ -e "$log" ] && { echo "--- $log:" >&2; tail -10 "$log" >&2; }
        done
      done
    done
  echo "slurm_smoke: daemon logs in $build/slurm-logs" >&2
}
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
# The daemons run from the cluster's folder, not from the checkout.
cd "$T"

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
SlurmdDebug=debug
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
wait $smpid || { tail -60 all.log; failed_jobs; fail "snakemake all through SLURM failed"; }
smpid=""
echo "slurm_smoke: smoke scale through SLURM in $((SECONDS - t0)) s"

# Every submitted job, with what its rule asked for: (1) as Snakemake printed each job before
# submitting it (threads, resources), for every job; (2) independently, from the config and the
# rule's formula, for dem_run and dem_pack.
sacct -X -n -P -a --format=JobID,JobName,Account,Partition,AllocCPUS,ReqMem,Timelimit,State >sacct.txt
/usr/bin/python3 - all.log <<'PY' || fail "sacct does not show the rules' resources"
import re, sys
sys.path.insert(0, "workflow/scripts")  # the package workflow/scripts/lib
import yaml
from lib.points import all_points

def planned(log):
    """SLURM job id -> (rule, threads, resources) from Snakemake's log of the run (a job's block
    starts with `rule`, `localrule` or, for dem_thread_choice, `checkpoint`)."""
    jobs, out, cur = {}, {}, None
    for ln in open(log).read().splitlines():
        m = re.match(r"(local)?(?:rule|checkpoint) (\w+):$", ln)
        if m:
            cur = {"rule": m[2], "threads": 1, "res": {}, "local": bool(m[1])}
        elif cur is not None and (m := re.match(r"\s+jobid: (\d+)$", ln)):
            jobs[m[1]] = cur
        elif cur is not None and (m := re.match(r"\s+threads: (\d+)$", ln)):
            cur["threads"] = int(m[1])
        elif cur is not None and (m := re.match(r"\s+resources: (.*)$", ln)):
            cur["res"] = dict(kv.split("=", 1) for kv in m[1].split(", "))
        elif m := re.match(r"Job (\d+) has been submitted with SLURM jobid (\d+)", ln):
            out[m[2]] = jobs[m[1]]
    return out

def minutes(limit):
    days, _, hms = limit.rpartition("-")
    h, m, s = (int(x) for x in hms.split(":"))
    return (int(days or 0) * 24 + h) * 60 + m + s / 60

cfg = yaml.safe_load(open("workflow/config/smoke.yaml"))
plan = planned(sys.argv[1])
rows = [ln.split("|") for ln in open("sacct.txt").read().splitlines() if ln]
assert rows, "sacct lists no job"
assert sorted(plan, key=int) == [r[0] for r in rows], ("submitted vs sacct", sorted(plan), rows)
assert not any(j["local"] for j in plan.values()), "a localrule was submitted"
t = cfg["dem"]["time"]
steps = (t["transient"] + t["measure"]) / t["dt"]
# dem.threads auto: the runs take the measured choice, the packings one thread.
if cfg["dem"]["threads"] == "auto":
    import json
    run_threads = json.load(open("results/smoke/dem/thread_choice.json"))["threads"]
    pack_threads = 1
else:
    run_threads = pack_threads = cfg["dem"]["threads"]
want = {"dem_run": (run_threads, "1000M", int(10 + 2 * steps / 2000.0 / 60)),
        "dem_pack": (pack_threads, "1000M", 30)}
seen = {}
for jobid, name, account, part, cpus, mem, limit, state in rows:
    job = plan[jobid]
    rule, res = job["rule"], job["res"]
    got = (account, part, int(cpus), mem, minutes(limit))
    declared = (res["slurm_account"], res["slurm_partition"], job["threads"],
                f"{res['mem_mb']}M", float(res["runtime"]))
    assert got == declared, (jobid, rule, got, declared)
    assert (account, part) == ("vibroacct", "vibro"), (jobid, account, part)
    assert state == "COMPLETED", (jobid, rule, state)
    if rule in want:
        assert got[2:] == (want[rule][0], want[rule][1], float(want[rule][2])), (rule, got)
    seen[rule] = seen.get(rule, 0) + 1
n_runs = len(all_points(cfg["dem"]))
assert seen.get("dem_run", 0) == n_runs, (seen, n_runs)
assert seen.get("dem_pack", 0) >= 1, seen
print(f"slurm_smoke: {len(rows)} jobs, each with the account, partition, CPUs, memory and time "
      f"limit its rule declared; per rule: {dict(sorted(seen.items()))}")
PY

# scancel after the first checkpoint, then rerun: the run resumes and equals the uninterrupted one.
run=results/smoke/dem/runs/vane/p92_s1/A58um_f150Hz.h5
cp "$run" ref.h5
[ ! -e "$run.ckpt" ] && [ ! -e "$run.spool" ] || fail "the completed run left its checkpoint or spool"
rm -f "$run"
"${sm[@]}" "$run" --retries 0 >cancel.log 2>&1 &
smpid=$!
# The job id as soon as it is queued; scancel the moment the first checkpoint exists (a smoke
# run lasts seconds).
jobid=""
# Time-based waits: on a loaded machine a job's start (two Snakemake start-ups) takes a while.
t_wait=$SECONDS
while [ -z "$jobid" ] && [ $((SECONDS - t_wait)) -lt 300 ]; do
  jobid=$(squeue -h -o %i | head -n1); [ -n "$jobid" ] || sleep 0.1
done
[ -n "$jobid" ] || { tail -30 cancel.log; fail "no job was queued in 300 s"; }
while [ ! -e "$run.ckpt" ] && [ $((SECONDS - t_wait)) -lt 600 ]; do sleep 0.02; done
[ -e "$run.ckpt" ] || { tail -30 cancel.log; failed_jobs; fail "no checkpoint appeared in 600 s"; }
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
echo "slurm_smoke: sacct of the whole test (also in $build/slurm_smoke.sacct.txt):"
sacct -X -a --format=JobID,JobName%36,State,Elapsed,AllocCPUS,ReqMem,Account,Partition,Timelimit |
  tee "$build/slurm_smoke.sacct.txt"
echo "slurm_smoke: OK in ${SECONDS} s"

