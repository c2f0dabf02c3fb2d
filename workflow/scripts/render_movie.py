"""A movie (GIF, matplotlib's Pillow writer) of a rheometer run's trajectory, beside Figure 2.

Input: RUN.h5 with a trajectory of several frames: /particles/grains and, where the run has
them, /particles/vane and /particles/lid (species 1 grain, 2 vane, 3 lid; radius [m]); the plate
lid, which is no particle, from /observables/lid_z; the container's dimensions from /parameters.
Each frame has two panels, drawn to scale (every sphere a disk of its own radius):
  left:  the side view (x, z) of the back half (y > 0) of the bed, the vane in front of it;
  right: the horizontal section through the vane's centre (|z - z_vane| < r), seen from above.
Grains are coloured by speed (one colour scale for the whole movie), the vane red, the lid grey.
The drawing is lib/movie.py's, shared with make_movie.py (a movie of one's own run).
Output: STEM.gif, STEM.png (the last frame) and STEM.json (provenance sidecar)."""
import json
import os
import sys
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.animation import PillowWriter

from lib import figlib  # figlib selects the Agg backend before any figure is made
from lib import movie
from lib.wfio import sha256_of, write_text_atomic


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--run", required=True)
    p.add_argument("--fps", type=float, default=8.0)
    p.add_argument("--max-frames", type=int, default=60)
    p.add_argument("--dpi", type=int, default=80)
    args = p.parse_args()
    figlib.use_style()
    try:
        run = movie.read_h5(args.run)
    except movie.MovieInputError as e:
        raise SystemExit(f"render_movie: {e}")
    frames = movie.select_frames(run, args.max_frames)
    vmax = movie.speed_scale(run, frames)
    cmap = plt.get_cmap("viridis")
    fig, axes = movie.new_figure(vmax, cmap)
    stem = Path(args.out)
    stem.parent.mkdir(parents=True, exist_ok=True)
    # The writer picks the format from the name: the temporary file keeps the .gif suffix.
    tmp = stem.with_name(f".{stem.name}.partial.{os.getpid()}.gif")
    try:
        writer = PillowWriter(fps=args.fps)
        with writer.saving(fig, str(tmp), dpi=args.dpi):
            for k in frames:
                movie.draw(fig, axes, run, k, cmap, vmax)
                writer.grab_frame()
        os.replace(tmp, stem.with_suffix(".gif"))
    finally:
        if tmp.exists():
            tmp.unlink()
    movie.draw(fig, axes, run, frames[-1], cmap, vmax)
    fig.savefig(stem.with_suffix(".png"), dpi=110)
    plt.close(fig)
    section = json.loads(args.section)
    record = figlib.sidecar(stem, [args.run], args.scale, section, rule=args.rule,
                            script=Path(sys.argv[0]),
                            extra=dict(frames=len(frames), fps=args.fps,
                                       time_span_s=[float(run["times"][frames[0]]),
                                                    float(run["times"][frames[-1]])]))
    record["outputs_sha256"][stem.with_suffix(".gif").name] = sha256_of(stem.with_suffix(".gif"))
    write_text_atomic(stem.with_suffix(".json"),
                      json.dumps(record, indent=2, sort_keys=True) + "\n")
    print(f"render_movie: {len(frames)} frames, t = {run['times'][frames[0]]:.4g} .. "
          f"{run['times'][frames[-1]]:.4g} s -> {stem.with_suffix('.gif')}")


if __name__ == "__main__":
    main()
