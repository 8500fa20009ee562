#!/usr/bin/python3
"""inputs/in.dispersion + tools/dispersion.py against the triangular
lattice's analytic branches. The analytic function first: without the
geometric term the long-wavelength ratio c_L / c_T is sqrt 3 and the
continuum speeds sqrt(9/8) and sqrt(3/8) a sqrt(k/m); the M point has
sqrt(6 k/m) and sqrt(2 k/m), the K point sqrt(4.5 k/m) twice. Then the run
(24 x 24 beads, overlap 1e-6 m, undamped, random velocities of 1e-5 m/s,
20.48 ms): every measured frequency (both branches, q along x and y,
36 wave vectors) within 1e-4 of the analytic one; the M point resolves the
geometric term (f/a softens the transverse stiffness by 1.1e-4: the
measurement is 10 times closer to the branch with it than to the one
without); the ratio of the sound speeds at the smallest q within 2e-3 of
sqrt 3; on 2 ranks the same frequencies to 1e-8. Then the scene of a
gravity packing (32 x 16 mono, in.packing, in.equilibrate, in.static, then
in.dispersion -var scene packing): its bonds file lists the packing's
bonds, and the branches along x follow those of its measured stiffnesses
per bond direction (median deviation below 0.3; 0.14 and 0.13 measured).

usage: check_dispersion.py INPUTS_DIR TOOLS_DIR   (GRANWAVE_LMP, GRANWAVE_MPIRUN)"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

import deckcheck as dc

inputs, tools = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(tools)), "python"))
from granwave import dispersion  # noqa: E402

a, k, m = 1e-3, 2000.0, 1.3e-6
w0 = np.sqrt(k / m)
x, y = np.array([1.0, 0.0]), np.array([0.0, 1.0])
small = 1e-4 / a
wl, wt = dispersion.branches(small * x, a, k, 0.0, m)
assert abs(wl / wt - np.sqrt(3)) < 1e-6 and abs(wl / small - np.sqrt(9 / 8) * a * w0) < 1e-6 * wl / small
assert abs(wt / small - np.sqrt(3 / 8) * a * w0) < 1e-6 * wt / small
wl, wt = dispersion.branches(2 * np.pi / (a * np.sqrt(3)) * y, a, k, 0.0, m)
assert abs(wl - np.sqrt(6) * w0) < 1e-9 * wl and abs(wt - np.sqrt(2) * w0) < 1e-9 * wt
wl, wt = dispersion.branches(4 * np.pi / (3 * a) * x, a, k, 0.0, m)
assert abs(wl - np.sqrt(4.5) * w0) < 1e-9 * wl and abs(wt - np.sqrt(4.5) * w0) < 1e-9 * wt
print("analytic: ratio sqrt 3, continuum speeds, M and K points: ok")

results = {}
with tempfile.TemporaryDirectory() as tmp:
    for np_ in (1, 2):
        dump = "dispersion%d.dump" % np_
        dc.run(os.path.join(inputs, "in.dispersion"), tmp, np_, inputs=inputs, out=dump)
        out = subprocess.run([sys.executable, os.path.join(tools, "dispersion.py"),
                              os.path.join(tmp, dump), "--json", os.path.join(tmp, "d.json")],
                             capture_output=True, text=True, check=True).stdout
        print("np %d:\n%s" % (np_, "\n".join(out.splitlines()[-3:])))
        results[np_] = json.load(open(os.path.join(tmp, "d.json")))
    # another bead diameter than the run's: an ERROR, not another lattice's branches
    bad = subprocess.run([sys.executable, os.path.join(tools, "dispersion.py"),
                          os.path.join(tmp, "dispersion1.dump"), "--D", "1"],
                         capture_output=True, text=True)
    assert bad.returncode == 1 and "is not the bead diameter --D 1 m" in bad.stderr, bad.stderr
    print("--D 1 on a 1 mm lattice:", bad.stderr.strip()[:100])
r = results[1]
s, geom = r["summary"], r["geometry"]
assert len(r["branches"]) == 36
assert s["worst_L"] < 1e-4 and s["worst_T"] < 1e-4, s
without = np.sqrt(6 * geom["k"] / geom["m"]) / (2 * np.pi)
assert abs(s["f_max"] - s["f_max_analytic"]) < 0.1 * abs(without - s["f_max_analytic"]), s
assert abs(s["ratio"] - np.sqrt(3)) < 2e-3, s
for b1, b2 in zip(r["branches"], results[2]["branches"]):
    for key in ("f_L", "f_T"):
        assert abs(b1[key] - b2[key]) < 1e-8 * b1[key], (b1, b2)
with tempfile.TemporaryDirectory() as tmp:
    dc.settle(tmp, inputs, ("in.packing", "in.equilibrate", "in.static"), NX=32, NY=16)
    dc.run(os.path.join(inputs, "in.dispersion"), tmp, 1, inputs=inputs, scene="packing",
           nsteps=8192, out="p.dump", **{"in": "static.restart"})
    bonds = dc.granwave_io.read_local(os.path.join(tmp, "p.dump.bonds"))
    assert len(bonds) == 16 * 31 + 15 * 63, len(bonds)
    out = subprocess.run([sys.executable, os.path.join(tools, "dispersion.py"),
                          os.path.join(tmp, "p.dump"), "--bonds", os.path.join(tmp, "p.dump.bonds"),
                          "--bands", "1", "--json", os.path.join(tmp, "p.json")],
                         capture_output=True, text=True, check=True).stdout
    print("gravity packing:", out.strip())
    band = json.load(open(os.path.join(tmp, "p.json")))[0]
assert band["median_dev_L"] < 0.3 and band["median_dev_T"] < 0.3, band
print("PASS")
