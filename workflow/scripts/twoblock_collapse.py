"""Collapse metric of the Figure 8 data: spread of the mu_min(A) curves (one per F_P) against
A/F_P, A^1.5/F_P and A^2/F_P, for Hertz and Hooke contacts (twoblock_analysis.collapse_spread).

Usage: twoblock_collapse.py --hertz fig8_hertz.csv --hooke fig8_hooke.csv --out fig8_collapse.csv
"""
import argparse

import pandas as pd

from lib.twoblock_analysis import collapse_table
from lib.wfio import write_csv_atomic


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--hertz", required=True)
    p.add_argument("--hooke", required=True)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    rows = collapse_table(pd.read_csv(args.hertz), "hertz") + \
        collapse_table(pd.read_csv(args.hooke), "hooke")
    df = pd.DataFrame(rows)
    write_csv_atomic(df, args.out, float_format="%.6g")
    print(df.to_string(index=False))


if __name__ == "__main__":
    main()
