"""Small I/O helpers shared by the workflow scripts: atomic writes, sha256, git describe.

An output is written under a hidden temporary name in its own folder and renamed onto its final
name only when complete, so an interrupted job never leaves a file that looks finished.
"""
import contextlib
import hashlib
import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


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
