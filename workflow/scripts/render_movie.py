"""A movie (GIF, matplotlib's Pillow writer) of a rheometer run's trajectory, beside Figure 2.

Input: RUN.h5 with a trajectory of several frames: /particles/grains and, where the run has
them, /particles/vane and /particles/lid (species 1 grain, 2 vane, 3 lid; radius [m]); the plate
lid, which is no particle, from /observables/lid_z; the container's dimensions from /parameters.
Each frame has two panels, drawn to scale (every sphere a disk of its own radius):
  left:  the side view (x, z) of the back half (y > 0) of the bed, the vane in front of it;
  right: the horizontal section through the vane's centre (|z - z_vane| < r), seen from above.
Grains are coloured by speed (one colour scale for the whole movie), the vane red, the lid grey.
Output: STEM.gif, STEM.png (the last frame) and STEM.json (provenance sidecar)."""
import json
import os
import sys
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import PillowWriter
from matplotlib.collections import EllipseCollection

from lib import figlib  # figlib selects the Agg backend before any figure is made
from lib.runfile import read_observable, read_parameters, read_trajectory
from lib.wfio import sha256_of, write_text_atomic

MM = 1e3  # drawn in millimetres


def read_run(path):
    """Every frame of the trajectory as arrays over all particles (groups joined)."""
    traj = read_trajectory(path)
    if not traj["groups"]:
        raise SystemExit(f"render_movie: {path} has no trajectory (/particles/<group>/position)")
    par = read_parameters(path)
    steps = traj["steps"]
    lid = read_observable(path, "lid_z", fields=("step", "value"), required=False)
    lid_z = np.interp(steps, *lid) if lid is not None else None
    if par.get("scene.kind") != "rheometer":
        raise SystemExit(f"render_movie: {path} is a '{par.get('scene.kind')}' run, "
                         "expected a rheometer")
    if len(steps) < 2:
        raise SystemExit(f"render_movie: {path} has {len(steps)} trajectory frame(s); a movie "
                         "needs several (set output.every to a fraction of the run's steps)")
    return dict(x=traj["x"], v=traj["v"], radius=traj["radius"], species=traj["species"],
                steps=steps, times=traj["times"], par=par, lid_z=lid_z)


def disks(ax, cx, cy, radius, colors, zorder=2):
    """Spheres as disks of their true size in data units."""
    d = 2 * radius * MM
    col = EllipseCollection(d, d, np.zeros_like(d), units="xy",
                            offsets=np.column_stack([cx, cy]) * MM, offset_transform=ax.transData,
                            facecolors=colors, edgecolors="none", zorder=zorder)
    ax.add_collection(col)


def container_profile(ax, par, top):
    rd, rc = par["scene.container.disk_radius"], par["scene.container.radius"]
    hc = par["scene.container.cone_height"]
    r = np.array([-rc, -rc, -rd, rd, rc, rc]) * MM
    z = np.array([top, hc, 0.0, 0.0, hc, top]) * MM
    ax.plot(r, z, color="0.25", lw=1.2, zorder=3)


