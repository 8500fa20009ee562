"""The paper's figures (S. Melin, PRE 49, 2353 (1994), Figs. 1-11) as PNG
files, from arrays that granwave_io reads and analysis derives. Each
function draws one figure into DIR and returns the file name."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt                    # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.colors import LogNorm, Normalize   # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator  # noqa: E402
import numpy as np                                 # noqa: E402

from . import analysis                                   

MM = 1e3   # m -> mm on the axes
# every tick of a log scale labelled as a plain number (0.2, 0.5, 1, 2, ...)
TICK_LABEL = FuncFormatter(lambda value, _: "%g" % value)


def _save(fig, out, name, dpi=110):
    fig.savefig(os.path.join(out, name), dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return name


def network(out, panels, window):
    """Fig. 1: bonds of the equilibrated packings, line width ~ normal force.
    panels: [(title, bonds, x_of_id, y_of_id)]; window (columns, rows) of D
    from the lower-left corner, an excerpt in which single bonds can be seen
    (each panel's widths scaled to its own largest force)."""
    fig, axes = plt.subplots(1, len(panels), figsize=(8 * len(panels), 4.8))
    for ax, (title, bonds, xi, yi) in zip(axes, panels):
        i, j, f = bonds[:, 0].astype(int), bonds[:, 1].astype(int), bonds[:, 3]
        x0, y0 = xi[i].min(), yi[i].min()
        sel = ((xi[i] - x0 < window[0] * 1e-3)
               & (yi[i] - y0 < window[1] * analysis.ROW * 1e-3) & (f > 0))
        seg = np.stack([np.stack([xi[i], yi[i]], 1), np.stack([xi[j], yi[j]], 1)], 1)[sel] * MM
        fmax = f[sel].max()
        width = 2.5 * f[sel] / fmax
        ax.add_collection(LineCollection(seg, linewidths=width, colors="k"))
        hor = ((bonds[:, 4] < 30) | (bonds[:, 4] > 150))[sel]
        ax.add_collection(LineCollection(seg[hor], linewidths=width[hor], colors="tab:red"))
        ax.set_xlim(x0 * MM - 0.5, x0 * MM + window[0] + 0.5)
        ax.set_ylim(y0 * MM - 0.5, y0 * MM + window[1] * analysis.ROW + 0.5)
        ax.set_aspect("equal")
        ax.set_title("%s: bonds carrying force (red: horizontal), width ~ force\n"
                     "(%d x %d beads from the lower-left corner; largest force %.3g N)"
                     % (title, window[0], window[1], fmax), fontsize=9)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
    # a 256-wide packing's excerpt has ~2400 lines: 100 dpi keeps it under 300 KB
    return _save(fig, out, "fig1_network.png", dpi=100)


def kemap(out, panels):
    """Fig. 2: kinetic energy per bead shortly before the front reaches the
    far wall; panels: [(title, x, y, ke, t)]."""
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.2))
    for ax, (title, x, y, ke, t) in zip(axes, panels):
        top = ke.max()
        sc = ax.scatter(x * MM, y * MM, c=np.clip(ke, top * 1e-6, None), s=4, marker="s",
                        cmap="gray_r", norm=LogNorm(top * 1e-6, top), linewidths=0)
        ax.set_aspect("equal")
        ax.set_title("%s, t = %.2f ms" % (title, t * 1e3), fontsize=9)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        fig.colorbar(sc, ax=ax, label="kinetic energy (J)", shrink=0.8)
    return _save(fig, out, "fig2_kinetic_energy.png")


