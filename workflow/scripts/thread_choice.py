"""Threads per DEM job from a measurement (config dem.threads: auto).

Times a short copy of one of the scale's run configs with 1, 2, ... max threads (vibro's own loop
timer, `--fixed-threads`), interleaved (1 2 1 2 ...) over several rounds, and keeps the minimum of
each count: other jobs and the host make single timings noisy. The choice:

  - at most cores // jobs threads per job (at least 1): when the scale has as many DEM jobs as
    cores or more, the cores are filled by separate jobs, and a job with two threads would make
    one run faster only by keeping another waiting;
  - among those counts, the fastest that beats one thread by the engine's own margin (5 %), else
    one thread.

Writes a JSON record: the choice for a job of the sweep (`threads`) and for a job that runs by
itself (`threads_alone`, as if the scale had one job), the times per step, the speed-ups, the rule
and its inputs.
Usage:
  thread_choice.py --vibro V --config RUN.yaml --max-threads N --jobs J --cores C --out F.json
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from wfio import write_text_atomic  # noqa: E402

MUST_BE_FASTER = 0.95  # of one thread's time per step, as the engine's adaptive choice


def choose_threads(ms_per_step, jobs, cores):
    """The threads per job from the measured ms per step by thread count (dict int -> float)."""
    if 1 not in ms_per_step:
        raise ValueError("the one-thread time is needed as the reference")
    limit = max(1, cores // max(1, jobs))
    one = ms_per_step[1]
    best = 1
    for k in sorted(ms_per_step):
        if 1 < k <= limit and ms_per_step[k] < MUST_BE_FASTER * one and \
                ms_per_step[k] < ms_per_step[best]:
            best = k
    return best, limit


def probe_config(run_config, steps):
    """The run config cut to `steps` steps (half settling, half measuring), as it is otherwise
    but for the snapshots (times of the full run)."""
    cfg = yaml.safe_load(Path(run_config).read_text())
    dt = float(cfg["time"]["dt"])
    half = max(1, steps // 2)
    cfg["time"]["transient"] = half * dt
    cfg["time"]["measure"] = half * dt
    cfg.get("output", {}).pop("snapshots", None)
    return cfg


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def time_run(vibro, config_path, out_path, threads):
    """vibro's loop seconds per step for one run with a fixed thread count."""
    cmd = [vibro, "dem", str(config_path), "--out", str(out_path), "--threads", str(threads),
           "--fixed-threads"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"thread_choice: `{' '.join(cmd)}` failed (exit {res.returncode}):\n"
                         f"{res.stderr.strip()}")
    with h5py.File(out_path, "r") as f:
        s = f["summary"].attrs
        return float(s["loop_wall_time_s"]) / float(s["steps"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vibro", required=True)
    ap.add_argument("--config", required=True, help="one of the scale's run configs")
    ap.add_argument("--max-threads", type=int, required=True)
    ap.add_argument("--jobs", type=int, required=True, help="DEM run jobs of the scale")
    ap.add_argument("--cores", type=int, required=True, help="cores the workflow may use")
    ap.add_argument("--steps", type=int, default=2000, help="steps per timing run")
    ap.add_argument("--rounds", type=int, default=3, help="timings of each count (minimum kept)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    for name in ("max_threads", "jobs", "cores", "steps", "rounds"):
        if getattr(a, name) < 1:
            ap.error(f"--{name.replace('_', '-')} must be at least 1, got {getattr(a, name)}")
    counts = list(range(1, a.max_threads + 1))
    times = {k: [] for k in counts}
    # The probe config sits beside the run config: its paths (the packing) are relative to it.
    run_dir = Path(a.config).parent
    with tempfile.TemporaryDirectory(prefix=".thread_choice_", dir=Path(a.out).parent) as tmp, \
            tempfile.NamedTemporaryFile("w", dir=run_dir, prefix=".thread_probe_", suffix=".yaml") as cfg:
        cfg.write(yaml.safe_dump(probe_config(a.config, a.steps)))
        cfg.flush()
        for _ in range(a.rounds):
            for k in counts:
                times[k].append(time_run(a.vibro, cfg.name, Path(tmp) / f"probe_{k}.h5", k))
    ms = {k: 1e3 * min(v) for k, v in times.items()}
    threads, limit = choose_threads(ms, a.jobs, a.cores)
    alone, _ = choose_threads(ms, 1, a.cores)
    record = {
        "threads": threads,
        "threads_alone": alone,
        "ms_per_step": {str(k): round(v, 5) for k, v in ms.items()},
        "speedup_vs_one_thread": {str(k): round(ms[1] / v, 3) for k, v in ms.items()},
        "all_timings_ms_per_step": {str(k): [round(1e3 * t, 5) for t in v] for k, v in times.items()},
        "rule": (f"at most cores // jobs = {limit} threads per job; the fastest count that beats "
                 f"one thread by {round(100 * (1 - MUST_BE_FASTER))} %, else 1"),
        "jobs": a.jobs, "cores": a.cores, "steps_per_timing": a.steps, "rounds": a.rounds,
        "probe_config": os.path.relpath(a.config), "host": platform.node(),
        "processor": cpu_model(), "logical_cpus": os.cpu_count(),
    }
    write_text_atomic(a.out, json.dumps(record, indent=2) + "\n")
    print(f"thread_choice: {threads} thread(s) per job of the sweep, {alone} for a job alone "
          f"(ms/step {record['ms_per_step']}, at most {limit} per job of {a.jobs})",
          file=sys.stderr)


if __name__ == "__main__":
    main()
