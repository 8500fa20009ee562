"""Does the 700 Hz mono drive change the packing, or does the packing change
by itself? The full run's equilibrated mono state (mono_256x256_g9.81.eq)
under the 700 Hz, 1/10-damping, 0.01 g drive of out/paper-full-f700-d0.1-a0.01g
(tools/paper full --drive freq=700 --drive gamma_n=1000 --drive gamma_s=500
--drive accel=0.0981 --drive duration=0.64 --drive window=56) against the
same with no drive (in.drive -var freq 700 -var gamma_n 1000 -var gamma_s 500
-var accel 9.81e-12 -var duration 0.32 -var window 56 on 2 ranks: NODRIVE/
nodrive_mono), both at t = 0.32 s (the drive's early window, the control's
last), and the linear responses (700 Hz, 1/10 damping) of the start, of the
state near the drive's end (the pipeline's linear_end task) and of the
packing made static (in.static: in.response -var freq 700 -var dscale 0.1
-var accel 0.0981 on out/scan-mono/mono_256x256.static: STATIC_RESPONSE).
usage: analyse.py NODRIVE_DIR RUN_DIR STATIC_RESPONSE"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
sys.path.insert(0, os.path.join(ROOT, "python"))
import numpy as np  # noqa: E402
from granwave import drive as dr, io, scan  # noqa: E402

D = 1e-3
NODRIVE, RUN, STATIC = sys.argv[1:4]
_, quiet = io.read_dump(os.path.join(NODRIVE, "nodrive_mono.dump"))
_, driven = io.read_dump(os.path.join(RUN, "drive_mono_256x256_g9.81.early.dump"))
_, start = io.read_dump(os.path.join(RUN, "linear_mono_256x256_g9.81.dump"))
_, static = io.read_dump(STATIC)
assert all((d["id"] == quiet["id"]).all() for d in (driven, start, static))


def dist(a, b):
    return np.hypot(a["x"] - b["x"], a["y"] - b["y"]) / D


def spread(r):
    return "median %.3g D, 99 %% %.3g D, largest %.3g D" % (np.median(r), np.percentile(r, 99),
                                                           r.max())


print("t = 0.32 s, a bead's displacement from the start: no drive %s; driven %s" % tuple(
    spread(np.hypot(d["c_disp[1]"], d["c_disp[2]"]) / D) for d in (quiet, driven)))
print("positions with and without the drive at t = 0.32 s: %s" % spread(dist(quiet, driven)))
print("distance to the static state: start %s; no drive at 0.32 s %s; driven %s" % tuple(
    spread(dist(d, static)) for d in (start, quiet, driven)))
for name, path in (("no drive", os.path.join(NODRIVE, "nodrive_mono.ycourse")),
                   ("driven", os.path.join(RUN, "drive_mono_256x256_g9.81.ycourse"))):
    _, t, near, far, whole = io.read_course(path)
    k = int(np.argmin(np.abs(np.asarray(t) - 0.32)))
    print("%s at t = %.4f s: mean y displacement of the near quarter %.3g D, far quarter %.3g D, "
          "all %.3g D" % (name, t[k], near[k], far[k], whole[k]))
# the settled states' beads placed by the start's IDs (the report's way)
first = scan.response_grid(os.path.join(RUN, "linear_mono_256x256_g9.81.dump"), D)
grids = {name: scan.response_grid(path, D, first["id"]) for name, path in (
    ("starting", os.path.join(RUN, "linear_mono_256x256_g9.81.dump")),
    ("end (0.62 s, driven)", os.path.join(RUN, "linear_end_mono_256x256_g9.81.dump")),
    ("static", STATIC))}
names = list(grids)
for i, a in enumerate(names):
    p = dr.peaks(grids[a]["ax_amp"], grids[a]["x"], grids[a]["y"], D)["n_peaks"]
    print("linear response of the %s state: %d x peaks; correlation with %s" % (a, p, ", ".join(
        "the %s state's %.4f" % (b, dr.complex_correlation(scan.complex_x(grids[a]),
                                                     scan.complex_x(grids[b])))
        for b in names[i + 1:]) or "-"))
