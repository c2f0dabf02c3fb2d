"""Snakemake log handler: the workflow's progress with an ETA and the running jobs' logs.

    snakemake -s workflow/Snakefile all --configfile workflow/config/smoke.yaml -c2 \\
        --log-handler-script workflow/scripts/progress_log.py

(tools/run.sh and profiles/local pass it.) Snakemake 7.21 calls log_handler(msg) with every
message (msg['level']: 'job_info' when a job starts, with its jobid, rule name, wildcards and
log files; 'job_finished' with the jobid; 'progress' with done and total; ...; every message
has a 'timestamp'), next to its own output, which is unchanged. rules/plan.smk adds one of level
'vibro_plan' before the first job: every job's estimated wall time (lib/plan.py, from the
measured costs of workflow/cost/measured.yaml), the dependencies and the cores.

When a job finishes it prints

    progress: 12 of 80 jobs, elapsed 3 min 5 s, about 4 min left (the plan's costs x 1.3, ...)
    progress:   running dem_pack (kind=vane, p=92, seed=1) for 45 s of about 1 min; log ...

The time left is the plan's estimate of the jobs not yet done, scaled by what the jobs done took
against their estimate, scheduled on the cores with their dependencies (lib/plan.schedule).
While jobs run and nothing else is printed, it repeats the running jobs every
VIBRO_PROGRESS_EVERY seconds (default 60; 0: never), a sign of life during a long packing or
run (vibro writes its progress line only to a terminal; a rule's stderr goes to its log).
Without the plan's message (another Snakefile) the time left is the mean time of the jobs done
times the jobs left, over the cores seen busy.
"""
import os
import statistics
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from lib.plan import job_key, schedule  # noqa: E402

PRIOR_S = 60.0     # weight of the plan's own estimate against the jobs done, in seconds of work
SHOW_RUNNING = 4   # running jobs named per print


