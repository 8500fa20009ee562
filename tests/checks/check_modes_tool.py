#!/usr/bin/python3
"""tools/modes.py on planted modes (no LAMMPS run): a 24 x 16 triangular
packing, the x component of the left column held; four M-orthonormal modes
(frequencies -5, 50, 80, 120 Hz): two smooth ones, a random one and one on
three beads (weights 0.6, 0.2, 0.2 of it). A drive field u = 0.6 phi_1 +
0.8i phi_2 + phi_3, plus motion of the held components (which must not
count), written as fix lockin's accelerations a = -w^2 u: the shares are
0.18, 0.32, 0.5 and 0 for the random mode; the localised mode's core is
its one heaviest bead, at that bead; one unstable mode; the drive's one x
peak lies on the localised mode, whose weight within 2 beads is 1.

usage: check_modes_tool.py TOOLS_DIR"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

tools = sys.argv[1]
rng = np.random.default_rng(2718)
D, rho, freq = 1e-3, 2500.0, 100.0
nx, ny = 24, 16
row, col = np.divmod(np.arange(nx * ny), nx)
x = (col + 0.5 * (row % 2)) * D
y = row * D * np.sqrt(3) / 2
mass = rho * np.pi / 6 * D ** 3 * np.ones(nx * ny)
free = np.ones((2, nx * ny), bool)
free[0, col == 0] = False
spot = 8 * nx + 12                              # row 8, column 12: the peak
centre_of_spot = (x[spot] / D, y[spot] / D)


def m_dot(a, b):
    return np.sum(mass * a * b)


local = np.zeros((2, nx * ny))
for bead, w in ((spot, 0.6), (spot + 1, 0.2), (spot - 1, 0.2)):
    local[:, bead] = np.sqrt(w / (2 * mass[bead]))
raw = [np.array([np.sin(np.pi * (col + 1) / (nx + 1)) * np.sin(np.pi * (row + 1) / (ny + 1))] * 2),
       np.array([np.sin(2 * np.pi * (col + 1) / (nx + 1)), np.cos(np.pi * (row + 0.5) / ny)]),
       rng.normal(size=(2, nx * ny))]
basis = [local]
for v in raw:
    v = np.where(free, v, 0.0)
    for b in basis:
        v = v - m_dot(b, v) * b
    basis.append(v / np.sqrt(m_dot(v, v)))
phi = [basis[3], basis[1], basis[2], basis[0]]   # random, smooth, smooth, local
freqs = [-5.0, 50.0, 80.0, 120.0]
u = 0.6 * phi[1] + 0.8j * phi[2] + phi[3]
u = np.where(free, u, 100 * (1 + 1j))            # the held components move: not counted
a = -(2 * np.pi * freq) ** 2 * u

with tempfile.TemporaryDirectory() as tmp:
    with open(tmp + "/m.txt", "w") as f:
        f.write("# Time-averaged data for fix t\n# TimeStep Number-of-rows\n"
                "# Row c_m[1] c_m[2]\n0 4\n")
        for j, fr in enumerate(freqs):
            f.write("%d %.12g 0.5\n" % (j + 1, fr))
    head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n" \
           "0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y diameter " % (nx * ny)
    with open(tmp + "/m.dump", "w") as f:
        f.write(head + " ".join("c_m[%d]" % k for k in range(1, 9)) + "\n")
        for i in range(nx * ny):
            f.write(" ".join("%.17g" % v for v in
                             [i + 1, x[i], y[i], D] + [p[c, i] for p in phi for c in (0, 1)]) + "\n")
    with open(tmp + "/drive.dump", "w") as f:
        f.write(head + "f_l[1] f_l[2] f_l[3] f_l[4]\n")
        for i in range(nx * ny):
            f.write(" ".join("%.17g" % v for v in
                             [i + 1, x[i], y[i], D, abs(a[0, i]), np.angle(a[0, i]),
                              abs(a[1, i]), np.angle(a[1, i])]) + "\n")
    out = subprocess.run([sys.executable, os.path.join(tools, "modes.py"), tmp + "/m",
                          "--drive", tmp + "/drive.dump", "--peaks", str(nx), "--json",
                          tmp + "/m.json", "--figure", tmp + "/m.png"],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    modes = json.load(open(tmp + "/m.json"))
    assert os.path.getsize(tmp + "/m.png") > 0
share = [m["share"] for m in modes]
for got, want in zip(share, [0.0, 0.18, 0.32, 0.5]):
    assert abs(got - want) < 1e-9, share
assert [m["freq"] for m in modes] == freqs
loc = modes[3]
assert loc["core"] == 1 and loc["top"][0] == spot + 1, loc
assert np.allclose(loc["centre"], centre_of_spot, atol=1e-9), loc
assert "4 modes, 1 unstable (w^2 < 0)" in out, out
peaks = [line for line in out.splitlines() if line.startswith("  peak at")]
assert len(peaks) == 1 and "(row 8, column 12)" in peaks[0] and "mode 120.00 Hz" in peaks[0] \
    and " 1 of it within 2 beads" in peaks[0], peaks
print("PASS")
