"""Writes the vibro config of one DEM job: the base config plus the job's point.

  make_dem_config.py pack [BASE.yaml] [--scale CONFIG] --pressure P --seed S --vane {0,1}
                     [--lid {spheres,plate}] --packing OUT.csv --out OUT.yaml [--set KEY=VALUE]
  make_dem_config.py run  [BASE.yaml] [--scale CONFIG] --variant V --amplitude-um A --frequency F
                     --pressure P --seed S [--packing PACK.csv] [--transient T0 --measure T]
                     [--lid {spheres,plate}] --out OUT.yaml [--set KEY=VALUE]

--scale CONFIG (a workflow config, e.g. workflow/config/quick.yaml) makes the job the workflow's
job of that scale: its base config (dem.base, unless BASE.yaml is given), its preparation of the
bed (dem.pack_overrides, e.g. the compacting shaken pour), its time step and dem.overrides, its
lid (dem.lid) and window (dem.time; --transient and --measure may then be left out), applied by
the same code as the rules' (lib/jobconfig.py). Without --scale, BASE.yaml is taken as it is.
A --set KEY the rheometer config has no such key for is refused (exit 2), naming the keys there.

`vibro dem` on a pack config pours, compacts, drops the lid and saves OUT.csv (plus its geometry
sidecar). A run config without --packing makes vibro pour its own bed first (same seed, same
preparation); a --packing that does not exist is refused (exit 2) before anything is written.
Packing paths are written relative to the folder of OUT.yaml (vibro resolves them from there),
so a config stays valid wherever its folder and the packings are moved together.

Variants (docs/model.md, Observables; seed Appendix B):
  vane       vane turning under the torque, glued-sphere lid (eta and K)
  novane     no vane, lid (K-only studies)
  wallpower  no vane, no lid, walls without tangential force (wall power w_d)
  plate      like vane, but the lid is the analytic plate (speed against error)
`run --lid plate` puts the plate in place of a variant's glued-sphere lid (the fast mode, config
dem.lid); a variant without a lid keeps none.
A pack job prepares the packing (pour, compact, lid drop) and runs one step of measurement.
"""
import argparse
from pathlib import Path

import yaml

from lib.demkeys import unknown_key
from lib.jobconfig import (override_items, pack_config, run_config, scale_lid,
                           scale_pack_overrides, scale_run_overrides)
from lib.wfio import write_text_atomic


def load_scale(path, parser):
    """The `dem` section of a workflow config (--scale)."""
    try:
        cfg = yaml.safe_load(Path(path).read_text())
    except OSError as e:
        parser.error(f"--scale {path}: {e.strerror}")
    if not isinstance(cfg, dict) or not isinstance(cfg.get("dem"), dict):
        parser.error(f"--scale {path}: not a workflow config (no `dem` section; see "
                     "workflow/config/quick.yaml)")
    return cfg["dem"]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("mode", choices=["pack", "run"])
    p.add_argument("base", nargs="?", help="base vibro config (default with --scale: its dem.base)")
    p.add_argument("--scale", metavar="CONFIG",
                   help="workflow config whose DEM job this is (its overrides, lid, window)")
    p.add_argument("--out", required=True)
    p.add_argument("--pressure", type=float, required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--packing", help="pack: the CSV to write; run: the CSV to start from "
                   "(omit it to let vibro pour a bed first)")
    p.add_argument("--vane", type=int, choices=[0, 1])
    p.add_argument("--lid", choices=["spheres", "plate"], default=None,
                   help="pack: the lid model the bed settles under; run: plate replaces the "
                   "variant's glued-sphere lid")
    p.add_argument("--variant")
    p.add_argument("--amplitude-um")
    p.add_argument("--frequency", type=float)
    p.add_argument("--transient", type=float)
    p.add_argument("--measure", type=float)
    p.add_argument("--set", action="append", default=[], help="KEY=VALUE (YAML) override")
    a = p.parse_args()
    dem = load_scale(a.scale, p) if a.scale else None
    if dem is not None:
        # The scale's keys first, the user's --set after them (a later item wins).
        extra = scale_pack_overrides(dem) if a.mode == "pack" else scale_run_overrides(dem)
        a.set = override_items(extra) + a.set
        a.lid = a.lid or scale_lid(dem)
        a.base = a.base or dem["base"]
        if a.mode == "run":
            a.transient = dem["time"]["transient"] if a.transient is None else a.transient
            a.measure = dem["time"]["measure"] if a.measure is None else a.measure
    a.lid = a.lid or "spheres"
    if a.base is None:
        p.error("give BASE.yaml (e.g. workflow/config/dem/rheometer.yaml) or --scale CONFIG")
    for item in a.set:
        key, eq, _ = item.partition("=")
        if not eq:
            p.error(f"--set {item}: expected KEY=VALUE")
        refusal = unknown_key(key)
        if refusal:
            p.error(refusal)
    base = yaml.safe_load(open(a.base))
    if a.mode == "pack":
        for name in ("packing", "vane"):
            if getattr(a, name) is None:
                p.error(f"pack needs --{name}")
        text = "# vibro pack job (workflow/scripts/make_dem_config.py)\n" + yaml.safe_dump(
            pack_config(base, a.pressure, a.seed, a.vane, a.packing, a.lid, a.out, a.set),
            sort_keys=False, default_flow_style=None)
    else:
        for name in ("variant", "amplitude_um", "frequency", "transient", "measure"):
            if getattr(a, name) is None:
                p.error(f"run needs --{name.replace('_', '-')}")
        try:
            float(a.amplitude_um)
        except (TypeError, ValueError):
            p.error(f"--amplitude-um is {a.amplitude_um!r}: expected a number (micrometres)")
        if a.packing is not None and not Path(a.packing).is_file():
            p.error(f"--packing '{a.packing}': no such packing file (make one with "
                    f"`make_dem_config.py pack ... --packing {a.packing}` and `vibro dem` on that "
                    "config, or omit --packing and vibro pours a bed first)")
        text = "# vibro run job (workflow/scripts/make_dem_config.py)\n" + run_config(
            base, a.variant, a.amplitude_um, a.frequency, a.pressure, a.seed, a.packing,
            a.transient, a.measure, a.set, a.out, a.lid)
    write_text_atomic(a.out, text)


if __name__ == "__main__":
    main()