def draw(fig, axes, run, k, cmap, vmax):
    par = run["par"]
    x, v, radius, species = run["x"][k], run["v"][k], run["radius"], run["species"]
    speed = np.linalg.norm(v, axis=1)
    grain_colors = cmap(np.clip(speed / vmax, 0, 1))
    colors = np.where((species == 2)[:, None], np.array(matplotlib.colors.to_rgba("crimson")),
                      np.where((species == 3)[:, None], np.array(matplotlib.colors.to_rgba("0.6")),
                               grain_colors))
    rc = par["scene.container.radius"]
    zc = par["scene.blade.center_z"] if "scene.blade.center_z" in par else 0.02
    lid_plate = run["lid_z"] is not None and not (species == 3).any()
    top_z = (run["lid_z"].max() if run["lid_z"] is not None else x[:, 2].max()) + 0.01
    side, above = axes
    for ax in axes:
        ax.clear()
        ax.set_aspect("equal")
    # Side: the back half, far grains first so nearer ones cover them; the vane on top.
    back = np.where((x[:, 1] > 0) | (species == 2))[0]
    back = back[np.argsort(-x[back, 1])]
    back = np.concatenate([back[species[back] != 2], back[species[back] == 2]])
    disks(side, x[back, 0], x[back, 2], radius[back], colors[back])
    container_profile(side, par, top_z)
    if lid_plate:
        side.plot([-rc * MM, rc * MM], [run["lid_z"][k] * MM] * 2, color="0.45", lw=3, zorder=3)
    side.set_xlim(-rc * MM * 1.05, rc * MM * 1.05)
    side.set_ylim(-2, top_z * MM)
    side.set_xlabel("x [mm]")
    side.set_ylabel("z [mm]")
    side.set_title("side view, back half (y > 0)", fontsize=9)
    # Above: the section through the vane's centre plane, lower spheres first.
    sec = np.where(np.abs(x[:, 2] - zc) < radius)[0]
    sec = sec[np.argsort(x[sec, 2])]
    sec = np.concatenate([sec[species[sec] != 2], sec[species[sec] == 2]])
    disks(above, x[sec, 0], x[sec, 1], radius[sec], colors[sec])
    t = np.linspace(0, 2 * np.pi, 200)
    # The wall at the section's height (the cone's radius there if the section cuts the funnel).
    hc, rd = par["scene.container.cone_height"], par["scene.container.disk_radius"]
    r_wall = rc if zc >= hc else rd + (rc - rd) * zc / hc
    above.plot(r_wall * MM * np.cos(t), r_wall * MM * np.sin(t), color="0.25", lw=1.2)
    above.set_xlim(-rc * MM * 1.05, rc * MM * 1.05)
    above.set_ylim(-rc * MM * 1.05, rc * MM * 1.05)
    above.set_xlabel("x [mm]")
    above.set_ylabel("y [mm]")
    where = "the vane's centre" if (species == 2).any() else "the vane's height (no vane)"
    above.set_title(f"section at {where}, z = {zc * MM:.3g} mm", fontsize=9)
    fig.suptitle(f"t = {run['times'][k]:.4f} s (step {run['steps'][k]}); A = "
                 f"{par['scene.amplitude'] * 1e6:.3g} um, f = {par['scene.frequency']:g} Hz, "
                 f"p = {par['scene.pressure']:g} Pa; grains coloured by speed, vane red, "
                 f"lid {'grey line (plate)' if lid_plate else 'grey'}",
                 fontsize=9)


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--run", required=True)
    p.add_argument("--fps", type=float, default=8.0)
    p.add_argument("--max-frames", type=int, default=60)
    p.add_argument("--dpi", type=int, default=80)
    args = p.parse_args()
    figlib.use_style()
    run = read_run(args.run)
    n_frames = len(run["steps"])
    frames = np.unique(np.linspace(0, n_frames - 1, min(args.max_frames, n_frames))
                       .round().astype(int))
    grains = run["species"] == 1
    speeds = np.linalg.norm(run["v"][frames][:, grains], axis=2)
    vmax = max(float(np.percentile(speeds, 95)), 1e-12)
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.6), gridspec_kw=dict(width_ratios=[1.35, 1]))
    fig.subplots_adjust(left=0.07, right=0.88, bottom=0.11, top=0.86, wspace=0.25)
    sm = matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(0, vmax * MM), cmap=cmap)
    fig.colorbar(sm, cax=fig.add_axes([0.9, 0.15, 0.018, 0.65]), label="grain speed [mm/s]")
    stem = Path(args.out)
    stem.parent.mkdir(parents=True, exist_ok=True)
    # The writer picks the format from the name: the temporary file keeps the .gif suffix.
    tmp = stem.with_name(f".{stem.name}.partial.{os.getpid()}.gif")
    try:
        writer = PillowWriter(fps=args.fps)
        with writer.saving(fig, str(tmp), dpi=args.dpi):
            for k in frames:
                draw(fig, axes, run, k, cmap, vmax)
                writer.grab_frame()
        os.replace(tmp, stem.with_suffix(".gif"))
    finally:
        if tmp.exists():
            tmp.unlink()
    draw(fig, axes, run, frames[-1], cmap, vmax)
    fig.savefig(stem.with_suffix(".png"), dpi=110)
    plt.close(fig)
    section = json.loads(args.section)
    record = figlib.sidecar(stem, [args.run], args.scale, section, rule=args.rule,
                            script=Path(sys.argv[0]),
                            extra=dict(frames=len(frames), fps=args.fps,
                                       time_span_s=[float(run["times"][frames[0]]),
                                                    float(run["times"][frames[-1]])]))
    record["outputs_sha256"][stem.with_suffix(".gif").name] = sha256_of(stem.with_suffix(".gif"))
    write_text_atomic(stem.with_suffix(".json"),
                      json.dumps(record, indent=2, sort_keys=True) + "\n")
    print(f"render_movie: {len(frames)} frames, t = {run['times'][frames[0]]:.4g} .. "
          f"{run['times'][frames[-1]]:.4g} s -> {stem.with_suffix('.gif')}")


if __name__ == "__main__":
    main()
