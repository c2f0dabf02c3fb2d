"""The README of a viewing bundle: what each file is, what it holds (counts read from the run),
its units, and how to open it in OVITO and ParaView (docs/viewing.md has the long version).

Input: the bundle folder, which already holds run.h5 (the run), run.dump (its trajectory as a
LAMMPS text dump), run.xdmf (ParaView's view of run.h5) and container.vtk / container.stl."""
import argparse
from pathlib import Path

from lib.runfile import read_parameters, read_trajectory
from lib.wfio import write_text_atomic


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--bundle", required=True,
                   help="folder of run.h5, run.dump, run.xdmf, container.*")
    p.add_argument("--scale", required=True)
    a = p.parse_args()
    d = Path(a.bundle)
    traj = read_trajectory(d / "run.h5", arrays=False)
    counts, t = traj["counts"], traj["times"]
    par = read_parameters(d / "run.h5")
    lid = str(par["scene.lid.model"])
    point = (f"A = {par['scene.amplitude'] * 1e6:.3g} um, f = {par['scene.frequency']:g} Hz, "
             f"p = {par['scene.pressure']:g} Pa, lid model {lid}")
    for name in ("run.dump", "run.xdmf", "container.vtk", "container.stl"):
        if not (d / name).exists():
            raise SystemExit(f"viewing_bundle: {d / name} is missing")
    members = ", ".join(f"{g}: {n}" for g, n in counts.items())
    text = f"""vibro viewing bundle ({a.scale} scale): the vane rheometer at {point}
{len(t)} frames, t = {t[0]:.4g} .. {t[-1]:.4g} s; particles per group: {members}.

Files
  run.h5         the run (H5MD); every dataset carries a `unit` attribute (SI; the vane's angle
                 in deg and its angular velocity in deg/s, as the seed paper reports Omega)
  run.dump       the trajectory as a LAMMPS text dump: id type radius x y z vx vy vz omegax
                 omegay omegaz; type 1 grain, 2 vane member, 3 lid member; m, m/s, rad/s
  run.xdmf       ParaView's description of run.h5 (one block per particle group); it names
                 run.h5 relative to its own folder: keep the two together
  container.vtk  the container (disk, cone, cylinder) at drive displacement 0, legacy VTK
                 polydata in m, cell data `part` (0 disk, 1 cone, 2 cylinder)
  container.stl  the same surface as ASCII STL (m)

OVITO (3.x): File > Load File > run.dump (id, type, radius, x y z, vx vy vz map to Particle
  Identifier, Type, Radius, Position, Velocity by name; check the column mapping for omegax..z,
  Angular Velocity); then Add modification >
  Slice (normal 0 1 0, slab width 0) to cut the bed open; File > Load File > container.stl,
  "Add to scene", for the walls (set the mesh's transparency in its visual element).
ParaView (5.x): File > Open > run.xdmf (reader "Xdmf3ReaderS" or "XDMF Reader"), Apply; filter
  Glyph, glyph type Sphere, Scale Array `radius`, scale factor 2 (radius to diameter), Glyph Mode
  "All Points"; colour by `species`. File > Open > container.vtk, Apply, Opacity 0.3.
  The play button steps through the frames; Clip (plane y = 0) cuts the bed open.
"""
    write_text_atomic(d / "README.txt", text)
    print(f"viewing_bundle: {d / 'README.txt'}")


if __name__ == "__main__":
    main()
