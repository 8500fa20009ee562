#!/usr/bin/python3
"""Normal modes of a packing (inputs/in.modes: compute linear/modes) next to
a drive's lock-in map (inputs/in.drive or in.linear): is the drive's
pattern a mode?

  tools/modes.py PREFIX [--drive DUMP [--peaks NX]] [--freq 100] [--figure PNG]
                 [--json FILE]

PREFIX.txt is the modes' table (fix ave/time of compute linear/modes:
frequency, participation ratio), PREFIX.dump their shapes (id x y diameter,
x and y of each mode). Per mode: frequency (negative: unstable, w^2 < 0),
participation ratio, its core (the fewest beads that carry half of its
weight sum m |phi|^2) with the core's size and centre in bead diameters
and the bead of largest amplitude. With --drive, the drive's displacement
field u = -a / w^2 (the lock-in's complex acceleration a e^{i phi} per
bead and component) is projected on the mass-normalised modes: mode j's
share |phi_j^T M u|^2 / (u^H M u) over the components the modes leave free
(shares of M-orthonormal modes add up to at most 1). --peaks NX (the
packing's beads per row): the drive's localised x-amplitude peaks as the
report finds them (python/granwave/drive.py peaks) and, for each, the mode with the
largest fraction of its weight within 2 beads of it. --figure draws the
drive's amplitude, the mode with the largest share, the most localised
modes and the lowest mode, each at the beads' positions."""
import json
import re
import sys

import numpy as np

from . import drive      
from . import io as granwave_io 
from . import cli 


def read_table(path):
    """(frequency, participation) arrays of one fix ave/time vector block."""
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    if not rows or len(rows[0]) != 2:
        sys.exit("ERROR: %s is not a fix ave/time table of compute linear/modes" % path)
    n = int(rows[0][1])
    t = np.array([[float(v) for v in r[1:3]] for r in rows[1:1 + n]])
    if len(t) != n:
        sys.exit("ERROR: %s lists %d of its %d modes" % (path, len(t), n))
    return t[:, 0], t[:, 1]


def shapes(columns, nmodes):
    """phi[mode, component, bead] from a dump of the shape columns c_ID[1 .. 2 N]."""
    names = sorted((k for k in columns if re.match(r"c_\w+\[\d+\]$", k)),
                   key=lambda k: int(k.split("[")[1][:-1]))
    if len(names) != 2 * nmodes:
        sys.exit("ERROR: the shapes dump has %d mode columns, the table %d modes (x and y each)"
                 % (len(names), nmodes))
    return np.array([[columns[names[2 * j]], columns[names[2 * j + 1]]] for j in range(nmodes)])


def core(phi, mass):
    """Indices of the fewest beads carrying half of the weight m |phi|^2."""
    w = mass * (phi[0] ** 2 + phi[1] ** 2)
    order = np.argsort(w)[::-1]
    half = int(np.searchsorted(np.cumsum(w[order]), 0.5 * w.sum())) + 1
    return order[:half]


def shares(phi, mass, u):
    """|phi_j^T M u|^2 / (u^H M u) per mode, u[component, bead] complex, over the
    components that some mode moves (the others are held or prescribed)."""
    free = np.abs(phi).max(axis=0) > 0
    uf = np.where(free, u, 0)
    norm = np.sum(mass * np.abs(uf) ** 2)
    c = np.einsum("jcb,b,cb->j", phi, mass, uf)
    return np.abs(c) ** 2 / norm


def drive_field(columns, freq):
    """u[component, bead] = -a e^{i phi} / w^2 from a dump with fix lockin's
    columns f_ID[1 .. 4]."""
    lock = sorted(k for k in columns if re.match(r"f_\w+\[[1-4]\]$", k))
    if len(lock) < 4:
        sys.exit("ERROR: the drive dump has no fix lockin columns f_ID[1] ... f_ID[4]")
    a = [columns[lock[0]] * np.exp(1j * columns[lock[1]]),
         columns[lock[2]] * np.exp(1j * columns[lock[3]])]
    return -np.array(a) / (2 * np.pi * freq) ** 2


def summary(freq, pr, phi, columns, D, mass, u=None):
    """One dict per mode: frequency, participation, core size and centre (D),
    largest-amplitude bead (id, x/D, y/D), share of the drive."""
    share = shares(phi, mass, u) if u is not None else [None] * len(freq)
    out = []
    for j in range(len(freq)):
        c = core(phi[j], mass)
        out.append(dict(freq=float(freq[j]), participation=float(pr[j]), core=int(len(c)),
                        centre=[float(columns["x"][c].mean() / D), float(columns["y"][c].mean() / D)],
                        top=[int(columns["id"][c[0]]), float(columns["x"][c[0]] / D),
                             float(columns["y"][c[0]] / D)],
                        share=None if share[j] is None else float(share[j])))
    return out


def peak_modes(phi, mass, dcol, nx, D, radius=2):
    """Per peak of the drive's x amplitude (drive.peaks on the lattice grid):
    (row, column, residual, mode index, the mode's weight fraction within
    radius beads of the peak)."""
    try:
        idx = granwave_io.lattice(dcol["x"], dcol["y"], nx)
    except ValueError as e:
        raise granwave_io.BadInput("--peaks %d: the drive's %s" % (nx, e))
    lock = sorted(k for k in dcol if re.match(r"f_\w+\[1\]$", k))[0]
    w = mass * (phi[:, 0] ** 2 + phi[:, 1] ** 2)
    w = (w / w.sum(axis=1, keepdims=True))[:, idx]
    out = []
    for p in drive.peaks(dcol[lock][idx], dcol["x"][idx], dcol["y"][idx], D)["peaks"]:
        r, c = p["row"], p["column"]
        near = w[:, max(r - radius, 0):r + radius + 1, max(c - radius, 0):c + radius + 1].sum((1, 2))
        j = int(np.argmax(near))
        out.append((r, c, p["residual"], j, float(near[j])))
    return out


