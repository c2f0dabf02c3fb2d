"""Assembles a data deposit (what a Zenodo record holds) in a folder, with MANIFEST.sha256.

Functions in lib/deposit.py.

    deposit.py --out DIR [--root ROOT] [--file DEST=SRC ...] [--glob DEST=PATTERN ...]
               [--text DEST=TEXT ...]
    deposit.py --check DIR

--file copies one file to DIR/DEST (DEST ending in '/' keeps the file's name); a missing SRC is
an error. --glob copies every file matching PATTERN (relative to ROOT, ** allowed) into DIR/DEST/,
keeping its path relative to the pattern's fixed leading folders; no match is allowed (printed).
--text writes TEXT to DIR/DEST. Two sources for one destination are an error.
The deposit is built in a hidden sibling folder and renamed onto DIR when complete;
MANIFEST.sha256 (sha256sum format, sorted, every file but itself) is written last, so
`sha256sum -c MANIFEST.sha256` in DIR checks it.

--check DIR verifies a finished deposit: MANIFEST.sha256 lists every file and each entry
resolves with its digest; no file holds an absolute path of the machine that made it (the
working directory, the repository root, $HOME); every path a vibro config in it names
(scene.packing, scene.save_packing, scene.particles_file) is relative and resolves to a file
of the deposit; .zenodo.json and CITATION.cff carry the version of the top-level VERSION file.
Exit 1 with every problem listed. Creators that are still the placeholder "vibro developers"
are only warned about: put your own names and affiliations in .zenodo.json and CITATION.cff
before uploading.
"""
import argparse
import sys
from pathlib import Path

from lib.deposit import (MANIFEST, DepositError, split_pair, build, check, creator_warnings,
                         plan, repo_version)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--check", metavar="DIR", help="verify a finished deposit instead")
    p.add_argument("--out")
    p.add_argument("--root", default=".")
    p.add_argument("--file", nargs="*", default=[], metavar="DEST=SRC")
    p.add_argument("--glob", nargs="*", default=[], metavar="DEST=PATTERN")
    p.add_argument("--text", nargs="*", default=[], metavar="DEST=TEXT")
    a = p.parse_args(argv)
    if a.check:
        problems = check(a.check)
        for msg in problems:
            print(f"deposit: {a.check}: {msg}", file=sys.stderr)
        for msg in creator_warnings(a.check):
            print(f"deposit: {a.check}: warning: {msg}", file=sys.stderr)
        if problems:
            return 1
        n = len((Path(a.check) / MANIFEST).read_text().splitlines())
        print(f"deposit: {a.check}: {n} files, every entry resolves, no absolute path, "
              f"version {repo_version()}")
        return 0
    if not a.out:
        p.error("--out DIR is required (or --check DIR)")
    entries = plan(a.file, a.glob, a.root)
    texts = dict(split_pair(t, "--text") for t in a.text)
    out = build(a.out, entries, texts)
    n = len((out / MANIFEST).read_text().splitlines())
    print(f"deposit: {out}: {n} files listed in {MANIFEST}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except DepositError as e:
        print(f"deposit.py: {e}", file=sys.stderr)
        sys.exit(2)
