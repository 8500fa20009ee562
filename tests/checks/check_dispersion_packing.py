#!/usr/bin/python3
"""tools/dispersion.py --bonds (a packing between walls) on planted waves
(no LAMMPS run): a 24 x 16 triangular packing whose x displacements are
sums of sin(q (x - x_wall)) cos(w_L(q) t + phase) and y displacements the
same with w_T(q), q = n pi / L, with the branches of a lattice of bond
stiffnesses 300 N/m horizontal and 1000 N/m inclined (planted in the bonds
file as force and overlap: 1.5 f / d), plus a floppy drift (a straight
line in time) that the tool removes. Two bands: both measure every
branch to 2e-3 (median) and the sound speeds over q a 0.1-0.4 to 2e-3,
with the planted stiffnesses.

usage: check_dispersion_packing.py TOOLS_DIR"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

tools = sys.argv[1]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(tools)), "python"))
from granwave import dispersion  # noqa: E402

rng = np.random.default_rng(99)
D, rho, nx, ny, dt, every, nframes = 1e-3, 2500.0, 24, 16, 1e-6, 20, 1024
m = rho * np.pi / 6 * D ** 3
k = np.array([300.0, 1000.0, 1000.0])
row, col = np.divmod(np.arange(nx * ny), nx)
x = (col + 0.5 * (row % 2)) * D
y = row * np.sqrt(3) / 2 * D
length = x.max() - x.min()
t = np.arange(nframes) * every * dt
ux = np.zeros((nframes, nx * ny))
uy = np.zeros((nframes, nx * ny))
for n in range(1, nx):
    q = n * np.pi / length
    wl, wt = dispersion.branches(np.array([q, 0.0]), D, k, 0.0, m)
    s = np.sin(q * (x - x.min()))
    ux += 1e-10 / n * np.outer(np.cos(wl * t + rng.uniform(0, 2 * np.pi)), s)
    uy += 1e-10 / n * np.outer(np.cos(wt * t + rng.uniform(0, 2 * np.pi)), s)
ux += np.outer(t, rng.normal(size=nx * ny)) * 1e-9      # floppy drift
ids = np.arange(1, nx * ny + 1)

with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(tmp, "d.dump"), "w") as f:
        for j in range(nframes):
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                    "0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y c_disp[1] c_disp[2]\n"
                    % (j * every, nx * ny))
            f.write("\n".join("%d %.10g %.10g %.10g %.10g" % (i, x[i - 1] + ux[j, i - 1],
                                                              y[i - 1] + uy[j, i - 1],
                                                              ux[j, i - 1], uy[j, i - 1])
                              for i in ids) + "\n")
    bonds = []
    for i in range(nx * ny):
        r, c = divmod(i, nx)
        if c + 1 < nx:
            bonds.append((i + 1, i + 2, 0.0))
        if r + 1 < ny:
            for dc, angle in (((0, 60.0), (-1, 120.0)) if r % 2 == 0 else ((1, 60.0), (0, 120.0))):
                if 0 <= c + dc < nx:
                    bonds.append((i + 1, (r + 1) * nx + c + dc + 1, angle))
    with open(os.path.join(tmp, "d.bonds"), "w") as f:
        f.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "0 1\n0 1\n-0.5 0.5\nITEM: ENTRIES c_b[1] c_b[2] c_b[3] c_b[4] c_b[5]\n"
                % len(bonds))
        for i, j, angle in bonds:
            kk = k[0] if angle == 0 else k[1]
            f.write("%d %d 2e-7 %.12g %g\n" % (i, j, kk * 2e-7 / 1.5, angle))
    out = subprocess.run([sys.executable, os.path.join(tools, "dispersion.py"),
                          os.path.join(tmp, "d.dump"), "--bonds", os.path.join(tmp, "d.bonds"),
                          "--bands", "2", "--json", os.path.join(tmp, "d.json")],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    table = json.load(open(os.path.join(tmp, "d.json")))
assert len(table) == 2
for band in table:
    assert np.allclose(band["k"], k, rtol=1e-9), band["k"]
    assert band["median_dev_L"] < 2e-3 and band["median_dev_T"] < 2e-3, band
    for c in ("c_L", "c_T"):
        assert abs(band[c] / band[c + "_analytic"] - 1) < 2e-3, (c, band[c], band[c + "_analytic"])
print("PASS")
