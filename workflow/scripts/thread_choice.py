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
import sys
import tempfile
from pathlib import Path

import yaml

from lib.threads import MUST_BE_FASTER, choose_threads, cpu_model, probe_config, time_run
from lib.wfio import write_text_atomic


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
            tempfile.NamedTemporaryFile("w", dir=run_dir, prefix=".thread_probe_",
                                        suffix=".yaml") as cfg:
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
        "all_timings_ms_per_step": {str(k): [round(1e3 * t, 5) for t in v]
                                    for k, v in times.items()},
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
