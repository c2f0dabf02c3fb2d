"""Grain and contact constants, read from the one place the workflow keeps each of them:

  contact law (kn, kt, gamma_n, gamma_t, mu, tangential_damping)
      the `material` of workflow/config/dem/rheometer.yaml, the base config of every DEM job;
  grain radius and density
      scene.radius and scene.density of reference/parameters.yaml, the parameter table that
      README and the report print (the rheometer's config leaves both at vibro's defaults).

The LAMMPS cross-check cases (workflow/lammps/parts/header.lmp) and the speed-against-error
impact use these grains and this contact law.
"""
import functools
from pathlib import Path

import yaml

from .parameters import load

REPO = Path(__file__).resolve().parents[3]
DEM_BASE = REPO / "workflow" / "config" / "dem" / "rheometer.yaml"
PARAMETERS = REPO / "reference" / "parameters.yaml"
CONTACT_KEYS = ("kn", "kt", "gamma_n", "gamma_t", "mu")


@functools.lru_cache(maxsize=None)
def contact(base=DEM_BASE):
    """The contact law of the DEM base config: kn, kt, gamma_n, gamma_t, mu as floats (YAML 1.1
    reads 6.1e7 as text) and tangential_damping as a bool."""
    m = yaml.safe_load(Path(base).read_text())["material"]
    out = {k: float(m[k]) for k in CONTACT_KEYS}
    out["tangential_damping"] = bool(m["tangential_damping"])
    return out


@functools.lru_cache(maxsize=None)
def grain(parameters=PARAMETERS):
    """The grains' radius [m] and density [kg/m^3], as floats."""
    rows = {r["key"]: r["value"] for r in load(parameters)}
    return {"radius": float(rows["scene.radius"]), "density": float(rows["scene.density"])}
