"""Figure 9: schematic of the two-block model (seed appendix C; docs/twoblock.md).

The driven bottom plate z_p(t) = A cos(2 pi f t), the particle (z) tied to it by the one-sided
spring k1 and the damper gamma (acting on z' - z_p'), the one-sided spring k2 to the top plate
(z_t), and the constant load F_P on the top plate. The values printed come from the model section
of the Figure 7 config.
"""
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import yaml
from matplotlib.patches import FancyArrowPatch, Rectangle

from lib import figlib


def zigzag(ax, x, y0, y1, turns=6, width=0.35, lead=0.35, **kw):
    ys = np.linspace(y0 + lead, y1 - lead, 2 * turns + 1)
    xs = x + width * np.array([0] + [(-1) ** i for i in range(1, 2 * turns)] + [0])
    ax.plot(np.r_[x, xs, x], np.r_[y0, ys, y1], color="k", lw=1.3, solid_joinstyle="miter", **kw)


def dashpot(ax, x, y0, y1, width=0.55):
    mid = 0.5 * (y0 + y1)
    ax.plot([x, x], [y0, mid - 0.45], color="k", lw=1.3)                     # lower rod
    ax.plot([x - width, x - width, x + width, x + width],
            [mid + 0.45, mid - 0.45, mid - 0.45, mid + 0.45], color="k", lw=1.3)  # cylinder
    ax.plot([x - 0.75 * width, x + 0.75 * width], [mid + 0.1] * 2, color="k", lw=2.2)  # piston
    ax.plot([x, x], [mid + 0.1, y1], color="k", lw=1.3)                      # upper rod


def block(ax, x0, y0, w, h, face, label, hatch=None):
    ax.add_patch(Rectangle((x0, y0), w, h, facecolor=face, edgecolor="k", lw=1.3, hatch=hatch))
    ax.text(x0 + w / 2, y0 + h / 2, label, ha="center", va="center", fontsize=10)


def arrow(ax, xy0, xy1, style="-|>", **kw):
    ax.add_patch(FancyArrowPatch(xy0, xy1, arrowstyle=style, mutation_scale=14, color="k",
                                 lw=1.3, **kw))


def main():
    p = figlib.figure_parser(__doc__)
    p.add_argument("--config", required=True)
    args = p.parse_args()
    figlib.use_style()
    model = yaml.safe_load(Path(args.config).read_text()).get("model", {})

    fig, ax = plt.subplots(figsize=(5.2, 5.6))
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.99)
    ax.set_xlim(0, 10.5)
    ax.set_ylim(-0.6, 12.4)
    ax.set_aspect("equal")
    ax.axis("off")

    # bottom plate, driven
    block(ax, 2.0, 0.4, 5.0, 0.8, "0.85", "", hatch="///")
    ax.text(4.5, -0.25, r"bottom plate, $z_p(t) = A\cos(2\pi f t)$", ha="center", fontsize=9)
    arrow(ax, (1.4, 0.1), (1.4, 1.5), style="<|-|>")
    ax.text(1.2, 0.8, r"$A$, $f$", ha="right", va="center", fontsize=10)

    # particle
    block(ax, 3.2, 4.0, 2.6, 1.4, "#9ecae1", "particle\n$m$, $z$")
    zigzag(ax, 3.8, 1.2, 4.0)
    ax.text(3.25, 2.6, r"$k_1$", ha="right", va="center", fontsize=11)
    dashpot(ax, 5.2, 1.2, 4.0)
    ax.text(5.9, 2.6, r"$\gamma$", ha="left", va="center", fontsize=12)

    # top plate
    block(ax, 2.0, 8.2, 5.0, 0.9, "#fdae6b", "top plate   $m$, $z_t$")
    zigzag(ax, 4.5, 5.4, 8.2)
    ax.text(5.05, 6.8, r"$k_2$", ha="left", va="center", fontsize=11)
    arrow(ax, (4.5, 10.9), (4.5, 9.15))
    ax.text(4.75, 10.2, r"$F_P$", ha="left", va="center", fontsize=12)

    # rest length and axis
    ax.annotate("", (7.5, 5.4), (7.5, 8.2), arrowprops=dict(arrowstyle="<->", color="0.35", lw=1))
    ax.text(7.65, 6.8, r"$z_t - z$" "\n" r"contact while" "\n" r"$z_t - z \leq \ell_0$",
            fontsize=8.5, va="center", color="0.25")
    arrow(ax, (9.9, 0.4), (9.9, 3.2))
    ax.text(9.75, 3.3, r"$z$", ha="center", va="bottom", fontsize=10)

    beta = model.get("beta", 1.5)
    ax.text(0.1, 12.2,
            "springs push only while compressed: $F = k\\,c^{\\beta}$,\n"
            f"$\\beta = 1$ (Hooke) or $3/2$ (Hertz); drawn values: "
            f"$k_1 = {model.get('k1', 1):g}$, $k_2 = {model.get('k2', 1):g}$,\n"
            f"$\\gamma = {model.get('gamma', 5):g}$, $\\ell_0 = {model.get('l0', 1):g}$, "
            f"$m = {model.get('mass', 1):g}$, $\\beta = {beta:g}$; no gravity",
            fontsize=8, va="top")
    figlib.finish(fig, args, [args.config])


if __name__ == "__main__":
    main()
