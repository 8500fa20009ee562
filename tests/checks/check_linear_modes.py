#!/usr/bin/python3
"""compute linear/modes on a chain (tests/decks/linear_modes.lmp, 40 beads
of 1 mm, overlap 1e-6 m, ends held): the four lowest modes, and the four
nearest the middle between modes 20 and 21, have the analytic frequencies
f_j = sqrt(k/m) sin(j pi / (2 L)) / pi, k = 1.5 Y sqrt(R/2) sqrt(d),
L = 39, to 1e-9, and the participation ratio of a sine over the 38 free
beads, 2 L / (3 (L - 1)); serial and on 2 ranks. With the beads free
across the chain (-var yfree 1) the compressed chain is unstable: the
lowest four are transverse with w^2 = -(4 f / (r m)) sin^2(j pi / (2 L)),
f the contact force, r the bead spacing, j = 4 ... 1, reported as negative
frequencies -sqrt(-w^2) / (2 pi) to 1e-9, with a WARNING. With a bead
without bonds beside the chain (-var loner 1) the lowest mode is its zero
mode, reported as 0 Hz with a WARNING that names it a zero mode, not an
instability; the next three the chain's. FREQ exactly at mode 3, exactly
at mode 37 (where the band's top modes crowd) and 1e160 (w^2 overflows)
give the nearest four in w^2 (1-4; 35-38; the four highest). With the
constraints changed between two run 0 at the same step (-var restate 1)
the second solve is the transverse one, not the first repeated.

usage: check_linear_modes.py   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import math
import re
import tempfile

import deckcheck as dc

D, Y, L = 1e-3, 8.2e7, 39
R, d = D / 2, D - 0.999 * D
m = 2500 * math.pi / 6 * D ** 3
g = Y * math.sqrt(R / 2)
k = 1.5 * g * math.sqrt(d)
f_contact = g * d ** 1.5


def f(j):
    return 2 * math.sqrt(k / m) * math.sin(j * math.pi / (2 * L)) / (2 * math.pi)


def f_transverse(j):
    """-sqrt(-w^2) / (2 pi) of the compressed chain's transverse mode j"""
    return -2 * math.sqrt(f_contact / (0.999 * D * m)) * math.sin(j * math.pi / (2 * L)) / (2 * math.pi)


mid = math.sqrt(0.5 * (f(20) ** 2 + f(21) ** 2))
top = [f(j) for j in range(35, 39)]
# (freq, yfree, loner, restate, the modes of each run 0)
cases = [(0, 0, 0, 0, [[f(j) for j in range(1, 5)]]),
         (mid, 0, 0, 0, [[f(j) for j in range(19, 23)]]),
         # exactly at a mode: it and the three nearest in w^2
         (f(3), 0, 0, 0, [[f(j) for j in range(1, 5)]]),
         # at the top of the band, where the modes crowd
         (f(37), 0, 0, 0, [top]),
         # far beyond the spectrum (w^2 overflows): the four highest
         (1e160, 0, 0, 0, [top]),
         (0, 1, 0, 0, [[f_transverse(j) for j in (4, 3, 2, 1)]]),
         (0, 0, 1, 0, [[0.0] + [f(j) for j in range(1, 4)]]),
         # a second run 0 at the same step after the constraints changed
         (0, 0, 0, 1, [[f(j) for j in range(1, 5)], [f_transverse(j) for j in (4, 3, 2, 1)]])]
ROW = re.compile(r"^\s*Step\s+c_modes.*\n(?:(?:Compute linear/modes|WARNING).*\n)*\s*0\s+(.*)$", re.M)
with tempfile.TemporaryDirectory() as tmp:
    for freq, yfree, loner, restate, wants in cases:
        for np_ in (1, 2):
            log = dc.run("linear_modes.lmp", tmp, np_, freq="%.17g" % freq, yfree=yfree,
                         loner=loner, restate=restate)
            rows = ROW.findall(log)
            assert len(rows) == len(wants), log[-2000:]
            for run, (row, want) in enumerate(zip(rows, wants)):
                values = [float(v) for v in row.split()]
                got, pr = values[:4], values[4:]
                print("near %.6g Hz, yfree %d, loner %d, run %d, np %d: %s (analytic %s), "
                      "participation %s" % (freq, yfree, loner, run, np_,
                                            ["%.10g" % v for v in got],
                                            ["%.10g" % v for v in want], pr))
                for a, b in zip(got, want):
                    assert abs(a - b) <= 1e-9 * abs(b), (a, b)
                # the participation of a sine over the 38 free beads; with the
                # loner 39 beads move: its zero mode has 1/39, a sine 38/39 of it
                sine = 2 * L / (3 * (L - 1)) * (38 / 39 if loner else 1)
                for p, q in zip(pr, (1 / 39 if loner else sine, sine)):
                    assert abs(p - q) < 1e-9, (p, q)
            unstable = re.findall(r"WARNING: Compute linear/modes: (\d+) of the 4 modes have "
                                  r"w\^2 < 0", log)
            assert sum(map(int, unstable)) == (4 if yfree or restate else 0), log[-2000:]
            zero = re.search(r"WARNING: Compute linear/modes: (\d+) of the 4 modes are zero modes",
                             log)
            assert (int(zero.group(1)) if zero else 0) == loner, log[-2000:]
            # the solve states its checks; beyond the spectrum, that it took the top
            assert re.search(r"checked: residuals below 1e-09 .* orthonormal, and 4 eigenvalues in",
                             log), log[-2000:]
            assert ("is above every mode" in log) == (freq > f(38)), log[-2000:]
print("PASS")
