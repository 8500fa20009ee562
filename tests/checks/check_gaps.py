#!/usr/bin/python3
"""tools/gaps.py on a synthetic packing with a planted slip line: a lattice of
48 x 24 beads (diameters 1 mm, rows touching), every bead right of a line at
60 degrees from the bottom-right corner shifted right by a gap that grows
with the height; gaps.py must find the gap, its row and its x, and stop with
an ERROR on a dump that is not rows of NX.
usage: check_gaps.py TOOLS_DIR"""
import os
import subprocess
import sys
import tempfile

import numpy as np

NX, NY, D = 48, 24, 1e-3
r, c = np.mgrid[0:NY, 0:NX]
x = (c + 0.5 * (r % 2)) * D
y = r * np.sqrt(3) / 2 * D
# the line: x_line(row) = (NX - 1) D - row * (D / 2), column index of the
# first bead right of it
first = NX - 1 - (r[:, 0] + 1) // 2
gap = 1e-6 * (1 + r[:, 0])          # 1 um in row 0 ... 24 um in row 23
right = c >= first[:, None]
x = x + right * gap[:, None]


def run(tmp, ids, xs, ys, *args):
    path = os.path.join(tmp, "p.dump")
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "0 1\n0 1\n0 1\nITEM: ATOMS id x y\n" % len(ids))
        for i, a, b in zip(ids, xs, ys):
            f.write("%d %.12g %.12g\n" % (i, a, b))
    return subprocess.run([sys.executable, os.path.join(sys.argv[1], "gaps.py"), "--every", "1",
                           "--nx", str(NX), *args, path], capture_output=True, text=True)


with tempfile.TemporaryDirectory() as tmp:
    ids = np.arange(1, NX * NY + 1)
    # shuffled ids: rows must come from positions, not from the order
    perm = np.random.default_rng(3).permutation(NX * NY)
    p = run(tmp, ids, x.ravel()[perm], y.ravel()[perm])
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    for row in range(NY):
        fields = lines[row].split()
        found_gap, found_x = float(fields[4]), float(fields[9])
        assert abs(found_gap - gap[row]) < 1e-10, (row, found_gap, gap[row])
        j = first[row] - 1          # the bead left of the gap
        assert abs(found_x - x[row, j]) < 1e-8, (row, found_x, x[row, j])
    last = lines[-1].split()
    assert last[0] == "largest" and int(last[5]) == NY - 1, lines[-1]
    assert abs(float(last[1]) - gap[-1]) < 1e-10, lines[-1]
    bad = run(tmp, ids[:-1], x.ravel()[:-1], y.ravel()[:-1])
    assert bad.returncode != 0 and "ERROR: 1151 beads are not rows of 48" in bad.stderr, bad.stderr
    # another box's row length that divides the count: rows would mix
    bad = run(tmp, ids, x.ravel(), y.ravel(), "--nx", "24")
    assert bad.returncode != 0 and "not rows of 24: rows overlap in y" in bad.stderr, bad.stderr
print("gaps: planted slip line found in all %d rows" % NY)
