#!/usr/bin/python3
"""Wave front of a pulse run from the per-bead dumps of inputs/in.pulse.

usage: tools/front.py --Y Y (--log LOG | --dt DT) [--D 1e-3] [--quiet] PREFIX
reads PREFIX.<step>.dump (id x y vx vy diameter c_kea, sorted by id) and prints
per-frame median front column, the crossing time and the mean front speed.
Nothing is guessed: times count from the first dump's step (in.pulse writes
one at the pulse's start, whatever the step number), the time step comes from
the run's log (its last timestep command) or --dt, and the beads per row from
the first dump; --dt that contradicts the log is an error.

Front (paper, Sec. III): in each row the bead of maximum total energy, kinetic
plus elastic; the elastic energy of a contact, (2/5) Y sqrt(Reff) d^(5/2), is
shared equally by its two beads, and the static elastic energy of the first
frame is subtracted (the energy the pulse brought). Rows are NX beads each,
found by sorting the first frame by y; lattice neighbours of a bead are its
row neighbours and the two nearest beads in x of the row above.
Crossing time: median over rows of the first time the front is at column
NX-2 or beyond (the last bead before the right wall), linearly interpolated
between frames; for rows the run ended before, extrapolated from the last
frame with the row's fitted speed. Speed: (NX-2) D / crossing time, and the median over rows of
a least-squares slope of front x(t) while the front is between 20 % and 80 %
of the row.
"""
import glob
import re
import sys

import numpy as np

from . import cli
from .analysis import hertz_energy, hertz_g
from .io import ROW, lattice, read_dump, read_timestep


def pairs(idx, x):
    ny, nx = idx.shape
    p = [np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], 1)]
    for r in range(ny - 1):
        lo, up = idx[r], idx[r + 1]
        k = np.searchsorted(x[up], x[lo])
        for kk in (k - 1, k):
            ok = (kk >= 0) & (kk < nx)
            p.append(np.stack([lo[ok], up[kk[ok]]], 1))
    return np.concatenate(p)


def elastic(d, pr, Y):
    i, j = pr[:, 0], pr[:, 1]
    ri, rj = d['diameter'][i] / 2, d['diameter'][j] / 2
    r = np.hypot(d['x'][i] - d['x'][j], d['y'][i] - d['y'][j])
    e = hertz_energy(hertz_g(Y, ri, rj), np.clip(ri + rj - r, 0, None))
    out = np.zeros(len(d['x']))
    np.add.at(out, i, e / 2)
    np.add.at(out, j, e / 2)
    return out


def row_length(y, D):
    """Beads in the lowest row: those within a quarter row spacing of the lowest y."""
    return int(np.count_nonzero(y < y.min() + 0.25 * ROW * D))


def main():
    ap = cli.parser(__doc__)
    ap.add_argument('prefix', metavar='PREFIX', help='reads PREFIX.<step>.dump')
    ap.add_argument('--Y', type=cli.positive, required=True, help='Hertz constant of the run (Pa)')
    ap.add_argument('--log', metavar='LOG', help="the run's LAMMPS log: the time step")
    ap.add_argument('--dt', type=cli.positive, metavar='DT', help='time step (s), if no log')
    ap.add_argument('--D', type=cli.positive, default=1e-3, metavar='M',
                    help='mean bead diameter, for the row spacing and the crossing distance '
                    '(default 1e-3)')
    ap.add_argument('--quiet', action='store_true', help='no per-frame lines')
    a = ap.parse_args()
    if a.log:
        try:
            dt = read_timestep(a.log)
        except (OSError, ValueError) as e:
            sys.exit("ERROR: %s" % e)
        if a.dt is not None and a.dt != dt:
            sys.exit("ERROR: --dt %g contradicts the log's timestep %g" % (a.dt, dt))
    elif a.dt is not None:
        dt = a.dt
    else:
        sys.exit("ERROR: give the run's log (--log LOG) or its time step (--dt DT)")
    files = [f for f in glob.glob(a.prefix + '.*.dump') if re.search(r'\.\d+\.dump$', f)]
    if len(files) < 2:
        sys.exit("ERROR: %d dumps %s.<step>.dump; in.pulse writes them with -var dumpdt"
                 % (len(files), a.prefix))
    frames = sorted(((read_dump(f), f) for f in files), key=lambda x: x[0][0])
    for ((step, _), name), ((step_next, _), name_next) in zip(frames, frames[1:]):
        if step == step_next:
            sys.exit("ERROR: %s and %s are dumps of the same step %d" % (name, name_next, step))
    frames = [frame for frame, _ in frames]
    step0, d0 = frames[0]
    nx = row_length(d0['y'], a.D)
    try:
        idx = lattice(d0['x'], d0['y'], nx)
    except ValueError as e:
        sys.exit("ERROR: %s (the lowest row of the first dump)" % e)
    pr = pairs(idx, d0['x'])
    e0 = elastic(d0, pr, a.Y)
    ny, nx = idx.shape
    t, col, xf = [], [], []
    for step, d in frames:
        e = d['c_kea'] + elastic(d, pr, a.Y) - e0
        c = np.argmax(e[idx], axis=1)
        t.append((step - step0) * dt)
        col.append(c)
        xf.append(d['x'][idx[np.arange(ny), c]] - d0['x'][idx[:, 0]])
    t, col, xf = np.array(t), np.array(col), np.array(xf)
    if not a.quiet:
        for k in range(len(t)):
            print(f"t {t[k]*1e3:8.3f} ms  median front column {np.median(col[k]):6.1f}")
    target = nx - 2
    tc, v, tx = [], [], []
    for r in range(ny):
        hit = np.nonzero((col[:, r] >= target) & (t > 0))[0]
        if len(hit) and hit[0] > 0:
            k = hit[0]
            c0, c1 = col[k - 1, r], col[k, r]
            tc.append(t[k - 1] + (t[k] - t[k - 1]) * (target - c0) / max(c1 - c0, 1))
        # frames before the front first passes 80 %, so reflections are excluded
        late = np.nonzero((col[:, r] > 0.8 * nx) & (t > 0))[0]
        before = np.arange(len(t)) < (late[0] if len(late) else len(t))
        w = before & (col[:, r] >= 0.2 * nx) & (t > 0)
        if w.sum() >= 3:
            v.append(np.polyfit(t[w], xf[w, r], 1)[0])
            if not len(hit):   # run ended first: extrapolate from the last frame
                tx.append(t[-1] + (target - col[-1, r]) * a.D / v[-1])
    print(f"rows {ny}, rows crossed {len(tc)}, extrapolated {len(tx)}")
    if not tc and not v:
        sys.exit("ERROR: no row's front crossed 20 %% of the width in the %d dumps (up to t = "
                 "%.3g ms): dump more often or longer (in.pulse -var dumpdt, -var tmax)"
                 % (len(t), t[-1] * 1e3))
    tc = np.array(tc + tx)
    if len(tc):
        tm = np.median(tc)
        print(f"crossing time median {tm*1e3:.3f} ms (rows: min {tc.min()*1e3:.3f}, max {tc.max()*1e3:.3f})")
        print(f"mean front speed (NX-2) D / t = {(nx-2)*a.D/tm:.2f} m/s")
    if len(v):
        v = np.array(v)
        print(f"fitted speed 20-80 %: median {np.median(v):.2f} m/s, bottom row {v[0]:.2f}, top row {v[-1]:.2f}")


if __name__ == '__main__':
    sys.exit(cli.run(main))
