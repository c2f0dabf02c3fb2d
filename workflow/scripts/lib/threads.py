"""Threads per DEM job from a measurement (config dem.threads: auto; thread_choice.py): the
timing runs and the rule that picks the count from them."""
import platform
import subprocess
from pathlib import Path

import yaml

from .runfile import read_summary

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
    but for the snapshots (times of the full run) and the vane's torque, set to 0: in its first
    steps from rest a driven vane spins up, which the run's drift check rightly ends with exit 1
    (the vane's rate over 10 ms of interval means: 22 then 193 deg/s), and a timing run needs no
    <Omega>. The vane's grains, contacts and work stay."""
    cfg = yaml.safe_load(Path(run_config).read_text())
    dt = float(cfg["time"]["dt"])
    half = max(1, steps // 2)
    cfg["time"]["transient"] = half * dt
    cfg["time"]["measure"] = half * dt
    cfg.get("output", {}).pop("snapshots", None)
    if "torque" in cfg.get("scene", {}):
        cfg["scene"]["torque"] = 0.0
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
    s = read_summary(out_path)
    return float(s["loop_wall_time_s"]) / float(s["steps"])
