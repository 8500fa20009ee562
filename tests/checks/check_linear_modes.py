#!/usr/bin/python3
"""compute linear/modes on a chain (tests/decks/linear_modes.lmp, 40 beads
of 1 mm, overlap 1e-6 m, ends held): the four lowest modes, and the four
nearest the middle between modes 20 and 21, have the analytic frequencies
f_j = sqrt(k/m) sin(j pi / (2 L)) / pi, k = 1.5 Y sqrt(R/2) sqrt(d),
L = 39, to 1e-9, and the participation ratio of a sine over the 38 free
beads, 2 L / (3 (L - 1)); serial and on 2 ranks.

usage: check_linear_modes.py   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import math
import re
import tempfile

import deckcheck as dc

D, Y, L = 1e-3, 8.2e7, 39
R, d = D / 2, D - 0.999 * D
m = 2500 * math.pi / 6 * D ** 3
k = 1.5 * Y * math.sqrt(R / 2) * math.sqrt(d)


def f(j):
    return 2 * math.sqrt(k / m) * math.sin(j * math.pi / (2 * L)) / (2 * math.pi)


mid = math.sqrt(0.5 * (f(20) ** 2 + f(21) ** 2))
with tempfile.TemporaryDirectory() as tmp:
    for freq, first in ((0, 1), (mid, 19)):
        for np_ in (1, 2):
            log = dc.run("linear_modes.lmp", tmp, np_, freq="%.17g" % freq)
            row = re.search(r"^\s*Step\s+c_modes.*\n(?:Compute linear/modes.*\n)?\s*0\s+(.*)$", log,
                            re.M)
            assert row, log[-2000:]
            values = [float(v) for v in row.group(1).split()]
            got, pr = values[:4], values[4:]
            want = [f(first + j) for j in range(4)]
            print("near %.6g Hz, np %d: %s (analytic %s), participation %s"
                  % (freq, np_, ["%.10g" % v for v in got], ["%.10g" % v for v in want], pr))
            for a, b in zip(got, want):
                assert abs(a - b) < 1e-9 * b, (a, b)
            for p in pr:
                assert abs(p - 2 * L / (3 * (L - 1))) < 1e-9, p
print("PASS")
