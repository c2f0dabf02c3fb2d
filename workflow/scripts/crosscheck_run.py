"""Run one GoogleTest verification binary; keep its stdout and its JSON report.

Usage: crosscheck_run.py BINARY --json OUT.json --stdout OUT.txt

A test that fails still yields both files (the failure is in the JSON and shows in the table
and the figure); a binary that crashes or writes no JSON makes this script exit 1, leaving
neither file.
"""
import argparse
import os
import subprocess
import sys
from pathlib import Path

from lib.wfio import atomic_output


def main():
    p = argparse.ArgumentParser()
    p.add_argument("binary")
    p.add_argument("--json", required=True)
    p.add_argument("--stdout", required=True)
    args = p.parse_args()
    with atomic_output(args.json) as tmp_json, atomic_output(args.stdout) as tmp_out:
        with open(tmp_out, "w") as out:
            rc = subprocess.run([os.path.abspath(args.binary), f"--gtest_output=json:{tmp_json}"],
                                stdout=out, stderr=subprocess.STDOUT).returncode
        if not Path(tmp_json).exists() or Path(tmp_json).stat().st_size == 0:
            sys.stderr.write(Path(tmp_out).read_text()[-4000:])
            sys.exit(f"crosscheck_run: {args.binary} exited {rc} without a JSON report")
        if rc != 0:
            print(f"crosscheck_run: WARNING {args.binary} reports failing tests (exit {rc}); "
                  "they are marked in the table", file=sys.stderr)


if __name__ == "__main__":
    main()
