"""Speed against error table: rheometer runs with one shortcut each, against the reference
run (the finest dt for dt; the production dt's run for the skin; the first lid model, the
glued spheres, for the lid; the production setting, the default mode, for the fast mode's run,
knob `mode`), plus the impact table.

  speed_table.py --impact impact.csv --production-dt DT --out speed_vs_error.csv \
      KNOB:VALUE:RUN.h5:BENCHMARK.tsv ...

cost_s is the run's CPU time as vibro records it (lib/wfio.job_cpu_seconds: loading the packing
included); for a run written before vibro recorded it, the Snakemake benchmark file's, which
misses up to 30 s at the end of a job.

The lid height of runs with different lid models is compared at the lid's underside: the
plate's z is its underside, the glued lid's z its members' centres, one lid radius higher (the
radius from the packing's sidecar, `lid.radius`).

For K and <Omega> the "error" is |x - x_ref| / |x_ref| with its standard error from the two
runs' block-average errors: runs that differ in dt follow different chaotic trajectories, so an
error within about two standard errors is not resolved from the statistical noise.
"""
import argparse

import pandas as pd

from lib.speed import error_rows, read_runs, references
from lib.wfio import write_csv_atomic


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--impact", required=True)
    ap.add_argument("--production-dt", required=True, help="dt of the skin and lid runs (text)")
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    runs, order = read_runs(a.runs)
    rows = error_rows(runs, order, references(runs, order, a.production_dt))
    table = pd.concat([pd.DataFrame(rows), pd.read_csv(a.impact)], ignore_index=True)
    write_csv_atomic(table, a.out, float_format="%.6g")
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
