#!/usr/bin/python3
"""Dispersion relation of a periodic triangular lattice from the space-time
Fourier transform of its displacements (a dump of inputs/in.dispersion),
against the analytic branches of the lattice of the measured contacts.

  tools/dispersion.py DUMP [--dt 1e-6] [--Y 8.2e7] [--D 1e-3] [--rho 2500]
                      [--figure PNG] [--json FILE]
  tools/dispersion.py DUMP --bonds DUMP.bonds [--bands 4] [--figure PNG] [--json FILE]

Wave vectors of the periodic box on the two symmetry lines: along x (a
bond direction; Gamma-K-M) q = 2 pi n / Lx, n = 1 ... NX, and along y
(Gamma-M) q = 2 pi n / Ly, n = 1 ... NY/2. For each, the displacements
projected on the plane wave, U(q, t) = sum_i u_i(t) e^{-i q.r_i} (r_i the
sites at the first snapshot), split into the components along q
(longitudinal) and across it (transverse; on these lines the modes are
exactly one or the other); the branch's frequency is the largest peak of
|U(q, f)|^2 + |U(q, -f)|^2 (Hann window, zero-padded 8 times, Gaussian
interpolation over the peak's neighbours). Analytic: the dynamical matrix
of the nearest-neighbour bonds,
  D(q) = (2/m) sum_e (1 - cos(a q.e)) [k e e^T - (f/a)(I - e e^T)],
over the three bond directions e, with the contact stiffness k = 1.5 g
sqrt(d) and force f = g d^1.5 at the measured overlap d = D - a (a the
mean bond length in the first snapshot, g = Y sqrt(D/4)). Prints per wave
vector the measured and analytic frequencies, then the largest relative
deviation per branch, the long-wavelength sound speeds (smallest q along
x) and their ratio (sqrt 3 in the continuum limit of the triangular
lattice), and the highest frequency, at the M points (sqrt(6 k/m) / 2 pi
without the geometric term f/a: longitudinal along y, transverse along x).

With --bonds (in.dispersion -var scene packing: a packing between walls,
under gravity): the rows in --bands bands of depth; per band and q = n pi
/ L along x (L between the wall beads, n = 1 ... NX - 1) the displacements
projected on sin(q (x - x_wall)), x longitudinal, y transverse, drift
removed, peaks chosen on the velocity's spectrum; analytic: the same
dynamical matrix with the band's mean tangent stiffness 1.5 f/d per bond
direction (0 for open bonds) from the bonds file. Prints per band the
stiffnesses, the sound speeds (slope over q a 0.1-0.4) measured and
analytic, and the median relative deviation over the wave vectors."""
import json
import sys

import numpy as np

from . import analysis    
from . import io as granwave_io 
from . import cli 

BONDS = np.array([[1.0, 0.0], [0.5, granwave_io.ROW], [-0.5, granwave_io.ROW]])


def branches(q, a, k, f, m):
    """Angular frequencies (longitudinal, transverse) of wave vector q (2,)
    on a symmetry line; an imaginary frequency (D < 0) as a negative one.
    k and f: one value for every bond, or one per bond direction of BONDS."""
    dyn = np.zeros((2, 2))
    for e, kj, fj in zip(BONDS, np.broadcast_to(k, 3), np.broadcast_to(f, 3)):
        dyn += (2 / m) * (1 - np.cos(a * q @ e)) * (kj * np.outer(e, e)
                                                     - fj / a * (np.eye(2) - np.outer(e, e)))
    w2, vec = np.linalg.eigh(dyn)
    along = np.argmax(np.abs(vec.T @ (q / np.linalg.norm(q))))
    w = np.sign(w2) * np.sqrt(np.abs(w2))
    return w[along], w[1 - along]


def contact(Y, D, a):
    """(k, f) of a bond between two beads of diameter D at distance a."""
    g, d = analysis.hertz_g(Y, D / 2, D / 2), D - a
    return analysis.hertz_stiffness(g, d), analysis.hertz_force(g, d)


