"""The paper's figures (S. Melin, PRE 49, 2353 (1994), Figs. 1-11) as PNG
files, from arrays that granwave_io reads and analysis derives. Each
function draws one figure into DIR and returns the file name."""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt                    # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm              # noqa: E402
import numpy as np                                 # noqa: E402

MM = 1e3   # m -> mm on the axes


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
               & (yi[i] - y0 < window[1] * np.sqrt(3) / 2 * 1e-3) & (f > 0))
        seg = np.stack([np.stack([xi[i], yi[i]], 1), np.stack([xi[j], yi[j]], 1)], 1)[sel] * MM
        fmax = f[sel].max()
        width = 2.5 * f[sel] / fmax
        ax.add_collection(LineCollection(seg, linewidths=width, colors="k"))
        hor = ((bonds[:, 4] < 30) | (bonds[:, 4] > 150))[sel]
        ax.add_collection(LineCollection(seg[hor], linewidths=width[hor], colors="tab:red"))
        ax.set_xlim(x0 * MM - 0.5, x0 * MM + window[0] + 0.5)
        ax.set_ylim(y0 * MM - 0.5, y0 * MM + window[1] * np.sqrt(3) / 2 + 0.5)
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
    """Figs. 3, 4: front velocity versus depth; curves: [(label, h, v, err)]."""
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for label, h, v, err in curves:
        ax.errorbar(h * MM, v, yerr=err, fmt=".-", ms=3, lw=1, elinewidth=0.5, label=label)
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


def _field(ax, fig, g, values, label, cmap, norm=None, vmin=None, vmax=None):
    extent = (g["x"].min() * MM, g["x"].max() * MM, g["y"].min() * MM, g["y"].max() * MM)
    im = ax.imshow(values, origin="lower", extent=extent, cmap=cmap, norm=norm, vmin=vmin,
                   vmax=vmax, aspect="equal", interpolation="nearest")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    fig.colorbar(im, ax=ax, label=label, shrink=0.8)


def amplitude_maps(out, name, title, g):
    """Figs. 6, 10: acceleration amplitude at the drive frequency, x and y."""
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    fig.get_layout_engine().set(wspace=0.08)
    for ax, col, comp in zip(axes, ("ax_amp", "ay_amp"), "xy"):
        a = g[col]
        pos = a[a > 0]
        _field(ax, fig, g, np.where(a > 0, a, np.nan), "|a_%s| (m/s^2)" % comp, "viridis",
               norm=LogNorm(pos.min(), pos.max()))
        ax.set_title("%s-acceleration amplitude at the drive frequency" % comp, fontsize=9)
    fig.suptitle(title, fontsize=10)
    return _save(fig, out, name)


def phase_maps(out, name, title, g):
    """Figs. 7, 11: acceleration phase relative to the driven wall's
    acceleration (phase pi against sin(omega t)); components held by the
    constraints (no amplitude) are blank."""
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    fig.get_layout_engine().set(wspace=0.08)
    for ax, col, amp, comp in zip(axes, ("ax_phase", "ay_phase"), ("ax_amp", "ay_amp"),
                                  "xy"):
        rel = np.angle(np.exp(1j * (g[col] - np.pi)))
        _field(ax, fig, g, np.where(g[amp] > 0, rel, np.nan), "phase of a_%s - wall's (rad)"
               % comp, "twilight_shifted", vmin=-np.pi, vmax=np.pi)
        ax.set_title("%s-acceleration phase relative to the driven wall" % comp, fontsize=9)
    fig.suptitle(title, fontsize=10)
    return _save(fig, out, name)


def displacement_velocity(out, g, t):
    """Fig. 8: displacement from the equilibrium (drive start) and the velocity
    field at the end of the drive."""
    fig, axes = plt.subplots(1, 2, figsize=(13.5, 4.2), layout="constrained")
    fig.get_layout_engine().set(wspace=0.08)
    _field(axes[0], fig, g, g["c_disp[4]"] * 1e6, "|displacement| (um)", "magma")
    axes[0].set_title("displacement from equilibrium, t = %.3f s" % t, fontsize=9)
    speed = np.hypot(g["vx"], g["vy"])
    _field(axes[1], fig, g, speed * 1e3, "|v| (mm/s)", "Blues")
    ny, nx = speed.shape
    s = (slice(None, None, max(1, ny // 16)), slice(None, None, max(1, nx // 16)))
    axes[1].quiver(g["x"][s] * MM, g["y"][s] * MM, g["vx"][s], g["vy"][s], color="k",
                   width=0.003)
    axes[1].set_title("velocity field (arrows: direction, subsampled), t = %.3f s" % t,
                      fontsize=9)
    return _save(fig, out, "fig8_displacement_velocity.png")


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
    ax.set_xlabel("distance from the driven wall (mm)")
    ax.set_ylabel("x-acceleration amplitude (m/s^2)")
    ax.set_title("amplitude decline with distance", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    return _save(fig, out, "fig9_decline.png")


if __name__ == "__main__":
    import module_help
    module_help.main(__doc__,
                     "tools/paper draws the figures; tools/paper --report-only --out DIR "
                     "redraws them from DIR")
