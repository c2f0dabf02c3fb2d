"""Frames of a rheometer run's trajectory, drawn with matplotlib (render_movie.py, the workflow's
GIF beside Figure 2, and make_movie.py, the movie of one's own run).

A run is read from RUN.h5 (read_h5: the trajectory, the plate lid's height, the container's
dimensions from /parameters) or from a LAMMPS text dump written by `vibro dump` (read_dump:
`ITEM: ATOMS id type radius x y z vx vy vz ...`, type 1 grain, 2 vane member, 3 lid member; the
container's dimensions then come from a RUN.h5 given as geometry, else the walls are not drawn).
Each frame has two panels, drawn to scale (every sphere a disk of its own radius):
  left:  the side view (x, z) of the back half (y > 0) of the bed, the vane in front of it;
  right: the horizontal section through the vane's centre (|z - z_vane| < r), seen from above.
Grains are coloured by speed (one colour scale for the whole movie), the vane red, the lid grey.
"""
import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import EllipseCollection

from . import figlib  # figlib selects the Agg backend before any figure is made
from .runfile import read_observable, read_parameters, read_trajectory

MM = 1e3  # drawn in millimetres
VANE, LID = 2, 3  # species (= dump type) of the vane's and the lid's members


class MovieInputError(ValueError):
    """A run that cannot make a movie (no trajectory, one frame, not a rheometer)."""


def geometry_of(par):
    """The container and vane dimensions a frame needs, from a run's /parameters."""
    return dict(rc=float(par["scene.container.radius"]),
                rd=float(par["scene.container.disk_radius"]),
                hc=float(par["scene.container.cone_height"]),
                zc=float(par["scene.blade.center_z"]) if "scene.blade.center_z" in par else None)


def point_of(par):
    """The drive point for the frame's title (None where the run has no such keys)."""
    try:
        return dict(A=float(par["scene.amplitude"]), f=float(par["scene.frequency"]),
                    p=float(par["scene.pressure"]))
    except KeyError:
        return None


def _check_frames(path, steps):
    if len(steps) < 2:
        raise MovieInputError(
            f"{path} has {len(steps)} trajectory frame(s); a movie needs several: set "
            "output.every to a fraction of the run's steps (e.g. make_dem_config.py ... "
            "--set output.every=5000 for 40 frames of a 2e5-step run) and run it again")


def read_h5(path):
    """Every frame of RUN.h5's trajectory as arrays over all particles (groups joined)."""
    traj = read_trajectory(path)
    if not traj["groups"]:
        raise MovieInputError(f"{path} has no trajectory (/particles/<group>/position): the run "
                              "set output.trajectory: false")
    par = read_parameters(path)
    if par.get("scene.kind") != "rheometer":
        raise MovieInputError(f"{path} is a '{par.get('scene.kind')}' run, expected a rheometer")
    steps = traj["steps"]
    _check_frames(path, steps)
    lid = read_observable(path, "lid_z", fields=("step", "value"), required=False)
    lid_z = np.interp(steps, *lid) if lid is not None else None
    return dict(x=traj["x"], v=traj["v"], radius=traj["radius"], species=traj["species"],
                steps=steps, times=traj["times"], geometry=geometry_of(par), point=point_of(par),
                lid_z=lid_z)


def read_dump(path, geometry_run=None):
    """Every frame of a LAMMPS text dump (`vibro dump`'s columns, rows in the same order in
    every frame); the container's dimensions, the point and the plate lid's height from
    `geometry_run` (the RUN.h5 the dump was made from), if given."""
    steps, times, frames, cols, radius, species = [], [], [], None, None, None
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if line.startswith("ITEM: TIMESTEP"):
                steps.append(int(next(lines)))
            elif line.startswith("ITEM: TIME"):
                times.append(float(next(lines)))
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                n = int(next(lines))
            elif line.startswith("ITEM: ATOMS"):
                names = line.split()[2:]
                if cols is None:
                    need = {"type", "radius", "x", "y", "z", "vx", "vy", "vz"}
                    if not need <= set(names):
                        raise MovieInputError(f"{path}: the dump lacks the column(s) "
                                              f"{sorted(need - set(names))}")
                    cols = {c: names.index(c) for c in need}
                rows = np.array([next(lines).split() for _ in range(n)], dtype=float)
                frames.append(rows)
                if radius is None:
                    radius = rows[:, cols["radius"]]
                    species = rows[:, cols["type"]].astype(int)
    if not frames:
        raise MovieInputError(f"{path}: no 'ITEM: ATOMS' frame (not a LAMMPS text dump)")
    if len({len(f) for f in frames}) != 1:
        raise MovieInputError(f"{path}: the frames hold different particle counts")
    steps = np.array(steps)
    _check_frames(path, steps)
    data = np.stack(frames)
    x = data[:, :, [cols["x"], cols["y"], cols["z"]]]
    v = data[:, :, [cols["vx"], cols["vy"], cols["vz"]]]
    times = np.array(times) if len(times) == len(steps) else steps.astype(float)
    geometry, point, lid_z = None, None, None
    if geometry_run is not None:
        par = read_parameters(geometry_run)
        geometry, point = geometry_of(par), point_of(par)
        lid = read_observable(geometry_run, "lid_z", fields=("step", "value"), required=False)
        lid_z = np.interp(steps, *lid) if lid is not None else None
    return dict(x=x, v=v, radius=radius, species=species, steps=steps, times=times,
                geometry=geometry, point=point, lid_z=lid_z)


