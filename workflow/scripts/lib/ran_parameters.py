"""What a scale's jobs ran with, for the report's parameter table and text (report_inputs.py).

The values come from what the workflow ran, never from reference/parameters.yaml:

  runs       each study run's /parameters (its resolved config, read with lib/runfile.py, the
             one reader of the run files) and its job config RUN.yaml beside RUN.h5 (the walls'
             friction, which /parameters does not carry);
  packings   the record of each packing the runs started from, PACKING.csv.geometry.yaml:
             `prepared_with` is the preparation the bed was made with (the scale's
             dem.pack_overrides included), `geometry` the scene it was made in; a run finds its
             packing through its own /parameters scene.packing;
  twoblock   the two-block job configs the scale wrote (results/<scale>/twoblock/JOB.yaml).

reference/parameters.yaml gives each row's meaning, unit, source and its reference value (the
seed's, or where the seed is silent the base config's), shown beside what ran. SPECS says, for
every row key of that file, where its value in the runs is found; a row without one is refused
(row_values), so no row can show the reference value as if it had run.
"""
import math
import os
import re
from pathlib import Path

import yaml

from . import runfile
from .latex import escape, number


class RanError(ValueError):
    pass


def _scalar(v):
    """numpy scalars as Python numbers (latex.number formats ints and floats apart)."""
    return v.item() if hasattr(v, "item") else v


def _onoff(v):
    return "on" if bool(v) else "off"


def _flat(d, prefix=""):
    """{a: {b: 1}} -> {'a.b': 1}."""
    out = {}
    for k, v in (d or {}).items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flat(v, key + "."))
        else:
            out[key] = v
    return out


# ---- reading ---------------------------------------------------------------------------------

def read_record(path):
    """A packing's record (its .geometry.yaml sidecar) as {path, kind, prepared, geometry,
    packing}; `prepared` is flat: settle_time, pour_shake.amplitude, ..., insertion.kind."""
    path = Path(path)
    doc = yaml.safe_load(path.read_text())
    if not isinstance(doc, dict) or "prepared_with" not in doc:
        raise RanError(f"{path}: not a packing record (no prepared_with section)")
    name = path.name[:-len(".geometry.yaml")] if path.name.endswith(".geometry.yaml") else path.name
    m = re.match(r"^([A-Za-z]+)_p[0-9.]+_s[0-9]+\.csv$", name)
    return {"path": str(path), "kind": m.group(1) if m else name,
            "prepared": _flat(doc.get("prepared_with")), "geometry": doc.get("geometry") or {},
            "packing": doc.get("packing") or {}}


def _same_file(a, b):
    return os.path.realpath(a) == os.path.realpath(b)


def read_run(label, path, records):
    """One study run: {label, path, params (/parameters), config (its job config), packing (its
    record, or None for a run that poured its own bed)}. `records` are the packing records
    given to the report; a run whose packing is not among them is refused, naming both."""
    params = {k: _scalar(v) for k, v in runfile.read_parameters(path).items()}
    cfg_path = Path(path).with_suffix(".yaml")
    if not cfg_path.is_file():
        raise RanError(f"{path}: its job config {cfg_path} is missing (the report reads the "
                       "walls' friction from it)")
    config = yaml.safe_load(cfg_path.read_text()) or {}
    packing = None
    pk = params.get("scene.packing") or ""
    if pk:
        sidecar = f"{pk}.geometry.yaml"
        found = [r for r in records if _same_file(r["path"], sidecar)]
        if not found:
            raise RanError(
                f"{path} started from the packing {pk}, whose record {sidecar} is not among the "
                f"packing records given to the report ({len(records)}: "
                f"{', '.join(r['path'] for r in records[:3])}{' ...' if len(records) > 3 else ''})")
        packing = found[0]
    return {"label": label, "path": str(path), "params": params, "config": config,
            "packing": packing}


def read(runs=(), records=(), twoblock=None):
    """What ran: runs are (label, RUN.h5) pairs (label: the variant), records the packings'
    .geometry.yaml files, twoblock {job: config}. Returns {runs, packings, twoblock}; `packings`
    are the records some run started from (in the order given), each with the labels of its runs,
    plus an entry per run that prepared its own bed (kind 'own')."""
    recs = [read_record(r) for r in records]
    rs = [read_run(label, path, recs) for label, path in runs]
    used = []
    for rec in recs:
        labels = sorted({r["label"] for r in rs if r["packing"] is rec})
        if labels:
            used.append(dict(rec, labels=labels))
    for r in rs:
        if r["packing"] is None:   # no packing: the run prepared its bed itself
            prep = {k[len("scene.prepare."):]: v for k, v in r["params"].items()
                    if k.startswith("scene.prepare.")}
            used.append({"path": r["path"], "kind": "own", "prepared": prep, "geometry": {},
                         "packing": {}, "labels": [r["label"]],
                         "pressure": r["params"].get("scene.pressure")})
    return {"runs": rs, "packings": used, "twoblock": dict(twoblock or {})}


