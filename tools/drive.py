"""Numbers behind the claims of Sec. IV (continuous 100 Hz drive) from the
lock-in window dumps of inputs/in.drive, each defined in doc/paper.md
("What the report measures: the drive"). Maps are grids [row, column] of
the triangular packing (row 0 at the bottom, column 0 the driven wall);
the measures use the interior beads (not the bottom row, not the walls)
unless they say otherwise. Every function returns plain floats, lists and
arrays; report.py turns them into rows with a verdict.
"""
import re

import numpy as np

from granwave_io import lattice

LOCKIN = ("ax_amp", "ax_phase", "ay_amp", "ay_phase", "ax_mean", "ay_mean")
# in.drive's lock-in of the displacement (fix disp*): its window means
DISPLACEMENT = ("ux_amp", "ux_phase", "uy_amp", "uy_phase", "ux_mean", "uy_mean")
PEAK = 3.0            # a peak: amplitude above PEAK times the smooth trend
JUMP = np.pi / 2      # a sharp phase shift: neighbours' phases differ by more


def lockin_maps(d, nx):
    """Per-bead columns of one of in.drive's window dumps on the lattice grid
    [row, column]; the columns of the fix lockin of the acceleration
    (f_lock*[1..6]) named as in LOCKIN, those of the displacement
    (f_disp*[1..6]) as in DISPLACEMENT."""
    idx = lattice(d["x"], d["y"], nx)
    out = {}
    for k in d:
        m = re.match(r"f_(lock|disp)\w*\[([1-6])\]$", k)
        name = (LOCKIN if m.group(1) == "lock" else DISPLACEMENT)[int(m.group(2)) - 1] if m else k
        out[name] = d[k][idx]
    return out


def interior(a):
    return a[1:, 1:-1]


def neighbour_pairs(nrows, ncols):
    """Flat indices (i, j) of every pair of lattice neighbours of a grid
    [row, column] whose even rows start at x = 0 and odd rows at D/2:
    horizontal pairs, then the two inclined directions."""
    r, c = np.mgrid[0:nrows, 0:ncols]
    flat = r * ncols + c
    pairs = [(flat[:, :-1].ravel(), flat[:, 1:].ravel())]
    for dc_even, dc_odd in ((-1, 0), (0, 1)):     # up-left, up-right
        rr, cc = r[:-1], c[:-1]
        c2 = cc + np.where(rr % 2 == 0, dc_even, dc_odd)
        ok = (c2 >= 0) & (c2 < ncols)
        pairs.append((flat[:-1][ok], ((rr + 1) * ncols + c2)[ok]))
    return np.concatenate([p[0] for p in pairs]), np.concatenate([p[1] for p in pairs])


def wrap(phi):
    """Angle differences into (-pi, pi]."""
    return np.angle(np.exp(1j * phi))


# --- decline and localisation (Fig. 9) -----------------------------------

def ipr(a):
    """Inverse participation ratio N sum a^4 / (sum a^2)^2: 1 for a uniform
    field, N when one bead carries everything."""
    a2 = np.ravel(a) ** 2
    return float(len(a2) * np.sum(a2 ** 2) / np.sum(a2) ** 2)


