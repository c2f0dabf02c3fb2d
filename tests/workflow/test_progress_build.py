"""tools/setup.sh's build progress (issue 25, item 6): the compiler's output goes to
build/.build.log, the terminal gets a line at every 10 % of make's [NN%] counter (or Ninja's
[N/M]) with the time so far and a last line with the total, nothing when nothing needs
building, and a failed build exits 1 with the log's tail. Run on a copy of the script in a
folder of its own, with stand-ins for dpkg-query and cmake on PATH: nothing is installed,
configured or built."""
import os
import subprocess

import pytest

from conftest import REPO

FAKE_CMAKE = """#!/bin/bash
[ "$1" = "--build" ] || exit 0          # configure: nothing to do
while IFS= read -r line; do echo "$line"; done < "$BUILD_LINES"
echo "c++: error: planted" >&2
exit "${BUILD_EXIT:-0}"
"""


def setup_sh(tmp_path, lines, exit_code=0):
    (tmp_path / "tools").mkdir(exist_ok=True)
    (tmp_path / "tools/setup.sh").write_text((REPO / "tools/setup.sh").read_text())
    bin_ = tmp_path / "bin"
    bin_.mkdir(exist_ok=True)
    (bin_ / "cmake").write_text(FAKE_CMAKE)
    (bin_ / "dpkg-query").write_text("#!/bin/bash\necho 'install ok installed'\n")
    for f in bin_.iterdir():
        f.chmod(0o755)
    (tmp_path / "lines.txt").write_text("\n".join(lines) + "\n")
    env = dict(os.environ, PATH=f"{bin_}:{os.environ['PATH']}",
               BUILD_LINES=str(tmp_path / "lines.txt"), BUILD_EXIT=str(exit_code))
    env.pop("CI", None)
    return subprocess.run(["bash", str(tmp_path / "tools/setup.sh")], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60)


MAKE = ([f"[{p:3d}%] Building CXX object src/f{p}.o" for p in range(1, 100, 3)]
        + ["[100%] Linking CXX executable vibro", "[100%] Built target vibro"])


def test_a_line_at_every_ten_percent(tmp_path):
    r = setup_sh(tmp_path, MAKE)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0] == "setup: building vibro and its tests (full log: build/.build.log)"
    shown = [int(ln.split()[2].rstrip("%")) for ln in lines[1:-1]]
    assert shown == [10, 22, 31, 40, 52, 61, 70, 82, 91, 100]   # the first counter past each 10 %
    assert all(" after " in ln and ln.endswith(" s") for ln in lines[1:-1])
    assert lines[-1].startswith("setup: build finished in ")
    log = (tmp_path / "build/.build.log").read_text()
    assert "[ 40%] Building CXX object src/f40.o" in log and "planted" in log   # all of it


def test_ninja_counter(tmp_path):
    r = setup_sh(tmp_path, [f"[{i}/20] Building CXX object f{i}.o" for i in range(1, 21)])
    assert r.returncode == 0, r.stderr
    assert [ln.split()[2] for ln in r.stdout.splitlines()[1:-1]] == \
        ["10%", "20%", "30%", "40%", "50%", "60%", "70%", "80%", "90%", "100%"]


def test_quiet_when_nothing_needs_building(tmp_path):
    r = setup_sh(tmp_path, ["[ 50%] Built target vibro_dem", "[100%] Built target vibro"])
    assert r.returncode == 0 and r.stdout == "" and r.stderr == ""


@pytest.mark.parametrize("code", [1, 2])
def test_a_failed_build_exits_1_with_the_log_tail(tmp_path, code):
    r = setup_sh(tmp_path, MAKE[:5], exit_code=code)
    assert r.returncode == 1
    assert f"setup: build failed (exit {code}) after " in r.stderr
    assert "c++: error: planted" in r.stderr and "finished" not in r.stdout
