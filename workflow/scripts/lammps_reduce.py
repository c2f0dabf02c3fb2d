"""Reduce the raw LAMMPS output of cross-check cases again to the small CSV/YAML files of
reference/lammps/<case>/ (summary.yaml, trajectories, README.md, vibro_configs/<case>.yaml),
without rerunning LAMMPS.

usage: lammps_reduce.py CASE ... [--raw build/lammps_raw]      (run from the repository root)

The raw output is what lammps_run.py left in RAW/<case>/<run>/; lammps_run.py runs LAMMPS and
then the same reduction (lib/lammps/). Numbers are written with repr(), the shortest text that
reads back to the same double, so nothing is lost from the %.17g dumps.
"""
import argparse
from pathlib import Path

from lib.lammps import reduce_case
from lib.lammps.cases import CASES, RAW, REFERENCE, raw_runs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("cases", nargs="+", choices=sorted(CASES) + ["all"], metavar="CASE")
    ap.add_argument("--raw", default=str(RAW), help="folder of lammps_run.py's raw output")
    args = ap.parse_args()
    cases = list(CASES) if "all" in args.cases else args.cases
    for case in cases:
        refdir = REFERENCE / case
        refdir.mkdir(parents=True, exist_ok=True)
        reduce_case(case, raw_runs(case, Path(args.raw)), refdir)
        print(f"lammps_reduce: {case} -> {refdir}/")


if __name__ == "__main__":
    main()
