"""Speed against error (rules/speed.smk; speed_impact.py, speed_table.py): the two-grain impact
run by `vibro dem` at a time step, and the table of the rheometer runs against their references.
"""
import math
import resource
import subprocess
from pathlib import Path

import yaml

from .material import grain
from .run_errors import series_means
from .runfile import read_observable, read_summary, read_trajectory
from .wfio import job_cpu_seconds

RADIUS = grain()["radius"]  # the rheometer's grain radius [m]


def impact(vibro, material, speed, dt, tmp):
    """One head-on impact at `speed` [m/s] with time step `dt`; `material` is a vibro material
    map (None: vibro's defaults). Returns a dict: restitution (relative velocity after /
    before), stored (peak energy stored in the contact: initial minus smallest kinetic energy),
    cpu_s (vibro's user time), loop_s (its step loop's wall time) and steps.
    bench/speed_vs_error uses it too."""
    gap = 1e-6
    steps = int(round((2 * RADIUS * 0.6 / speed + 2 * gap / speed) / dt)) + int(3e-3 / dt)
    cfg = {
        "scene": {"kind": "particles", "particles": [
            {"x": [-RADIUS - gap / 2, 0, 0], "v": [speed / 2, 0, 0]},
            {"x": [RADIUS + gap / 2, 0, 0], "v": [-speed / 2, 0, 0]}]},
        **({"material": material} if material is not None else {}),
        "time": {"dt": dt, "steps": steps, "max_impact_velocity": speed},
        "gravity": [0, 0, 0],
        "output": {"every": steps, "observe_every": 1, "trajectory": True},
    }
    path = Path(tmp) / f"impact_{speed:g}_{dt:g}"
    path.with_suffix(".yaml").write_text(yaml.safe_dump(cfg))
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    subprocess.run([vibro, "dem", str(path.with_suffix(".yaml")), "--out",
                    str(path.with_suffix(".h5"))], check=True, stderr=subprocess.PIPE)
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - cpu0
    run = path.with_suffix(".h5")
    v = read_trajectory(run, groups=["grains"])["v"][-1]
    (ke,) = read_observable(run, "kinetic_energy", fields=("value",))
    loop = float(read_summary(run)["loop_wall_time_s"])
    return dict(restitution=(v[1, 0] - v[0, 0]) / speed, stored=float(ke[0] - ke.min()),
                cpu_s=cpu, loop_s=loop, steps=steps)


QUANTITIES = [("K", "K", "K_stderr"), ("Omega", "mean_omega_deg_s", "mean_omega_stderr_deg_s"),
              ("lid_z", "lid_z_mean", "lid_z_stderr")]


def series_stderrs(path):
    """The autocorrelation errors of a run's K, <Omega> and lid height over its window
    (run_errors.series_means; docs/statistics.md) under the /summary error names, the engine's
    16-block errors moved to `<name>_block`; {} for a run file without series or parameters
    (the /summary errors are then used as they are)."""
    try:
        means = series_means(path)
        s = summary(path)
    except KeyError:
        return {}
    out = {}
    for col, (_, _, err) in zip(("K", "omega_deg_s", "lid_z"), QUANTITIES):
        if math.isfinite(means[col].stderr):
            out[err + "_block"] = s.get(err, math.nan)
            out[err] = means[col].stderr
    return out


def summary(path):
    """A run's /summary without its text values."""
    return {k: v for k, v in read_summary(path).items() if not isinstance(v, (bytes, str))}


def lid_underside_offset(run_h5):
    """How far the lid's underside sits below the z its run reports (0 for the plate, the lid
    radius for the glued spheres), from the run's config (RUN.yaml beside RUN.h5) and its
    packing's sidecar."""
    cfg_path = Path(run_h5).with_suffix(".yaml")
    scene = yaml.safe_load(cfg_path.read_text())["scene"]
    if scene.get("lid", {}).get("model", "spheres") == "plate":
        return 0.0
    packing = Path(scene["packing"])
    side = (cfg_path.parent / packing).with_name(packing.name + ".geometry.yaml")
    geometry = yaml.safe_load(side.read_text())["geometry"]
    return float(geometry["lid.radius"])


def read_runs(items):
    """The runs of KNOB:VALUE:RUN.h5:BENCHMARK.tsv items: ({(knob, value): summary with the lid's
    underside and the CPU seconds}, [(knob, value) in the given order])."""
    runs, order = {}, []
    for item in items:
        knob, value, path, bench = item.split(":", 3)
        s = summary(path)
        s.update(series_stderrs(path))
        s["lid_underside_z"] = float(s["lid_z_mean"]) - lid_underside_offset(path)
        s["lid_underside_stderr"] = s["lid_z_stderr"]
        s["cpu_s"] = job_cpu_seconds(path, bench)
        runs[(knob, value)] = s
        order.append((knob, value))
    return runs, order


def references(runs, order, production_dt):
    """The reference run of each knob: the finest dt for dt, the production dt's run for the
    skin and the fast mode, the first lid model for the lid."""
    dt_ref = next(k for k in order if k[0] == "dt")
    lid_ref = next(k for k in order if k[0] == "lid")
    if ("dt", production_dt) not in runs:
        raise SystemExit(f"speed_table: the dt list lacks the production dt {production_dt}: "
                         "the skin runs have no reference (config speed.dt_s)")
    return {"dt": runs[dt_ref], "skin": runs[("dt", production_dt)], "lid": runs[lid_ref],
            "mode": runs[("dt", production_dt)]}


def error_rows(runs, order, refs):
    """One row per run and quantity: result, reference, relative error with its standard error,
    and the run's cost."""
    rows = []
    for knob, value in order:
        ref = refs[knob]
        s = runs[(knob, value)]
        for q, key, err in QUANTITIES:
            if q == "lid_z" and knob in ("lid", "mode"):
                # Lid models differ: compare the underside (the bed's top).
                key, err = "lid_underside_z", "lid_underside_stderr"
            if key not in s or key not in ref:
                continue
            x, r = float(s[key]), float(ref[key])
            same = s is ref
            e = 0.0 if same else abs(x - r) / abs(r)
            ee = 0.0 if same else math.hypot(float(s[err]), float(ref[err])) / abs(r)
            rows.append(dict(study="rheometer", knob=knob,
                             value=float(value) if knob in ("dt", "skin") else value, quantity=q,
                             result=x, reference=r, error=e, error_err=ee,
                             cost_s=float(s["cpu_s"]),
                             loop_wall_time_s=float(s["loop_wall_time_s"]),
                             cost_per_step_ms=(1e3 * float(s["loop_wall_time_s"])
                                               / float(s["steps"]))))
    return rows
