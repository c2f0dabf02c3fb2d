"""Writes the vibro config of one job of the convergence study (rules/convergence.smk).

  convergence_config.py pack BASE.yaml --section JSON --prep NAME --kind {vane,novane}
                        --packing OUT.csv --out OUT.yaml
  convergence_config.py run  BASE.yaml --section JSON --prep NAME --variant {vane,novane}
                        --amplitude-um A --frequency F --packing PACK.csv --out OUT.yaml

The section is the scale's `convergence` config: the preparation NAME's keys go under
scene.prepare (e.g. pour_shake), `scene` overrides the base scene (the smoke scale's reduced
apparatus), `time` gives dt, t0 and T, `pressure_Pa` and `seed` the rest. The configs are the
workflow's own (dem_config.py's pack_config and run_config), so a run here is the run the
figures' rules would make with the same windows and packing.
"""
import argparse
import json
import sys
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from dem_config import pack_config, run_config  # noqa: E402
from wfio import write_text_atomic  # noqa: E402


def merge(into, extra):
    """Deep merge of extra into the dict `into` (extra wins)."""
    for k, v in extra.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            merge(into[k], v)
        else:
            into[k] = v
    return into


def preparation(section, name):
    preps = section["preparations"]
    if name not in preps:
        raise SystemExit(f"convergence_config: preparation '{name}' is not one of {sorted(preps)}")
    return preps[name] or {}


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
    merge(base["scene"], sec.get("scene", {}))
    base["scene"].setdefault("prepare", {})
    merge(base["scene"]["prepare"], preparation(sec, a.prep))
    base["time"]["dt"] = sec["time"]["dt"]
    if "observe_every" in sec:
        base.setdefault("output", {})["observe_every"] = sec["observe_every"]
    p, seed = float(sec["pressure_Pa"]), int(sec.get("seed", 1))
    if a.mode == "pack":
        cfg = pack_config(base, p, seed, a.kind == "vane", a.packing)
        text = "# vibro convergence pack job (workflow/scripts/convergence_config.py)\n" + \
            yaml.safe_dump(cfg, sort_keys=False, default_flow_style=None)
    else:
        try:
            float(a.amplitude_um)
        except (TypeError, ValueError):
            ap.error(f"--amplitude-um is {a.amplitude_um!r}: expected a number (micrometres)")
        text = "# vibro convergence run job (workflow/scripts/convergence_config.py)\n" + \
            run_config(base, a.variant, a.amplitude_um, a.frequency, p, seed, a.packing,
                       sec["time"]["transient"], sec["time"]["measure"])
    write_text_atomic(a.out, text)


if __name__ == "__main__":
    main()
