#!/usr/bin/env bash
# `vibro dump`: the LAMMPS text dump holds every frame of the run with the positions of the
# HDF5 file to full precision, the XDMF sidecar is well-formed and points at datasets that
# exist; a missing input is an input error (exit 2) that leaves no output behind.
set -euo pipefail
vibro=$(realpath "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/run.yaml" <<'YAML'
scene:
  kind: particles
  particles:
    - {x: [0, 0, 0.003], v: [0.01, 0, -0.1], omega: [0, 3, 0]}
    - {x: [0.005, 0, 0.003], v: [0, 0.02, -0.05]}
  walls:
    - {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
time: {dt: 1.0e-6, steps: 3000}
output: {every: 500}
YAML
"$vibro" dem "$dir/run.yaml" --out "$dir/run.h5" 2>/dev/null
"$vibro" dump "$dir/run.h5" --out "$dir/run.dump" --xdmf "$dir/run.xdmf" 2>/dev/null
/usr/bin/python3 - "$dir" <<'PY'
import sys, xml.etree.ElementTree as ET
import h5py, numpy as np
d = sys.argv[1]
f = h5py.File(f"{d}/run.h5", "r")
pos = f["particles/grains/position/value"][:]
lines = open(f"{d}/run.dump").read().splitlines()
frames = [i for i, l in enumerate(lines) if l == "ITEM: TIMESTEP"]
assert len(frames) == pos.shape[0] == 7, (len(frames), pos.shape)
for k, start in enumerate(frames):
    atoms = start + lines[start:].index("ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz") + 1
    for i in range(pos.shape[1]):
        cols = lines[atoms + i].split()
        xyz = np.array([float(c) for c in cols[3:6]])
        assert np.array_equal(xyz, pos[k, i]), (k, i, xyz, pos[k, i])
root = ET.parse(f"{d}/run.xdmf").getroot()
grids = root.findall(".//Grid[@GridType='Uniform']")
assert len(grids) == pos.shape[0], len(grids)
for item in root.iter("DataItem"):
    if item.get("Format") == "HDF":
        name, path = item.text.strip().split(":")
        assert name == "run.h5" and path in f, item.text
print("dump and xdmf: ok")
PY
set +e
"$vibro" dump "$dir/missing.h5" --out "$dir/missing.dump" 2>/dev/null
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "missing input: exit $rc, expected 2"; exit 1; }
[ ! -e "$dir/missing.dump" ] && [ ! -e "$dir/missing.dump.partial" ] || { echo "output left behind"; exit 1; }
