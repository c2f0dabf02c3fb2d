#!/usr/bin/env bash
# Every numeric key refuses a non-finite value (issue 12: about half of them let NaN or inf
# through, to fail later as "grain N: velocity is not finite", naming no key). For each numeric
# leaf of the fuzz corpus configs (every scene kind, both two-block models), of a rheometer
# config that spells out every rheometer key, and of the packing sidecar, the test sets that one
# leaf to NaN, inf or -inf (in turn) and expects exit 2, a message naming the key (for a vector
# element, the vector's key), and no output. The unmutated inputs must run (exit 0), so that a
# refusal for another reason cannot pass.
# Usage: bash tests/cli/nonfinite_keys_cli.sh PATH_TO_VIBRO
set -u
vibro=$(realpath "${1:?usage: nonfinite_keys_cli.sh PATH_TO_VIBRO}")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$here/../fuzz/corpus/"* "$tmp/"
# The corpus rheometer (committed packing, no vane) with every key it leaves to a default.
cat >"$tmp/rheometer_all.yaml" <<'EOF'
scene:
  kind: rheometer
  count: 30
  radius: 0.002
  density: 8057
  amplitude: 1.0e-5
  frequency: 100
  pressure: 92
  torque: 0.006
  vane: false
  blade: {long: 10, high: 4, radius: 0.002, spacing: 0.003, center_z: 0.02, density: 8057}
  container: {disk_radius: 0.005, cone_height: 0.004, radius: 0.012, height: 0.04}
  lid: {model: spheres, count: 9, radius: 0.002, gap: 0.0002}
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.0},
            rest_time: 0.01, lid_settle_time: 0.15}
  packing: pack.csv
material: {kn: 6.1e7, kt: 7.0e7, gamma_n: 2.9e7, gamma_t: 2.3e5, mu: 0.5}
time: {dt: 1.0e-5, transient: 0.0005, measure: 0.0005, max_impact_velocity: 1.0}
gravity: [0, 0, -9.81]
neighbor: {skin: 0.001}
stability: {max_overlap_ratio: 0.5}
output: {every: 50, observe_every: 10}
seed: 1
EOF
cd "$tmp" || exit 1
/usr/bin/python3 - "$vibro" <<'PY'
import os, subprocess, sys
import yaml

vibro = sys.argv[1]
# (subcommand, file mutated, config given to vibro, how the message names a key)
INPUTS = [
    ("dem", "particles.yaml", None, "config key '{}'"),
    ("dem", "shaken_box.yaml", None, "config key '{}'"),
    ("dem", "particles_file.yaml", None, "config key '{}'"),
    ("dem", "rheometer.yaml", None, "config key '{}'"),
    ("dem", "rheometer_all.yaml", None, "config key '{}'"),
    ("twoblock", "twoblock.yaml", None, "'{}'"),
    ("twoblock", "one_particle.yaml", None, "'{}'"),
    # The sidecar names its keys within their section (geometry, prepared_with, state).
    ("dem", "pack.csv.geometry.yaml", "rheometer.yaml", "key '{}'"),
]
VALUES = [float("nan"), float("inf"), float("-inf")]


def numeric_leaves(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from numeric_leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from numeric_leaves(v, path + (i,))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path


def dotted(path):
    name = ""
    for p in path:
        name += f"[{p}]" if isinstance(p, int) else ("." if name else "") + str(p)
    return name


def key_names(path, sidecar):
    """The names a message may use for a leaf: dotted, with or without a vector's index."""
    if sidecar:
        path = path[1:]  # the section
    whole = path
    while whole and isinstance(whole[-1], int):
        whole = whole[:-1]
    return {dotted(path), dotted(whole)}


def run(cmd, config):
    out = "out.h5" if cmd == "dem" else "out.csv"
    for o in (out, out + ".partial"):
        if os.path.exists(o):
            os.remove(o)
    p = subprocess.run([vibro, cmd, config, "--out", out], capture_output=True, text=True,
                       timeout=120)
    left = [o for o in (out, out + ".partial") if os.path.exists(o)]
    return p.returncode, p.stderr, left


failures, cases = [], 0
for cmd, name, config, pattern in INPUTS:
    original = open(name).read()
    rc, err, _ = run(cmd, config or name)
    if rc != 0:
        failures.append(f"{name} unmutated: exit {rc}: {err.strip()[:300]}")
        continue
    tree = yaml.safe_load(original)
    for k, path in enumerate(numeric_leaves(tree)):
        mutated = yaml.safe_load(original)
        node = mutated
        for p in path[:-1]:
            node = node[p]
        value = VALUES[k % len(VALUES)]
        node[path[-1]] = value
        with open(name, "w") as f:
            f.write(yaml.safe_dump(mutated, sort_keys=False))
        rc, err, left = run(cmd, config or name)
        cases += 1
        names = [pattern.format(n) for n in sorted(key_names(path, config is not None))]
        where = f"{name} {'/'.join(map(str, path))} = {value}"
        if rc != 2:
            failures.append(f"{where}: exit {rc}, expected 2: {err.strip()[:300]}")
        elif not any(n in err for n in names):
            failures.append(f"{where}: message names none of {names}: {err.strip()[:300]}")
        if left:
            failures.append(f"{where}: left {left}")
    with open(name, "w") as f:
        f.write(original)
for line in failures:
    print("FAIL: " + line, file=sys.stderr)
print(f"nonfinite_keys: {cases} keys set to NaN/inf/-inf, {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
PY
