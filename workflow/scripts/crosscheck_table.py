"""Collect the verification binaries' deviations into one table.

Usage: crosscheck_table.py --out table.csv KIND:STDOUT:JSON ...   (KIND: two_body | shaken_bed)
Columns: case, quantity, deviation, tolerance, unit, within_tolerance, test_passed, detail.
"""
import argparse
import sys
from pathlib import Path

import pandas as pd

from lib.crosscheck import PARSERS, gtest_results
from lib.wfio import write_csv_atomic


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--out", required=True)
    p.add_argument("runs", nargs="+", help="KIND:STDOUT:JSON")
    args = p.parse_args()
    rows = []
    for spec in args.runs:
        kind, stdout_path, json_path = spec.split(":")
        found = PARSERS[kind](Path(stdout_path).read_text(),
                              gtest_results(Path(json_path).read_text()))
        if not found:
            sys.exit(f"crosscheck_table: no deviation lines recognised in {stdout_path}; "
                     "did the test's output format change? (see crosscheck_parse.py)")
        rows += found
    df = pd.DataFrame(rows)
    write_csv_atomic(df, args.out, float_format="%.6g")
    bad = df[~df["within_tolerance"] | ~df["test_passed"]]
    print(f"crosscheck_table: {len(df)} rows, {len(bad)} outside tolerance or failing")


if __name__ == "__main__":
    main()
