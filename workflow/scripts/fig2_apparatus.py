"""Figure 2: the simulated apparatus, rendered from the final state of a real run: the
container's walls (cylinder, funnel, floor disk) as lines, the grains cut away in front of the
vane's plane and coloured by speed, the vane's members and the lid's members.

The blade is seen face-on, whatever angle it has turned to by the end of the run: the scene is
drawn in the frame turned with the vane about the container's (vertical) axis, x' along the
blade (its long direction, from its members' positions) and y' normal to it, looking along +y'
(the container is axisymmetric, so only the particles turn). Seen in the lab frame at the angle
the run ended on, the blade could show only its edge, a thin red strip.

Input: the run's RUN.h5: its last snapshot (/particles/snapshots, every particle with its body
id), the lid's height at that snapshot and /parameters for the container's geometry."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lib import figlib
from lib.runfile import read_last_snapshot, read_parameters


# Drawing order, back to front (the camera looks along +y from y < 0; mplot3d's own order, by
# each collection's nearest point, may put the grains' top layer over the blade): the walls'
# far side, the grains behind the blade's plane, the lid, the blade, the walls' near side.
Z_WALL_BACK, Z_GRAINS, Z_LID, Z_VANE, Z_WALL_FRONT = 1, 2, 3, 4, 5


def container_lines(ax, rd, rc, hc, top):
    """The floor disk's rim, the funnel's top rim and the cylinder's top as circles, and twelve
    funnel-and-wall lines; each split into its far (y > 0) and near (y < 0) side."""
    for rad, z in [(rd, 0.0), (rc, hc), (rc, top)]:
        for t, zo in ((np.linspace(0, np.pi, 61), Z_WALL_BACK),
                      (np.linspace(np.pi, 2 * np.pi, 61), Z_WALL_FRONT)):
            ax.plot(rad * np.cos(t), rad * np.sin(t), np.full_like(t, z), color="0.35", lw=0.7,
                    zorder=zo)
    for phi in np.linspace(0, 2 * np.pi, 12, endpoint=False):
        c, s = np.cos(phi), np.sin(phi)
        ax.plot([rd * c, rc * c, rc * c], [rd * s, rc * s, rc * s], [0.0, hc, top], color="0.6",
                lw=0.5, zorder=Z_WALL_BACK if s > 0 else Z_WALL_FRONT)


def blade_angle(x, y):
    """Direction of the blade's long axis in the horizontal plane [rad, in (-pi/2, pi/2]]: the
    principal axis of its members' (x, y) positions; 0 without a vane."""
    if len(x) < 2:
        return 0.0
    xy = np.column_stack([x, y]) - np.mean(np.column_stack([x, y]), axis=0)
    w, v = np.linalg.eigh(xy.T @ xy)
    ux, uy = v[:, np.argmax(w)]
    phi = float(np.arctan2(uy, ux))
    if phi <= -np.pi / 2:
        phi += np.pi
    elif phi > np.pi / 2:
        phi -= np.pi
    return phi


