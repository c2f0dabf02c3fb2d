"""make_movie.py, the movie of one's own run (docs/viewing.md, "A movie of one's own point"), on
a tiny rheometer run made with build/vibro in a temporary folder (600 grains, vane, glued lid,
7 frames; about 1 s): a GIF from RUN.h5 and one from its `vibro dump`, with one frame per
trajectory frame and the vane and the lid in the still; an .mp4 through ffmpeg (a stand-in
ffmpeg on PATH here: it records its arguments) and its refusal without one; the refusals of a
run with one frame and of a time window with none. About 15 s."""
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, SCRIPTS

VIBRO = REPO / "build/vibro"
MOVIE = SCRIPTS / "make_movie.py"
pytestmark = pytest.mark.skipif(not os.access(VIBRO, os.X_OK), reason="build/vibro not built")

CONFIG = """scene:
  kind: rheometer
  count: 600
  amplitude: 5.8e-5
  frequency: 150
  container: {disk_radius: 0.005, cone_height: 0.007, radius: 0.022, height: 0.07}
  blade: {center_z: 0.014}
  lid: {count: 383}
  prepare: {settle_time: 0.05, compact: {amplitude: 3.0e-4, frequency: 50, time: 0.04},
            rest_time: 0.02, lid_settle_time: 0.04}
time: {dt: 1.0e-5, transient: 0.002, measure: 0.004}
output: {every: EVERY, observe_every: 50}
"""


def make_run(folder, every):
    folder.mkdir(parents=True, exist_ok=True)
    cfg = folder / "run.yaml"
    cfg.write_text(CONFIG.replace("EVERY", str(every)))
    subprocess.run([str(VIBRO), "dem", str(cfg), "--out", str(folder / "run.h5")], check=True,
                   capture_output=True)
    return folder / "run.h5"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return make_run(tmp_path_factory.mktemp("movie"), 100)   # steps 0, 100, ..., 600


def movie(*args, env=None):
    return subprocess.run([sys.executable, str(MOVIE)] + [str(a) for a in args],
                          capture_output=True, text=True, env=env)


def colour_pixels(png, rgb, tol):
    from PIL import Image
    px = np.asarray(Image.open(png).convert("RGB")).astype(int)
    return int((np.abs(px - rgb).sum(axis=2) < tol).sum())


def test_help_names_the_formats_and_the_recipe():
    r = movie("--help")
    assert r.returncode == 0, r.stderr
    for word in (".gif", ".mp4", "ffmpeg", "vibro dump", "output.every", "--frames-dir",
                 "docs/viewing.md"):
        assert word in r.stdout, word


def test_gif_from_the_run_and_from_its_dump(run, tmp_path):
    from PIL import Image
    r = movie(run, "--out", tmp_path / "m.gif", "--still", tmp_path / "m.png", "--frames-dir",
              tmp_path / "frames")
    assert r.returncode == 0, r.stderr
    assert "7 frames" in r.stdout
    assert Image.open(tmp_path / "m.gif").n_frames == 7
    assert len(list((tmp_path / "frames").glob("frame_*.png"))) == 7
    # the still shows the vane (crimson) and the glued lid (grey 0.6)
    assert colour_pixels(tmp_path / "m.png", [220, 20, 60], 30) > 500
    assert colour_pixels(tmp_path / "m.png", [153, 153, 153], 6) > 500
    dump = tmp_path / "run.dump"
    subprocess.run([str(VIBRO), "dump", str(run), "--out", str(dump)], check=True,
                   capture_output=True)
    r = movie(dump, "--geometry", run, "--out", tmp_path / "d.gif", "--from", "0.002")
    assert r.returncode == 0, r.stderr
    assert Image.open(tmp_path / "d.gif").n_frames == 5   # t = 0.002 .. 0.006 s
    assert not list(tmp_path.glob(".*partial*"))


def test_mp4_joins_the_frames_with_ffmpeg(run, tmp_path):
    stub = tmp_path / "bin" / "ffmpeg"
    stub.parent.mkdir()
    # A stand-in that records its arguments, counts the frames and writes its last argument.
    stub.write_text("#!/bin/sh\necho \"$@\" > \"$FFMPEG_LOG\"\n"
                    "for a; do last=$a; done\n"
                    "ls \"$(dirname \"$(echo \"$@\" | sed 's/.*-i \\([^ ]*\\).*/\\1/')\")\" "
                    "| grep -c '^frame_' >> \"$FFMPEG_LOG\"\n"
                    "echo mp4 > \"$last\"\n")
    stub.chmod(0o755)
    env = dict(os.environ, PATH=f"{stub.parent}:{os.environ['PATH']}",
               FFMPEG_LOG=str(tmp_path / "ffmpeg.log"))
    r = movie(run, "--out", tmp_path / "m.mp4", "--fps", "12", env=env)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "m.mp4").read_text() == "mp4\n"
    args, frames = (tmp_path / "ffmpeg.log").read_text().splitlines()
    assert "-framerate 12" in args and "frame_%04d.png" in args and "yuv420p" in args
    assert int(frames) == 7


def test_mp4_without_ffmpeg_is_refused_before_any_work(run, tmp_path):
    env = dict(os.environ, PATH=str(tmp_path))   # no ffmpeg there
    r = subprocess.run(["/usr/bin/python3", str(MOVIE), str(run), "--out",
                        str(tmp_path / "m.mp4")], capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "ffmpeg" in r.stderr and ".gif" in r.stderr
    assert not (tmp_path / "m.mp4").exists()


def test_one_frame_and_an_empty_window_are_refused(run, tmp_path):
    one = make_run(tmp_path / "one", 1000000000)   # the workflow's base: step 0 only
    r = movie(one, "--out", tmp_path / "x.gif")
    assert r.returncode == 2 and "output.every" in r.stderr, r.stderr
    r = movie(run, "--out", tmp_path / "x.gif", "--from", "1.0")
    assert r.returncode == 2 and "t >= 1 s" in r.stderr, r.stderr
    assert not (tmp_path / "x.gif").exists()
