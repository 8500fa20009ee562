"""Numbers behind the claims of Sec. IV (continuous 100 Hz drive) from the
lock-in window dumps of inputs/in.drive, and the verdict rules that judge
them, each defined in doc/paper.md ("The drive: measures and verdict
rules"). Maps are grids [row, column] of the triangular packing: row 0 at
the bottom (held in y), column 0 the driven wall and the last column the
far wall (both held in x), odd rows offset by D/2. The measures use the
interior beads (not the bottom row, not the walls) unless they say
otherwise; every set of neighbour pairs is checked against the beads'
positions before it is used. Measures return plain floats, lists and
arrays; each rule returns (verdict, why), which report.py turns into a row.
"""
import re

import numpy as np

from .io import ROW, BadInput, lattice

LOCKIN = ("ax_amp", "ax_phase", "ay_amp", "ay_phase", "ax_mean", "ay_mean")
# the displacement's own fit in the same fix lockin displace: its window means
DISPLACEMENT = ("ux_amp", "ux_phase", "uy_amp", "uy_phase", "ux_mean", "uy_mean")

PEAK = 3.0            # a peak bead: amplitude above PEAK times the local trend
TREND_HALF = 6        # the local trend: median over (2 TREND_HALF + 1)^2 beads
IRREGULAR = 0.3       # "far from regular": robust rms of ln(amplitude / trend) above this
JUMP = np.pi / 2      # a sharp phase shift: phases differ by more than JUMP ...
SHARP = 4             # ... between neighbours or beads SHARP lattice steps apart
NOISY = 0.25          # a phase map with more than this fraction of jumps is noise
RISE = 1e-4           # a mean y displacement counts as rise or sinking beyond RISE D
FAULT_FLOOR = 1e-5    # a fault offset: above 10 x the median and above FAULT_FLOOR D
AGREES, DISAGREES, UNDECIDED = "agrees", "disagrees", "not decidable"


# compute displace/atom at the window's end (a snapshot)
SNAPSHOT = {"c_disp[1]": "dx", "c_disp[2]": "dy", "c_disp[4]": "d"}
# what the Sec. IV measures and figures read of a window
COLUMNS = ("id", "x", "y", "vx", "vy", "diameter") + LOCKIN + ("dx", "dy", "d",
                                                               "ux_mean", "uy_mean")


def window_columns(d, path, snapshot=True):
    """The columns of one of in.drive's window dumps ({column: array}, as
    granwave_io.read_dump gives them) under the names of COLUMNS: fix lockin
    displace's fit of the acceleration (f_lock*[1..6]) as LOCKIN, of the
    displacement (f_lock*[7..12]) as DISPLACEMENT, compute displace/atom as SNAPSHOT (not
    required with snapshot False: the measures read it of the last window
    only). A BadInput naming path and the column if one is missing or not
    finite."""
    out = {}
    for k, v in d.items():
        m = re.match(r"f_lock\w*\[([1-9]|1[0-2])\]$", k)
        out[(LOCKIN + DISPLACEMENT)[int(m.group(1)) - 1] if m else SNAPSHOT.get(k, k)] = v
    for k in COLUMNS if snapshot else tuple(c for c in COLUMNS if c not in SNAPSHOT.values()):
        if k not in out:
            raise BadInput("%s: no column %s (in.drive's window dumps have %s)"
                             % (path, k, " ".join(COLUMNS)))
        bad = ~np.isfinite(out[k])
        if bad.any():
            raise BadInput("%s: column %s is not finite for %d beads (first id %d)"
                             % (path, k, bad.sum(), int(out["id"][np.argmax(bad)])))
    return out


def drive_start(d):
    """The beads' positions when the drive started, {"id", "x", "y"}, of a
    window with the snapshot (window_columns): its end positions less
    compute displace/atom's displacement since the drive's start."""
    return {"id": d["id"], "x": d["x"] - d["dx"], "y": d["y"] - d["dy"]}


def lockin_maps(d, nx, path="window", snapshot=True, start=None):
    """A window's columns (window_columns) on the lattice grid [row, column]
    of a packing of rows of nx beads, the grid's x and y the positions of
    start (drive_start, of this window if None): the maps are fields on the
    packing the drive started from, since where the damping is low surface
    beads hop by a diameter and more, out of their rows. A BadInput naming
    path if the beads are not such rows or not start's beads."""
    d = window_columns(d, path, snapshot)
    if start is None:
        if not snapshot:
            raise BadInput("%s: a window without the snapshot displacement needs the drive's "
                           "start (drive_start of the last window)" % path)
        start = drive_start(d)
    if not np.array_equal(d["id"], start["id"]):
        raise BadInput("%s: not the beads of the drive's last window (atom IDs differ): "
                       "the windows are not of one drive" % path)
    d = dict(d, x=start["x"], y=start["y"])
    try:
        idx = lattice(d["x"], d["y"], nx)
    except ValueError as e:
        raise BadInput("%s: %s (the drive's packing has rows of %d beads)" % (path, e, nx))
    return {k: v[idx] for k, v in d.items()}


