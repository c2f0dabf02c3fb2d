"""The keys of a vibro rheometer config (`vibro dem`), for refusing a misspelt `--set KEY=VALUE`
before a config is written (make_dem_config.py, lib/jobconfig.py).

vibro refuses unknown keys itself, but only when the run starts, and without naming the keys it
knows. This is the tree its parser reads for `scene.kind: rheometer` (src/config/parse_scene.cpp
parse_rheometer, src/config/parse_sections.cpp, src/config/dem_config.cpp; README "DEM
configuration", docs/rheometer.md): a mapping is a section, None a value.
tests/workflow/test_own_point.py checks it against build/vibro, key by key.
"""
import difflib

RHEOMETER_KEYS = {
    "scene": {
        "kind": None, "amplitude": None, "frequency": None, "pressure": None, "vane": None,
        "torque": None, "packing": None, "save_packing": None, "count": None, "radius": None,
        "density": None,
        "container": {"disk_radius": None, "cone_height": None, "radius": None, "height": None,
                      "friction": None},
        "blade": {"long": None, "high": None, "radius": None, "spacing": None, "center_z": None,
                  "density": None},
        "lid": {"model": None, "count": None, "radius": None, "gap": None},
        "prepare": {"settle_time": None, "rest_time": None, "lid_settle_time": None,
                    "pour_shake": {"amplitude": None, "frequency": None, "duration": None,
                                   "taper": None},
                    "compact": {"amplitude": None, "frequency": None, "time": None}},
    },
    "material": {"kn": None, "kt": None, "gamma_n": None, "gamma_t": None, "mu": None,
                 "tangential_damping": None},
    "time": {"dt": None, "transient": None, "measure": None, "max_impact_velocity": None},
    "gravity": None,
    "drive": {"amplitude": None, "frequency": None, "phase": None, "offset": None,
              "velocity": None},
    "neighbor": {"skin": None, "prune_margin": None},
    "output": {"every": None, "observe_every": None, "energy": None, "trajectory": None,
               "snapshots": None},
    "stability": {"max_overlap_ratio": None},
    "seed": None,
}


def leaves(tree=RHEOMETER_KEYS, prefix=""):
    """Every dotted key of the tree (sections and values)."""
    for k, v in tree.items():
        yield prefix + k
        if isinstance(v, dict):
            yield from leaves(v, prefix + k + ".")


def unknown_key(dotted, tree=RHEOMETER_KEYS):
    """None when `dotted` is a key vibro reads (a value, a whole section, or anything under a
    value such as a list); otherwise the refusal: the key, and the known keys where it went
    wrong, closest first."""
    node, done = tree, []
    for part in dotted.split("."):
        if node is None:  # below a value (e.g. gravity): vibro says what it expects
            return None
        if part not in node:
            here = ".".join(done) or "the top level"
            known = sorted(node)
            near = difflib.get_close_matches(part, known, n=3, cutoff=0.5)
            text = (f"--set {dotted}: vibro knows no key '{part}' under {here}"
                    + (f" (did you mean {' or '.join(repr('.'.join(done + [n])) for n in near)}?)"
                       if near else "")
                    + f"; the keys there: {', '.join(known)}")
            return text
        node = node[part]
        done.append(part)
    return None
