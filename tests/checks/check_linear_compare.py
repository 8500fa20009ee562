#!/usr/bin/python3
"""tools/linear_compare.py on planted maps (no LAMMPS run): a lock-in map
that is the linear one times 0.5 e^{0.3 i} has correlation 1, phase 0.3 and
largest difference |0.5 e^{0.3 i} - 1|; adding a map orthogonal to the
linear one, of the same norm times 0.75, gives correlation 1/sqrt(1 + 0.75^2)
= 0.8; held beads (linear amplitude 0) are left out. With --bonds, three
local dumps of a chain's bonds where bond k opens and closes for k % 3 ==
1 and stays open for k % 3 == 2: the counts, and per bead its opening bonds
against a difference planted on those beads (the correlation of the
planted arrays). A dump with the old in.linear's c_lin columns (the
driven state's response) is refused with an ERROR.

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
                "f_lin0[1] f_lin0[2] f_lin0[3] f_lin0[4]\n" % n)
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
    # bonds (k, k + 1) of a chain; the difference planted as the opening bonds per bead
    nb = n - 1
    overlap = np.array([[1e-7 if k % 3 == 0 else (1e-7 if (k % 3 == 1 and s != 1) else -1e-7)
                         for k in range(nb)] for s in range(3)])
    opening = np.zeros(n)
    for k in range(nb):
        if k % 3 == 1:
            opening[k] += 1
            opening[k + 1] += 1
    for s, ov in enumerate(overlap):
        with open(tmp + "/c.bonds.%d" % s, "w") as f:
            f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ENTRIES\n%d\nITEM: BOX BOUNDS ff ff pp\n"
                    "0 1\n0 1\n-0.5 0.5\nITEM: ENTRIES c_bonds[1] c_bonds[2] c_bonds[3]\n"
                    % (s, nb))
            for k in range(nb):
                f.write("%d %d %.17g\n" % (k + 1, k + 2, ov[k]))
    planted = {c: lin[c] + np.where(held, 0, 0.3 * opening) for c in "xy"}
    write(tmp + "/c.dump", planted)
    with open(tmp + "/c.dump") as f:
        text = f.read().replace("ITEM: ATOMS id x y ", "ITEM: ATOMS id x y diameter ")
    rows = text.split("\n")
    start = [i for i, r in enumerate(rows) if r.startswith("ITEM: ATOMS")][0]
    for i in range(start + 1, len(rows)):
        if rows[i]:
            parts = rows[i].split()
            rows[i] = " ".join(parts[:3] + ["0.001"] + parts[3:])
    with open(tmp + "/c.dump", "w") as f:
        f.write("\n".join(rows))
    bonds_out = subprocess.run([sys.executable, os.path.join(tools, "linear_compare.py"),
                                tmp + "/c.dump", "--bonds", tmp + "/c.bonds.*",
                                "--figure", tmp + "/c.png"], capture_output=True, text=True,
                               check=True).stdout
    figure_made = os.path.getsize(tmp + "/c.png") > 1000
    # a dump of the old in.linear (c_lin: the driven state's response at
    # its last step) is refused, not compared
    with open(tmp + "/scaled.dump") as f:
        old = f.read().replace("f_lin0[", "c_lin[")
    with open(tmp + "/old.dump", "w") as f:
        f.write(old)
    refused = subprocess.run([sys.executable, os.path.join(tools, "linear_compare.py"),
                              tmp + "/old.dump"], capture_output=True, text=True)
    assert refused.returncode != 0 and "ERROR:" in refused.stderr and "f_lin0" in refused.stderr, \
        (refused.returncode, refused.stderr)
print(out)
print(bonds_out)
m = re.search(r"over 3 dumps: (\d+) stay closed, (\d+) open and close, (\d+) stay open; per bead, "
              r"difference against opening bonds: correlation (\S+)", bonds_out)
assert m, bonds_out
third = [len(range(r, nb, 3)) for r in range(3)]
assert [int(v) for v in m.groups()[:3]] == third, (m.groups(), third)
# held beads (every tenth) have no difference: the planted correlation
expected = np.corrcoef(np.where(held, 0.0, np.sqrt(2) * 0.3 * opening), opening)[0, 1]
assert abs(float(m.group(4)) - expected) < 1e-3, (m.group(4), expected)
assert figure_made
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
