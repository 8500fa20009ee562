"""The poly time-domain drive at damping x 0.01 (1.28 s, windows of 8
cycles) measured as Sec. IV measures the full run's drive, beside the
linear response of its starting state at the same damping."""
import os
import sys
import numpy as np
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "python"))
RUN = sys.argv[1]    # the directory of the drive and the linear response
from granwave import drive as dr, scan, report
D = 1e-3
NX = 256
# the maps on the lattice of the drive's start (report.drive_grids): at x 0.01
# surface beads hop up to 1 D
prefix = os.path.join(RUN, "drive_poly_d0.01")
windows, meta = report.read_windows(prefix, 5e-7)
grids = report.drive_grids(windows, meta, NX, lambda w: prefix + dict(report.WINDOWS)[w])
last, prev, early = grids["last"], grids["prev"], grids["early"]
for name, g in (("last", last), ("prev", prev), ("early", early)):
    p = dr.peaks(g["ax_amp"], g["x"], g["y"], D)
    print("%s window: %d x peaks (%s), share %.3g, irregularity %.3g, IPR %.3g" % (
        name, p["n_peaks"], dr.rule_localised(p)[0], p["share"], p["irregularity"], p["ipr"]))
py = dr.peaks(last["ay_amp"], last["x"], last["y"], D)
print("last window y: %d peaks, irregularity %.3g" % (py["n_peaks"], py["irregularity"]))
s = dr.map_similarity(prev, last)
print("standing (prev vs last): amplitude corr %.4f, phase cos %.4f -> %s" % (
    s["amplitude_corr"], s["phase_cos"], dr.rule_standing(s)[0]))
s2 = dr.map_similarity(early, last)
print("early vs last: amplitude corr %.4f, phase cos %.4f" % (s2["amplitude_corr"], s2["phase_cos"]))
print("decline x far/near %.3g" % dr.decline(last["ax_amp"])["far_near"])
# against the linear response of the starting state, same damping
lin = scan.response_grid(os.path.join(RUN, "lin_eq_d0.01.dump"), D)
a = dr.interior(last["ax_amp"] * np.exp(1j * last["ax_phase"]))
b = scan.complex_x(lin)
print("drive vs linear response (starting state, x 0.01): complex correlation %.4f" %
      (abs(np.vdot(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b))))
pl = dr.peaks(lin["ax_amp"], lin["x"], lin["y"], D)
print("linear response of the starting state: %d peaks, irregularity %.3g" % (pl["n_peaks"], pl["irregularity"]))
# the full run's poly drive (decks' damping), from the committed maps
w, course, bonds, meta = report.load_maps(os.path.join(ROOT, "doc", "figures", "full", "maps", "drive_poly.npz"))
g = report.drive_grids(w, meta, NX, lambda k: k)
pf = dr.peaks(g["last"]["ax_amp"], g["last"]["x"], g["last"]["y"], D)
print("full run's poly drive (decks' damping): %d peaks, irregularity %.3g" % (pf["n_peaks"], pf["irregularity"]))
# the bonds the drive opens: the first harmonic of its last window against
# the linear response of its starting state (scan.bond_swings)
bd = scan.bond_swings(last, 100.0, D)
bl = scan.bond_swings(lin, 100.0, D)
assert (bd["id1"] == bl["id1"]).all() and (bd["id2"] == bl["id2"]).all(), "other bonds"
t = bd["overlap"] > 0
print("touching bonds: drive start %d, linear %d (static overlaps %.2g m apart at most)" % (
    t.sum(), (bl["overlap"] > 0).sum(), np.abs(bd["overlap"] - bl["overlap"]).max()))
print("swing beyond the static overlap (opens every cycle): drive %.3f, linear %.3f of the "
      "touching bonds; swing drive / linear median %.3f" % (
          np.mean(bd["swing"][t] >= bd["overlap"][t]), np.mean(bl["swing"][t] >= bl["overlap"][t]),
          np.median(bd["swing"][t] / bl["swing"][t])))
