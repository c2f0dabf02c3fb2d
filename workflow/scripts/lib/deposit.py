"""Assembles a data deposit (what a Zenodo record holds) in a folder, with MANIFEST.sha256
(the command line is workflow/scripts/deposit.py).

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
of the deposit; the version of its .zenodo.json and CITATION.cff is the checkout's, the first
line of the top-level VERSION file (the one source of the version). Exit 1 with every problem
listed. Creators that are still the placeholder "vibro developers" are a warning, not a
problem: the person making a deposit puts their own names and affiliations in .zenodo.json and
CITATION.cff before uploading it.
"""
import glob
import os
import shutil
import sys
from pathlib import Path

from .wfio import REPO, sha256_of

MANIFEST = "MANIFEST.sha256"
VERSION_FILE = REPO / "VERSION"
PLACEHOLDER_CREATORS = {"vibro developers"}


class DepositError(ValueError):
    pass


def split_pair(item, option):
    """DEST and SOURCE of a DEST=SOURCE item of the option `option`."""
    dest, sep, src = item.partition("=")
    if not sep or not dest or not src:
        raise DepositError(f"{option} {item!r}: expected DEST=SOURCE")
    return dest, src


def _fixed_prefix(pattern):
    parts = Path(pattern).parts
    fixed = []
    for p in parts:
        if any(ch in p for ch in "*?["):
            break
        fixed.append(p)
    return Path(*fixed) if fixed else Path(".")


def plan(files=(), globs=(), root="."):
    """{destination relative path: source path} for the --file and --glob items."""
    root = Path(root)
    out = {}

    def add(dest, src):
        dest = str(Path(dest))
        if dest == MANIFEST:
            raise DepositError(f"{src}: {MANIFEST} is written by the deposit itself")
        if dest in out and Path(out[dest]).resolve() != Path(src).resolve():
            raise DepositError(f"two sources for {dest}: {out[dest]} and {src}")
        out[dest] = str(src)

    for item in files:
        dest, src = split_pair(item, "--file")
        if not Path(src).is_file():
            raise DepositError(f"--file {item}: {src} does not exist")
        add(str(Path(dest) / Path(src).name) if dest.endswith("/") else dest, src)
    for item in globs:
        dest, pattern = split_pair(item, "--glob")
        base = root / _fixed_prefix(pattern)
        matches = sorted(p for p in glob.glob(str(root / pattern), recursive=True)
                         if Path(p).is_file() and ".partial" not in Path(p).name)
        if not matches:
            print(f"deposit: no file matches {pattern} (under {root})", file=sys.stderr)
        for m in matches:
            add(str(Path(dest) / Path(m).relative_to(base)), m)
    return out


def manifest_text(folder):
    """sha256sum lines for every file under folder except the manifest, sorted by path."""
    folder = Path(folder)
    paths = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*")
                   if p.is_file() and p.relative_to(folder).as_posix() != MANIFEST)
    return "".join(f"{sha256_of(folder / p)}  {p}\n" for p in paths)


def build(out, entries, texts=None):
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.partial.{os.getpid()}")
    if tmp.exists():
        shutil.rmtree(tmp)
    try:
        for dest, src in sorted(entries.items()):
            target = tmp / dest
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src, target)
        for dest, text in sorted((texts or {}).items()):
            if dest in entries:
                raise DepositError(f"two sources for {dest}: {entries[dest]} and --text")
            (tmp / dest).parent.mkdir(parents=True, exist_ok=True)
            (tmp / dest).write_text(text)
        (tmp / MANIFEST).write_text(manifest_text(tmp))
        if out.exists():
            shutil.rmtree(out)
        os.replace(tmp, out)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp)
    return out


CONFIG_PATH_KEYS = ("packing", "save_packing", "particles_file")


def machine_paths():
    """Absolute folders of this machine that must not leak into a deposit."""
    paths = {os.getcwd(), str(REPO), os.path.realpath(os.getcwd()), str(REPO.resolve())}
    home = os.environ.get("HOME", "")
    if len(home) > 1:
        paths.add(home)
    return sorted(p for p in paths if len(p) > 1)


