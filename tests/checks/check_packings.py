#!/usr/bin/python3
"""Every construction of inputs/in.packing (sites, spaced, deposit) builds a
16 x 8 polydisperse packing, settles (deposit: poured with stock contacts
first) and freezes the full triangular lattice's bonds, serial and on 2
ranks, with the same packing to round-off.
usage: check_packings.py INPUTS_DIR"""
import os
import re
import sys
import tempfile

import deckcheck

inputs = os.path.abspath(sys.argv[1])
NX, NY = 16, 8
BONDS = NY * (NX - 1) + 2 * (NY - 1) * NX - (NY - 1)     # every lattice neighbour


def lmp(deck, cwd, np_, **variables):
    return deckcheck.run(deck, cwd, np_, inputs=inputs, **variables)


def build(construction, cwd, np_):
    log = lmp(os.path.join(inputs, "in.packing"), cwd, np_, NX=NX, NY=NY, disperse="poly",
              construction=construction, out="p.pack")
    spacing = float(re.search(r"^packing: .*\(spacing (\S+) D\)", log, re.M).group(1))
    source = "p.pack"
    if construction == "deposit":
        log = lmp(os.path.join(inputs, "in.equilibrate"), cwd, np_, engine="stock", keatom=1e-14,
                  **{"in": source, "out": "p.pour"})
        assert "settled:" in log, construction + ": the pour did not settle"
        source = "p.pour"
    log = lmp(os.path.join(inputs, "in.equilibrate"), cwd, np_, engine="granwave",
              **{"in": source, "out": "p.eq"})
    bonds = int(re.search(r"froze (\d+) bonds", log).group(1))
    settled = re.search(r"^settled: .* (\S+) s in all", log, re.M)
    assert settled, construction + " did not settle"
    lmp(os.path.join(deckcheck.DECKS, "restart_dump.lmp"), cwd, 1,
        **{"in": "p.eq", "out": "p.dump"})
    return spacing, bonds, float(settled.group(1)), deckcheck.read_dump(
        os.path.join(cwd, "p.dump"))[1]


for c, spacing in (("sites", 1.0), ("spaced", 1.0024937810560446),
                   ("deposit", 1.0049875621120890)):
    with tempfile.TemporaryDirectory() as d1, tempfile.TemporaryDirectory() as d2:
        s1, b1, t1, x1 = build(c, d1, 1)
        s2, b2, t2, x2 = build(c, d2, 2)
    diff = deckcheck.scaled_diff(x2, x1)
    print("%-8s spacing %.6f D, %d bonds (lattice %d), settled after %g s (np 2: %g s), "
          "np 2 vs serial %.2g" % (c, s1, b1, BONDS, t1, t2, diff))
    assert abs(s1 - spacing) < 1e-12 and s1 == s2
    assert b1 == b2 == BONDS, "%s froze %d / %d bonds, not the lattice's %d" % (c, b1, b2, BONDS)
    assert t1 == t2 and diff < 1e-9, c + ": np 2 differs from serial"
print("PASS")
