#!/usr/bin/python3
"""tools/linear_compare.py on planted maps (no LAMMPS run): a lock-in map
that is the linear one times 0.5 e^{0.3 i} has correlation 1, phase 0.3 and
largest difference |0.5 e^{0.3 i} - 1|; adding a map orthogonal to the
linear one, of the same norm times 0.75, gives correlation 1/sqrt(1 + 0.75^2)
= 0.8; held beads (linear amplitude 0) are left out.

usage: check_linear_compare.py TOOLS_DIR"""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

tools = sys.argv[1]
rng = np.random.default_rng(4711)
n = 200
lin = {c: rng.uniform(0.5, 2.0, n) * np.exp(1j * rng.uniform(-3, 3, n)) for c in "xy"}
held = np.arange(n) % 10 == 0
factor = 0.5 * np.exp(0.3j)


def orthogonal(v):
    z = rng.normal(size=n) + 1j * rng.normal(size=n)
    z[held] = 0
    w = np.where(held, 0, v)
    z -= np.vdot(w, z) / np.vdot(w, w) * w
    return z * np.linalg.norm(w) / np.linalg.norm(z)


def write(path, lock):
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                "0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y f_lock[1] f_lock[2] f_lock[3] f_lock[4] "
                "c_lin[1] c_lin[2] c_lin[3] c_lin[4]\n" % n)
        for i in range(n):
            row = [i + 1, 0.001 * i, 0.0]
            for part in (lock, lin):
                for c in "xy":
                    v = 0 if (held[i] and part is lin) else part[c][i]
                    row += [abs(v), np.angle(v)]
            f.write(" ".join("%.17g" % v for v in row) + "\n")


with tempfile.TemporaryDirectory() as tmp:
    write(tmp + "/scaled.dump", {c: factor * lin[c] for c in "xy"})
    write(tmp + "/noisy.dump", {c: lin[c] + 0.75 * orthogonal(lin[c]) for c in "xy"})
    out = subprocess.run([sys.executable, os.path.join(tools, "linear_compare.py"),
                          tmp + "/scaled.dump", tmp + "/noisy.dump"], capture_output=True,
                         text=True, check=True).stdout
print(out)
found = re.findall(r"(\w+)\.dump (\w): correlation (\S+), phase (\S+) rad, largest difference "
                   r"(\S+), (\d+) beads", out)
assert len(found) == 4, out
for name, comp, corr, phase, diff, beads in found:
    assert int(beads) == n - held.sum(), beads
    if name == "scaled":
        assert abs(float(corr) - 1) < 1e-6 and abs(float(phase) - 0.3) < 1e-6, (corr, phase)
        assert abs(float(diff) - abs(factor - 1)) < 1e-3, diff
    else:
        assert abs(float(corr) - 0.8) < 1e-6, corr
print("PASS")