def decline(profile):
    """Decline of a column-mean amplitude profile (columns 1 .. NX-2, i.e.
    distances 1 .. NX-2 D from the driven wall): decay length of an
    exponential fit (in D), the ratio far/near (last over first column; the
    last sits next to the far wall, which holds x) and the same of the means
    of the last and the first quarter of the columns."""
    x = np.arange(1, len(profile) + 1, dtype=float)
    ok = np.isfinite(profile) & (profile > 0)
    b = np.polyfit(x[ok], np.log(profile[ok]), 1)[0]
    good = profile[ok]
    q = max(1, len(good) // 4)
    return dict(decay_length=float(-1 / b) if b < 0 else float("inf"),
                far_near=float(good[-1] / good[0]),
                far_near_quarter=float(good[-q:].mean() / good[:q].mean()))


def trend(a):
    """Smooth trend of an amplitude grid: the product of its row and column
    means over the overall mean (exact for a separable field)."""
    return np.outer(a.mean(axis=1), a.mean(axis=0)) / a.mean()


def components(n, i, j):
    """Connected components of a graph of n nodes with edges (i, j): a label
    per node (union-find)."""
    parent = np.arange(n)

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for a, b in zip(i, j):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    return np.array([find(a) for a in range(n)])


def peaks(amp):
    """Localised peaks of an amplitude grid: the interior amplitude divided by
    its smooth trend (trend()), the IPR of that residual (1 if the amplitude is
    the trend; the whole field's IPR too), and the peaks: connected groups of
    beads whose residual exceeds PEAK, each as (row, column) of its largest
    residual in grid coordinates, that residual and the group's size."""
    a = interior(amp)
    rho = a / trend(a)
    nr, nc = rho.shape
    i, j = neighbour_pairs(nr, nc)
    hot = (rho > PEAK).ravel()
    keep = hot[i] & hot[j]
    label = components(nr * nc, i[keep], j[keep])
    found = []
    for lab in np.unique(label[hot]):
        members = np.flatnonzero(hot & (label == lab))
        top = members[np.argmax(rho.ravel()[members])]
        found.append(dict(row=int(top // nc) + 1, column=int(top % nc) + 1,
                          residual=float(rho.ravel()[top]), size=int(len(members))))
    found.sort(key=lambda p: -p["residual"])
    a2 = np.sort(a.ravel() ** 2)[::-1]
    half = int(np.searchsorted(np.cumsum(a2), 0.5 * a2.sum())) + 1
    return dict(ipr=ipr(a), ipr_residual=ipr(rho), ipr_smooth=ipr(trend(a)),
                half_fraction=half / len(a2), n_peaks=len(found), peaks=found,
                profile=a.mean(axis=0))


def peak_persistence(now, before, radius=2):
    """Fraction of the peaks of `now` (peaks()['peaks']) with a peak of
    `before` within radius rows and columns."""
    if not now:
        return float("nan")
    hits = sum(any(abs(p["row"] - q["row"]) <= radius and abs(p["column"] - q["column"])
                   <= radius for q in before) for p in now)
    return hits / len(now)


# --- standing wave, velocity and phase -----------------------------------

def map_similarity(g1, g2, comp="ax"):
    """Between two windows' grids: Pearson correlation of the log amplitudes
    and the mean cosine of the phase difference (1: the same phase map)."""
    a1, a2 = np.log(interior(g1[comp + "_amp"])), np.log(interior(g2[comp + "_amp"]))
    dphi = interior(g1[comp + "_phase"]) - interior(g2[comp + "_phase"])
    return dict(amplitude_corr=float(np.corrcoef(a1.ravel(), a2.ravel())[0, 1]),
                phase_cos=float(np.mean(np.cos(dphi))))


def velocity_phase(g, freq):
    """Correlation of the velocity field with the x phase: at the end of a
    window (a whole number of cycles after t = 0) a bead oscillating with
    a = A sin(omega t + phi) has v = -A cos(phi) / omega. Pearson correlation
    of vx with that, and with cos(phi) alone."""
    A, phi, vx = (interior(g[k]).ravel() for k in ("ax_amp", "ax_phase", "vx"))
    pred = -A * np.cos(phi) / (2 * np.pi * freq)
    return dict(corr=float(np.corrcoef(vx, pred)[0, 1]),
                corr_cos=float(np.corrcoef(vx, -np.cos(phi))[0, 1]))


def verticality(phi):
    """Vertical against horizontal structure of a phase map: mean over columns
    of |<exp(i phi)> over the rows| and the same over rows (1: one phase per
    column, resp. per row)."""
    z = np.exp(1j * interior(phi))
    return dict(vertical=float(np.mean(np.abs(z.mean(axis=0)))),
                horizontal=float(np.mean(np.abs(z.mean(axis=1)))))


def phase_similarity(phi1, phi2):
    """Two phase maps of the same grid: mean cos of their difference per bead,
    and the same for their circular column means (the vertical structure)."""
    z1, z2 = np.exp(1j * interior(phi1)), np.exp(1j * interior(phi2))
    return dict(phase_cos=float(np.mean(np.real(z1 * np.conj(z2)))),
                column_phase_cos=float(np.mean(np.cos(np.angle(
                    z1.mean(axis=0) * np.conj(z2.mean(axis=0)))))))


def phase_roughness(phi):
    """Mean |wrapped phase difference| between lattice neighbours (interior)."""
    p = interior(phi)
    i, j = neighbour_pairs(*p.shape)
    return float(np.mean(np.abs(wrap(p.ravel()[i] - p.ravel()[j]))))


# --- lines: sharp phase shifts and faults ---------------------------------

def clusters(points, radius):
    """Connected groups of points (n x 2) closer than radius: a label each."""
    n = len(points)
    if n == 0:
        return np.zeros(0, int)
    cell = np.floor(points / radius).astype(int)
    bins = {}
    for k, key in enumerate(map(tuple, cell)):
        bins.setdefault(key, []).append(k)
    ii, jj = [], []
    for (cx, cy), members in bins.items():
        near = np.array([m for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                         for m in bins.get((cx + dx, cy + dy), [])])
        for k in members:
            d = np.hypot(*(points[near] - points[k]).T)
            close = near[(d < radius) & (near > k)]
            ii += [k] * len(close)
            jj += close.tolist()
    return components(n, np.array(ii, int), np.array(jj, int))


def line_fit(points):
    """A straight-line description of a set of points (n x 2, metres): angle
    of the principal axis to the horizontal in degrees, (-90, 90], negative
    when the line descends to the right; length along it; straightness, the
    ratio of the spread across to along (0: a perfect line); centroid."""
    c = points.mean(axis=0)
    w, v = np.linalg.eigh(np.cov((points - c).T))
    major = v[:, 1]
    angle = np.degrees(np.arctan2(major[1], major[0]))
    angle = angle - 180 if angle > 90 else angle + 180 if angle <= -90 else angle
    s = (points - c) @ major
    return dict(angle=float(angle), length=float(s.max() - s.min()),
                spread=float(np.sqrt(max(w[0], 0) / w[1])) if w[1] > 0 else float("nan"),
                x=float(c[0]), y=float(c[1]), n=int(len(points)))


def longest_line(mid, D):
    """line_fit of the largest group of bond midpoints (n x 2) within 1.5 D
    of each other, or None for fewer than 3 points."""
    if len(mid) < 3:
        return None
    label = clusters(mid, 1.5 * D)
    values, counts = np.unique(label, return_counts=True)
    members = mid[label == values[np.argmax(counts)]]
    return line_fit(members) if len(members) >= 3 else None


def phase_jumps(g, D, comp="ax"):
    """Sharp phase shifts: interior neighbour pairs whose phases differ by
    more than JUMP; their number and the longest line they form (longest_line
    of the pairs' midpoints)."""
    phi, x, y = (interior(g[k]) for k in (comp + "_phase", "x", "y"))
    i, j = neighbour_pairs(*phi.shape)
    jump = np.abs(wrap(phi.ravel()[i] - phi.ravel()[j])) > JUMP
    mid = 0.5 * np.stack([x.ravel()[i] + x.ravel()[j], y.ravel()[i] + y.ravel()[j]], 1)[jump]
    return dict(n_jumps=int(jump.sum()), fraction=float(jump.mean()),
                line=longest_line(mid, D))


def expansion(g, D):
    """Vertical expansion under the drive (Fig. 8): mean y displacement per
    column over all rows above the bottom (columns 0 .. NX-1, in D), its mean
    in the quarter next to the driven wall and in the opposite quarter, the
    fraction of columns that rose, and the first column from the wall whose
    mean is below zero (-1 if none)."""
    dy = g["c_disp[2]"][1:] / D
    prof = dy.mean(axis=0)
    q = max(1, len(prof) // 4)
    neg = np.flatnonzero(prof < 0)
    return dict(profile=prof, near=float(prof[:q].mean()), far=float(prof[-q:].mean()),
                rising=float(np.mean(prof > 0)), first_sinking=int(neg[0]) if len(neg) else -1)


def faults(g, D, top=10):
    """Fault lines of vertical offsets: for horizontal neighbours (same row)
    the difference of their y displacements; the largest |offsets| (in D)
    with the row and the left column of their pair, the median |offset|, and
    the longest line (longest_line) of the pairs whose |offset| exceeds ten
    times the median."""
    dy = g["c_disp[2]"][1:]
    off = np.abs(dy[:, 1:] - dy[:, :-1])
    order = np.argsort(off.ravel())[::-1][:top]
    nc = off.shape[1]
    largest = [dict(offset=float(off.ravel()[k] / D), row=int(k // nc) + 1, column=int(k % nc))
               for k in order]
    med = float(np.median(off))
    x, y = g["x"][1:], g["y"][1:]
    mid = 0.5 * np.stack([(x[:, 1:] + x[:, :-1]).ravel(), (y[:, 1:] + y[:, :-1]).ravel()], 1)
    strong = off.ravel() > 10 * med
    return dict(largest=largest, median=med / D, n_strong=int(strong.sum()),
                line=longest_line(mid[strong], D))


if __name__ == "__main__":
    import module_help
    module_help.main(__doc__,
                     "tools/paper computes Sec. IV with it")
