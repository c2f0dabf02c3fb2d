"""Paths, inputs and arguments of rules/sensitivity.smk (the sensitivity study, issue 21.4), so
that the rule file holds only its rules (`snakemake --lint`: no functions beside rules).

`Study(path)` reads workflow/config/sensitivity.yaml; variant `sv` lives in
RESULTS/SCALE/sv/, the results/<scale>/ of the variant's own workflow config, laid out as
rules/dem.smk lays a scale out (dem/packings/, dem/runs/, tables/, logs/).
"""
import json

import yaml

from .points import dem_num, packing_kind, study_points
from .sensitivity import MEASURED, blade_center_z, blade_half_height, variant_config


class ShellWord:
    """A value a rule's shell command uses, passed through `params:` without becoming a rerun
    trigger: Snakemake records only params of builtin types, and the interpreter's path (which
    differs between machines) must not rerun finished jobs. Formats as its text ({x}, {x:q})."""

    __slots__ = ("text",)

    def __init__(self, value):
        self.text = str(value)

    def __str__(self):
        return self.text

    def __format__(self, spec):
        return format(self.text, spec)

    def __repr__(self):
        return f"ShellWord({self.text!r})"


class Study:
    def __init__(self, path):
        self.path = path
        with open(path) as f:
            self.cfg = yaml.safe_load(f)
        with open(self.cfg["base"]) as f:
            self.base = yaml.safe_load(f)
        self.dem = self.base["dem"]
        self.root = f"{self.cfg['results']}/{self.cfg['scale']}"
        self.vibro = self.cfg["vibro"]
        self.threads = int(self.cfg["threads"])
        self.variants = self.cfg["variants"]
        self.groups = self.cfg["groups"]
        self.baseline = self.cfg["baseline"]
        self.variant_re = "|".join(sorted(self.variants))
        self.group_re = "|".join(sorted(self.groups))
        self.study_re = "|".join(MEASURED)
        self.pressures = sorted(float(p) for p in
                                self.cfg["studies"]["fig4_eta_pressure"]["pressures_Pa"])
        self.lid = self.dem.get("lid", "spheres")

    # ---- paths (those of rules/dem.smk under the variant's config)
    def dir(self, sv):
        return f"{self.root}/{sv}"

    def kind(self, variant):
        """The packing kind a run of `variant` (vane, novane) starts from."""
        return packing_kind(variant, self.lid)

    def packing_file(self, sv, kind, p, seed=1):
        return f"{self.dir(sv)}/dem/packings/{kind}_p{p}_s{seed}.csv"

    def run_file(self, sv, pt, ext="h5"):
        return (f"{self.dir(sv)}/dem/runs/{pt['variant']}/p{pt['p']}_s{pt['seed']}/"
                f"A{pt['A']}um_f{pt['f']}Hz.{ext}")

    def points(self, study):
        return study_points({"studies": self.cfg["studies"]}, study)

    def studies_of(self, sv):
        """The tables the target makes for sv: the vane set, and the no-vane set unless the
        variant takes K from another (novane: false)."""
        return [s for s in MEASURED
                if s != "fig5_K_pressure" or self.variants[sv].get("novane", True)]

    def run_files(self, sv, study):
        return [self.run_file(sv, pt) for pt in self.points(study)]

    def summarize_points(self, sv, study):
        """dem_summarize.py's VARIANT:A:F:P:SEED:RUN.h5 arguments."""
        return [f"{pt['variant']}:{pt['A']}:{pt['f']}:{pt['p']}:{pt['seed']}:"
                f"{self.run_file(sv, pt)}" for pt in self.points(study)]

    # ---- the variant's config
    def reference(self, sv):
        """The packing whose bed top places sv's blade (blade_top_below_bed_top), or None."""
        spec = self.variants[sv].get("blade_top_below_bed_top")
        if not spec:
            return None
        return self.packing_file(spec["reference"], "vane", dem_num(spec["pressure_Pa"]))

    def reference_inputs(self, sv):
        ref = self.reference(sv)
        return [ref, f"{ref}.geometry.yaml"] if ref else []

    def reference_args(self, sv):
        ref = self.reference(sv)
        return ["--reference-packing", ref] if ref else []

    def config_digest(self, sv):
        """What the variant's config holds, as one parameter: a change to it (bed, blade, the
        base scale's dem section, the studies, the binary's path) remakes the config and what
        follows; comments of sensitivity.yaml and the sections of the base scale's config that
        the variant does not use do not."""
        v = self.variants[sv]
        with open(self.dem["base"]) as f:
            half = blade_half_height(yaml.safe_load(f))
        center = (blade_center_z(v, half) if "blade_center_z" in v
                  else {"from": v["blade_top_below_bed_top"]})
        cfg = variant_config(self.cfg, sv, self.base, center)
        return json.dumps({"dem": cfg["dem"], "vibro": cfg["vibro"], "results": cfg["results"],
                           "variant": v}, sort_keys=True)

    # ---- the table
    def table_inputs(self, group):
        """Everything the table of `group` reads: each variant's config, tables and vane
        packings' sidecars, and the no-vane table of the variant it takes K from."""
        out = []
        for sv in self.groups[group]:
            out.append(f"{self.dir(sv)}/scale.yaml")
            for s in self.studies_of(sv):
                out += [f"{self.dir(sv)}/tables/{s}.csv", f"{self.dir(sv)}/tables/{s}_runs.csv"]
            out += [f"{self.packing_file(sv, 'vane', dem_num(p))}.geometry.yaml"
                    for p in self.pressures]
            k_from = self.variants[sv].get("K_from")
            if k_from:
                out.append(f"{self.dir(k_from)}/tables/fig5_K_pressure.csv")
        return out

    def table_args(self, group):
        """sensitivity_analysis.py's --variant NAME DIR K_DIR items of `group`."""
        out = []
        for sv in self.groups[group]:
            out += ["--variant", sv, self.dir(sv), self.dir(self.variants[sv].get("K_from", sv))]
        return out
