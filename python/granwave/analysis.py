"""Numbers behind the paper's claims of Sec. III, from the outputs of
inputs/in.pulse (read with granwave_io); python/granwave/drive.py has those of Sec. IV
(inputs/in.drive). Every function returns plain floats/arrays; figures.py
draws them and report.py states them.

Depth h of row k in a packing of nrows rows: (nrows - 1 - k) sqrt(3)/2 D,
the height of the beads resting on it (the pressure grows linearly in h).
"""
import numpy as np

from .io import ROW  # noqa: F401  (the row spacing in D; analysis.ROW for the tools)


# The Hertz contact of the pair (src/hertz_kernel.h): with g = Y sqrt(R_eff),
# R_eff = R_i R_j / (R_i + R_j), a bond of overlap d > 0 carries the force
# g d^1.5, has the tangent stiffness 1.5 g sqrt(d) and stores 0.4 g d^2.5.
def hertz_g(Y, ri, rj):
    return Y * np.sqrt(ri * rj / (ri + rj))


def hertz_force(g, d):
    return g * d ** 1.5


def hertz_stiffness(g, d):
    return 1.5 * g * np.sqrt(d)


def hertz_energy(g, d):
    return 0.4 * g * d ** 2.5


def depth(nrows, D):
    return (nrows - 1 - np.arange(nrows)) * ROW * D


def power_law(h, v):
    """Fit v = c h^b over the rows with h > 0: (b, standard error of b), by
    least squares of ln v against ln h."""
    ok = h > 0
    X = np.log(h[ok])
    Y = np.log(v[ok])
    A = np.stack([X, np.ones_like(X)], 1)
    coef, res, _, _ = np.linalg.lstsq(A, Y, rcond=None)
    dof = ok.sum() - 2
    s2 = float(res[0]) / dof if len(res) and dof > 0 else 0.0
    return float(coef[0]), float(np.sqrt(s2 / np.sum((X - X.mean()) ** 2)))


def linear_slope(h, v):
    """dv/dh by least squares (velocity per depth) and its standard error."""
    A = np.stack([h, np.ones_like(h)], 1)
    coef, res, _, _ = np.linalg.lstsq(A, v, rcond=None)
    s2 = float(res[0]) / (len(h) - 2) if len(res) and len(h) > 2 else 0.0
    return float(coef[0]), float(np.sqrt(s2 / np.sum((h - h.mean()) ** 2)))


def fitted_rows(h):
    """The rows the depth fits use: below the free surface (h > 0); the
    surface row's beads have no neighbours above."""
    return h > 0