def depth_curves(out, name, title, curves, ylabel):
    """Figs. 3, 4: front velocity versus depth; curves: [(label, h, v, err)].
    The rows the fits use (analysis.fitted_rows) are filled markers and set
    the scale; the others (the surface row) are open markers, drawn at the
    edge if they lie beyond it."""
    fig, ax = plt.subplots(figsize=(6, 4.2))
    lo, hi = np.inf, -np.inf
    for label, h, v, err in curves:
        fit = analysis.fitted_rows(h)
        line = ax.errorbar(h[fit] * MM, v[fit], yerr=err[fit], fmt=".-", ms=3, lw=1,
                           elinewidth=0.5, label=label)[0]
        lo, hi = min(lo, (v - err)[fit].min()), max(hi, (v + err)[fit].max())
        ax.plot(h[~fit] * MM, v[~fit], "o", mfc="none", ms=5, color=line.get_color())
    pad = 0.05 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    for line in ax.lines:
        if line.get_marker() == "o":
            line.set_ydata(np.clip(line.get_ydata(), lo - pad, hi + pad))
    ax.plot([], [], "o", mfc="none", color="gray", label="surface row (not fitted; clipped "
            "to the axes)")
    ax.set_xlabel("depth h (mm)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, out, name)


def speed_time(out, curves):
    """Fig. 5: front speed versus time; curves: [(label, t, v, err)]."""
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for label, t, v, err in curves:
        ax.errorbar(t * 1e3, v, yerr=err, fmt="o-", ms=4, label=label)
    ax.set_xlabel("time after the pulse (ms)")
    ax.set_ylabel("front speed, median row (m/s)")
    ax.set_title("front speed versus time (windows of the crossing)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, out, "fig5_speed_time.png")


def _colour_norm(values):
    """Log colours where the positive values span more than a decade and a
    half, linear ones otherwise; the colour bar's ticks to match (labelled
    at 1, 2, 5 of every decade on a log scale, so a short range still shows
    several labels)."""
    pos = values[np.isfinite(values) & (values > 0)]
    lo, hi = (pos.min(), pos.max()) if pos.size else (0.0, 1.0)
    if pos.size and hi > 30 * lo:
        return LogNorm(lo, hi), LogLocator(subs=(1.0, 2.0, 5.0)), TICK_LABEL
    finite = values[np.isfinite(values)]
    return Normalize(finite.min(), finite.max()), None, None


def bead_map(ax, fig, g, values, label, cmap, norm, ticks=None, tick_format=None):
    """Each bead a disc of its diameter where it sat when the drive started
    (the grid's positions, drive.lockin_maps; the odd rows' half-diameter
    offset kept); NaN values (held components) are left out."""
    ok = np.isfinite(values)
    x, y = g["x"][ok] * MM, g["y"][ok] * MM
    d = g["diameter"][ok] * MM
    # (without edges or antialiasing: discs of a 256 x 256 packing are about a
    # pixel wide, and blended edges would texture the map and triple the file)
    discs = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.column_stack([x, y]),
                              offset_transform=ax.transData, cmap=cmap, norm=norm,
                              linewidths=0, antialiaseds=d.size < 10000)
    discs.set_array(values[ok])
    ax.add_collection(discs)
    ax.set_xlim(g["x"].min() * MM - d.max(), g["x"].max() * MM + d.max())
    ax.set_ylim(g["y"].min() * MM - d.max(), g["y"].max() * MM + d.max())
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    fig.colorbar(discs, ax=ax, label=label, shrink=0.8, ticks=ticks, format=tick_format)


def amplitude_maps(out, name, title, g):
    """Figs. 6, 10: acceleration amplitude at the drive frequency, x and y,
    on a log colour scale where the amplitudes span more than a decade and a
    half (else linear); components held by the constraints are left out."""
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    fig.get_layout_engine().set(wspace=0.08)
    for ax, col, comp in zip(axes, ("ax_amp", "ay_amp"), "xy"):
        a = np.where(g[col] > 0, g[col], np.nan)
        norm, ticks, fmt = _colour_norm(a)
        bead_map(ax, fig, g, a, "|a_%s| (m/s^2)" % comp, "viridis", norm, ticks, fmt)
        ax.set_title("%s-acceleration amplitude at the drive frequency" % comp, fontsize=9)
    fig.suptitle(title, fontsize=10)
    return _save(fig, out, name)


def phase_maps(out, name, title, g):
    """Figs. 7, 11: acceleration phase relative to the driven wall's
    acceleration (phase pi against sin(omega t)), in a cyclic colour map
    whose range is the data's, symmetric about 0 (the full -pi..pi only if
    the phases reach it); components held by the constraints are blank."""
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    fig.get_layout_engine().set(wspace=0.08)
    for ax, col, amp, comp in zip(axes, ("ax_phase", "ay_phase"), ("ax_amp", "ay_amp"),
                                  "xy"):
        rel = np.where(g[amp] > 0, np.angle(np.exp(1j * (g[col] - np.pi))), np.nan)
        reach = np.nanmax(np.abs(rel)) if np.isfinite(rel).any() else np.pi
        limit = min(np.pi, np.ceil(max(reach, 1e-3) * 10) / 10)
        bead_map(ax, fig, g, rel, "phase of a_%s - wall's (rad)" % comp, "twilight_shifted",
                  Normalize(-limit, limit))
        ax.set_title("%s-acceleration phase relative to the driven wall (range +-%.1f rad)"
                     % (comp, limit), fontsize=9)
    fig.suptitle(title, fontsize=10)
    return _save(fig, out, name)


def displacement_velocity(out, g, t):
    """Fig. 8: displacement from the equilibrium (drive start) and the velocity
    field at the end of the drive."""
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    fig.get_layout_engine().set(wspace=0.08)
    disp = g["d"] * 1e6
    bead_map(axes[0], fig, g, disp, "|displacement| (um)", "magma", Normalize(0, disp.max()))
    axes[0].set_title("displacement from equilibrium, t = %.3f s" % t, fontsize=9)
    speed = np.hypot(g["vx"], g["vy"])
    bead_map(axes[1], fig, g, speed * 1e3, "|v| (mm/s)", "Blues", Normalize(0, speed.max() * 1e3))
    ny, nx = speed.shape
    s = (slice(None, None, max(1, ny // 16)), slice(None, None, max(1, nx // 16)))
    axes[1].quiver(g["x"][s] * MM, g["y"][s] * MM, g["vx"][s], g["vy"][s], color="k",
                   width=0.003)
    axes[1].set_title("velocity field (arrows: direction, subsampled), t = %.3f s" % t,
                      fontsize=9)
    return _save(fig, out, "fig8_displacement_velocity.png")


def expansion(out, panels, courses, D):
    """Fig. 8b: the window-mean y displacement of each bead in the last
    window (mono and poly; the bottom row, held in y, left out), and the
    expansion's time course: the mean y displacement once a cycle of the
    quarter of the columns next to the driven wall and of the opposite
    quarter (rows above the bottom). panels: [(label, grid)]; courses:
    {label: (steps, t, near, far, all)}."""
    fig, axes = plt.subplots(1, 3, figsize=(17, 4.2), layout="constrained",
                             gridspec_kw=dict(width_ratios=(1, 1, 0.9)))
    for ax, (label, g) in zip(axes, panels):
        u = g["uy_mean"] / D
        u = np.where(np.arange(u.shape[0])[:, None] > 0, u, np.nan)
        lim = np.nanmax(np.abs(u)) or 1.0
        bead_map(ax, fig, g, u, "window-mean y displacement (D)", "RdBu_r", Normalize(-lim, lim))
        ax.set_title("%s: window-mean y displacement, last window" % label, fontsize=9)
    ax = axes[-1]
    for (label, (steps, t, near, far, whole)), ls in zip(courses.items(), ("-", "--")):
        ax.plot(t, near, ls, color="C3", label=label + ": quarter next to the wall")
        ax.plot(t, far, ls, color="C0", label=label + ": opposite quarter")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("time since the drive started (s)")
    ax.set_ylabel("mean y displacement (D)")
    ax.set_title("expansion's time course (once a cycle, rows above the bottom)", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return _save(fig, out, "fig8b_expansion.png")


def decline(out, curves, D):
    """Fig. 9: acceleration amplitude versus distance from the driven wall;
    curves: [(label, amplitude grid [row, column])]; interior beads only (not
    the bottom row, not the walls)."""
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for label, amp in curves:
        a = amp[1:, 1:-1]
        x = np.arange(1, a.shape[1] + 1) * D * MM
        ax.semilogy(x, a.mean(0), "-", label=label + ": column mean")
        ax.semilogy(x, a.max(0), ":", label=label + ": column max")
    # labels at 1, 2, 5 of every decade: a range under a decade still reads
    ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(TICK_LABEL)
    ax.set_xlabel("distance from the driven wall (mm)")
    ax.set_ylabel("x-acceleration amplitude (m/s^2)")
    ax.set_title("amplitude decline with distance", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return _save(fig, out, "fig9_decline.png")
