"""Marks for error bars that a log axis cannot show in full, and the fitted power laws drawn on
Figures 3(d) and 4(d) (used by fig3_eta_gamma.py and fig4_eta_min.py).

On a log y axis a lower bar y - e <= 0 (or below the axis' bottom) runs off the panel and reads
as a bar that simply ends there; such points get a downward triangle on the bottom edge, in the
curve's colour, and the panel a note saying what the triangle means."""
import numpy as np

CLIPPED_NOTE = r"$\blacktriangledown$: lower error bar runs off the axis"


def lower_extent(y, yerr):
    """The lower bar lengths of errorbar's yerr (a scalar, one array, or a 2 x n array)."""
    y = np.asarray(y, dtype=float)
    if yerr is None:
        return np.zeros_like(y)
    e = np.asarray(yerr, dtype=float)
    if e.ndim == 2:
        return e[0]
    return np.broadcast_to(e, y.shape)


def clipped_lower(y, yerr, bottom):
    """Which points' lower bars reach the axis bottom (or below zero)."""
    y = np.asarray(y, dtype=float)
    lo = y - lower_extent(y, yerr)
    return np.isfinite(y) & np.isfinite(lo) & ((lo <= 0.0) | (lo <= bottom))


def mark_clipped(ax, series):
    """series: (x, y, yerr, colour) of every curve drawn on ax, after its limits are final.
    Returns the number of points marked; adds the note when there is one."""
    bottom, top = ax.get_ylim()
    xlim = ax.get_xlim()
    n = 0
    for x, y, yerr, color in series:
        sel = clipped_lower(y, yerr, bottom)
        if sel.any():
            xs = np.asarray(x, dtype=float)[sel]
            ax.plot(xs, np.full(xs.shape, bottom), "v", color=color, ms=6, mec="k", mew=0.4,
                    clip_on=False, zorder=5)
            n += int(sel.sum())
    ax.set_ylim(bottom, top)
    ax.set_xlim(xlim)
    if n:
        ax.text(0.02, 0.02, CLIPPED_NOTE, transform=ax.transAxes, fontsize=6.5, va="bottom")
    return n


def draw_fit(ax, fit, variable, label_var):
    """The fitted eta = c x^alpha of eta_K_fit.csv's row `variable` over its x range, with alpha
    and its standard error in the legend; nothing when the fit has no finite value."""
    if fit is None:
        return False
    row = fit[fit["variable"] == variable]
    if row.empty:
        return False
    r = row.iloc[0]
    vals = [float(r[k]) for k in ("alpha", "alpha_err", "prefactor", "x_min", "x_max")]
    if not all(np.isfinite(vals[:1] + vals[2:])):
        return False
    alpha, err, c, lo, hi = vals
    xg = np.geomspace(lo, hi, 30)
    ax.plot(xg, c * xg ** alpha, "-", color="crimson", lw=1.2,
            label=rf"fit: $\alpha$ = {alpha:.2f} $\pm$ {err:.2f} ({int(r['n_points'])} pts)")
    return True
