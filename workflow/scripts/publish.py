"""The `publish` target: copies the quick scale's figures and the tables behind them into the
committed figures/ folder (figures/data/ for the tables), the only way anything writes there.

    publish.py --scale S --to figures --file DEST=SRC ...

Refused (exit 2) at any scale but quick, the scale README's figures show, and when a figure's
sidecar names a dirty checkout (`git describe --dirty`): the committed figures must come from a
clean commit. Each file is copied under a temporary name and renamed (wfio.atomic_output).
"""
import argparse
import json
import shutil
import sys
from pathlib import Path

from lib.wfio import atomic_output

PUBLISHED_SCALE = "quick"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scale", required=True)
    p.add_argument("--to", required=True)
    p.add_argument("--file", nargs="+", required=True, metavar="DEST=SRC")
    a = p.parse_args(argv)
    if a.scale != PUBLISHED_SCALE:
        print(f"publish: scale is {a.scale!r}; only the {PUBLISHED_SCALE} scale's figures are "
              f"committed in {a.to}/ (this scale's stay in results/{a.scale}/figures)",
              file=sys.stderr)
        return 2
    pairs = [item.split("=", 1) for item in a.file]
    for dest, src in pairs:
        if src.endswith(".json") and "/figures/" in src:
            made = json.loads(Path(src).read_text()).get("git_commit", "unknown")
            if made.endswith("-dirty") or made == "unknown":
                print(f"publish: {src} was made from checkout {made!r}, not a clean commit; "
                      "commit your changes, remove results/quick/figures and run `snakemake -s "
                      "workflow/Snakefile -c2 publish` again (only the figures are redone)",
                      file=sys.stderr)
                return 2
    for dest, src in pairs:
        target = Path(a.to) / dest
        target.parent.mkdir(parents=True, exist_ok=True)
        with atomic_output(target) as tmp:
            shutil.copyfile(src, tmp)
    print(f"publish: {len(pairs)} files copied into {a.to}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
