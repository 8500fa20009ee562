#!/usr/bin/python3
"""Writes tests/data/hertz_lattice.data: a perturbed, slightly polydisperse 10 x 8
triangular lattice of spheres (SI units, D ~ 1 mm, periodic in x) with random
velocities, plus one type-2 sphere above the surface falling onto it (it comes
within the bonding tolerance only after 100 steps of the test decks).
Deterministic (fixed seed), so serial and mpirun runs see the same atom IDs.

usage: make_hertz_lattice_data.py > tests/data/hertz_lattice.data"""
import math
import random

rng = random.Random(20260113)
a, ncol, nrow = 1.0e-3, 10, 8
diam0, dens = 1.002e-3, 2500.0
atoms = []
for k in range(nrow):
    for i in range(ncol):
        x = (i + 0.5 * (k % 2)) * a + rng.uniform(-5e-7, 5e-7)
        y = k * math.sqrt(3.0) / 2.0 * a + rng.uniform(-5e-7, 5e-7)
        d = diam0 * (1.0 + rng.uniform(-0.002, 0.002))
        v = (rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01))
        atoms.append((1, d, x, y, v))
top = atoms[-ncol + 3]
gap = 1.2e-4    # surface-to-surface; closes at 2 m/s in 60 us (120 steps of 5e-7 s)
atoms.append((2, diam0, top[2], top[3] + 0.5 * (top[1] + diam0) + gap, (0.0, -2.0)))

print("# hertz/lattice test lattice (tests/checks/make_hertz_lattice_data.py)\n")
print("%d atoms\n2 atom types\n" % len(atoms))
print("0 %.17g xlo xhi" % (ncol * a))
print("%.17g %.17g ylo yhi" % (-2 * a, (nrow + 2) * a))
print("-0.0005 0.0005 zlo zhi\n\nAtoms # sphere\n")
for n, (t, d, x, y, v) in enumerate(atoms, 1):
    print("%d %d %.17g %.17g %.17g %.17g 0" % (n, t, d, dens, x, y))
print("\nVelocities\n")
for n, (t, d, x, y, v) in enumerate(atoms, 1):
    print("%d %.17g %.17g 0 0 0 0" % (n, v[0], v[1]))