def select_frames(run, max_frames, t_from=None, t_to=None):
    """Indices of at most max_frames frames, evenly spread over those with t in [from, to]."""
    t = run["times"]
    ok = np.ones(len(t), bool)
    if t_from is not None:
        ok &= t >= t_from - 1e-12
    if t_to is not None:
        ok &= t <= t_to + 1e-12
    idx = np.flatnonzero(ok)
    if len(idx) == 0:
        bounds = [f"t >= {t_from:g} s" if t_from is not None else "",
                  f"t <= {t_to:g} s" if t_to is not None else ""]
        span = " and ".join(b for b in bounds if b)
        raise MovieInputError(f"no frame with {span} (the run's frames: t = {t[0]:.4g} .. "
                              f"{t[-1]:.4g} s)")
    pick = np.unique(np.linspace(0, len(idx) - 1, min(max_frames, len(idx))).round().astype(int))
    return idx[pick]


def speed_scale(run, frames):
    """Top of the grains' speed colour scale [m/s]: the 95th percentile over the frames."""
    grains = run["species"] == 1
    speeds = np.linalg.norm(run["v"][frames][:, grains], axis=2)
    return max(float(np.percentile(speeds, 95)), 1e-12)


def disks(ax, cx, cy, radius, colors, zorder=2):
    """Spheres as disks of their true size in data units."""
    d = 2 * radius * MM
    col = EllipseCollection(d, d, np.zeros_like(d), units="xy",
                            offsets=np.column_stack([cx, cy]) * MM, offset_transform=ax.transData,
                            facecolors=colors, edgecolors="none", zorder=zorder)
    ax.add_collection(col)


def container_profile(ax, geo, top):
    rd, rc, hc = geo["rd"], geo["rc"], geo["hc"]
    r = np.array([-rc, -rc, -rd, rd, rc, rc]) * MM
    z = np.array([top, hc, 0.0, 0.0, hc, top]) * MM
    ax.plot(r, z, color="0.25", lw=1.2, zorder=3)


def new_figure(vmax, cmap):
    """The movie's figure: the two panels and the speed colour bar."""
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.6), gridspec_kw=dict(width_ratios=[1.35, 1]))
    fig.subplots_adjust(left=0.07, right=0.88, bottom=0.11, top=0.86, wspace=0.25)
    sm = matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(0, vmax * MM), cmap=cmap)
    fig.colorbar(sm, cax=fig.add_axes([0.9, 0.15, 0.018, 0.65]), label="grain speed [mm/s]")
    return fig, axes


def draw(fig, axes, run, k, cmap, vmax):
    """Frame k of the run on the two panels (cleared first) and the figure's title."""
    geo = run["geometry"]
    x, v, radius, species = run["x"][k], run["v"][k], run["radius"], run["species"]
    speed = np.linalg.norm(v, axis=1)
    grain_colors = cmap(np.clip(speed / vmax, 0, 1))
    crimson, grey = (np.array(matplotlib.colors.to_rgba(c)) for c in ("crimson", "0.6"))
    colors = np.where((species == VANE)[:, None], crimson,
                      np.where((species == LID)[:, None], grey, grain_colors))
    rc = geo["rc"] if geo else float(np.abs(x[:, :2]).max()) + float(radius.max())
    zc = geo["zc"] if geo and geo["zc"] is not None else (
        float(x[species == VANE, 2].mean()) if (species == VANE).any() else 0.02)
    lid_plate = run["lid_z"] is not None and not (species == LID).any()
    top_z = (run["lid_z"].max() if run["lid_z"] is not None else x[:, 2].max()) + 0.01
    side, above = axes
    for ax in axes:
        ax.clear()
        ax.set_aspect("equal")
    # Side: the back half, far grains first so nearer ones cover them; the vane on top.
    back = np.where((x[:, 1] > 0) | (species == VANE))[0]
    back = back[np.argsort(-x[back, 1])]
    back = np.concatenate([back[species[back] != VANE], back[species[back] == VANE]])
    disks(side, x[back, 0], x[back, 2], radius[back], colors[back])
    if geo:
        container_profile(side, geo, top_z)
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
    sec = np.concatenate([sec[species[sec] != VANE], sec[species[sec] == VANE]])
    disks(above, x[sec, 0], x[sec, 1], radius[sec], colors[sec])
    if geo:
        # The wall at the section's height (the cone's radius there if it cuts the funnel).
        t = np.linspace(0, 2 * np.pi, 200)
        hc, rd = geo["hc"], geo["rd"]
        r_wall = rc if zc >= hc else rd + (rc - rd) * zc / hc
        above.plot(r_wall * MM * np.cos(t), r_wall * MM * np.sin(t), color="0.25", lw=1.2)
    above.set_xlim(-rc * MM * 1.05, rc * MM * 1.05)
    above.set_ylim(-rc * MM * 1.05, rc * MM * 1.05)
    above.set_xlabel("x [mm]")
    above.set_ylabel("y [mm]")
    where = "the vane's centre" if (species == VANE).any() else "the vane's height (no vane)"
    above.set_title(f"section at {where}, z = {zc * MM:.3g} mm", fontsize=9)
    pt = run["point"]
    point = (f"; A = {pt['A'] * 1e6:.3g} {figlib.UM}, f = {pt['f']:g} Hz, p = {pt['p']:g} Pa"
             if pt else "")
    fig.suptitle(f"t = {run['times'][k]:.4f} s (step {run['steps'][k]}){point}; grains coloured "
                 f"by speed, vane red, lid {'grey line (plate)' if lid_plate else 'grey'}",
                 fontsize=9)
