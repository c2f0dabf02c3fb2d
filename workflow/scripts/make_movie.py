"""Make a movie of one's own rheometer run (docs/viewing.md, "A movie of one's own point").

    make_movie.py RUN.h5 --out MOVIE.gif
    make_movie.py RUN.dump [--geometry RUN.h5] --out MOVIE.gif
    make_movie.py RUN.h5 --out MOVIE.mp4 [--frames-dir DIR]      # needs ffmpeg on PATH

The input is a `vibro dem` run file with a trajectory of several frames (output.every a fraction
of the run's steps: the workflow's base config writes one frame only), or the LAMMPS text dump
`vibro dump RUN.h5 --out RUN.dump` made of it; with a dump, --geometry RUN.h5 adds the container's
walls, the drive point and a plate lid's height, which the dump does not hold. Every frame is
drawn with matplotlib, to scale: the side view of the back half of the bed with the vane in
front, and the horizontal section through the vane's centre (lib/movie.py; the same drawing as
the workflow's figures/fig2_movie.gif). Grains are coloured by speed, one scale for the whole
movie; vane red, lid grey.

The output's suffix picks the format: .gif is written with matplotlib's Pillow writer (no other
program needed); .mp4 (H.264) renders the frames as PNG files and joins them with ffmpeg, which
must be on PATH (exit 2 naming it otherwise). --frames-dir DIR also keeps the PNG frames
(frame_0000.png, ...), e.g. to join them elsewhere with
    ffmpeg -framerate 8 -i DIR/frame_%04d.png -pix_fmt yuv420p MOVIE.mp4
The output is written under a temporary name and renamed when complete. Exit 2 on bad input
(no trajectory, a single frame, not a rheometer, no frame in --from/--to), with the reason."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.animation import PillowWriter

from lib import figlib  # figlib selects the Agg backend before any figure is made
from lib import movie


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="RUN.h5 (vibro dem) or RUN.dump (vibro dump) with several frames")
    p.add_argument("--out", required=True, help="MOVIE.gif, or MOVIE.mp4 (needs ffmpeg)")
    p.add_argument("--geometry", help="with a dump: the RUN.h5 it was made from (the container's "
                   "walls, the drive point, a plate lid's height)")
    p.add_argument("--fps", type=float, default=8.0, help="frames per second [8]")
    p.add_argument("--max-frames", type=int, default=120,
                   help="at most this many frames, evenly spread over the run's [120]")
    p.add_argument("--from", dest="t_from", type=float, help="first time to include [s]")
    p.add_argument("--to", dest="t_to", type=float, help="last time to include [s]")
    p.add_argument("--dpi", type=int, default=80, help="resolution of the frames [80: 800x368]")
    p.add_argument("--frames-dir", help="also write every frame as DIR/frame_NNNN.png")
    p.add_argument("--still", help="also write the last frame as this PNG")
    a = p.parse_args(argv)
    suffix = Path(a.out).suffix.lower()
    if suffix not in (".gif", ".mp4"):
        p.error(f"--out {a.out}: the suffix must be .gif or .mp4")
    if suffix == ".mp4" and shutil.which("ffmpeg") is None:
        p.error(f"--out {a.out}: an .mp4 needs ffmpeg, which is not on PATH; write a .gif "
                "instead (matplotlib's Pillow writer), or install ffmpeg")
    if a.max_frames < 2:
        p.error("--max-frames must be 2 or more")
    if a.fps <= 0:
        p.error("--fps must be positive")
    if a.geometry and Path(a.run).suffix == ".h5":
        p.error("--geometry goes with a dump; a RUN.h5 holds its own geometry")
    return a


def read(a):
    if not Path(a.run).is_file():
        raise movie.MovieInputError(f"{a.run}: no such file")
    if a.geometry and not Path(a.geometry).is_file():
        raise movie.MovieInputError(f"--geometry {a.geometry}: no such file")
    with open(a.run, "rb") as fh:
        is_h5 = fh.read(8) == b"\x89HDF\r\n\x1a\n"
    return movie.read_h5(a.run) if is_h5 else movie.read_dump(a.run, a.geometry)


def frame_files(fig, axes, run, frames, cmap, vmax, folder, dpi):
    for i, k in enumerate(frames):
        movie.draw(fig, axes, run, k, cmap, vmax)
        fig.savefig(Path(folder) / f"frame_{i:04d}.png", dpi=dpi)


def write_gif(fig, axes, run, frames, cmap, vmax, tmp, a):
    writer = PillowWriter(fps=a.fps)
    with writer.saving(fig, str(tmp), dpi=a.dpi):
        for k in frames:
            movie.draw(fig, axes, run, k, cmap, vmax)
            writer.grab_frame()


def write_mp4(folder, tmp, a):
    # yuv420p and even dimensions: what common players accept from libx264.
    cmd = ["ffmpeg", "-v", "error", "-y", "-framerate", f"{a.fps:g}", "-i",
           str(Path(folder) / "frame_%04d.png"), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
           "-c:v", "libx264", "-pix_fmt", "yuv420p", str(tmp)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0 or not Path(tmp).is_file():
        raise RuntimeError(f"ffmpeg failed (exit {done.returncode}): {' '.join(cmd)}\n"
                           f"{done.stderr.strip()}")


def main(argv=None):
    a = parse_args(argv)
    figlib.use_style()
    try:
        run = read(a)
        frames = movie.select_frames(run, a.max_frames, a.t_from, a.t_to)
    except movie.MovieInputError as e:
        print(f"make_movie: {e}", file=sys.stderr)
        return 2
    vmax = movie.speed_scale(run, frames)
    cmap = plt.get_cmap("viridis")
    fig, axes = movie.new_figure(vmax, cmap)
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    # The temporary name keeps the suffix: the writers pick the format from it.
    tmp = out.with_name(f".{out.stem}.partial.{os.getpid()}{out.suffix}")
    try:
        with tempfile.TemporaryDirectory(prefix="make_movie.") as scratch:
            # Frames go to a fresh folder (ffmpeg joins every frame_NNNN.png it finds there),
            # then to --frames-dir.
            if a.frames_dir or out.suffix.lower() == ".mp4":
                frame_files(fig, axes, run, frames, cmap, vmax, scratch, a.dpi)
            if out.suffix.lower() == ".mp4":
                write_mp4(scratch, tmp, a)
            else:
                write_gif(fig, axes, run, frames, cmap, vmax, tmp, a)
            if a.frames_dir:
                Path(a.frames_dir).mkdir(parents=True, exist_ok=True)
                for f in sorted(Path(scratch).glob("frame_*.png")):
                    shutil.copyfile(f, Path(a.frames_dir) / f.name)
        os.replace(tmp, out)
    except RuntimeError as e:
        print(f"make_movie: {e}", file=sys.stderr)
        return 1
    finally:
        if tmp.exists():
            tmp.unlink()
    if a.still:
        movie.draw(fig, axes, run, frames[-1], cmap, vmax)
        fig.savefig(a.still, dpi=110)
    plt.close(fig)
    t = run["times"]
    print(f"make_movie: {len(frames)} frames, t = {t[frames[0]]:.4g} .. {t[frames[-1]]:.4g} s, "
          f"{a.fps:g} frames/s -> {out} ({out.stat().st_size / 1e6:.2f} MB)"
          + (f"; frames in {a.frames_dir}" if a.frames_dir else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
