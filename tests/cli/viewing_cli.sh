#!/usr/bin/env bash
# Viewing a run (docs/viewing.md) end to end on a small rheometer (600 grains, vane, glued lid;
# ~2 s): `vibro dump` writes the bundle's files (dump with every particle, XDMF resolving from
# another folder, container surface), viewing_bundle.py its README, render_movie.py a GIF of
# every frame whose last frame shows the vane (red) and the lid (grey); the workflow plans the
# `viewing` target. About 15 s.
set -euo pipefail
vibro=$(realpath "$1")
repo=$(pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$dir/bundle" "$dir/other/deeper"
cat >"$dir/bundle/run.yaml" <<'YAML'
scene:
  kind: rheometer
  count: 600
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.014}
  lid: {count: 383}
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.04},
            rest_time: 0.02, lid_settle_time: 0.04}
time: {dt: 1.0e-5, transient: 0.002, measure: 0.004}
output: {every: 100, observe_every: 50}
YAML
"$vibro" dem "$dir/bundle/run.yaml" --out "$dir/bundle/run.h5" 2>/dev/null || fail "vibro dem"
b="$dir/bundle"
"$vibro" dump "$b/run.h5" --out "$b/run.dump" --xdmf "$b/run.xdmf" --container "$b/container.vtk" \
  2>/dev/null || fail "vibro dump"
"$vibro" dump "$b/run.h5" --container "$b/container.stl" --xdmf "$dir/other/deeper/run.xdmf" \
  2>/dev/null || fail "vibro dump (stl, xdmf elsewhere)"
/usr/bin/python3 workflow/scripts/viewing_bundle.py --bundle "$b" --scale test >/dev/null ||
  fail "viewing_bundle.py"
/usr/bin/python3 workflow/scripts/render_movie.py --run "$b/run.h5" --out "$dir/fig/movie" \
  --scale test >/dev/null || fail "render_movie.py"
/usr/bin/python3 - "$dir" <<'PY' || fail "bundle / movie content"
import json, sys, xml.etree.ElementTree as ET
from pathlib import Path
import h5py, numpy as np
from PIL import Image
d = Path(sys.argv[1]); b = d / "bundle"
with h5py.File(b / "run.h5") as f:
    frames = len(f["particles/grains/position/step"])
    n = {g: len(f[f"particles/{g}/radius"]) for g in ("grains", "vane", "lid")}
assert frames == 7, frames                       # steps 0, 100, ..., 600
assert n["grains"] == 600 and n["vane"] == 40, n
# The dump: every frame with every particle, types 1/2/3 in the counts of the groups.
lines = (b / "run.dump").read_text().splitlines()
starts = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")]
assert len(starts) == frames
last = np.array([l.split()[:2] for l in lines[starts[-1] + 1:]], dtype=float)
assert len(last) == sum(n.values())
assert [int((last[:, 1] == t).sum()) for t in (1, 2, 3)] == [n["grains"], n["vane"], n["lid"]]
# The XDMF written in another folder names the file by a path that resolves from there.
for x in (b / "run.xdmf", d / "other" / "deeper" / "run.xdmf"):
    refs = {i.text.strip().split(":")[0] for i in ET.parse(x).getroot().iter("DataItem")
            if i.get("Format") == "HDF"}
    assert len(refs) == 1, refs
    assert (x.parent / refs.pop()).resolve() == (b / "run.h5").resolve(), x
assert "DATASET POLYDATA" in (b / "container.vtk").read_text()
assert (b / "container.stl").read_text().count("facet normal") == 5 * 96
readme = (b / "README.txt").read_text()
assert f"{frames} frames" in readme and "grains: 600" in readme and "OVITO" in readme, readme
# The movie: one GIF frame per trajectory frame; the still shows the vane and the lid.
gif = Image.open(d / "fig" / "movie.gif")
assert gif.n_frames == frames, gif.n_frames
side = json.loads((d / "fig" / "movie.json").read_text())
assert side["frames"] == frames and "movie.gif" in side["outputs_sha256"]
px = np.asarray(Image.open(d / "fig" / "movie.png").convert("RGB")).astype(int)
crimson = (np.abs(px - [220, 20, 60]).sum(axis=2) < 30).sum()
grey = (np.abs(px - [153, 153, 153]).sum(axis=2) < 6).sum()
assert crimson > 500 and grey > 500, (crimson, grey)
print("viewing bundle and movie: ok")
PY
# A run without a trajectory of several frames is refused by name.
"$vibro" dump "$b/run.h5" --snapshots --out "$dir/none.dump" 2>"$dir/err" && fail "no snapshots accepted"
grep -q "output.snapshots" "$dir/err" || fail "no snapshots: message $(cat "$dir/err")"
# The workflow plans the viewing target (config, run, bundle, movie) at the smoke scale.
cd "$repo"
/usr/bin/snakemake -s workflow/Snakefile --configfile workflow/config/smoke.yaml \
  --config results="$dir/res" -n viewing >"$dir/plan" 2>&1 || fail "dry run: $(tail "$dir/plan")"
for rule in viewing_run_config viewing_run viewing_bundle fig2_movie; do
  grep -q "^rule $rule:\|^localrule $rule:" "$dir/plan" || fail "dry run lacks $rule"
done
echo "viewing: ok"
