"""The layering of src/: each folder is a layer with a rank, and a file may include only headers of
its own folder or of folders of lower rank (docs/architecture.md draws the stack). Two folders of
the same rank are independent and may not include each other. engine/detail/ is private to
engine/. Namespaces follow folders: the physics layers (rank 0-4) share `vibro`, every layer above
has `vibro::<folder>`.

Usage: check_layers.py [--src DIR]       exit 1 listing every offending include or namespace
       check_layers.py --self-test       plants an upward include in a copy of src/ and checks
                                         that it is reported (the checker can fail)
"""
import argparse
import re
import shutil
import sys
import tempfile
from pathlib import Path

# Lower rank = lower layer. Same-rank folders are peers (no includes between them).
RANKS = {
    "core": 0,
    "state": 1,
    "geometry": 2, "motion": 2, "contact": 2,
    "neighbor": 3, "bodies": 3,
    "engine": 4,
    "io": 5,
    "config": 6,
    "scenes": 7, "twoblock": 7,
    "observe": 8,
    "run": 9, "convert": 9,
    "apps": 10,
}
# Folders up to this rank declare their namespace inline (vibro::inline core, ...): each name
# has its folder's full name (vibro::core::Vec3) and is also reachable as vibro::Vec3, as the
# physics layers' code and tests use it.
PHYSICS_RANK = 4
# Generated at build time (tools/make_version.cmake): the version, readable from any layer.
GENERATED = {"vibro/version.hpp"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
NAMESPACE = re.compile(r"^namespace\s+(vibro(?:::(?:inline\s+)?\w+)*)\s*\{", re.M)


def folder_of(rel):
    return rel.parts[0]


def check(src):
    problems = []
    files = sorted(p for p in src.rglob("*") if p.suffix in (".hpp", ".cpp"))
    for path in files:
        rel = path.relative_to(src)
        here = folder_of(rel)
        if here not in RANKS:
            problems.append(f"{rel}: folder '{here}' has no layer (add it to RANKS and the docs)")
            continue
        text = path.read_text()
        for target in INCLUDE.findall(text):
            if target in GENERATED:
                continue
            parts = Path(target).parts
            there = parts[0]
            if len(parts) < 2 or there not in RANKS:
                problems.append(f"{rel}: includes '{target}', which is not a src/<layer>/ header")
                continue
            if there == "engine" and len(parts) > 2 and parts[1] == "detail" and here != "engine":
                problems.append(f"{rel}: includes '{target}': engine/detail/ is private to engine/")
            if there == here:
                continue
            if RANKS[there] >= RANKS[here]:
                kind = "a peer layer" if RANKS[there] == RANKS[here] else "a higher layer"
                problems.append(f"{rel}: includes '{target}' from {kind} "
                                f"({there} rank {RANKS[there]} >= {here} rank {RANKS[here]})")
        physics = RANKS[here] <= PHYSICS_RANK
        expected = f"vibro::inline {here}" if physics else f"vibro::{here}"
        for ns in NAMESPACE.findall(text):
            ns = re.sub(r"\s+", " ", ns)
            if not (ns == expected or ns.startswith(expected + "::")):
                problems.append(f"{rel}: namespace '{ns}', expected '{expected}' "
                                f"for folder {here}/")
    return problems


def self_test(src):
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "src"
        shutil.copytree(src, copy)
        clean = check(copy)
        if clean:
            print("self-test: the tree is not clean to begin with:", *clean, sep="\n  ")
            return 1
        target = copy / "core" / "errors.hpp"
        target.write_text(target.read_text() + '\n#include "run/dem_run.hpp"\n')
        planted = check(copy)
        if not any("core/errors.hpp: includes 'run/dem_run.hpp' from a higher layer" in p
                   for p in planted):
            print("self-test: a planted upward include was not reported:", planted)
            return 1
        target.write_text(target.read_text().replace('#include "run/dem_run.hpp"',
                                                     '#include "engine/detail/thread_team.hpp"'))
        if not any("private to engine" in p or "higher layer" in p for p in check(copy)):
            print("self-test: an include of engine/detail/ from core/ was not reported")
            return 1
        # A namespace that does not follow its folder: geometry code in core's namespace.
        wall = copy / "geometry" / "wall.hpp"
        wall.write_text(wall.read_text() + "\nnamespace vibro::inline core {}\n")
        if not any("geometry/wall.hpp: namespace 'vibro::inline core'" in p for p in check(copy)):
            print("self-test: a namespace outside its folder was not reported")
            return 1
    print("self-test: planted upward includes and a misplaced namespace are reported")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--src", type=Path, default=Path(__file__).resolve().parents[2] / "src")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test(a.src)
    problems = check(a.src)
    for p in problems:
        print(p)
    n = sum(1 for p in a.src.rglob("*") if p.suffix in (".hpp", ".cpp"))
    print(f"check_layers: {n} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
