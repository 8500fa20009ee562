"""The mono drive from the static state at a frequency where its linear
response has the sharp 60-degree phase shift (doc/linear.md: the scan's
phase columns), below the bonds' opening: in.drive by hand from the full
run's mono packing made static (in.static: out/scan-mono/mono_256x256.static),
-var freq 80 -var accel 0.00981 (1e-3 g) -var duration 0.6 -var window 8,
the decks' damping (drive_mono_static_80); measured as Sec. IV measures the
full run's drive (x peaks, the sharp phase shift of the x phase and its
rule), beside the linear response of the static state at the same settings
(in.response -var freq 80 -var accel 0.00981 on the static restart:
lin_static80.dump) and of the state near the drive's end (in.response on
the drive's restart: drive_mono_static_80.linear_end.dump), as the report's
linear table measures them (scan.against_linear, against_end).
usage: analyse.py RUN_DIR"""
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "python"))
from granwave import drive as dr, io, report, scan  # noqa: E402

D, NX, FREQ, ACCEL = 1e-3, 256, 80.0, 0.00981
RUN = sys.argv[1]
dt = io.inputs_params("in.drive")["dt"]


def shift_text(g):
    """scan.phase_shift: "right" is Sec. IV's rule agreeing (rule_phase_line)."""
    ph = scan.phase_shift(g, D)
    ln = ph["line"]
    return "phase shift %s (jumps %.4f; longest line %s); Sec. IV's phase-line rule: %s" % (
        ph["shift"], ph["jump_fraction"], "none" if ln is None else
        "%.1f D at %.1f deg, spread %.3g, step %.2f rad" % (ln["length"], ln["angle"],
                                                           ln["spread"], ph["step"]),
        dr.AGREES if ph["shift"] == "right" else dr.DISAGREES)


lin = scan.response_grid(os.path.join(RUN, "lin_static80.dump"), D)
pl = dr.peaks(lin["ax_amp"], lin["x"], lin["y"], D)
print("linear response of the static state at %g Hz (decks' damping): %d x peaks; %s" % (
    FREQ, pl["n_peaks"], shift_text(lin)))
prefix = os.path.join(RUN, "drive_mono_static_80")
windows, meta = report.read_windows(prefix, dt)
grids = report.drive_grids(windows, meta, NX, lambda w: prefix + dict(report.WINDOWS)[w])
print("drive_mono_static_80 (%g g, windows of 8 cycles ending at %s s):" % (
    ACCEL / 9.81, ", ".join("%g" % grids[w]["time"] for w in ("early", "prev", "last"))))
for w in ("early", "prev", "last"):
    g = grids[w]
    p = dr.peaks(g["ax_amp"], g["x"], g["y"], D)
    print("  %s window: %d x peaks; %s; correlation with the linear response %.6f" % (
        w, p["n_peaks"], shift_text(g), scan.linear_correlation(g, lin, D)))
a = scan.against_linear(grids["last"], lin, FREQ, D, ACCEL)
print("  last window against the linear response: touching bonds opening every cycle: drive "
      "%.4f, predicted %.4f of %d; a bond's swing / predicted (median) %.3f" % (
          a["open_drive"], a["open_linear"], a["touching"], a["swing_ratio"]))
end = scan.response_grid(prefix + ".linear_end.dump", D, lin["id"])
e = scan.against_end(grids["last"], lin, end, D, ACCEL / (2 * math.pi * FREQ) ** 2, FREQ)
print("  the state near the end (t = %g s): largest move of an interior bead %.3g D (the "
      "largest amplitude of an interior bead %.2g D, the wall's %.2g D); its linear response "
      "against the last window %.6f, against the start's %.6f" % (
          end["step"] * dt, e["moved"], e["swing"], e["amplitude"], e["corr"],
          e["corr_states"]))
