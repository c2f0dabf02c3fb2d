"""Solid fraction of the rheometer packing against the shaken pour's strength and duration.

  packing_study.py --vibro build/vibro --base workflow/config/dem/rheometer.yaml
                   [--amplitudes-m 5e-4 1e-3 --durations-s 0.5 1 --frequency-hz 50]
                   [--cases A:F:DURATION:TAPER ...] [--loose] [--vane 1] [--seed 1]
                   --work DIR --out OUT.csv

One `vibro dem` pack job per (amplitude, duration) of the grid, per --cases entry (amplitude
[m], frequency [Hz], duration and taper [s] of scene.prepare.pour_shake), and, with --loose,
one without the shaken pour (today's protocol), each preparing a full-size packing exactly as
the workflow's pack jobs do (the base config's scene.prepare with scene.prepare.pour_shake set),
then reading the solid fraction, bed height and lid height from the packing's sidecar. Also
records the CPU time of each job. The packings are left in DIR.
"""
import argparse
import resource
import subprocess
import time
from pathlib import Path

import pandas as pd
import yaml

from lib.jobconfig import pack_config
from lib.wfio import write_csv_atomic, write_text_atomic


def prepare(vibro, base, work, name, pour_shake, vane, seed, pressure):
    packing = work / f"{name}.csv"
    cfg = pack_config(base, pressure, seed, vane, str(packing))
    cfg["scene"].setdefault("prepare", {})["pour_shake"] = pour_shake
    path = work / f"{name}.yaml"
    write_text_atomic(str(path), yaml.safe_dump(cfg, sort_keys=False))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.time()
    subprocess.run([vibro, "dem", str(path), "--out", str(work / f"{name}.h5"), "--threads", "1"],
                   check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    side = yaml.safe_load(open(str(packing) + ".geometry.yaml"))
    rec = side["packing"]
    return dict(name=name, pour_shake_amplitude_m=pour_shake["amplitude"],
                pour_shake_frequency_Hz=pour_shake["frequency"],
                pour_shake_duration_s=pour_shake["duration"],
                pour_shake_taper_s=pour_shake.get("taper", 0.0),
                Gamma_pour=(2 * 3.141592653589793 * pour_shake["frequency"]) ** 2
                * pour_shake["amplitude"] / 9.81,
                solid_fraction=rec["solid_fraction"], bed_height_m=rec["bed_height"],
                lid_z_m=rec["lid_z"], bed_top_m=rec["bed_top"],
                cpu_s=(after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime),
                wall_s=time.time() - t)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--vibro", required=True)
    ap.add_argument("--base", required=True)
    ap.add_argument("--amplitudes-m", type=float, nargs="*", default=[])
    ap.add_argument("--durations-s", type=float, nargs="*", default=[])
    ap.add_argument("--frequency-hz", type=float, default=50.0)
    ap.add_argument("--cases", nargs="*", default=[], help="A:F:DURATION:TAPER")
    ap.add_argument("--loose", action="store_true", help="also today's protocol (no shaken pour)")
    ap.add_argument("--vane", type=int, choices=[0, 1], default=1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--pressure", type=float, default=92.0)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    base = yaml.safe_load(open(a.base))
    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    cases = []
    if a.loose:
        cases.append(("loose", dict(amplitude=0.0, frequency=a.frequency_hz, duration=0.0)))
    for amp in a.amplitudes_m:
        for d in a.durations_s:
            cases.append((f"A{amp * 1e3:g}mm_f{a.frequency_hz:g}Hz_d{d:g}s",
                          dict(amplitude=amp, frequency=a.frequency_hz, duration=d)))
    for item in a.cases:
        amp, f, d, taper = (float(x) for x in item.split(":"))
        cases.append((f"A{amp * 1e3:g}mm_f{f:g}Hz_d{d:g}s_taper{taper:g}s",
                      dict(amplitude=amp, frequency=f, duration=d, taper=taper)))
    rows = []
    for name, ps in cases:
        row = prepare(a.vibro, base, work, name, ps, a.vane, a.seed, a.pressure)
        row.update(vane=a.vane, seed=a.seed, pressure_Pa=a.pressure)
        print(f"{name}: phi = {row['solid_fraction']:.4f}, bed height "
              f"{row['bed_height_m'] * 1e3:.2f} mm, {row['cpu_s']:.0f} s CPU", flush=True)
        rows.append(row)
        # Written after every case, so a long study interrupted keeps what it measured.
        write_csv_atomic(pd.DataFrame(rows), a.out, float_format="%.6g")


if __name__ == "__main__":
    main()
