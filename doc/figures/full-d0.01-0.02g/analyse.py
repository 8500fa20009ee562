"""The two drives of tools/paper full --drive gamma_n=100 --drive gamma_s=50
--drive accel=0.1962 --drive duration=0.64 --drive window=8 (1/100 of the
decks' damping, 0.02 g) against the linear response of their starting
states at the same damping (inputs/in.response -var dscale 0.01 -var freq
100 on the .eq restarts): the complex correlation of the last window's x
map with it over the interior, the peaks of both, and the touching bonds
whose oscillation reaches their static overlap, in the drive (its first
harmonic) and predicted at the drive's amplitude.
usage: analyse.py RUN_DIR LINEAR_MONO.dump LINEAR_POLY.dump"""
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "python"))
from granwave import drive as dr, io, report, scan  # noqa: E402

D, NX, FREQ = 1e-3, 256, 100.0
run, linear = sys.argv[1], dict(mono=sys.argv[2], poly=sys.argv[3])
dt = io.inputs_params("in.drive")["dt"]
for key in ("mono", "poly"):
    prefix = os.path.join(run, "drive_%s_256x256_g9.81" % key)
    windows, meta = report.read_windows(prefix, dt)
    g = report.drive_grids(windows, meta, NX, lambda w: prefix + dict(report.WINDOWS)[w])["last"]
    lin = scan.response_grid(linear[key], D)
    a, b = dr.interior(g["ax_amp"] * np.exp(1j * g["ax_phase"])), scan.complex_x(lin)
    corr = abs(np.vdot(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b))
    pd = dr.peaks(g["ax_amp"], g["x"], g["y"], D)
    pl = dr.peaks(lin["ax_amp"], lin["x"], lin["y"], D)
    bd, bl = scan.bond_swings(g, FREQ, D), scan.bond_swings(lin, FREQ, D)
    assert (bd["id1"] == bl["id1"]).all() and (bd["id2"] == bl["id2"]).all(), "other bonds"
    t = bd["overlap"] > 0
    wall = float(np.median(g["ax_amp"][:, 0]))
    print("%s: drive (last window) %d x peaks, irregularity %.3g; linear response %d peaks, "
          "irregularity %.3g; complex correlation %.4f" % (
              key, pd["n_peaks"], pd["irregularity"], pl["n_peaks"], pl["irregularity"], corr))
    print("  touching bonds open every cycle at %.4g m/s^2: drive %.4f, linear prediction %.4f; "
          "swing drive / linear (scaled) median %.3f" % (
              wall, np.mean(bd["swing"][t] >= bd["overlap"][t]),
              np.mean(bl["at"][t] < wall),
              np.median(bd["swing"][t] / (bl["swing"][t] * wall / float(np.median(lin["ax_amp"][:, 0]))))))