def depth_profile(v, D, passed=None):
    """Claims of Fig. 3/4 for one per-row front velocity profile v[row]. The
    fits use the rows below the free surface (h > 0) whose front passed the
    fit window (passed[row], fix front/speed's column 4; all if None): a row
    whose front stalled in the window, or a run stopped at tmax, has a fit
    of part of it. The surface row, whose beads have no neighbours above,
    is reported on its own. nan where a measure has no row left (a half,
    the surface row); a ValueError if fewer than 3 rows are left in all."""
    n = len(v)
    h = depth(n, D)
    passed = np.ones(n, bool) if passed is None else np.asarray(passed, bool)
    ok = fitted_rows(h) & passed
    if ok.sum() < 3:
        raise ValueError("the front passed the fit window in %d of the %d rows below the "
                         "surface: no depth profile" % (ok.sum(), fitted_rows(h).sum()))
    b, b_err = power_law(h[ok], v[ok])
    # lower and upper half separately: how much the exponent depends on the range
    half = np.arange(n) < n // 2
    b_low = power_law(h[ok & half], v[ok & half])[0] if (ok & half).sum() >= 3 else np.nan
    b_up = power_law(h[ok & ~half], v[ok & ~half])[0] if (ok & ~half).sum() >= 3 else np.nan
    slope, slope_err = linear_slope(h[ok], v[ok])
    k = max(2, n // 10)
    top = np.zeros(n, bool)
    top[n - 1 - k:n - 1] = True          # the k rows below the surface row
    bottom = np.zeros(n, bool)
    bottom[:k] = True
    surface_mean = float(v[top & ok].mean()) if (top & ok).any() else np.nan
    bottom_mean = float(v[bottom & ok].mean()) if (bottom & ok).any() else np.nan
    # the continuum law's ratio between the same rows: (h_top / h_bottom)^(1/6)
    ratio_continuum = (h[top].mean() / h[bottom].mean()) ** (1 / 6)
    return dict(rows=n, mean=float(v[ok].mean()), exponent=b, exponent_err=b_err,
                exponent_lower_half=b_low, exponent_upper_half=b_up,
                slope=slope, slope_err=slope_err, surface=surface_mean, bottom=bottom_mean,
                ratio=surface_mean / bottom_mean,
                ratio_continuum=float(ratio_continuum), band=k,
                surface_row=float(v[-1]) if passed[-1] else np.nan,
                rows_not_passed=[int(r) for r in np.nonzero(~passed)[0]])


def speed_vs_time(steps, xf, dt, width, nwin=6):
    """Front speed versus time (Fig. 5): the median over rows of the front
    position, fitted by straight lines over nwin consecutive windows while the
    median front is between 20 % and 90 % of the width. Returns window
    centres (s), speeds and standard errors (m/s)."""
    # at step 0 nothing has moved yet and the front is undefined (ties)
    t = steps[1:] * dt
    xf = xf[1:]
    m = np.median(xf - xf.min(), axis=1)
    # frames up to the first arrival at 90 %: no reflections
    stop = np.nonzero(m > 0.9 * width)[0]
    end = stop[0] if len(stop) else len(t)
    sel = np.nonzero(m[:end] >= 0.2 * width)[0]
    tc, v, e = [], [], []
    for w in np.array_split(sel, nwin):
        if len(w) < 3:
            continue
        s, se = linear_slope(t[w], m[w])
        tc.append(t[w].mean())
        v.append(s)
        e.append(se)
    return np.array(tc), np.array(v), np.array(e), t[:end], m[:end]


def front_roughness(xf, width, D, at=0.5):
    """Spread of the front across rows: the standard deviation over rows of
    the front position (in D) in the first frame in which the median front
    has crossed `at` of the width (no well-defined front: a large spread)."""
    x = xf[1:] - xf[1:].min()
    m = np.median(x, axis=1)
    k = int(np.argmax(m >= at * width))
    return float(np.std(x[k]) / D)


def kinetic_energy(d):
    return 0.5 * d["mass"] * (d["vx"] ** 2 + d["vy"] ** 2)


def horizontal(angle):
    """The bonds along the rows, by their direction in [0, 180) degrees (the
    others lie along the 60 and 120 degree lines)."""
    return (angle < 30) | (angle > 150)


def contact_stats(bonds, y_of_id, D):
    """Contact network claims (Fig. 1) from compute contact/local rows
    (id1 id2 overlap force angle) and bead heights by id."""
    angle, force, overlap = bonds[:, 4], bonds[:, 3], bonds[:, 2]
    hor = horizontal(angle)
    fh, fd = force[hor], force[~hor]
    mean_d = fd[fd > 0].mean()
    # mean horizontal overlap and force in the lower and upper half of the
    # packing: the paper says the horizontal overlap hardly depends on depth
    # in the polydisperse case, unlike the 60-degree bonds'
    y = y_of_id[bonds[:, 0].astype(int)]
    mid = 0.5 * (y.min() + y.max())
    low = y < mid
    oh = overlap[hor]

    def halves(a, sel):
        return float(a[sel & low].mean()), float(a[sel & ~low].mean())

    return dict(n_horizontal=int(hor.sum()), n_inclined=int((~hor).sum()),
                force_h_halves=halves(force, hor), force_d_halves=halves(force, ~hor),
                carrying=float(np.mean(fh > 1e-3 * mean_d)),
                strong=float(np.mean(fh > 0.1 * mean_d)),
                force_ratio=float(fh.sum() / fd.sum()),
                max_ratio=float(fh.max() / fd.max()),
                inclined_open=float(np.mean(fd <= 0)),
                overlap_lower=float(oh[low[hor]].mean() / D),
                overlap_upper=float(oh[~low[hor]].mean() / D))
