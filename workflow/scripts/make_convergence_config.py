"""Writes the vibro config of one job of the convergence study (rules/convergence.smk).

  make_convergence_config.py pack BASE.yaml --section JSON --prep NAME --kind {vane,novane}
                             --packing OUT.csv --out OUT.yaml
  make_convergence_config.py run  BASE.yaml --section JSON --prep NAME --variant {vane,novane}
                             --amplitude-um A --frequency F --packing PACK.csv --out OUT.yaml

The section is the scale's `convergence` config: the preparation NAME's keys go under
scene.prepare (e.g. pour_shake), `scene` overrides the base scene (the smoke scale's reduced
apparatus), `time` gives dt, t0 and T, `pressure_Pa` and `seed` the rest. The configs are the
workflow's own (lib/jobconfig.py's pack_config and run_config, as make_dem_config.py's), so a
run here is the run the figures' rules would make with the same windows and packing.
"""
import argparse
import json

import yaml

from lib.jobconfig import convergence_base, pack_config, run_config
from lib.wfio import write_text_atomic


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("mode", choices=["pack", "run"])
    ap.add_argument("base")
    ap.add_argument("--section", required=True, help="the convergence config section (JSON)")
    ap.add_argument("--prep", required=True)
    ap.add_argument("--kind", choices=["vane", "novane"])
    ap.add_argument("--variant", choices=["vane", "novane"])
    ap.add_argument("--amplitude-um")
    ap.add_argument("--frequency", type=float)
    ap.add_argument("--packing", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    sec = json.loads(a.section)
    base = yaml.safe_load(open(a.base))
    convergence_base(base, sec, a.prep)
    p, seed = float(sec["pressure_Pa"]), int(sec.get("seed", 1))
    if a.mode == "pack":
        cfg = pack_config(base, p, seed, a.kind == "vane", a.packing)
        text = "# vibro convergence pack job (workflow/scripts/make_convergence_config.py)\n" + \
            yaml.safe_dump(cfg, sort_keys=False, default_flow_style=None)
    else:
        try:
            float(a.amplitude_um)
        except (TypeError, ValueError):
            ap.error(f"--amplitude-um is {a.amplitude_um!r}: expected a number (micrometres)")
        text = "# vibro convergence run job (workflow/scripts/make_convergence_config.py)\n" + \
            run_config(base, a.variant, a.amplitude_um, a.frequency, p, seed, a.packing,
                       sec["time"]["transient"], sec["time"]["measure"])
    write_text_atomic(a.out, text)


if __name__ == "__main__":
    main()