def interior(a):
    """The interior of a grid: without the bottom row and the two walls. Its
    row 0 is lattice row 1, an odd (offset) row: see FIRST_ROW."""
    return a[1:, 1:-1]


FIRST_ROW = 1         # the lattice row of interior()'s row 0


# --- the lattice's pairs ------------------------------------------------------

# one lattice step in each direction: (row step, column step in an even row,
# column step in an odd row); odd rows are offset by +D/2
DIRECTIONS = ((0, 1, 1), (1, 0, 1), (1, -1, 0))   # right, up-right, up-left


def lattice_steps(nrows, ncols, steps=1, first_row=FIRST_ROW):
    """Flat indices (i, j) of every pair of beads `steps` lattice steps apart
    along one of the three lattice directions, on a grid [row, column] whose
    row 0 is lattice row first_row (0: even, not offset; 1: odd)."""
    r, c = np.mgrid[0:nrows, 0:ncols]
    ii, jj = [], []
    for dr, dc_even, dc_odd in DIRECTIONS:
        rr, cc = r.ravel().copy(), c.ravel().copy()
        ok = np.ones(rr.shape, bool)
        for _ in range(steps):
            odd = (rr + first_row) % 2 == 1
            cc = cc + np.where(odd, dc_odd, dc_even)
            rr = rr + dr
            ok &= (rr < nrows) & (cc >= 0) & (cc < ncols)
            rr, cc = np.where(ok, rr, 0), np.where(ok, cc, 0)
        ii.append(np.flatnonzero(ok))
        jj.append((rr * ncols + cc)[ok])
    return np.concatenate(ii), np.concatenate(jj)


def checked_pairs(x, y, D, steps=1, first_row=FIRST_ROW):
    """lattice_steps of the grid with positions x, y (m; an interior grid, or
    a full one with first_row 0), after checking that every pair is `steps`
    diameters apart to within 10 %: a BadInput otherwise (a grid of another
    layout)."""
    i, j = lattice_steps(*x.shape, steps, first_row)
    dist = np.hypot(x.ravel()[i] - x.ravel()[j], y.ravel()[i] - y.ravel()[j]) / (steps * D)
    if len(dist) and (dist.min() < 0.9 or dist.max() > 1.1):
        raise BadInput("lattice pairs %d steps apart are %.3g - %.3g x %d D apart: the grid "
                         "is not the triangular lattice of in.packing (odd rows offset by D/2)"
                         % (steps, dist.min(), dist.max(), steps))
    return i, j


def wrap(phi):
    """Angle differences into (-pi, pi]."""
    return np.angle(np.exp(1j * phi))


def components(n, i, j):
    """Connected components of a graph of n nodes with edges (i, j): a label
    per node, the smallest node of its component. Vectorised union-find: each
    pass hooks every root to the smallest root it has an edge to, then jumps
    every node to its root; a few passes for any graph."""
    parent = np.arange(n)
    i, j = np.asarray(i, int), np.asarray(j, int)
    while True:
        pi, pj = parent[i], parent[j]
        differ = pi != pj
        if not differ.any():
            return parent
        i, j = i[differ], j[differ]
        lo, hi = np.minimum(pi[differ], pj[differ]), np.maximum(pi[differ], pj[differ])
        order = np.lexsort((lo, hi))
        roots, first = np.unique(hi[order], return_index=True)
        parent[roots] = np.minimum(parent[roots], lo[order][first])
        while True:
            up = parent[parent]
            if (up == parent).all():
                break
            parent = up


# --- decline, localisation, irregularity (Figs. 6, 9, 10) ---------------------

def ipr(a):
    """Inverse participation ratio N sum a^4 / (sum a^2)^2: 1 for a uniform
    field, N when one bead carries everything."""
    a2 = np.ravel(a) ** 2
    return float(len(a2) * np.sum(a2 ** 2) / np.sum(a2) ** 2)