def duration(seconds):
    seconds = round(max(0.0, float(seconds)))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{int(seconds // 60)} min {int(seconds % 60)} s"
    return f"{int(seconds // 3600)} h {int(seconds % 3600 // 60)} min"


class ProgressLog:
    """The handler's state; `handle(msg)` takes one Snakemake message, `heartbeat(now)` prints
    the running jobs when nothing was printed for `every` seconds. `out` is where lines go."""

    def __init__(self, out=None, every=60.0):
        self.out = out
        self.every = every
        self.lock = threading.RLock()
        self.start = None
        self.est = {}        # key -> estimated wall seconds (the plan's)
        self.deps = {}       # key -> keys it waits for
        self.threads = {}    # key -> cores it takes
        self.cores = None
        self.plan_total = None
        self.source = None
        self.running = {}    # jobid -> {key, rule, wildcards, log, start}
        self.done = {}       # key -> (estimate, seconds taken)
        self.finished = 0
        self.total = None
        self.last_print = None
        self.max_busy = 1

    # -- messages ---------------------------------------------------------------------------
    def handle(self, msg):
        with self.lock:
            now = float(msg.get("timestamp", time.time()))
            level = msg.get("level")
            if level == "vibro_plan":
                self._plan(msg, now)
            elif level == "job_info":
                self._job_started(msg, now)
            elif level == "job_finished":
                self._job_finished(msg, now)
            elif level in ("job_error", "group_error"):
                self.running.pop(msg.get("jobid"), None)
            elif level == "progress":
                self.finished, self.total = int(msg["done"]), int(msg["total"])
                self.emit(self.report(now), now)

    def _plan(self, msg, now):
        self.start = now if self.start is None else self.start
        self.cores = msg.get("cores")
        self.source = msg.get("source")
        self.plan_total = msg.get("total_s") if msg.get("modelled") else None
        for job in msg.get("jobs", []):
            self.est[job["key"]] = float(job["est_s"] or 0.0)
            self.threads[job["key"]] = int(job.get("threads") or 1)
        self.deps = {k: list(v) for k, v in msg.get("deps", {}).items()}
        if self.est:
            self.emit([f"progress: {len(self.est)} jobs planned"
                       + (f", about {duration(self.plan_total)} of wall time at the measured pace"
                          if self.plan_total is not None else "")
                       + "; the jobs done and the time left follow as each job finishes"], now)

    def _job_started(self, msg, now):
        self.start = now if self.start is None else self.start
        wildcards = dict(msg.get("wildcards") or {})
        self.running[msg.get("jobid")] = {
            "key": job_key(msg.get("name", "?"), wildcards), "rule": msg.get("name", "?"),
            "wildcards": wildcards, "log": list(msg.get("log") or []), "start": now}
        self.max_busy = max(self.max_busy, len(self.running))

    def _job_finished(self, msg, now):
        job = self.running.pop(msg.get("jobid"), None)
        if job is not None:
            self.done[job["key"]] = (self.est.get(job["key"]), now - job["start"])

    # -- the estimate -----------------------------------------------------------------------
    def factor(self):
        """What the jobs done took against the plan's estimate of them (1 before any)."""
        pairs = [(e, t) for e, t in self.done.values() if e is not None]
        est = sum(e for e, _ in pairs)
        took = sum(t for _, t in pairs)
        return (took + PRIOR_S) / (est + PRIOR_S)

    def left(self, now):
        """(seconds left, how they were estimated) or (None, reason)."""
        cores = self.cores or self.max_busy
        todo = (self.total - self.finished) if self.total is not None else None
        if not self.est:
            times = [t for _, t in self.done.values()]
            if not times or todo is None:
                return None, "no job done yet"
            return (statistics.fmean(times) * todo / max(1, cores),
                    f"the mean of the {len(times)} jobs done")
        f = self.factor()
        running = {j["key"]: j for j in self.running.values()}
        durations = {}
        for key, est in self.est.items():
            if key in self.done:
                continue
            d = est * f
            if key in running:
                # a job past its estimate still has some time left: a tenth of it, at least
                d = max(d - (now - running[key]["start"]), 0.1 * d)
            durations[key] = d
        # jobs the plan did not know (after a checkpoint changed the DAG), at the median's cost
        for key in running:
            durations.setdefault(key, statistics.median(self.est.values()) * f)
        if todo is not None and todo > len(durations):
            typical = statistics.median(self.est.values()) * f
            for i in range(todo - len(durations)):
                durations[f"unplanned {i}"] = typical
        secs = schedule(durations, self.deps, cores, self.threads)
        n = sum(1 for e, _ in self.done.values() if e is not None)
        return secs, (f"the plan's costs x {f:.2f}, from the {n} jobs done" if n
                      else "the plan's costs")

    # -- printing ---------------------------------------------------------------------------
    def report(self, now):
        elapsed = self.elapsed(now)
        if self.total is not None and self.finished >= self.total:
            line = f"progress: {self.finished} of {self.total} jobs, done in {duration(elapsed)}"
            if self.plan_total is not None:
                line += f" (the plan said about {duration(self.plan_total)})"
            return [line]
        secs, how = self.left(now)
        line = (f"progress: {self.finished} of {self.total} jobs, elapsed {duration(elapsed)}, "
                + (f"about {duration(secs)} left ({how})" if secs is not None
                   else f"no estimate yet ({how})"))
        return [line] + self.running_lines(now)

    def elapsed(self, now):
        return now - (now if self.start is None else self.start)

    def running_lines(self, now):
        jobs = sorted(self.running.values(), key=lambda j: j["start"])
        f = self.factor() if self.est else None
        lines = []
        for j in jobs[:SHOW_RUNNING]:
            wc = ", ".join(f"{k}={v}" for k, v in j["wildcards"].items())
            text = f"progress:   running {j['rule']}" + (f" ({wc})" if wc else "")
            text += f" for {duration(now - j['start'])}"
            if f is not None and self.est.get(j["key"]):
                text += f" of about {duration(self.est[j['key']] * f)}"
            if j["log"]:
                text += f"; log {', '.join(j['log'])} (tail -f it)"
            lines.append(text)
        if len(jobs) > SHOW_RUNNING:
            lines.append(f"progress:   and {len(jobs) - SHOW_RUNNING} more running")
        return lines

    def heartbeat(self, now):
        """The running jobs, when nothing was printed for `every` seconds."""
        with self.lock:
            last = self.last_print if self.last_print is not None else self.start
            if not self.running or not self.every or last is None:
                return
            if now - last < self.every:
                return
            secs, _ = self.left(now)
            done = (f"{self.finished} of {self.total} jobs done" if self.total is not None
                    else "no job finished yet")
            head = (f"progress: still running, elapsed {duration(self.elapsed(now))}, "
                    f"{done}"
                    + (f", about {duration(secs)} left" if secs is not None else ""))
            self.emit([head] + self.running_lines(now), now)

    def emit(self, lines, now):
        out = self.out or sys.stderr
        for line in lines:
            print(line, file=out)
        out.flush()
        self.last_print = now


_STATE = []


def _state():
    if not _STATE:
        every = float(os.environ.get("VIBRO_PROGRESS_EVERY", "60") or 0)
        _STATE.append(ProgressLog(every=every))
        if every > 0:
            def beat():
                while True:
                    time.sleep(max(0.5, min(5.0, every / 4)))
                    _STATE[0].heartbeat(time.time())
            threading.Thread(target=beat, name="progress-heartbeat", daemon=True).start()
    return _STATE[0]


def log_handler(msg):
    """Snakemake's entry point (--log-handler-script)."""
    try:
        _state().handle(msg)
    except Exception as e:  # noqa: BLE001 (a progress line must never stop the workflow)
        print(f"progress: (the progress log failed on a {msg.get('level')} message: {e!r})",
              file=sys.stderr)
