"""The readers of run files check RUN.h5.sha256, the digest vibro writes beside each run file
(issue 24.5): a run file damaged in place (same size) is refused, naming both files."""
import hashlib

import h5py
import pytest

from lib import runfile


def _run_file(tmp_path, digest=True):
    path = tmp_path / "run.h5"
    with h5py.File(path, "w") as f:
        f.create_group("summary").attrs["K"] = 1.25
    if digest:
        hexdigest = hashlib.sha256(path.read_bytes()).hexdigest()
        (tmp_path / "run.h5.sha256").write_text(f"{hexdigest}  run.h5\n")
    return path


def test_matching_digest_reads(tmp_path):
    path = _run_file(tmp_path)
    assert runfile.read_summary(str(path))["K"] == 1.25


def test_without_digest_file_reads(tmp_path):
    path = _run_file(tmp_path, digest=False)
    assert runfile.read_summary(str(path))["K"] == 1.25


def test_damaged_in_place_same_size_is_refused(tmp_path):
    path = _run_file(tmp_path)
    data = bytearray(path.read_bytes())
    size = len(data)
    # A byte of the superblock's free space... any byte: flip the last one.
    data[-1] ^= 0xFF
    path.write_bytes(bytes(data))
    assert path.stat().st_size == size
    with pytest.raises(runfile.RunFileDigestError, match="does not match its digest file"):
        runfile.read_summary(str(path))
    with pytest.raises(runfile.RunFileDigestError, match=r"run\.h5\.sha256"):
        runfile.read_parameters(str(path))
