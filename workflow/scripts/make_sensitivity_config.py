"""Writes the workflow config of one variant of the sensitivity study (issue 21.4).

  make_sensitivity_config.py --study workflow/config/sensitivity.yaml --variant NAME
      [--reference-packing PACK.csv] --out results/sensitivity/NAME/scale.yaml

The config is the study's `base` (workflow/config/quick.yaml) with scale NAME, results
RESULTS/sensitivity, the study's vibro, threads and studies, the bed's dem.pack_overrides and
the blade's centre (scene.blade.center_z) in every packing and run config (lib/sensitivity.py).
A variant with `blade_top_below_bed_top` needs --reference-packing: the reference variant's vane
packing, whose sidecar's packing.bed_top (the top of the highest grain) places the blade's top.
The config is checked against workflow/schemas/config.schema.yaml, so
`snakemake -s workflow/Snakefile --configfile OUT ...` runs it as any scale; its DEM job configs
are those of rules/sensitivity.smk, byte for byte (both go through make_dem_config.py --scale).
"""
import argparse
from pathlib import Path

import yaml

from lib.sensitivity import blade_center_z, blade_half_height, variant_config
from lib.wfio import write_text_atomic

SCHEMA = Path(__file__).resolve().parents[1] / "schemas" / "config.schema.yaml"


def check_schema(cfg):
    """The workflow's own check of a config (the Snakefile's validate), where jsonschema is."""
    try:
        import jsonschema
    except ImportError:  # Snakemake checks it again when the config is used
        return
    jsonschema.validate(cfg, yaml.safe_load(SCHEMA.read_text()))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--study", required=True)
    ap.add_argument("--variant", required=True)
    ap.add_argument("--reference-packing", help="the packing CSV whose bed top places the blade")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    study = yaml.safe_load(Path(a.study).read_text())
    if a.variant not in study["variants"]:
        ap.error(f"--variant {a.variant}: not one of {sorted(study['variants'])}")
    v = study["variants"][a.variant]
    base = yaml.safe_load(Path(study["base"]).read_text())
    vibro_base = yaml.safe_load(Path(base["dem"]["base"]).read_text())
    half = blade_half_height(vibro_base)
    top = None
    note = ""
    if "blade_top_below_bed_top" in v:
        if not a.reference_packing:
            ap.error(f"variant {a.variant} places its blade under a packing's bed top: give "
                     "--reference-packing")
        side = yaml.safe_load(Path(a.reference_packing + ".geometry.yaml").read_text())
        top = float(side["packing"]["bed_top"])
        note = (f"# blade top {v['blade_top_below_bed_top']['m']} m under the bed top {top:.6g} m"
                f" of {a.reference_packing}\n")
    center = blade_center_z(v, half, top)
    cfg = variant_config(study, a.variant, base, center)
    check_schema(cfg)
    head = (f"# Sensitivity study variant {a.variant} (workflow/scripts/make_sensitivity_config.py"
            f" from {a.study}): bed {v['bed']}, blade centre {center:.6g} m, top "
            f"{center + half:.6g} m\n" + note)
    write_text_atomic(a.out, head + yaml.safe_dump(cfg, sort_keys=False,
                                                   default_flow_style=None))


if __name__ == "__main__":
    main()
