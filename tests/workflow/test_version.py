"""One version number: the top-level VERSION file is its source, and CITATION.cff, .zenodo.json
(when it has a version), the top release of CHANGELOG.md, the README's BibTeX entry of the
software, CMakeLists.txt's project() (through
VERSION), tools/make_version.cmake's kVersion and `build/vibro --version` (when built) agree
with it. The same comparison run on a copy with one of them changed must fail."""
import json
import re
import shutil
import subprocess

import pytest
import yaml

from conftest import REPO

VIBRO = REPO / "build" / "vibro"


def read_version(root):
    return (root / "VERSION").read_text().splitlines()[0].strip()


def changelog_release(root):
    """The newest release heading of CHANGELOG.md ('## [X.Y.Z] - date'), [Unreleased] skipped."""
    for line in (root / "CHANGELOG.md").read_text().splitlines():
        m = re.match(r"^## \[(\d+\.\d+\.\d+)\]", line)
        if m:
            return m[1]
    return None


def versions(root):
    """{where: version} for every place the version is written, in the tree at `root`."""
    found = {"CITATION.cff": str(yaml.safe_load((root / "CITATION.cff").read_text())["version"]),
             "CHANGELOG.md": changelog_release(root)}
    readme = root / "README.md"
    if readme.is_file():  # the software's BibTeX entry in "How to cite"
        m = re.search(r"@software\{[^@]*?version\s*=\s*\{([^}]*)\}", readme.read_text())
        found["README.md"] = m[1] if m else None
    zenodo = json.loads((root / ".zenodo.json").read_text())
    if "version" in zenodo:
        found[".zenodo.json"] = str(zenodo["version"])
    return found


def disagreements(root):
    want = read_version(root)
    return {where: v for where, v in versions(root).items() if v != want}


def test_version_file_is_semver():
    assert re.fullmatch(r"\d+\.\d+\.\d+", read_version(REPO))
    assert (REPO / "VERSION").read_text() == read_version(REPO) + "\n"


def test_every_copy_equals_the_version_file():
    assert disagreements(REPO) == {}


def test_cmake_reads_the_version_file():
    text = (REPO / "CMakeLists.txt").read_text()
    assert re.search(r"^project\(vibro VERSION \$\{VIBRO_VERSION\}", text, re.M)
    assert re.search(r"^file\(STRINGS \$\{CMAKE_CURRENT_SOURCE_DIR\}/VERSION VIBRO_VERSION", text,
                     re.M)


COPIES = ["CITATION.cff", "CHANGELOG.md", ".zenodo.json", "README.md"]


@pytest.mark.parametrize("where", COPIES + ["VERSION"])
def test_a_changed_copy_is_caught(tmp_path, where):
    for name in COPIES + ["VERSION"]:
        shutil.copy(REPO / name, tmp_path / name)
    assert disagreements(tmp_path) == {}
    old = read_version(tmp_path)
    path = tmp_path / where
    if where == "CHANGELOG.md":
        path.write_text(path.read_text().replace(f"## [{old}]", "## [99.0.0]", 1))
    elif where == "VERSION":
        path.write_text("99.0.0\n")
    elif where == "README.md":
        path.write_text(re.sub(r"(@software\{[^@]*?version\s*=\s*\{)[^}]*", r"\g<1>99.0.0",
                               path.read_text(), count=1))
    else:
        path.write_text(path.read_text().replace(old, "99.0.0", 1))
    bad = disagreements(tmp_path)
    assert bad, f"changing {where} went unnoticed"
    assert (where in bad) if where != "VERSION" else set(bad) == set(versions(tmp_path))


def test_make_version_writes_the_version_file(tmp_path):
    cmake = shutil.which("cmake")
    if cmake is None:
        pytest.skip("no cmake")
    out = tmp_path / "version.hpp"
    subprocess.run([cmake, f"-DSOURCE_DIR={REPO}", f"-DOUT={out}", "-DCXX_ID=test",
                    "-DBUILD_FLAGS=test", "-P", str(REPO / "tools/make_version.cmake")],
                   check=True, capture_output=True, timeout=60)
    assert f'kVersion = "{read_version(REPO)}";' in out.read_text()


def test_make_version_refuses_a_malformed_version_file(tmp_path):
    cmake = shutil.which("cmake")
    if cmake is None:
        pytest.skip("no cmake")
    (tmp_path / "VERSION").write_text("two\n")
    run = subprocess.run([cmake, f"-DSOURCE_DIR={tmp_path}", f"-DOUT={tmp_path}/v.hpp",
                          "-DCXX_ID=t", "-DBUILD_FLAGS=t", "-P",
                          str(REPO / "tools/make_version.cmake")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode != 0 and "MAJOR.MINOR.PATCH" in run.stderr
    assert not (tmp_path / "v.hpp").exists()


def test_the_built_binary_prints_it():
    if not VIBRO.is_file():
        pytest.skip("build/vibro is not built")
    run = subprocess.run([str(VIBRO), "--version"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    m = re.match(r"vibro (\S+) ", run.stdout)
    assert m, run.stdout
    assert m[1] == read_version(REPO), (
        f"build/vibro says {m[1]}, VERSION says {read_version(REPO)}: rebuild "
        "(cmake --build build)")
