#!/usr/bin/python3
"""Dispersion relation of a periodic triangular lattice from the space-time
Fourier transform of its displacements (a dump of inputs/in.dispersion),
against the analytic branches of the lattice of the measured contacts.

  tools/dispersion.py DUMP [--dt 1e-6] [--Y 8.2e7] [--D 1e-3] [--rho 2500]
                      [--figure PNG] [--json FILE]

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
without the geometric term f/a: longitudinal along y, transverse along x)."""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import granwave_io  # noqa: E402

BONDS = np.array([[1.0, 0.0], [0.5, np.sqrt(3) / 2], [-0.5, np.sqrt(3) / 2]])


def branches(q, a, k, f, m):
    """Angular frequencies (longitudinal, transverse) of wave vector q (2,)
    on a symmetry line; an imaginary frequency (D < 0) as a negative one."""
    dyn = np.zeros((2, 2))
    for e in BONDS:
        dyn += (2 / m) * (1 - np.cos(a * q @ e)) * (k * np.outer(e, e) - f / a * (np.eye(2) - np.outer(e, e)))
    w2, vec = np.linalg.eigh(dyn)
    along = np.argmax(np.abs(vec.T @ (q / np.linalg.norm(q))))
    w = np.sign(w2) * np.sqrt(np.abs(w2))
    return w[along], w[1 - along]


def contact(Y, D, a):
    """(k, f) of a bond between two beads of diameter D at distance a."""
    g = Y * np.sqrt(D / 4)
    d = D - a
    return 1.5 * g * np.sqrt(d), g * d ** 1.5


def peak_frequency(signal, dt, pad=8):
    """Frequency (Hz) of the largest peak of |F(f)|^2 + |F(-f)|^2 of a complex
    series (Hann window), and the folded spectrum over f >= 0."""
    n = len(signal)
    spec = np.fft.fft(signal * np.hanning(n), pad * n)
    power = np.abs(spec) ** 2
    freqs = np.fft.fftfreq(pad * n, dt)
    half = pad * n // 2
    folded = power[:half].copy()
    folded[1:] += power[::-1][:half - 1]
    j = int(np.argmax(folded[1:-1])) + 1
    lo, mid, hi = np.log(folded[j - 1:j + 2])
    shift = 0.5 * (lo - hi) / (lo - 2 * mid + hi)
    return (j + shift) * (freqs[1] - freqs[0]), freqs[:half], folded


def measure(steps, frames, dt, D):
    """Lattice geometry and, per wave vector, the measured spectra: (geometry
    dict, list of dicts with direction, n, q, measured f_L, f_T, spectra)."""
    x0, y0 = frames["x"][0], frames["y"][0]
    ux, uy = frames["c_disp[1]"], frames["c_disp[2]"]
    nx = int(np.sum(y0 < y0.min() + 0.4 * D))      # the lowest row; rows are 0.87 a apart
    idx = granwave_io.lattice(x0, y0, nx)
    ny = idx.shape[0]
    a = float(np.mean(np.diff(x0[idx], axis=1)))
    lx, ly = nx * a, ny * a * np.sqrt(3) / 2
    every = np.diff(steps)
    if (every != every[0]).any():
        raise ValueError("snapshots are not evenly spaced in steps")
    sample = dt * every[0]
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


def figure(path, rows, geom):
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained",
                             gridspec_kw=dict(width_ratios=[geom["nx"], geom["ny"] // 2]))
    for ax, direction, label in ((axes[0], "x", "q along x (bonds): Gamma - K - M"),
                                 (axes[1], "y", "q along y: Gamma - M")):
        sel = [r for r in rows if r["direction"] == direction]
        q = np.array([r["q"] for r in sel]) * geom["a"]
        freqs = sel[0]["freqs"] / 1e3
        image = np.array([r["power_L"] / r["power_L"].max() + r["power_T"] / r["power_T"].max()
                          for r in sel]).T
        dq = q[1] - q[0]
        ax.imshow(np.log10(np.maximum(image, 1e-8)), origin="lower", aspect="auto", cmap="Greys",
                  vmin=-6, vmax=0.3,
                  extent=(q[0] - dq / 2, q[-1] + dq / 2, freqs[0], freqs[-1]))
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
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("dump", metavar="DUMP", help="the dump of inputs/in.dispersion")
    ap.add_argument("--dt", type=float, default=1e-6, help="the run's time step (s; in.params)")
    ap.add_argument("--Y", type=float, default=8.2e7, help="Hertz constant (Pa; in.params)")
    ap.add_argument("--D", type=float, default=1e-3, help="bead diameter (m; in.params)")
    ap.add_argument("--rho", type=float, default=2500.0, help="bead density (kg/m^3; in.params)")
    ap.add_argument("--figure", metavar="PNG", help="spectra and branches against q")
    ap.add_argument("--json", metavar="FILE", help="the measured and analytic frequencies")
    a = ap.parse_args()
    steps, frames = granwave_io.read_frames(a.dump)
    missing = [c for c in ("x", "y", "c_disp[1]", "c_disp[2]") if c not in frames]
    if missing or len(steps) < 16:
        sys.exit("ERROR: %s needs the columns x y c_disp[1] c_disp[2] and 16 snapshots or more "
                 "(a dump of inputs/in.dispersion)" % a.dump)
    geom, rows = measure(steps, frames, a.dt, a.D)
    geom["k"], geom["f"] = contact(a.Y, a.D, geom["a"])
    geom["m"] = a.rho * np.pi / 6 * a.D ** 3
    if geom["k"] <= 0 or not np.isfinite(geom["k"]):
        sys.exit("ERROR: bond length %.6g m is not below D = %g m: no contact stiffness"
                 % (geom["a"], a.D))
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
    sys.exit(main())
