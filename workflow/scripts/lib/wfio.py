"""Small I/O helpers shared by the workflow scripts: atomic writes, sha256, git describe, the CPU
time of a job.

An output is written under a hidden temporary name in its own folder and renamed onto its final
name only when complete, so an interrupted job never leaves a file that looks finished.
"""
import contextlib
import hashlib
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[3]


def sha256_of(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def git_describe():
    """`git describe --always --dirty` of the repository, or 'unknown' outside git."""
    try:
        out = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=REPO,
                             capture_output=True, text=True, timeout=30)
        return out.stdout.strip() if out.returncode == 0 else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def repo_relative(path):
    p = Path(path).resolve()
    try:
        return str(p.relative_to(REPO))
    except ValueError:
        return str(p)


@contextlib.contextmanager
def atomic_output(path):
    """Yield a temporary path next to `path`; rename it onto `path` only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.partial.{os.getpid()}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def write_text_atomic(path, text):
    with atomic_output(path) as tmp:
        Path(tmp).write_text(text)


def write_csv_atomic(df, path, **kwargs):
    with atomic_output(path) as tmp:
        df.to_csv(tmp, index=False, **kwargs)


def job_cpu_seconds(path, benchmark=None):
    """CPU seconds of a DEM job: from its vibro result file (RUN.h5: /summary loop_cpu_time_s +
    prepare_cpu_time_s) or, for a path ending in .tsv, a Snakemake benchmark file. Benchmark
    files sample a job's CPU time every 0.5 s for 15 s and then every 30 s, so they miss up to
    30 s at the end of a job (the quick speed runs, 23-43 s of CPU, all read about 15 s); a
    result file written before vibro recorded its CPU time falls back to its benchmark file
    (`benchmark`, by default RUN.benchmark.tsv beside it), with a warning."""
    import pandas as pd

    from .runfile import read_summary
    path = Path(path)
    if path.suffix == ".h5":
        a = read_summary(path)
        if "loop_cpu_time_s" in a:
            return float(a["loop_cpu_time_s"]) + float(a["prepare_cpu_time_s"])
        bench = Path(benchmark) if benchmark else path.with_suffix(".benchmark.tsv")
        print(f"{Path(sys.argv[0]).stem}: warning: {path} has no loop_cpu_time_s (written by an "
              f"older vibro); using its benchmark file {bench}, which misses up to 30 s of the "
              "job", file=sys.stderr)
        path = bench
    return float(pd.read_csv(path, sep="\t")["cpu_time"].iloc[0])
