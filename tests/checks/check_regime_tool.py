#!/usr/bin/python3
"""tools/regime.py report on planted sweeps (no LAMMPS run): a network of
inclined bonds with overlaps 1e-7 and 3e-7 m in alternate rows (mean 2e-7,
row means 1e-7 and 3e-7 m) and per-row front velocities v = c h^b with b
planted per run (1/6 at A = 1e-4 D, 0.01 at A = 0.01 D); a run whose rows
have no samples in their lower half gives b from the upper half only, one
whose front runs backwards in most rows has none; rows whose front did
not pass the fit window (passed 0, a slow partial fit) are left out. The
report's b equal the planted ones to 1e-9, A D / overlap is A D / 2e-7,
the rows without a front are counted.

usage: check_regime_tool.py TOOLS_DIR"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

tools = sys.argv[1]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(tools)), "python"))
from granwave import analysis  # noqa: E402

D, nrows, nx = 1e-3, 21, 10
h = analysis.depth(nrows, D)
planted = {("0.0001", "energy"): 1 / 6, ("0.01", "energy"): 0.01, ("0.01", "displacement"): 0.02,
           ("0.001", "energy"): 0.05}
STALLED = range(3, 7)      # A = 0.001 D: these rows' front stalled in the window

with tempfile.TemporaryDirectory() as tmp:
    ids, ys, bonds = [], [], []
    for r in range(nrows):
        for c in range(nx):
            ids.append(r * nx + c + 1)
            ys.append(r * analysis.ROW * D)
    with open(os.path.join(tmp, "network.dump"), "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y diameter\n" % len(ids))
        for i, y in zip(ids, ys):
            f.write("%d %.9g %.12g %g\n" % (i, ((i - 1) % nx) * D, y, D))
    with open(os.path.join(tmp, "network"), "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "0 1\n0 1\n-0.5 0.5\nITEM: ENTRIES c_b[1] c_b[2] c_b[3] c_b[4] c_b[5]\n"
                % (2 * (nrows - 1) * nx))
        for r in range(nrows - 1):
            for c in range(nx):
                i, j = r * nx + c + 1, (r + 1) * nx + c + 1
                overlap = 1e-7 if r % 2 == 0 else 3e-7
                f.write("%d %d %g 1e-4 60\n%d %d 0 0 0\n" % (i, j, overlap, i, j))
    for (amp, front), b in planted.items():
        v = 30 * np.where(h > 0, h, 1) ** b
        samples = np.full(nrows, 50)
        passed = np.ones(nrows, int)
        if front == "displacement":
            samples[:nrows // 2 - 1] = 0          # fewer than half the rows without: still fitted
            v[:nrows // 2 - 1] = 0
            passed[:nrows // 2 - 1] = 0
        if amp == "0.001":
            # a slow fit of part of the window (in.pulse stopped at tmax)
            v[list(STALLED)] = 0.276
            passed[list(STALLED)] = 0
        with open(os.path.join(tmp, "A%s_%s.speed" % (amp, front)), "w") as f:
            f.write("# row v(m/s) v_error(m/s) samples passed\n")
            for r in range(nrows):
                f.write("%d %.17g 0.01 %d %d\n" % (r, v[r], samples[r], passed[r]))
    with open(os.path.join(tmp, "A1e-06_energy.speed"), "w") as f:
        f.write("# row v(m/s) v_error(m/s) samples passed\n")
        for r in range(nrows):
            f.write("%d %g 0.01 40 1\n" % (r, -5.0 if r % 4 else 5.0))
    out = subprocess.run([sys.executable, os.path.join(tools, "regime.py"), "report", tmp,
                          "--json", os.path.join(tmp, "r.json"), "--figure",
                          os.path.join(tmp, "r.png")], capture_output=True, text=True,
                         check=True).stdout
    print(out)
    res = list(json.load(open(os.path.join(tmp, "r.json"))).values())[0]
    assert os.path.getsize(os.path.join(tmp, "r.png")) > 0
o = res["overlap"]
assert abs(o["mean"] - 2e-7) < 1e-20 and abs(o["row_min"] - 1e-7) < 1e-20 \
    and abs(o["row_max"] - 3e-7) < 1e-20, o
runs = {("%g" % r["A"], r["front"]): r for r in res["runs"]}
for (amp, front), b in planted.items():
    r = runs[("%g" % float(amp), front)]
    assert abs(r["b"] - b) < 1e-9, r
    assert abs(r["ratio"] - float(amp) * D / 2e-7) < 1e-9 * r["ratio"], r
    assert r["rows_without_front"] == (nrows // 2 - 1 if front == "displacement" else
                                       len(STALLED) if amp == "0.001" else 0), r
bad = runs[("1e-06", "energy")]
assert bad["b"] is None and bad["rows_without_front"] == 15, bad
print("PASS")
