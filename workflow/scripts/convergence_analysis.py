"""The convergence study's tables from its runs (rules/convergence.smk; functions in
lib/convergence.py).

  convergence_analysis.py --section JSON --series-out SERIES.csv --table-out TABLE.csv
      --answers-out ANSWERS.csv PREP:VARIANT:A_UM:F:RUN.h5 ...

SERIES.csv: per run and quantity (K without vane and with it, <Omega> and the lid height), on a
time grid: the running mean from t0 with its block standard error (`running_*`, t = t0 + T),
and the mean of the sliding window (t - width, t] with its error (`window_*`).
TABLE.csv: per run and quantity: the packing's solid fraction, the value over the compared
(quick-scale) window and over the seed window (t0, t0 + T], their difference in combined
standard errors, and the T from which the relative error stays within the target (measured on
the grid and extrapolated with 1/sqrt(T) from the full window).
ANSWERS.csv: per point, variant and quantity: after what time the two preparations' window
means agree within 2 combined standard errors, the T each target needs (the larger of the two
preparations), and the compared window's bias for each preparation.
"""
import argparse
import json

import pandas as pd

from lib.convergence import answers_table, study_tables
from lib.wfio import write_csv_atomic


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--section", required=True)
    ap.add_argument("--series-out", required=True)
    ap.add_argument("--table-out", required=True)
    ap.add_argument("--answers-out", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    sec = json.loads(a.section)
    series_rows, table_rows, windows = study_tables([item.split(":", 4) for item in a.runs], sec)
    table = pd.DataFrame(table_rows)
    answers = answers_table(table, windows, sec)
    write_csv_atomic(pd.DataFrame(series_rows), a.series_out, float_format="%.8g")
    write_csv_atomic(table, a.table_out, float_format="%.6g")
    write_csv_atomic(pd.DataFrame(answers), a.answers_out, float_format="%.6g")
    print(pd.DataFrame(answers).to_string(index=False))


if __name__ == "__main__":
    main()
