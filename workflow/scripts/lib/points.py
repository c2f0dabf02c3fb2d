"""The DEM runs a scale's config asks for (shared by rules/dem.smk and scale_cost.py).

A point is a dict with variant, A (micrometres, as text), f (Hz, text), p (Pa, text), seed.
File names carry these texts, so a run two studies share is made once."""


def dem_num(x):
    """A number as it appears in file names: 58e-6 m -> '58' (um), 100.0 -> '100'."""
    return f"{round(float(x), 9):g}"


# Packing kinds: kind -> (grains poured around the vane, lid model the bed settles under).
PACKING_KINDS = {"vane": (True, "spheres"), "novane": (False, "spheres"),
                 "plate": (True, "plate"), "novaneplate": (False, "plate")}


def packing_kind(variant, lid="spheres"):
    """Grains poured around the vane under the glued-sphere lid ('vane'), without the vane
    ('novane'), or under the plate lid, with the vane ('plate') or without ('novaneplate'):
    vibro refuses to put a lid on a bed that settled under the other lid model. `lid` is the
    scale's lid (config dem.lid): with 'plate' (the fast mode) the lidded studies settle under
    the plate; the lid-less wall-power runs keep the glued lid's bed without the vane (vibro
    takes a lid-less run's packing only from under the glued lid)."""
    if lid == "plate":
        return {"novane": "novaneplate", "wallpower": "novane"}.get(variant, "plate")
    return {"novane": "novane", "wallpower": "novane", "plate": "plate"}.get(variant, "vane")


def study_points(dem, name):
    s = dem["studies"][name]
    return [dict(variant=s["variant"], A=dem_num(a * 1e6), f=dem_num(f), p=dem_num(p), seed=seed)
            for a in s["amplitudes_m"] for f in s["frequencies_Hz"] for p in s["pressures_Pa"]
            for seed in range(1, int(s.get("seeds", 1)) + 1)]


def all_points(dem):
    """Every distinct run of every study."""
    seen = {}
    for name in sorted(dem["studies"]):
        for pt in study_points(dem, name):
            seen[(pt["variant"], pt["A"], pt["f"], pt["p"], pt["seed"])] = pt
    return list(seen.values())


def packings(dem):
    """(kind, p, seed) of every packing the runs start from."""
    lid = dem.get("lid", "spheres")
    return sorted({(packing_kind(pt["variant"], lid), pt["p"], pt["seed"])
                   for pt in all_points(dem)})


def speed_packings(cfg):
    """(kind, p, seed) of the packings the speed-against-error runs start from (rules/speed.smk:
    the first seed's, at the point's pressure, one per lid model)."""
    sp = cfg.get("speed")
    if not sp:
        return []
    p = dem_num(sp["point"]["pressure_Pa"])
    lids = set(sp["lid"]) | ({sp["fast"]["lid"]} if "fast" in sp else set())
    return sorted({("plate" if lid == "plate" else "vane", p, 1) for lid in lids})


def all_packings(cfg):
    """Every packing a whole config's DEM jobs make: the studies' and the speed runs'."""
    return sorted(set(packings(cfg["dem"])) | set(speed_packings(cfg)))