def figure(path, columns, phi, modes, amp, nloc):
    """The drive's amplitude |a| (if amp is given), the mode with the largest
    share, the nloc most localised modes and the lowest, as |phi|^2 / max."""
    from . import figures
    from matplotlib.colors import LogNorm
    import matplotlib.pyplot as plt
    g = {"x": columns["x"], "y": columns["y"], "diameter": columns["diameter"]}
    chosen = []
    if amp is not None:
        chosen.append(int(np.argmax([m["share"] for m in modes])))
    chosen += [int(j) for j in np.argsort([m["participation"] for m in modes])[:nloc]]
    chosen.append(int(np.argmin([m["freq"] for m in modes])))
    chosen = list(dict.fromkeys(chosen))
    npanel = len(chosen) + (amp is not None)
    ncol = 3
    nrow = (npanel + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.2 * ncol, 4.4 * nrow), layout="constrained",
                             squeeze=False)
    axes = list(axes.ravel())
    if amp is not None:
        ax = axes.pop(0)
        pos = amp[amp > 0]
        figures.bead_map(ax, fig, g, np.maximum(amp, pos.min()), "|a| (m/s^2)", "magma",
                         LogNorm(pos.min(), pos.max()))
        ax.set_title("the drive's acceleration amplitude", fontsize=9)
    for ax, j in zip(axes, chosen):
        m = modes[j]
        a2 = phi[j][0] ** 2 + phi[j][1] ** 2
        figures.bead_map(ax, fig, g, np.maximum(a2 / a2.max(), 1e-6), "|phi|^2 / max", "viridis",
                         LogNorm(1e-6, 1))
        ax.set_title("mode %.2f Hz, participation %.3g%s" % (
            m["freq"], m["participation"],
            "" if m["share"] is None else ", %.1f %% of the drive" % (100 * m["share"])),
            fontsize=9)
    for ax in axes[len(chosen):]:
        ax.axis("off")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def main():
    ap = cli.parser(__doc__)
    ap.add_argument("prefix", metavar="PREFIX", help="PREFIX.txt and PREFIX.dump of in.modes")
    ap.add_argument("--drive", metavar="DUMP", help="a drive's lock-in dump (same bead IDs)")
    ap.add_argument("--peaks", type=cli.count, metavar="NX",
                    help="with --drive: the drive's peaks (NX beads per row) against the modes")
    ap.add_argument("--freq", type=cli.positive, default=100.0, help="the drive's frequency (Hz)")
    ap.add_argument("--D", type=cli.positive, default=1e-3, help="bead diameter for lengths (m)")
    ap.add_argument("--rho", type=cli.positive, default=2500.0, help="bead density (kg/m^3)")
    ap.add_argument("--localised", type=cli.count, default=3, metavar="N",
                    help="the N most localised modes in the figure (default 3)")
    ap.add_argument("--figure", metavar="PNG")
    ap.add_argument("--json", metavar="FILE", help="the per-mode table as JSON")
    a = ap.parse_args()
    if a.peaks and not a.drive:
        ap.error("--peaks needs --drive")
    freq, pr = read_table(a.prefix + ".txt")
    _, columns = granwave_io.read_dump(a.prefix + ".dump")
    phi = shapes(columns, len(freq))
    u = amp = None
    if a.drive:
        _, dcol = granwave_io.read_dump(a.drive)
        if len(dcol["id"]) != len(columns["id"]) or (dcol["id"] != columns["id"]).any():
            sys.exit("ERROR: %s has other beads than %s.dump" % (a.drive, a.prefix))
        u = drive_field(dcol, a.freq)
        amp = np.sqrt((np.abs(u) ** 2).sum(0)) * (2 * np.pi * a.freq) ** 2
    mass = a.rho * np.pi / 6 * columns["diameter"] ** 3
    modes = summary(freq, pr, phi, columns, a.D, mass, u)
    for m in modes:
        print("%10.4f Hz  participation %.4g  core %6d beads at (%.1f, %.1f) D  top bead %d%s"
              % (m["freq"], m["participation"], m["core"], m["centre"][0], m["centre"][1],
                 m["top"][0], "" if m["share"] is None else "  share %.4f" % m["share"]))
    unstable = sum(m["freq"] < 0 for m in modes)
    print("%d modes, %d unstable (w^2 < 0)%s" % (
        len(modes), unstable,
        "" if u is None else "; the drive's field: %.3f in these modes, %.3f in the largest"
        % (sum(m["share"] for m in modes), max(m["share"] for m in modes))))
    if a.peaks:
        found = peak_modes(phi, mass, dcol, a.peaks, a.D)
        print("%d peaks of the drive's x amplitude above %g x its trend" % (len(found), drive.PEAK))
        for r, c, res, j, frac in found:
            print("  peak at (row %d, column %d), %.1f x trend: mode %.2f Hz has the most weight "
                  "there, %.3g of it within 2 beads (%.3g if spread evenly)"
                  % (r, c, res, modes[j]["freq"], frac, 25 / len(columns["id"])))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(modes, f, indent=1)
    if a.figure:
        figure(a.figure, columns, phi, modes, amp, a.localised)
    return 0


if __name__ == "__main__":
    sys.exit(cli.run(main))