def peak_frequency(signal, dt, pad=8, detrend=False):
    """Frequency (Hz) of the largest peak of |F(f)|^2 + |F(-f)|^2 of a complex
    series (Hann window), and the folded spectrum over f >= 0. detrend (a
    packing's displacements): the straight-line fit removed first (the drift
    of floppy modes), and the peak chosen on the spectrum times f^2, the
    velocity's, which white initial velocities spread evenly over the modes
    (then located on the displacement's own spectrum, unbiased by f^2)."""
    n = len(signal)
    if detrend:
        t = np.arange(n)
        signal = signal - np.polyval(np.polyfit(t, signal.real, 1), t) \
            - 1j * np.polyval(np.polyfit(t, signal.imag, 1), t)
    spec = np.fft.fft(signal * np.hanning(n), pad * n)
    power = np.abs(spec) ** 2
    freqs = np.fft.fftfreq(pad * n, dt)
    half = pad * n // 2
    folded = power[:half].copy()
    folded[1:] += power[::-1][:half - 1]
    if detrend:
        weighted = folded * freqs[:half] ** 2
        j = int(np.argmax(weighted[1:-1])) + 1
        near = slice(max(j - pad, 1), min(j + pad + 1, half - 1))
        j = max(near.start + int(np.argmax(folded[near])), 2)
        folded = weighted
    else:
        j = int(np.argmax(folded[1:-1])) + 1
    lo, mid, hi = np.log(folded[j - 1:j + 2] / (freqs[j - 1:j + 2] ** 2 if detrend else 1))
    shift = 0.5 * (lo - hi) / (lo - 2 * mid + hi)
    return (j + shift) * (freqs[1] - freqs[0]), freqs[:half], folded


def sample_spacing(steps, dt):
    """Time between snapshots (s); a ValueError unless they are evenly spaced."""
    every = np.diff(steps)
    if (every != every[0]).any():
        raise ValueError("snapshots are not evenly spaced in steps")
    return dt * every[0]


