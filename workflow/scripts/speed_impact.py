"""Contact-level part of speed against error: a head-on impact of two grains (the rheometer's
grain and material) run by `vibro dem` at several time steps; restitution coefficient and
peak overlap energy against the finest step.

  speed_impact.py --vibro build/vibro --material BASE.yaml --speeds 0.1 1 --dts 2.5e-6 1e-5 \
      --out T.csv
"""
import argparse
import tempfile

import pandas as pd
import yaml

from lib.speed import impact  # bench/speed_vs_error calls it as speed_impact.impact
from lib.wfio import write_csv_atomic


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vibro", required=True)
    ap.add_argument("--material", required=True, help="a vibro config; its `material` is used")
    ap.add_argument("--speeds", type=float, nargs="+", required=True)
    ap.add_argument("--dts", type=float, nargs="+", required=True, help="finest first")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    material = yaml.safe_load(open(a.material))["material"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for speed in a.speeds:
            res = {dt: impact(a.vibro, material, speed, dt, tmp) for dt in a.dts}
            ref = res[a.dts[0]]
            for dt in a.dts:
                run = res[dt]
                cost, steps = run["cpu_s"], run["steps"]
                for q, key in (("restitution", "restitution"), ("peak_stored_energy", "stored")):
                    val, r = run[key], ref[key]
                    rows.append(dict(study=f"impact {speed:g} m/s", knob="dt", value=dt,
                                     quantity=q, result=val, reference=r,
                                     error=abs(val - r) / abs(r), error_err=0.0, cost_s=cost,
                                     steps=steps))
    df = pd.DataFrame(rows)
    write_csv_atomic(df, a.out, float_format="%.8g")
    print(df.to_string(index=False))


if __name__ == "__main__":
    main()
