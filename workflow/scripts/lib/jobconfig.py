"""The vibro job configs the workflow writes (make_dem_config.py, make_twoblock_config.py,
make_convergence_config.py; packing_study.py): a base config plus one job's point.

DEM variants (docs/model.md, Observables; seed Appendix B):
  vane       vane turning under the torque, glued-sphere lid (eta and K)
  novane     no vane, lid (K-only studies)
  wallpower  no vane, no lid, walls without tangential force (wall power w_d)
  plate      like vane, but the lid is the analytic plate (speed against error)
Packing paths are written relative to the folder of the config (vibro resolves them from there).
"""
import copy
import os
from pathlib import Path

import yaml

VARIANTS = {
    "vane": {"vane": True, "lid": "spheres", "wall_friction": True},
    "novane": {"vane": False, "lid": "spheres", "wall_friction": True},
    "wallpower": {"vane": False, "lid": "none", "wall_friction": False},
    "plate": {"vane": True, "lid": "plate", "wall_friction": True},
}


def _set_path(cfg, dotted, value):
    node = cfg
    keys = dotted.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    node[keys[-1]] = value


def apply_overrides(cfg, overrides):
    """KEY=VALUE items (dotted key, YAML value) set into cfg (--set, config dem.*overrides)."""
    for item in overrides:
        key, _, text = item.partition("=")
        _set_path(cfg, key, yaml.safe_load(text))


def relative_to_config(path, out):
    """PATH as vibro should read it from the config OUT: relative to OUT's folder."""
    return os.path.relpath(Path(path).resolve(), Path(out).resolve().parent)


def pack_config(base, pressure, seed, vane, packing, lid="spheres", out=None, overrides=()):
    cfg = copy.deepcopy(base)
    sc = cfg["scene"]
    sc.update(pressure=pressure, vane=bool(vane), amplitude=0.0, frequency=100.0,
              save_packing=(relative_to_config(packing, out) if out
                            else str(Path(packing).resolve())))
    sc["lid"] = {"model": lid}
    cfg["seed"] = int(seed)
    dt = float(cfg["time"]["dt"])
    cfg["time"].update(transient=dt, measure=dt)
    apply_overrides(cfg, overrides)   # e.g. the scale's preparation (config dem.pack_overrides)
    return cfg


def run_config(base, variant, amplitude_um, frequency, pressure, seed, packing, transient,
               measure, overrides=(), out=None, lid="spheres"):
    if variant not in VARIANTS:
        raise SystemExit(f"make_dem_config: variant '{variant}' is not one of {sorted(VARIANTS)}")
    v = VARIANTS[variant]
    cfg = copy.deepcopy(base)
    sc = cfg["scene"]
    sc.update(pressure=pressure, vane=v["vane"], frequency=frequency)
    if packing is not None:
        sc["packing"] = relative_to_config(packing, out) if out else str(Path(packing).resolve())
    sc["lid"] = {"model": "plate" if lid == "plate" and v["lid"] == "spheres" else v["lid"]}
    sc.setdefault("container", {})["friction"] = v["wall_friction"]
    cfg["seed"] = int(seed)
    cfg["time"].update(transient=transient, measure=measure)
    # One full frame at the run's end (every particle, vane and lid members with body ids):
    # what Figure 2 renders, and a state any run can be looked at in (docs/rheometer.md).
    cfg.setdefault("output", {})["snapshots"] = [round(transient + measure, 12)]
    apply_overrides(cfg, overrides)
    # The amplitude is written as the decimal text of the job's name (58e-6, not
    # 5.7999999999999995e-05), so the value vibro parses is the one the config states.
    text = yaml.safe_dump(cfg, sort_keys=False, default_flow_style=None)
    return text.replace("  kind: rheometer\n",
                        f"  kind: rheometer\n  amplitude: {amplitude_um}e-6\n", 1)


# What a scale (a workflow config's `dem` section) adds to the job configs, beyond the point:
# the rules (rules/dem.smk, viewing.smk, speed.smk) pass these as --set items and --lid, and
# `make_dem_config.py --scale CONFIG` applies the same, so that a point made by hand is the
# workflow's point.
def scale_lid(dem):
    """The lid of the scale's lidded variants and of the packings they settle under."""
    return dem.get("lid", "spheres")


def scale_pack_overrides(dem):
    """Dotted keys set in every packing config of the scale (the bed's preparation)."""
    return dict(dem.get("pack_overrides", {}))


def scale_run_overrides(dem):
    """Dotted keys set in every run config of the scale: its time step and dem.overrides."""
    return {"time.dt": dem["time"]["dt"], **dem.get("overrides", {})}


def override_items(overrides):
    """{dotted key: value} as the KEY=VALUE items of --set (values as JSON, which is YAML)."""
    import json
    return [f"{k}={json.dumps(v, sort_keys=True)}" for k, v in overrides.items()]


REPLACED_WHOLE = {"sweep"}


def twoblock_merge(base, override, top=True):
    """The two-block base config with the scale's overrides: mappings merge key by key
    (recursively), everything else is replaced; `sweep` is replaced as a whole (vibro accepts
    exactly one of sweep.f and sweep.Gamma). Returns a new dict."""
    out = copy.deepcopy(base)
    for key, value in override.items():
        if (isinstance(value, dict) and isinstance(out.get(key), dict)
                and not (top and key in REPLACED_WHOLE)):
            out[key] = twoblock_merge(out[key], value, top=False)
        else:
            out[key] = copy.deepcopy(value)
    return out


def deep_merge(into, extra):
    """Deep merge of extra into the dict `into` (extra wins)."""
    for k, v in extra.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            deep_merge(into[k], v)
        else:
            into[k] = v
    return into


def preparation(section, name):
    preps = section["preparations"]
    if name not in preps:
        raise SystemExit(f"make_convergence_config: preparation '{name}' is not one of "
                         f"{sorted(preps)}")
    return preps[name] or {}


def convergence_base(base, sec, prep):
    """The base config of the convergence study's jobs: the section's scene overrides, the
    preparation's keys under scene.prepare, its dt and observe_every (base is changed)."""
    deep_merge(base["scene"], sec.get("scene", {}))
    base["scene"].setdefault("prepare", {})
    deep_merge(base["scene"]["prepare"], preparation(sec, prep))
    base["time"]["dt"] = sec["time"]["dt"]
    if "observe_every" in sec:
        base.setdefault("output", {})["observe_every"] = sec["observe_every"]
    return base