def turn(frame, phi):
    """The particles' positions and velocities in the frame turned by phi about the z axis."""
    c, s = np.cos(phi), np.sin(phi)
    out = frame.copy()
    out["x"], out["y"] = c * frame["x"] + s * frame["y"], -s * frame["x"] + c * frame["y"]
    out["vx"], out["vy"] = c * frame["vx"] + s * frame["vy"], -s * frame["vx"] + c * frame["vy"]
    return out


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--run", required=True)
    args = p.parse_args()
    figlib.use_style()
    par = read_parameters(args.run)
    snap = read_last_snapshot(args.run)
    if snap is None:
        raise SystemExit(f"fig2: {args.run} has no /particles/snapshots (the run's config "
                         "needs output.snapshots; workflow/scripts/make_dem_config.py sets it)")
    x, v, t_end, body, names = snap["x"], snap["v"], snap["time"], snap["body"], snap["names"]
    lid_z = snap["lid_z"]
    st = pd.DataFrame(dict(x=x[:, 0], y=x[:, 1], z=x[:, 2], vx=v[:, 0], vy=v[:, 1], vz=v[:, 2],
                           body=body))
    n = int((body < 0).sum())
    vane0 = st[st["body"] == names.index("vane")] if "vane" in names else st.iloc[0:0]
    phi = blade_angle(vane0["x"].to_numpy(), vane0["y"].to_numpy())
    st = turn(st, phi)  # from here on x' along the blade, y' normal to it
    grains = st[st["body"] < 0]
    members_of = {name: st[st["body"] == k] for k, name in enumerate(names)}
    lid = members_of.get("lid", st.iloc[0:0])
    vane = members_of.get("vane", st.iloc[0:0])

    # The scene is twice as wide as high: a wide, short figure, the 3D box zoomed to fill it and
    # the colour bar close by, so the drawing has no large blank margins.
    fig = plt.figure(figsize=(6.0, 4.2))
    ax = fig.add_subplot(projection="3d")
    ax.computed_zorder = False  # the painter's order above, not mplot3d's
    fig.subplots_adjust(left=-0.12, right=0.93, bottom=0.0, top=0.93)
    mm = 1e3
    rd = float(par["scene.container.disk_radius"])
    rc = float(par["scene.container.radius"])
    hc = float(par["scene.container.cone_height"])
    top = (lid_z + 0.012) if lid_z is not None else float(grains["z"].max()) + 0.012
    container_lines(ax, rd * mm, rc * mm, hc * mm, top * mm)
    back = grains[grains["y"] > 0]  # cut away the half in front of the blade to show it
    speed = np.sqrt(back["vx"] ** 2 + back["vy"] ** 2 + back["vz"] ** 2)
    sc = ax.scatter(back["x"] * mm, back["y"] * mm, back["z"] * mm, c=speed * mm, s=14,
                    cmap="viridis", depthshade=False, linewidths=0, zorder=Z_GRAINS)
    ax.scatter(vane["x"] * mm, vane["y"] * mm, vane["z"] * mm, color="crimson", s=30,
               depthshade=False, label=f"vane ({len(vane)} spheres)", zorder=Z_VANE)
    lid_back = lid[lid["y"] > 0]
    ax.scatter(lid_back["x"] * mm, lid_back["y"] * mm, lid_back["z"] * mm, color="0.55", s=5,
               depthshade=False, label=f"lid ({len(lid)} spheres, back half)", zorder=Z_LID)
    fig.colorbar(sc, ax=ax, shrink=0.6, pad=0.06, label="grain speed [mm/s]")
    ax.set_xlabel("x' [mm] (along the blade)" if len(vane) else "x [mm]")
    ax.set_ylabel("y' [mm]" if len(vane) else "y [mm]")
    ax.set_zlabel("z [mm]")
    ax.set_box_aspect((2 * rc, 2 * rc, top), zoom=1.25)
    ax.view_init(elev=14, azim=-90)
    ax.legend(loc="upper left", fontsize=8, bbox_to_anchor=(0.02, 0.98))
    frame = (f"\nblade face-on: frame turned with the vane by {np.degrees(phi):.0f}\u00b0 "
             "about the axis" if len(vane) else "")
    fig.suptitle(f"{n} grains (back half shown) at t = {t_end:.3g} s; A = "
                 f"{float(par['scene.amplitude']) * 1e6:.3g} {figlib.UM}, "
                 f"f = {float(par['scene.frequency']):g} Hz, "
                 f"p = {float(par['scene.pressure']):g} Pa{frame}", fontsize=9, x=0.5, y=0.985)
    figlib.finish(fig, args, [args.run], extra=dict(frame_turned_deg=round(np.degrees(phi), 3)))


if __name__ == "__main__":
    main()