def repo_version(version_file=None):
    """The version of the checkout: the first line of VERSION (the one source of the number)."""
    return Path(version_file or VERSION_FILE).read_text().splitlines()[0].strip()


def _metadata(folder):
    """{name: parsed document} of the deposit's top-level .zenodo.json and CITATION.cff."""
    import json
    import yaml
    docs = {}
    for name, load in ((".zenodo.json", json.loads), ("CITATION.cff", yaml.safe_load)):
        path = Path(folder) / name
        if path.is_file():
            try:
                docs[name] = load(path.read_text())
            except (ValueError, yaml.YAMLError):  # json.JSONDecodeError is a ValueError
                docs[name] = None
    return docs


def _creator_names(name, doc):
    people = doc.get("creators" if name == ".zenodo.json" else "authors", []) or []
    return [str(p.get("name") or " ".join(filter(None, [p.get("given-names"),
                                                        p.get("family-names")])))
            for p in people if isinstance(p, dict)]


def version_problems(folder, version_file=None):
    """The deposit's .zenodo.json and CITATION.cff must carry the version of VERSION."""
    want = repo_version(version_file)
    problems = []
    for name, doc in _metadata(folder).items():
        if not isinstance(doc, dict):
            problems.append(f"{name} cannot be read")
        elif str(doc.get("version")) != want:
            problems.append(f"{name}: version {doc.get('version')!r}, expected {want!r} "
                            f"(the VERSION file)")
    return problems


def creator_warnings(folder):
    """Warnings while the creators of .zenodo.json or CITATION.cff are the placeholder."""
    warnings = []
    for name, doc in _metadata(folder).items():
        if not isinstance(doc, dict):
            continue
        names = _creator_names(name, doc)
        if not names or all(n.strip() in PLACEHOLDER_CREATORS for n in names):
            key = "creators" if name == ".zenodo.json" else "authors"
            warnings.append(f"{name}: the {key} are still the placeholder 'vibro developers': "
                            f"put your own names and affiliations in .zenodo.json and "
                            f"CITATION.cff before uploading")
    return warnings


def check(folder, version_file=None):
    """Problems of a finished deposit (an empty list when it is sound)."""
    import yaml
    folder = Path(folder)
    problems = version_problems(folder, version_file)
    manifest = folder / MANIFEST
    if not manifest.is_file():
        return [f"{manifest} is missing"]
    listed = {}
    for n, line in enumerate(manifest.read_text().splitlines(), 1):
        digest, sep, path = line.partition("  ")
        if not sep or len(digest) != 64:
            problems.append(f"{MANIFEST} line {n} is not 'SHA256  PATH': {line!r}")
            continue
        listed[path] = digest
        target = folder / path
        if Path(path).is_absolute() or ".." in Path(path).parts:
            problems.append(f"{MANIFEST} lists {path!r}: not a path inside the deposit")
        elif not target.is_file():
            problems.append(f"{MANIFEST} lists {path}, which does not exist")
        elif sha256_of(target) != digest:
            problems.append(f"{path}: sha256 differs from {MANIFEST}")
    present = {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}
    for path in sorted(present - set(listed) - {MANIFEST}):
        problems.append(f"{path} is in the deposit but not in {MANIFEST}")
    leaks = [m.encode() for m in machine_paths()]
    for path in sorted(present):
        data = (folder / path).read_bytes()
        for m in leaks:
            if m in data:
                problems.append(f"{path} holds the absolute path {m.decode()!r}")
        if path.endswith(".yaml"):
            try:
                doc = yaml.safe_load(data)
            except yaml.YAMLError:
                continue
            scene = doc.get("scene") if isinstance(doc, dict) else None
            for key in CONFIG_PATH_KEYS if isinstance(scene, dict) else ():
                if key not in scene:
                    continue
                ref = Path(str(scene[key]))
                if ref.is_absolute():
                    problems.append(f"{path}: scene.{key} is the absolute path {str(ref)!r}")
                elif not ((folder / path).parent / ref).is_file():
                    problems.append(f"{path}: scene.{key} '{ref}' does not resolve in the deposit")
    return problems