def wall_layer(ncols):
    """Columns next to each wall left out of the decline's quarters: the
    held far wall pins the x amplitude to zero over a few beads."""
    return max(2, ncols // 32)


def decline(amp):
    """Decline of the interior column-mean amplitude with the distance from
    the driven wall (amp: a full grid): the profile (columns 1 .. NX-2), and
    over the columns that are not within wall_layer() of a wall: the decay
    length of an exponential fit (in D) and far/near, the mean of the last
    quarter of those columns over the mean of the first."""
    profile = interior(amp).mean(axis=0)
    b = wall_layer(amp.shape[1])
    mid = profile[b:len(profile) - b]
    x = np.arange(b + 1, b + 1 + len(mid), dtype=float)
    ok = np.isfinite(mid) & (mid > 0)
    slope = np.polyfit(x[ok], np.log(mid[ok]), 1)[0]
    q = max(1, len(mid) // 4)
    return dict(profile=profile, wall_layer=b,
                decay_length=float(-1 / slope) if slope < 0 else float("inf"),
                far_near=float(mid[-q:].mean() / mid[:q].mean()))


def rule_decline(mono, poly):
    ok = mono["far_near"] < 0.5 and poly["far_near"] < 0.5
    return (AGREES, "far/near of x below 0.5 in both") if ok else \
        (DISAGREES, "far/near of x not below 0.5 in both")


def local_trend(a, half=TREND_HALF):
    """The smooth trend of an amplitude grid: at each bead the median over
    the (2 half + 1)^2 beads around it (fewer at the edges). A peak of fewer
    beads than half the window does not move it."""
    nr, nc = a.shape
    p = np.full((nr + 2 * half, nc + 2 * half), np.nan)
    p[half:half + nr, half:half + nc] = a
    out = np.empty_like(a, dtype=float)
    win = np.lib.stride_tricks.sliding_window_view(p, (2 * half + 1, 2 * half + 1))
    for r0 in range(0, nr, 32):          # in blocks of rows: bounded memory
        out[r0:r0 + 32] = np.nanmedian(win[r0:r0 + 32].reshape(
            min(32, nr - r0), nc, -1), axis=2)
    return out


def peaks(amp, x, y, D):
    """Localised peaks of an amplitude grid (full grid; x, y its positions):
    on the interior, the residual amplitude / local_trend(); a peak is a
    connected group (lattice neighbours) of at least two beads whose residual
    exceeds PEAK and whose amplitude exceeds the interior median (so that a
    small amplitude over a trend near zero is no peak), each as (row,
    column) in full-grid coordinates of its largest residual, that residual
    and the group's size. Also: the peaks' share of sum a^2; the
    irregularity, the robust rms of ln(residual) (1.4826 x its median
    absolute value: a standing wave's nodes, where the residual of a zero
    amplitude is meaningless, do not dominate it; 0.57 for Rayleigh speckle);
    the IPR of the raw amplitude and of the residual (where it has one)."""
    a = interior(amp)
    # the linear response of a state whose beads are in flight, alone or as
    # a cluster without contact to the rest (the decks' mono drive near its
    # end: 579 surface beads), is 0 there: a residual of 0 (its ln, -inf, is
    # far off) or, where the trend is 0, nan (nothing to measure against: no
    # peak, and left out of the irregularity)
    trend = local_trend(a)
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.where(trend > 0, a / trend, np.nan)
    nr, nc = rho.shape
    i, j = checked_pairs(interior(x), interior(y), D)
    hot = ((rho > PEAK) & (a > np.median(a))).ravel()
    keep = hot[i] & hot[j]
    label = components(nr * nc, i[keep], j[keep])
    found, share = [], 0.0
    for lab in np.unique(label[hot]):
        members = np.flatnonzero(hot & (label == lab))
        if len(members) < 2:
            continue
        top = members[np.argmax(rho.ravel()[members])]
        share += float(np.sum(a.ravel()[members] ** 2))
        found.append(dict(row=int(top // nc) + 1, column=int(top % nc) + 1,
                          residual=float(rho.ravel()[top]), size=int(len(members))))
    found.sort(key=lambda p: -p["residual"])
    with np.errstate(divide="ignore"):
        irregularity = float(1.4826 * np.nanmedian(np.abs(np.log(rho))))
    return dict(n_peaks=len(found), peaks=found, share=share / float(np.sum(a ** 2)),
                irregularity=irregularity, ipr=ipr(a), residual_ipr=ipr(rho[np.isfinite(rho)]),
                isolated=int(hot.sum()) - sum(p["size"] for p in found))


def rule_localised(p):
    ok = p["n_peaks"] >= 3
    return (AGREES, "%d peaks of >= 2 beads above %g x the local trend" % (p["n_peaks"], PEAK)) \
        if ok else (DISAGREES, "%d peaks of >= 2 beads above %g x the local trend (rule: >= 3)"
                    % (p["n_peaks"], PEAK))


def rule_irregular(p):
    ok = p["irregularity"] > IRREGULAR
    return (AGREES, "rms ln(amplitude / trend) %.3g > %g" % (p["irregularity"], IRREGULAR)) \
        if ok else (DISAGREES, "robust rms ln(amplitude / trend) %.3g <= %g"
                    % (p["irregularity"], IRREGULAR))


def rule_more_irregular(mono, poly):
    ok = poly["irregularity"] > 1.25 * mono["irregularity"]
    return (AGREES, "poly's irregularity above 1.25 x mono's") if ok else \
        (DISAGREES, "poly's irregularity not above 1.25 x mono's")


def peak_persistence(now, before, radius=2):
    """Fraction of the peaks of `now` (peaks()['peaks']) with a peak of
    `before` within radius rows and columns."""
    if not now:
        return float("nan")
    hits = sum(any(abs(p["row"] - q["row"]) <= radius and abs(p["column"] - q["column"])
                   <= radius for q in before) for p in now)
    return hits / len(now)


def rule_peaks_change(now, persistence):
    if not now["n_peaks"]:
        return UNDECIDED, "no peaks in the last window"
    return (AGREES, "fewer than half of the peaks stayed") if persistence < 0.5 else \
        (DISAGREES, "at least half of the peaks stayed")


# --- standing wave, velocity and phase ----------------------------------------

def complex_correlation(a, b):
    """|<a, b>| / (|a| |b|) of two complex maps: 1 for the same map up to one
    complex factor."""
    return float(abs(np.vdot(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b)))


def map_similarity(g1, g2, comp="ax"):
    """Between two windows' grids: Pearson correlation of the log amplitudes
    and the mean cos of the phase difference (1: the same phase map)."""
    a1, a2 = np.log(interior(g1[comp + "_amp"])), np.log(interior(g2[comp + "_amp"]))
    dphi = interior(g1[comp + "_phase"]) - interior(g2[comp + "_phase"])
    return dict(amplitude_corr=float(np.corrcoef(a1.ravel(), a2.ravel())[0, 1]),
                phase_cos=float(np.mean(np.cos(dphi))))


def rule_standing(s):
    ok = s["amplitude_corr"] > 0.9 and s["phase_cos"] > 0.9
    return (AGREES, "x correlation and phase cos both above 0.9") if ok else \
        (DISAGREES, "x correlation or phase cos not above 0.9")


def velocity_phase(g, freq):
    """Correlation of the velocity field with the x phase: at the end of a
    window (a whole number of cycles after t = 0) a bead oscillating with
    a = A sin(omega t + phi) has v = -A cos(phi) / omega. Pearson correlation
    of vx with that, and with cos(phi) alone."""
    A, phi, vx = (interior(g[k]).ravel() for k in ("ax_amp", "ax_phase", "vx"))
    pred = -A * np.cos(phi) / (2 * np.pi * freq)
    return dict(corr=float(np.corrcoef(vx, pred)[0, 1]),
                corr_cos=float(np.corrcoef(vx, -np.cos(phi))[0, 1]))


def rule_velocity_phase(mono, poly):
    ok = mono["corr"] > 0.5 and poly["corr"] > 0.5
    return (AGREES, "both above 0.5") if ok else (DISAGREES, "not both above 0.5")


def explained(v):
    """Share of the variance of an interior field explained by its column
    means (a function of x alone) and by its row means (of depth alone)."""
    a = interior(v)
    total = np.sum((a - a.mean()) ** 2)
    if total == 0:
        return dict(columns=float("nan"), rows=float("nan"))
    return dict(columns=float(1 - np.sum((a - a.mean(axis=0)) ** 2) / total),
                rows=float(1 - np.sum((a - a.mean(axis=1)[:, None]) ** 2) / total))


def rule_vertical_velocity(mono, poly):
    ok = all(e["columns"] > 0.5 and e["columns"] > e["rows"] for e in (mono, poly))
    return (AGREES, "column means explain more than half of vx, and more than row means, "
            "in both") if ok else (DISAGREES, "column means do not explain more than half of "
                                   "vx, or less than row means, in mono or poly")


def verticality(phi):
    """Vertical against horizontal structure of a phase map: mean over columns
    of |<exp(i phi)> over the rows| and the same over rows (1: one phase per
    column, resp. per row)."""
    z = np.exp(1j * interior(phi))
    return dict(vertical=float(np.mean(np.abs(z.mean(axis=0)))),
                horizontal=float(np.mean(np.abs(z.mean(axis=1)))))


def rule_vertical_phase(mono, poly):
    """mono, poly: borders() of the x phase. Vertical structures: the lines
    of equal phase stand within 15 degrees of vertical (a mirage bends
    them)."""
    if min(mono["n_lines"], poly["n_lines"]) < 1:
        return UNDECIDED, "no line of equal phase in mono or poly"
    ok = max(mono["tilt"], poly["tilt"]) < np.tan(np.radians(15))
    return (AGREES, "lines of equal phase within 15 degrees of vertical in both") if ok else \
        (DISAGREES, "lines of equal phase more than 15 degrees from vertical (median) in mono or "
         "poly")


def phase_similarity(phi1, phi2):
    """Two phase maps of the same grid: mean cos of their difference per bead,
    and the same for their circular column means (the vertical structure)."""
    z1, z2 = np.exp(1j * interior(phi1)), np.exp(1j * interior(phi2))
    return dict(phase_cos=float(np.mean(np.real(z1 * np.conj(z2)))),
                column_phase_cos=float(np.mean(np.cos(np.angle(
                    z1.mean(axis=0) * np.conj(z2.mean(axis=0)))))))


def rule_similar_phase(s):
    ok = s["column_phase_cos"] > 0.5
    return (AGREES, "column means agree (cos > 0.5)") if ok else \
        (DISAGREES, "column means differ (cos <= 0.5)")


def phase_speed(g, freq, D):
    """The x phase's speed along each row (rows above the bottom, interior
    columns of the half next to the driven wall): the phase unwrapped along
    the row falls by k per metre for a wave travelling away from the wall,
    speed omega / k. A row travels if its phase falls by at least pi/4 over
    that half and its x amplitude has no node there (no bead below 0.1 of the
    row's mean); a standing wave's pi steps at its nodes are no speed. Per
    row (top row last): depth (rows below the surface x sqrt(3)/2 D), speed
    (nan where the row does not travel); the fraction of travelling rows; the
    exponent b of speed ~ depth^b over them (rows below the surface); the
    surface row's mean x amplitude over the mean of all rows (same columns)."""
    phi, amp, x = (interior(g[k]) for k in ("ax_phase", "ax_amp", "x"))
    half = max(2, phi.shape[1] // 2)
    phi, amp, x = phi[:, :half], amp[:, :half], x[:, :half]
    drop = -(np.unwrap(phi, axis=1)[:, -1] - phi[:, 0])
    dist = x[:, -1] - x[:, 0]
    node = (amp.min(axis=1) < 0.1 * amp.mean(axis=1))
    travels = (drop >= np.pi / 4) & ~node
    speed = np.where(travels, 2 * np.pi * freq * dist / np.where(drop > 0, drop, 1), np.nan)
    nrows = phi.shape[0]
    depth = (nrows - 1 - np.arange(nrows)) * ROW * D
    fit = travels & (depth > 0)
    b = float(np.polyfit(np.log(depth[fit]), np.log(speed[fit]), 1)[0]) \
        if fit.sum() >= 3 else float("nan")
    return dict(depth=depth, speed=speed, travelling=float(travels.mean()), exponent=b,
                surface_amplitude=float(amp[-1].mean() / amp.mean()))


def rule_phase_speed(s):
    if s["travelling"] < 0.5:
        return UNDECIDED, "the x phase travels in fewer than half of the rows"
    ok = abs(s["exponent"]) < 1 / 12
    return (AGREES, "abs(b) < 1/12, half the continuum 1/6") if ok else \
        (DISAGREES, "abs(b) >= 1/12")


def rule_surface(mono, poly):
    ok = mono["surface_amplitude"] >= 0.5 and poly["surface_amplitude"] >= 0.5
    return (AGREES, "surface row at >= 0.5 of the mean x amplitude in both") if ok else \
        (DISAGREES, "surface row below 0.5 of the mean x amplitude")


def borders(phi, x, y, D, link=2.0):
    """Borders between areas of the same x phase, as contour lines: in each
    row, where the phase crosses one of the levels -pi/2, 0, pi/2, pi between
    horizontal neighbours (the crossing interpolated; a crossing is one where
    the two phases lie on either side of the level within pi of each other);
    crossings of a level in adjacent rows within `link` D in x are one line.
    For each line of at least max(8, rows / 8) rows, its raggedness: the rms
    of its crossings' x about a quadratic x(y), in D (about D/4 for a sharp
    straight border on the lattice, more where the border is fuzzy or
    frayed), and its tilt, abs(dx/dy) of a straight fit (0: vertical).
    Returns the number of lines, the median raggedness and the median tilt
    (nan without lines), for the interior of full grids."""
    phi, x, y = interior(phi), interior(x), interior(y)
    nr = phi.shape[0]
    rows, xs, ys, levels = [], [], [], []
    for k, level in enumerate((-np.pi / 2, 0.0, np.pi / 2, np.pi)):
        d = wrap(phi - level)
        d0, d1 = d[:, :-1], d[:, 1:]
        cross = (np.sign(d0) != np.sign(d1)) & (np.abs(d0) + np.abs(d1) < np.pi)
        r, c = np.nonzero(cross)
        w = np.abs(d0[r, c]) / (np.abs(d0[r, c]) + np.abs(d1[r, c]))
        rows.append(r)
        xs.append(x[r, c] + w * (x[r, c + 1] - x[r, c]))
        ys.append(y[r, c])
        levels.append(np.full(len(r), k))
    rows, xs, ys, levels = (np.concatenate(a) for a in (rows, xs, ys, levels))
    ii, jj = [], []
    at = {}
    for n, key in enumerate(zip(levels.tolist(), rows.tolist())):
        at.setdefault(key, []).append(n)
    for (k, r), a in at.items():
        b = np.array(at.get((k, r + 1), []), int)
        a = np.array(a)
        if len(b):
                dx = np.abs(xs[a][:, None] - xs[b][None, :])
                near = dx.argmin(axis=1)
                ok = dx[np.arange(len(a)), near] <= link * D
                ii += a[ok].tolist()
                jj += b[near[ok]].tolist()
    label = components(len(rows), np.array(ii, int), np.array(jj, int))
    rag, tilt = [], []
    for lab in np.unique(label):
        m = label == lab
        if len(np.unique(rows[m])) < max(8, nr // 8):
            continue
        coef = np.polyfit(ys[m], xs[m], 2)
        rag.append(float(np.sqrt(np.mean((xs[m] - np.polyval(coef, ys[m])) ** 2)) / D))
        tilt.append(abs(float(np.polyfit(ys[m], xs[m], 1)[0])))
    return dict(n_lines=len(rag), raggedness=float(np.median(rag)) if rag else float("nan"),
                tilt=float(np.median(tilt)) if tilt else float("nan"))


def rule_chains_cause_fuzziness(fuzzier, chains):
    """fuzzier: rule_fuzzier's verdict; chains: surface_chains over all rows."""
    if fuzzier[0] != AGREES:
        return UNDECIDED, "the poly borders are not fuzzier"
    return rule_surface_chains(chains)


def rule_fuzzier(mono, poly):
    if min(mono["n_lines"], poly["n_lines"]) < 1:
        return UNDECIDED, "no phase border in mono or poly"
    ok = poly["raggedness"] > 1.25 * mono["raggedness"]
    return (AGREES, "poly's borders more than 1.25 x as ragged") if ok else \
        (DISAGREES, "poly's borders not more than 1.25 x as ragged")


def loaded_horizontal(bonds):
    """The loaded horizontal bonds of a packing, from compute contact/local
    rows (id1 id2 overlap force angle): those within 30 degrees of horizontal
    whose force exceeds 0.1 of the mean 60-degree force (Fig. 1's "carry
    force"), as id pairs (n x 2, the smaller id first)."""
    from . import analysis
    angle, force = bonds[:, 4], bonds[:, 3]
    hor = analysis.horizontal(angle)
    mean_d = force[~hor & (force > 0)].mean()
    sel = hor & (force > 0.1 * mean_d)
    return np.sort(bonds[sel, :2].astype(int), axis=1)


def surface_chains(g, loaded, band=None):
    """Do chains of loaded horizontal bonds (loaded_horizontal) oscillate
    coherently in x? Over the horizontal neighbour pairs of the top `band`
    rows (default a tenth of the rows, at least 3; all rows above the bottom
    with band = -1; interior columns): the mean abs(x-phase difference) and
    mean abs(ln amplitude ratio) of the pairs joined by a loaded bond and of
    the other pairs."""
    nr = g["id"].shape[0]
    band = nr - 1 if band == -1 else band or max(3, nr // 10)
    ids, phi, amp = (g[k][nr - band:, 1:-1] for k in ("id", "ax_phase", "ax_amp"))
    loaded = set(map(tuple, np.asarray(loaded, int).reshape(-1, 2).tolist()))
    a, b = ids[:, :-1].ravel().astype(int), ids[:, 1:].ravel().astype(int)
    on = np.array([(min(p, q), max(p, q)) in loaded for p, q in zip(a, b)], bool)
    dphi = np.abs(wrap(phi[:, :-1] - phi[:, 1:])).ravel()
    damp = np.abs(np.log(amp[:, :-1] / amp[:, 1:])).ravel()

    def mean(v, sel):
        return float(v[sel].mean()) if sel.any() else float("nan")
    return dict(rows=band, n_loaded=int(on.sum()), n_other=int((~on).sum()),
                phase_loaded=mean(dphi, on), phase_other=mean(dphi, ~on),
                amp_loaded=mean(damp, on), amp_other=mean(damp, ~on))


def rule_surface_chains(s):
    if s["n_loaded"] < 20:
        return UNDECIDED, "%d loaded horizontal bonds in the %d rows (< 20)" % (
            s["n_loaded"], s["rows"])
    ok = s["phase_loaded"] <= 0.5 * s["phase_other"]
    return (AGREES, "across loaded bonds the x phase differs by at most half as much as "
            "across the other pairs") if ok else \
        (DISAGREES, "across loaded bonds the x phase differs by more than half as much as "
         "across the other pairs")


# --- lines: sharp phase shifts and faults --------------------------------------

def clusters(points, radius):
    """Connected groups of points (n x 2) closer than radius: a label each.
    The candidate pairs come from square cells of side radius, each point
    against its own cell and four of its neighbours (the other four see it)."""
    n = len(points)
    if n == 0:
        return np.zeros(0, int)
    cell = np.floor((points - points.min(axis=0)) / radius).astype(np.int64)
    width = cell[:, 0].max() + 3
    key = (cell[:, 1] + 1) * width + cell[:, 0] + 1
    order = np.argsort(key, kind="stable")
    skey = key[order]
    ii, jj = [], []
    for off in (0, 1, width - 1, width, width + 1):
        lo = np.searchsorted(skey, key + off, "left")
        hi = np.searchsorted(skey, key + off, "right")
        count = hi - lo
        a = np.repeat(np.arange(n), count)
        b = order[np.repeat(lo, count) + np.arange(count.sum()) - np.repeat(np.cumsum(count) -
                                                                            count, count)]
        keep = (np.hypot(*(points[a] - points[b]).T) < radius) & ((a < b) | (off != 0))
        ii.append(a[keep])
        jj.append(b[keep])
    return components(n, np.concatenate(ii), np.concatenate(jj))


def line_fit(points):
    """A straight-line description of a set of points (n x 2, metres): angle
    of the principal axis to the horizontal in degrees, (-90, 90], negative
    when the line descends to the right; length along it; straightness, the
    ratio of the spread across to along (0: a perfect line); centroid; and
    the points themselves."""
    c = points.mean(axis=0)
    w, v = np.linalg.eigh(np.cov((points - c).T))
    major = v[:, 1]
    angle = np.degrees(np.arctan2(major[1], major[0]))
    angle = angle - 180 if angle > 90 else angle + 180 if angle <= -90 else angle
    s = (points - c) @ major
    return dict(angle=float(angle), length=float(s.max() - s.min()),
                spread=float(np.sqrt(max(w[0], 0) / w[1])) if w[1] > 0 else float("nan"),
                x=float(c[0]), y=float(c[1]), n=int(len(points)), points=points)


def longest_line(mid, D, radius=1.5):
    """line_fit of the largest group of points (n x 2) within radius D of
    each other, or None for fewer than 3 points."""
    if len(mid) < 3:
        return None
    label = clusters(mid, radius * D)
    values, counts = np.unique(label, return_counts=True)
    members = mid[label == values[np.argmax(counts)]]
    return line_fit(members) if len(members) >= 3 else None


def is_line(ln, height):
    """A line as the paper describes them: at least a quarter of the box
    height long, straight (spread across/along < 0.2), 60 +- 10 degrees."""
    return (ln is not None and ln["length"] >= 0.25 * height and ln["spread"] < 0.2
            and 50 <= abs(ln["angle"]) <= 70)


def phase_jumps(g, D, comp="ax"):
    """Sharp phase shifts: pairs of interior beads, neighbours or SHARP
    lattice steps apart along a lattice direction, whose phases differ by
    more than JUMP (so a shift spread over up to a few beads counts); their
    number and fraction of the pairs, and the longest line their midpoints
    form (longest_line), with the phase step across it (side_step). Where
    more than NOISY of the pairs jump the phase is noise, and no line is
    looked for."""
    phi, x, y = (interior(g[k]) for k in (comp + "_phase", "x", "y"))
    mids, n = [], 0
    npairs = 0
    for steps in (1, SHARP):
        i, j = checked_pairs(x, y, D, steps)
        jump = np.abs(wrap(phi.ravel()[i] - phi.ravel()[j])) > JUMP
        n += int(jump.sum())
        npairs += len(i)
        mids.append(0.5 * np.stack([x.ravel()[i] + x.ravel()[j],
                                    y.ravel()[i] + y.ravel()[j]], 1)[jump])
    mid = np.concatenate(mids)
    noisy = n > NOISY * npairs
    line = None if noisy else longest_line(mid, D)
    return dict(n_jumps=n, fraction=n / npairs, noisy=bool(noisy), line=line,
                step=side_step(line, phi, x, y, D))


def near_line(line, px, py, lo, hi):
    """Points (px, py) at signed distance lo .. hi (m) across a straight
    line (line_fit) and within its extent along it."""
    t = np.radians(line["angle"])
    along, across = np.array([np.cos(t), np.sin(t)]), np.array([-np.sin(t), np.cos(t)])
    c = np.array([line["x"], line["y"]])
    s = (line["points"] - c) @ along
    p = np.stack([px - c[0], py - c[1]], -1)
    sp, dp = p @ along, p @ across
    return (dp >= lo) & (dp <= hi) & (sp >= s.min()) & (sp <= s.max())


def side_step(line, phi, x, y, D):
    """The phase step across a line: the difference of the circular mean
    phases of the beads 3 - 8 D from it on either side (a sharp shift steps,
    a noisy band between equal phases does not); nan without a line."""
    if line is None:
        return float("nan")
    z = np.exp(1j * phi)
    plus, minus = near_line(line, x, y, 3 * D, 8 * D), near_line(line, x, y, -8 * D, -3 * D)
    if not plus.any() or not minus.any():
        return float("nan")
    return float(abs(wrap(np.angle(z[plus].sum()) - np.angle(z[minus].sum()))))


def is_shift(j, height):
    """A sharp phase shift as the paper describes it: a line (is_line)
    across which the phase steps by more than JUMP."""
    return is_line(j["line"], height) and j["step"] > JUMP


def rule_phase_line(j, width, height):
    ok = is_shift(j, height) and j["line"]["x"] > 0.5 * width
    return (AGREES, "a straight 60-degree line in the right half, the phase stepping across it") \
        if ok else (DISAGREES, "no straight line of >= 1/4 of the height at 60 +- 10 degrees in "
                    "the right half with a phase step across it")


def line_distance(a, b):
    """Mean distance (m) of line a's points from the straight line b, and the
    angle between them (degrees)."""
    t = np.radians(b["angle"])
    normal = np.array([-np.sin(t), np.cos(t)])
    d = np.abs((a["points"] - np.array([b["x"], b["y"]])) @ normal)
    da = abs(a["angle"] - b["angle"])
    return float(d.mean()), float(min(da, 180 - da))


def rule_shift_on_fault(jumps, faults_, height, D):
    pl, fl = jumps["line"], faults_["line"]
    if not (is_shift(jumps, height) and is_line(fl, height)):
        return UNDECIDED, "no phase-shift line and fault line both"
    dist, angle = line_distance(pl, fl)
    ok = dist <= 3 * D and angle <= 10
    return (AGREES, "the phase-shift line lies on the fault line (within 3 D, 10 deg)") if ok \
        else (DISAGREES, "the phase-shift line is %.3g D from the fault line, %.3g deg off"
              % (dist / D, angle))


def noisy_region(line, last, D, comp="ax"):
    """Where the early window had a phase-shift line (phase_jumps' line): the
    mean abs(phase difference) of the last window's neighbours within 3 D of
    that straight line and along its extent, over the same of all interior
    neighbours (nan without a line)."""
    if line is None:
        return float("nan")
    phi, x, y = (interior(last[k]) for k in (comp + "_phase", "x", "y"))
    i, j = checked_pairs(x, y, D)
    d = np.abs(wrap(phi.ravel()[i] - phi.ravel()[j]))
    near = near_line(line, 0.5 * (x.ravel()[i] + x.ravel()[j]),
                     0.5 * (y.ravel()[i] + y.ravel()[j]), -3 * D, 3 * D)
    return float(d[near].mean() / d.mean()) if near.any() else float("nan")


def rule_replaced_by_noise(early_jumps, last_jumps, ratio, height):
    if not is_shift(early_jumps, height):
        return UNDECIDED, "no sharp shift in the early window to disappear"
    if is_shift(last_jumps, height):
        return UNDECIDED, "the early line is still there (the paper says it of other parameters)"
    ok = ratio > 2
    return (AGREES, "where the line was, the phase is %.3g x as rough as on average" % ratio) \
        if ok else (DISAGREES, "where the line was, the phase is only %.3g x as rough as on "
                    "average" % ratio)


def expansion(g, D, key="uy_mean"):
    """Vertical expansion under the drive (Fig. 8) from the window-mean y
    displacement (in.drive's displacement lock-in): mean per column over all
    rows above the bottom (columns 0 .. NX-1, in D), its mean in the quarter
    of the columns next to the driven wall and in the opposite quarter, the
    fraction of columns that rose by more than RISE D, and the first column
    from the wall whose mean is below -RISE D (-1 if none)."""
    prof = g[key][1:].mean(axis=0) / D
    q = max(1, len(prof) // 4)
    neg = np.flatnonzero(prof < -RISE)
    return dict(profile=prof, near=float(prof[:q].mean()), far=float(prof[-q:].mean()),
                rising=float(np.mean(prof > RISE)), first_sinking=int(neg[0]) if len(neg) else -1)


def rule_expansion(ex):
    ok = ex["near"] > RISE and ex["far"] < -RISE
    return (AGREES, "near > %g D and far < -%g D" % (RISE, RISE)) if ok else \
        (DISAGREES, "not near > %g D > -%g D > far" % (RISE, RISE))


def expansion_course(steps, t, near, far, whole):
    """The expansion's time course (in.drive's .ycourse: the mean y
    displacement of the near and far quarters and of all columns, rows above
    the bottom, in D, once a cycle): the first time from which the near
    quarter stays above RISE D to the end (nan if it does not), and the
    three at the end."""
    above = near > RISE
    stays = np.flatnonzero(~above)
    k = 0 if not len(stays) else stays[-1] + 1
    return dict(onset=float(t[k]) if k < len(t) else float("nan"), near_end=float(near[-1]),
                far_end=float(far[-1]), whole_end=float(whole[-1]), t_end=float(t[-1]))


def rule_starts_to_expand(c):
    ok = np.isfinite(c["onset"]) and c["onset"] < 0.5 * c["t_end"]
    return (AGREES, "the near quarter rises above %g D in the first half of the drive and "
            "stays up" % RISE) if ok else \
        (DISAGREES, "the near quarter does not stay above %g D from the first half of the drive "
         "on" % RISE)


def faults(g, D, key="uy_mean", top=10):
    """Fault lines of vertical offsets: for horizontal neighbours (same row,
    rows above the bottom) the difference of their window-mean y
    displacements; the largest abs(offsets) (in D) with the row and the left
    column of their pair, the median, and the longest line (longest_line) of
    the pairs whose offset exceeds ten times the median and FAULT_FLOOR D."""
    dy = g[key][1:]
    off = np.abs(dy[:, 1:] - dy[:, :-1])
    order = np.argsort(off.ravel())[::-1][:top]
    nc = off.shape[1]
    largest = [dict(offset=float(off.ravel()[k] / D), row=int(k // nc) + 1, column=int(k % nc))
               for k in order]
    med = float(np.median(off))
    x, y = g["x"][1:], g["y"][1:]
    mid = 0.5 * np.stack([(x[:, 1:] + x[:, :-1]).ravel(), (y[:, 1:] + y[:, :-1]).ravel()], 1)
    strong = off.ravel() > max(10 * med, FAULT_FLOOR * D)
    return dict(largest=largest, median=med / D, n_strong=int(strong.sum()),
                line=longest_line(mid[strong], D))


def rule_fault(f, height):
    ok = is_line(f["line"], height)
    return (AGREES, "a straight 60-degree line of >= 1/4 of the height") if ok else \
        (DISAGREES, "no straight line of >= 1/4 of the height at 60 +- 10 degrees")


def rule_poly_expands(ex, f, height):
    ok = ex["rising"] >= 0.95 and not is_line(f["line"], height)
    return (AGREES, ">= 95 %% of the columns rose by more than %g D and no fault line" % RISE) \
        if ok else (DISAGREES, "fewer than 95 %% of the columns rose by more than %g D, or a "
                    "fault line" % RISE)
