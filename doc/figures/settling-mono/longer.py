"""The 700 Hz mono drive of out/paper-full-f700-d0.1-a0.01g run on to 1.28 s
by hand (in.drive on 2 ranks from mono_256x256_g9.81.eq, -var freq 700
-var gamma_n 1000 -var gamma_s 500 -var accel 0.0981 -var duration 1.28
-var window 56: LONGER/drive_mono_f700), to test the reading of
results.txt before looking: if the peaks change because the packing
settles toward its static equilibrium, they stop changing as it gets
there, so that by Sec. IV's rule the peaks of the last window (1.2-1.28 s)
no longer "still change" against those of the window ending at 0.64 s
(at least half of them within 2 beads of one), the state is nearer the
static one than at 0.64 s, and the window correlates better with the
static state's linear response than the window ending at 0.64 s does
(longer.txt). The window ending at 0.64 s is the pipeline's last one,
from the same state on the same ranks, but in.drive splits the longer run
into chunks at other steps: the numbers that differ are shown with their
largest difference.
The same measures of the pipeline's drive over the paper's 2.56 s
(out/paper-full-f700-d0.1-a0.01g-2.56s, measured after its report, not
predicted), whose early window ends at 1.28 s where the run above ends:
longer256.txt.
usage: longer.py PREFIX SHORTER STATIC_RESPONSE
  PREFIX: the drive's window dumps without .dump (LONGER/drive_mono_f700,
  or RUN_2.56s/drive_mono_256x256_g9.81); SHORTER: the last window of the
  shorter run, which ends where PREFIX's early one does
  (RUN/drive_mono_256x256_g9.81.dump, or LONGER/drive_mono_f700.dump);
  STATIC_RESPONSE: in.response at the drive's settings on in.static's
  equilibrium of the same state"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "python"))
import numpy as np  # noqa: E402
from granwave import drive as dr, io, report, scan  # noqa: E402

D, NX = 1e-3, 256
prefix, SHORTER, STATIC = sys.argv[1:4]
dt = io.inputs_params("in.drive")["dt"]
# the shorter run's last window is this run's early one
_, a = io.read_dump(SHORTER)
_, b = io.read_dump(prefix + ".early.dump")
# the same columns in the same order (named after their lock-in fix); the
# phases (lock-in columns 2 and 4) in rad, where a bead's phase near +-pi
# may wrap, the others over their largest value
differ = ["%s %.2g%s" % (k, np.abs(dr.wrap(u - v)).max(), " rad") if k.endswith(("[2]", "[4]"))
          and k.startswith("f_") else "%s %.2g" % (k, np.abs(u - v).max() / np.abs(u).max())
          for k, u, v in zip(a, a.values(), b.values()) if not np.array_equal(u, v)]
windows, meta = report.read_windows(prefix, dt)
print("window ending at %g s, the shorter run's last window against this run's early one: %s" % (
    meta["early_time"], "largest difference: " + ", ".join(differ) if differ else
    "the same numbers"))
grids = report.drive_grids(windows, meta, NX, lambda w: prefix + dict(report.WINDOWS)[w])
static = scan.response_grid(STATIC, D, grids["last"]["id"])
_, sp = io.read_dump(STATIC)
peaks = {}
for w in ("early", "prev", "last"):
    g = grids[w]
    peaks[w] = dr.peaks(g["ax_amp"], g["x"], g["y"], D)
    _, d = io.read_dump(prefix + dict(report.WINDOWS)[w])
    far = np.hypot(d["x"] - sp["x"], d["y"] - sp["y"]) / D
    print("window ending at %g s: %d x peaks; distance to the static state median %.3g D, "
          "largest %.3g D; correlation with the static state's linear response %.4f" % (
              g["time"], peaks[w]["n_peaks"], np.median(far), far.max(),
              dr.complex_correlation(scan.complex_x(static), scan.complex_x(g))))
for now, before in (("last", "early"), ("last", "prev")):
    kept = dr.peak_persistence(peaks[now]["peaks"], peaks[before]["peaks"])
    verdict, why = dr.rule_peaks_change(peaks[now], kept)
    print("peaks of the %s window against the %s one: %.0f %% within 2 beads; Sec. IV's 'still "
          "change': %s (%s)" % (now, before, 100 * kept, verdict, why))
print("last against prev window: %s" % dr.map_similarity(grids["prev"], grids["last"]))