def measure(steps, frames, dt, D):
    """Lattice geometry and, per wave vector, the measured spectra: (geometry
    dict, list of dicts with direction, n, q, measured f_L, f_T, spectra)."""
    x0, y0 = frames["x"][0], frames["y"][0]
    ux, uy = frames["c_disp[1]"], frames["c_disp[2]"]
    nx = int(np.sum(y0 < y0.min() + 0.4 * D))      # the lowest row; rows are 0.87 a apart
    idx = granwave_io.lattice(x0, y0, nx)
    ny = idx.shape[0]
    a = float(np.mean(np.diff(x0[idx], axis=1)))
    lx, ly = nx * a, ny * a * granwave_io.ROW
    sample = sample_spacing(steps, dt)
    out = []
    for direction, length, count, unit in (("x", lx, nx, np.array([1.0, 0.0])),
                                           ("y", ly, ny // 2, np.array([0.0, 1.0]))):
        for n in range(1, count + 1):
            q = 2 * np.pi * n / length * unit
            phase = np.exp(-1j * (q[0] * x0 + q[1] * y0))
            ul = (ux * unit[0] + uy * unit[1]) @ phase
            ut = (-ux * unit[1] + uy * unit[0]) @ phase
            fl, freqs, pl = peak_frequency(ul, sample)
            ft, _, pt = peak_frequency(ut, sample)
            out.append(dict(direction=direction, n=n, q=float(np.linalg.norm(q)), f_L=fl, f_T=ft,
                            freqs=freqs, power_L=pl, power_T=pt))
    return dict(nx=nx, ny=ny, a=a, duration=float(sample * (len(steps) - 1))), out


def band_stiffness(bonds, band_of_id, nbands):
    """Per band (both beads in it) and bond direction of BONDS (horizontal,
    60 and 120 degrees): the mean tangent stiffness 1.5 f / d of the loaded
    bonds' force f and overlap d (0 for the open ones, counted in the mean)
    and the mean force."""
    angle, d, force = bonds[:, 4], bonds[:, 2], bonds[:, 3]
    cls = np.where(analysis.horizontal(angle), 0, np.where(angle < 90, 1, 2))
    b1, b2 = band_of_id[bonds[:, 0].astype(int)], band_of_id[bonds[:, 1].astype(int)]
    k = np.where(d > 0, 1.5 * force / np.where(d > 0, d, 1), 0.0)
    out = []
    for b in range(nbands):
        sel = (b1 == b) & (b2 == b)
        out.append((np.array([k[sel & (cls == j)].mean() for j in range(3)]),
                    np.array([force[sel & (cls == j)].mean() for j in range(3)])))
    return out


def measure_packing(steps, frames, dt, D, bonds, nbands):
    """Bands of rows of a packing between walls: per band its depth range and
    stiffnesses, and per wave vector q = n pi / L along x (n = 1 ... NX - 1,
    L between the wall beads) the peaks of the displacements projected on
    sin(q (x - x_wall)), x for longitudinal, y for transverse."""
    x0, y0 = frames["x"][0], frames["y"][0]
    ux, uy = frames["c_disp[1]"], frames["c_disp[2]"]
    row = np.round((y0 - y0.min()) / (granwave_io.ROW * D)).astype(int)
    nrows = row.max() + 1
    band = np.minimum(row * nbands // nrows, nbands - 1)
    band_of_id = np.full(int(frames["id"][0].max()) + 1, -1)
    band_of_id[frames["id"][0].astype(int)] = band
    stiff = band_stiffness(bonds, band_of_id, nbands)
    sample = sample_spacing(steps, dt)
    xl, length = x0.min(), x0.max() - x0.min()
    ncols = int(np.sum(row == 0))
    out = []
    for b in range(nbands):
        sel = band == b
        rows_b = np.unique(row[sel])
        geom = dict(band=b, rows=(int(rows_b.min()), int(rows_b.max())),
                    depth=((nrows - 1 - rows_b.max()) * granwave_io.ROW * D,
                           (nrows - 1 - rows_b.min()) * granwave_io.ROW * D),
                    k=stiff[b][0], f=stiff[b][1], spectra=[])
        for n in range(1, ncols):
            q = n * np.pi / length
            wave = np.sin(q * (x0[sel] - xl))
            fl, freqs, pl = peak_frequency(ux[:, sel] @ wave, sample, detrend=True)
            ft, _, pt = peak_frequency(uy[:, sel] @ wave, sample, detrend=True)
            geom["spectra"].append(dict(n=n, q=q, f_L=fl, f_T=ft, freqs=freqs, power_L=pl,
                                        power_T=pt))
        out.append(geom)
    return out


def packing_report(bands, D, m, figure_path=None):
    """Per band: measured against the band's analytic branches (its mean
    stiffness per bond direction), the median relative deviation over the
    wave vectors, and the sound speeds at the smallest q."""
    table = []
    for g in bands:
        dev = {"L": [], "T": []}
        rows = []
        for r in g["spectra"]:
            wl, wt = branches(np.array([r["q"], 0.0]), D, g["k"], g["f"], m)
            al, at = wl / (2 * np.pi), wt / (2 * np.pi)
            dev["L"].append(r["f_L"] / al - 1)
            dev["T"].append(r["f_T"] / at - 1)
            rows.append(dict(n=r["n"], qa=r["q"] * D, f_L=r["f_L"], f_L_analytic=al,
                             f_T=r["f_T"], f_T_analytic=at))
        # sound speeds: the slope of w = c q through 0 over q a in [0.1, 0.4],
        # above the lowest wave vectors' few cycles and below the dispersion
        low = [r for r in rows if 0.1 <= r["qa"] <= 0.4]
        qs = np.array([r["qa"] / D for r in low])

        def speed(key):
            w = 2 * np.pi * np.array([r[key] for r in low])
            return float(qs @ w / (qs @ qs))
        entry = dict(band=g["band"], rows=g["rows"], depth=g["depth"], k=list(g["k"]),
                     f=list(g["f"]), c_L=speed("f_L"), c_L_analytic=speed("f_L_analytic"),
                     c_T=speed("f_T"), c_T_analytic=speed("f_T_analytic"),
                     median_dev_L=float(np.median(np.abs(dev["L"]))),
                     median_dev_T=float(np.median(np.abs(dev["T"]))), branches=rows)
        table.append(entry)
        print("band %d (rows %d-%d, depth %.1f-%.1f D): k %s N/m (horizontal, 60, 120 degrees); "
              "c_L %.2f m/s (analytic %.2f), c_T %.2f m/s (analytic %.2f) over q a 0.1-0.4; "
              "median |deviation| L %.3f, T %.3f over %d wave vectors"
              % (g["band"], g["rows"][0], g["rows"][1], g["depth"][0] / D, g["depth"][1] / D,
                 np.array2string(g["k"], precision=1), entry["c_L"], entry["c_L_analytic"],
                 entry["c_T"], entry["c_T_analytic"], entry["median_dev_L"],
                 entry["median_dev_T"], len(rows)))
    if figure_path:
        packing_figure(figure_path, bands, table, D)
    return table


def spectrum_image(ax, q, spectra):
    """Both branches' normalised spectra per wave vector (q a on x, kHz on y,
    log grey scale) behind the points; the wave vectors' spacing."""
    freqs = spectra[0]["freqs"] / 1e3
    image = np.array([r["power_L"] / r["power_L"].max() + r["power_T"] / r["power_T"].max()
                      for r in spectra]).T
    dq = q[1] - q[0]
    ax.imshow(np.log10(np.maximum(image, 1e-8)), origin="lower", aspect="auto", cmap="Greys",
              vmin=-6, vmax=0.3, extent=(q[0] - dq / 2, q[-1] + dq / 2, freqs[0], freqs[-1]))
    return dq


def packing_figure(path, bands, table, D):
    """Per band: spectra, measured and analytic branches along x."""
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(bands), figsize=(3.6 * len(bands), 3.8),
                             layout="constrained", squeeze=False, sharey=True)
    for ax, g, t in zip(axes[0], bands, table):
        q = np.array([r["q"] for r in g["spectra"]]) * D
        spectrum_image(ax, q, g["spectra"])
        ax.plot(q, [r["f_L_analytic"] / 1e3 for r in t["branches"]], "C0-", lw=1,
                label="analytic, L")
        ax.plot(q, [r["f_T_analytic"] / 1e3 for r in t["branches"]], "C3-", lw=1,
                label="analytic, T")
        ax.plot(q, [r["f_L"] / 1e3 for r in t["branches"]], "C0o", ms=2, mfc="none",
                label="measured, L")
        ax.plot(q, [r["f_T"] / 1e3 for r in t["branches"]], "C3s", ms=2, mfc="none",
                label="measured, T")
        top = max(max(r["f_L_analytic"], r["f_T_analytic"]) for r in t["branches"]) / 1e3
        ax.set_ylim(0, 1.3 * top)
        ax.set_xlabel("q a (along x)")
        ax.set_title("rows %d-%d, depth %.0f-%.0f D" % (g["rows"][0], g["rows"][1],
                                                       g["depth"][0] / D, g["depth"][1] / D),
                     fontsize=8)
    axes[0][0].set_ylabel("frequency (kHz)")
    axes[0][0].legend(fontsize=6, loc="upper left")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure(path, rows, geom):
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained",
                             gridspec_kw=dict(width_ratios=[geom["nx"], geom["ny"] // 2]))
    for ax, direction, label in ((axes[0], "x", "q along x (bonds): Gamma - K - M"),
                                 (axes[1], "y", "q along y: Gamma - M")):
        sel = [r for r in rows if r["direction"] == direction]
        q = np.array([r["q"] for r in sel]) * geom["a"]
        dq = spectrum_image(ax, q, sel)
        qq = np.linspace(1e-3, q[-1], 400)
        unit = np.array([1.0, 0.0]) if direction == "x" else np.array([0.0, 1.0])
        w = np.array([branches(v / geom["a"] * unit, geom["a"], geom["k"], geom["f"], geom["m"])
                      for v in qq]) / (2 * np.pi * 1e3)
        ax.plot(qq, w[:, 0], "C0-", lw=1, label="analytic, longitudinal")
        ax.plot(qq, w[:, 1], "C3-", lw=1, label="analytic, transverse")
        ax.plot(q, [r["f_L"] / 1e3 for r in sel], "C0o", ms=3.5, mfc="none", label="measured, L")
        ax.plot(q, [r["f_T"] / 1e3 for r in sel], "C3s", ms=3.5, mfc="none", label="measured, T")
        top = max(w.max(), max(r["f_L"] for r in sel) / 1e3)
        ax.set_ylim(0, 1.15 * top)
        ax.set_xlim(0, q[-1] + dq / 2)
        marks = ((4 * np.pi / 3, "K"), (2 * np.pi, "M")) if direction == "x" else \
            ((2 * np.pi / np.sqrt(3), "M"),)
        for qa, name in marks:
            ax.axvline(qa, color="0.5", lw=0.6, ls=":")
            ax.text(qa, 1.12 * top, name, ha="center", va="top", fontsize=8)
        ax.set_xlabel("q a")
        ax.set_title(label, fontsize=9)
    axes[0].set_ylabel("frequency (kHz)")
    axes[0].legend(fontsize=7, loc="upper left")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def main():
    ap = cli.parser(__doc__)
    ap.add_argument("dump", metavar="DUMP", help="the dump of inputs/in.dispersion")
    ap.add_argument("--dt", type=cli.positive, default=1e-6, help="the run's time step (s; in.params)")
    ap.add_argument("--Y", type=cli.positive, default=8.2e7, help="Hertz constant (Pa; in.params)")
    ap.add_argument("--D", type=cli.positive, default=1e-3, help="bead diameter (m; in.params)")
    ap.add_argument("--rho", type=cli.positive, default=2500.0, help="bead density (kg/m^3; in.params)")
    ap.add_argument("--bonds", metavar="FILE", help="a packing between walls (in.dispersion "
                    "-var scene packing): its DUMP.bonds, for the bands' stiffnesses")
    ap.add_argument("--bands", type=cli.count, default=4, help="with --bonds: bands of rows (default 4)")
    ap.add_argument("--figure", metavar="PNG", help="spectra and branches against q")
    ap.add_argument("--json", metavar="FILE", help="the measured and analytic frequencies")
    a = ap.parse_args()
    steps, frames = granwave_io.read_frames(a.dump)
    missing = [c for c in ("x", "y", "c_disp[1]", "c_disp[2]") if c not in frames]
    if missing or len(steps) < 16:
        sys.exit("ERROR: %s needs the columns x y c_disp[1] c_disp[2] and 16 snapshots or more "
                 "(a dump of inputs/in.dispersion)" % a.dump)
    if a.bonds:
        bands = measure_packing(steps, frames, a.dt, a.D, granwave_io.read_local(a.bonds),
                                a.bands)
        table = packing_report(bands, a.D, a.rho * np.pi / 6 * a.D ** 3, a.figure)
        if a.json:
            with open(a.json, "w") as f:
                json.dump(table, f, indent=1)
        return 0
    geom, rows = measure(steps, frames, a.dt, a.D)
    # the lattice's bonds are D less an overlap of order 1e-6 D: another D
    # would give another lattice's branches
    if geom["a"] < 0.9 * a.D:
        sys.exit("ERROR: %s: its mean bond length %.6g m is not the bead diameter --D %g m less "
                 "a small overlap; give the run's D (in.params)" % (a.dump, geom["a"], a.D))
    geom["k"], geom["f"] = contact(a.Y, a.D, geom["a"])
    geom["m"] = a.rho * np.pi / 6 * a.D ** 3
    if geom["k"] <= 0 or not np.isfinite(geom["k"]):
        sys.exit("ERROR: %s: its mean bond length %.6g m is not below D = %g m, so it is not "
                 "the precompressed lattice of in.dispersion's default scene; for a packing "
                 "(in.dispersion -var scene packing) give --bonds %s.bonds"
                 % (a.dump, geom["a"], a.D, a.dump))
    print("%d x %d beads, bond length %.9g m (overlap %.4g m), k %.6g N/m, f %.4g N, "
          "%.4g s of motion" % (geom["nx"], geom["ny"], geom["a"], a.D - geom["a"], geom["k"],
                                geom["f"], geom["duration"]))
    worst = {"L": 0.0, "T": 0.0}
    table = []
    for r in rows:
        unit = np.array([1.0, 0.0]) if r["direction"] == "x" else np.array([0.0, 1.0])
        wl, wt = branches(r["q"] * unit, geom["a"], geom["k"], geom["f"], geom["m"])
        al, at = wl / (2 * np.pi), wt / (2 * np.pi)
        dl, dt_ = r["f_L"] / al - 1, r["f_T"] / at - 1
        worst["L"], worst["T"] = max(worst["L"], abs(dl)), max(worst["T"], abs(dt_))
        table.append(dict(direction=r["direction"], n=r["n"], qa=r["q"] * geom["a"],
                          f_L=r["f_L"], f_L_analytic=al, f_T=r["f_T"], f_T_analytic=at))
        print("q along %s, n %3d, q a %.4f: L %9.2f Hz (analytic %9.2f, %+.2e), T %9.2f Hz "
              "(analytic %9.2f, %+.2e)" % (r["direction"], r["n"], r["q"] * geom["a"], r["f_L"],
                                           al, dl, r["f_T"], at, dt_))
    first = table[0]
    c_l, c_t = (2 * np.pi * first[k] / (first["qa"] / geom["a"]) for k in ("f_L", "f_T"))
    top = max(({**r, "branch": b, "f": r["f_" + b], "f_analytic": r["f_%s_analytic" % b]}
               for r in table for b in "LT"), key=lambda r: r["f"])
    w0 = np.sqrt(geom["k"] / geom["m"]) / (2 * np.pi)
    summary = dict(worst_L=worst["L"], worst_T=worst["T"], c_L=c_l, c_T=c_t, ratio=c_l / c_t,
                   c_L_continuum=np.sqrt(9 / 8) * geom["a"] * 2 * np.pi * w0,
                   c_T_continuum=np.sqrt(3 / 8) * geom["a"] * 2 * np.pi * w0,
                   f_max=top["f"], f_max_analytic=top["f_analytic"], sqrt6_w0=np.sqrt(6) * w0)
    print("largest deviation from the analytic branches: longitudinal %.2e, transverse %.2e"
          % (worst["L"], worst["T"]))
    print("sound speeds at the smallest q (q a %.4f): c_L %.4f m/s, c_T %.4f m/s, ratio %.5f "
          "(continuum: %.4f, %.4f m/s, sqrt 3 = %.5f)"
          % (first["qa"], c_l, c_t, c_l / c_t, summary["c_L_continuum"],
             summary["c_T_continuum"], np.sqrt(3)))
    print("highest frequency: %.2f Hz, %s at q along %s, q a %.4f (analytic %.2f Hz; "
          "sqrt(6 k/m)/2pi = %.2f Hz)" % (top["f"], top["branch"], top["direction"], top["qa"],
                                          top["f_analytic"], summary["sqrt6_w0"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(dict(geometry=geom, summary=summary, branches=table), f, indent=1)
    if a.figure:
        figure(a.figure, rows, geom)
    return 0


if __name__ == "__main__":
    sys.exit(cli.run(main))