# ---- where each row's value is ---------------------------------------------------------------

def _vane(p):
    return int(p.get("scene.vane", 0)) == 1


def _lid(p):
    return str(p.get("scene.lid.model", "spheres")) != "none"


def _spheres(p):
    return str(p.get("scene.lid.model", "spheres")) == "spheres"


def _param(key, when=None, fn=None):
    """The value of /parameters KEY of a run (None where `when` excludes the run)."""
    def get(run):
        p = run["params"]
        if (when and not when(p)) or key not in p:
            return None
        return fn(p[key]) if fn else p[key]
    return get


def _friction(run):
    # vibro records it in /parameters; a run made before it did has only its YAML, where an
    # absent key is vibro's default, true (docs/rheometer.md).
    if "scene.container.friction" in run["params"]:
        return _onoff(bool(run["params"]["scene.container.friction"]))
    cont = (run["config"].get("scene") or {}).get("container") or {}
    return _onoff(cont.get("friction", True))


def _blade(run):
    p = run["params"]
    return f"{p['scene.blade.long']} x {p['scene.blade.high']}" if _vane(p) else None


def _orientation(run):
    # vibro builds one blade only: in the x-z plane, turning about the vertical axis
    # (src/scenes/rheometer.cpp; docs/rheometer.md, Vane).
    return "horizontal" if _vane(run["params"]) else None


def _prep(sub, default=None):
    def get(pk):
        return pk["prepared"].get(sub, default)
    return get


def _insertion(pk):
    prep = pk["prepared"]
    if prep.get("insertion.kind", "random") == "lattice":
        return f"lattice (spacing {number(float(prep['insertion.spacing']) * 1e3)} mm)"
    return "random"


def _model(key, kinds=None):
    def get(job, cfg):
        m = cfg.get("model") or {}
        if kinds and m.get("kind", "two_block") not in kinds:
            return None
        return m.get(key)
    return get


def _springs(job, cfg):
    m = cfg.get("model") or {}
    k1, k2 = m.get("k1"), m.get("k2")
    if k1 is None:
        return None
    return k1 if k2 is None or k2 == k1 else f"{k1}, {k2}"


# key of reference/parameters.yaml -> (source, getter). Sources: run (the study runs, labelled
# by variant), packing (the packings' records, labelled by kind), twoblock (the job configs,
# labelled by job).
SPECS = {
    "scene.count": ("run", _param("scene.count")),
    "scene.radius": ("run", _param("scene.radius")),
    "scene.density": ("run", _param("scene.density")),
    "material.kn": ("run", _param("material.kn")),
    "material.kt": ("run", _param("material.kt")),
    "material.gamma_n": ("run", _param("material.gamma_n")),
    "material.gamma_t": ("run", _param("material.gamma_t")),
    "material.mu": ("run", _param("material.mu")),
    "material.tangential_damping": ("run", _param("material.tangential_damping", fn=_onoff)),
    "gravity": ("run", _param("gravity.z", fn=lambda g: -g)),
    "scene.container.radius": ("run", _param("scene.container.radius")),
    "scene.container.height": ("run", _param("scene.container.height")),
    "scene.container.disk_radius": ("run", _param("scene.container.disk_radius")),
    "scene.container.cone_height": ("run", _param("scene.container.cone_height")),
    "scene.container.friction": ("run", _friction),
    "scene.blade.long x high": ("run", _blade),
    "blade orientation": ("run", _orientation),
    "scene.blade.radius": ("run", _param("scene.blade.radius", _vane)),
    "scene.blade.spacing": ("run", _param("scene.blade.spacing", _vane)),
    "scene.blade.center_z": ("run", _param("scene.blade.center_z", _vane)),
    "scene.torque": ("run", _param("scene.torque", _vane)),
    "scene.lid.model": ("run", _param("scene.lid.model")),
    "scene.lid.count": ("run", _param("scene.lid.count_target", _spheres)),
    "scene.lid.radius": ("run", _param("scene.lid.radius", _spheres)),
    "scene.lid.gap": ("run", _param("scene.lid.gap", _lid)),
    "scene.pressure": ("run", _param("scene.pressure", _lid)),
    "scene.lid.mass": ("run", _param("scene.lid.mass", _lid)),
    "time.dt": ("run", _param("time.dt")),
    "neighbor.skin": ("run", _param("neighbor.skin")),
    "time.transient": ("run", _param("time.transient")),
    "time.measure": ("run", _param("time.measure")),
    "scene.prepare.insertion": ("packing", _insertion),
    "scene.prepare.settle_time": ("packing", _prep("settle_time")),
    "scene.prepare.pour_shake.amplitude": ("packing", _prep("pour_shake.amplitude")),
    "scene.prepare.pour_shake.frequency": ("packing", _prep("pour_shake.frequency")),
    "scene.prepare.pour_shake.duration": ("packing", _prep("pour_shake.duration")),
    "scene.prepare.pour_shake.taper": ("packing", _prep("pour_shake.taper")),
    "scene.prepare.compact.amplitude": ("packing", _prep("compact.amplitude")),
    "scene.prepare.compact.frequency": ("packing", _prep("compact.frequency")),
    "scene.prepare.compact.time": ("packing", _prep("compact.time")),
    "scene.prepare.rest_time": ("packing", _prep("rest_time")),
    "scene.prepare.lid_settle_time": ("packing", _prep("lid_settle_time")),
    "model.k1 = model.k2": ("twoblock", _springs),
    "model.gamma": ("twoblock", _model("gamma", ("two_block",))),
    "model.mass": ("twoblock", _model("mass")),
    "model.l0": ("twoblock", _model("l0", ("two_block",))),
    "model.beta": ("twoblock", _model("beta")),
    "model.alpha": ("twoblock", _model("alpha", ("one_particle",))),
}


