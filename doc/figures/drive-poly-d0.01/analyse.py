"""The poly time-domain drives at damping x 0.01 (in.drive by hand from the
full run's poly_256x256_g9.81.eq, -var gamma_n 100 -var gamma_s 50, windows
of 8 cycles): at 0.5 g over 1.28 s (drive_poly_d0.01) and at 1e-3 g over
0.32 s and 0.64 s (disc/drive_poly_1e-3g, disc064/drive_poly_1e-3g, -var
accel 0.00981 -var duration 0.32 or 0.64), measured as Sec. IV measures the
full run's drive, beside the linear response of their starting state at
the same damping (in.response -var dscale 0.01 on the same restart:
lin_eq_d0.01.dump) and of the state near each drive's end (in.response
-var dscale 0.01 on the drive's restart: NAME.linear_end.dump), as the
report's linear table measures them (scan.against_linear, against_end).
usage: analyse.py RUN_DIR"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "python"))
import numpy as np  # noqa: E402
from granwave import drive as dr, io, report, scan  # noqa: E402

D, NX, FREQ = 1e-3, 256, 100.0
RUN = sys.argv[1]
dt = io.inputs_params("in.drive")["dt"]
lin = scan.response_grid(os.path.join(RUN, "lin_eq_d0.01.dump"), D)
pl = dr.peaks(lin["ax_amp"], lin["x"], lin["y"], D)
print("linear response of the starting state (x 0.01): %d peaks, irregularity %.3g" % (
    pl["n_peaks"], pl["irregularity"]))
for name, accel in (("drive_poly_d0.01", 4.905), ("disc/drive_poly_1e-3g", 0.00981),
                    ("disc064/drive_poly_1e-3g", 0.00981)):
    prefix = os.path.join(RUN, name)
    windows, meta = report.read_windows(prefix, dt)
    # the maps on the lattice of the drive's start: at 0.5 g surface beads hop up to 1 D
    grids = report.drive_grids(windows, meta, NX, lambda w: prefix + dict(report.WINDOWS)[w])
    print("%s (%g g, windows ending at %s s):" % (name, accel / 9.81, ", ".join(
        "%g" % grids[w]["time"] for w in ("early", "prev", "last"))))
    for w in ("early", "prev", "last"):
        g = grids[w]
        p = dr.peaks(g["ax_amp"], g["x"], g["y"], D)
        print("  %s window: %d x peaks (%s), share %.3g, irregularity %.3g; correlation with "
              "the linear response %.4f" % (w, p["n_peaks"], dr.rule_localised(p)[0], p["share"],
                                            p["irregularity"], scan.linear_correlation(g, lin, D)))
    s = dr.map_similarity(grids["prev"], grids["last"])
    py = dr.peaks(grids["last"]["ay_amp"], grids["last"]["x"], grids["last"]["y"], D)
    print("  standing (prev vs last): amplitude corr %.4f, phase cos %.4f -> %s; last window "
          "y: %d peaks, irregularity %.3g; decline x far/near %.3g" % (
              s["amplitude_corr"], s["phase_cos"], dr.rule_standing(s)[0], py["n_peaks"],
              py["irregularity"], dr.decline(grids["last"]["ax_amp"])["far_near"]))
    a = scan.against_linear(grids["last"], lin, FREQ, D, accel)
    print("  last window against the linear response: touching bonds opening every cycle: "
          "drive %.4f, predicted %.4f of %d; a bond's swing / predicted (median) %.3f" % (
              a["open_drive"], a["open_linear"], a["touching"], a["swing_ratio"]))
    n = a["near_peaks"]
    print("  the %d bonds the linear response opens at %g g: median %.3g D from a linear peak "
          "(all bonds %.3g D), %.3g within 5 D (all %.3g)" % (
              n["opening"], accel / 9.81, n["median_open"], n["median_all"], n["near_open"],
              n["near_all"]))
    end = scan.response_grid(prefix + ".linear_end.dump", D, lin["id"])
    e = scan.against_end(grids["last"], lin, end, D, accel / (2 * np.pi * FREQ) ** 2, FREQ)
    print("  the state near the end (t = %g s): largest move of an interior bead %.3g D (the "
          "largest amplitude of an interior bead %.2g D, the wall's %.2g D); its linear "
          "response against the last window %.4f, against the start's %.4f; %d x peaks" % (
              end["step"] * dt, e["moved"], e["swing"], e["amplitude"], e["corr"],
              e["corr_states"], e["peaks"]))
# the full run's poly drive (decks' damping), from the committed maps
w, course, bonds, meta = report.load_maps(os.path.join(ROOT, "doc", "figures", "full", "maps",
                                                       "drive_poly.npz"))
g = report.drive_grids(w, meta, NX, lambda k: k)["last"]
pf = dr.peaks(g["ax_amp"], g["x"], g["y"], D)
print("full run's poly drive (decks' damping): %d peaks, irregularity %.3g" % (
    pf["n_peaks"], pf["irregularity"]))