def pairs(key, ran):
    """(label, value) of every job that has a value for row KEY."""
    if key not in SPECS:
        raise RanError(f"reference/parameters.yaml row {key!r}: lib/ran_parameters.SPECS does not "
                       "say where its value in the runs is; add it there")
    source, get = SPECS[key]
    if source == "run":
        items = [(r["label"], get(r)) for r in ran["runs"]]
    elif source == "packing":
        items = [(pk["kind"], get(pk)) for pk in ran["packings"]]
    else:
        items = [(job, get(job, cfg)) for job, cfg in sorted(ran["twoblock"].items())]
    return [(label, _scalar(v)) for label, v in items if v is not None]


def _key(v):
    """Values compared as the same when they print the same to 12 digits (0.29999999999999999
    and 0.3), numbers apart from texts."""
    if isinstance(v, bool):
        return ("t", _onoff(v))
    if isinstance(v, (int, float)):
        return ("n", float(f"{float(v):.12g}"))
    return ("t", str(v).strip())


def _text(v):
    return number(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else escape(v)


def _sort(values):
    return sorted(values, key=lambda v: (_key(v)[0], _key(v)[1]))


def summarize(found):
    """The LaTeX text of a row's values that ran: one value; values per label ('1.5 (fig7);
    1 (fig8\\_hooke)') when each label ran one value; else the list of values (a range when
    more than six). '' when nothing ran."""
    if not found:
        return ""
    distinct = {}
    for label, v in found:
        distinct.setdefault(_key(v), v)
    values = _sort(distinct.values())
    if len(values) == 1:
        return _text(values[0])
    per_label = {}
    for label, v in found:
        per_label.setdefault(label, set()).add(_key(v))
    if all(len(s) == 1 for s in per_label.values()) and len(values) <= 3:
        parts = []
        for v in values:
            labels = sorted(lb for lb, s in per_label.items() if _key(v) in s)
            names = ", ".join(escape(lb).replace(r"\_", r"\_\allowbreak{}") for lb in labels)
            parts.append(f"{_text(v)} ({names})")
        return "; ".join(parts)
    if len(values) <= 6:
        return ", ".join(_text(v) for v in values)
    nums = [float(v) for v in values if isinstance(v, (int, float))]
    if len(nums) == len(values):
        return f"{_text(min(nums))}--{_text(max(nums))} ({len(values)} values)"
    return ", ".join(_text(v) for v in values)


def differs(found, reference):
    """True when some value that ran is not the reference value."""
    ref = _key(reference)
    return any(_key(v) != ref for _, v in found)


def row_values(rows, ran):
    """{key: {text, differs, found}} for every row of the parameter file."""
    out = {}
    for r in rows:
        found = pairs(r["key"], ran)
        out[r["key"]] = {"found": found, "text": summarize(found),
                         "differs": bool(found) and differs(found, r["value"])}
    return out


def lid_members(ran):
    """The glued-sphere lid's members as placed (the square lattice's count), '' without one."""
    got = {_scalar(r["params"]["scene.lid.members"]) for r in ran["runs"]
           if _spheres(r["params"]) and "scene.lid.members" in r["params"]}
    return ", ".join(str(v) for v in sorted(got))


def values_of(ran, key, when=None):
    """The distinct values of /parameters KEY over the runs (sorted)."""
    got = {}
    for r in ran["runs"]:
        p = r["params"]
        if key in p and (when is None or when(p)):
            got.setdefault(_key(p[key]), p[key])
    return _sort(got.values())


def window_text(ran, key, fallback):
    """t0, T or dt of the runs for the text (the values that ran; `fallback`, the config's, when
    no run was read)."""
    vals = values_of(ran, key)
    if not vals:
        return number(fallback) if fallback is not None and not (
            isinstance(fallback, float) and math.isnan(fallback)) else "--"
    return ", ".join(number(v) for v in vals)
