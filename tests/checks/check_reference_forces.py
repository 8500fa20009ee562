#!/usr/bin/python3
"""pair hertz/lattice's forces as data, as upstream's force-style tests keep
theirs: on the test scene (tests/decks/hertz_lattice_forces.lmp: the 10 x 8
perturbed polydisperse lattice of tests/data/hertz_lattice.data with its
random velocities, so the dashpots act; gravity off), the per-atom fx, fy
and pair energy at the first step equal tests/data/hertz_lattice_forces.txt
to 1e-12 of the largest of each column, serial and on 2 ranks. A change of
the force law shows as a failure listing the atoms that moved; after an
intended change, --record writes the reference anew (and the diff of that
file is the change, for review).

usage: check_reference_forces.py [--record]   (GRANWAVE_LMP, GRANWAVE_MPIRUN as deckcheck)"""
import os
import sys
import tempfile

import numpy as np

import deckcheck as dc

REFERENCE = os.path.join(dc.ROOT, "tests", "data", "hertz_lattice_forces.txt")
COLUMNS = ("fx", "fy", "c_pe")


def forces(tmp, np_):
    out = os.path.join(tmp, "forces%d.dump" % np_)
    dc.run("hertz_lattice_forces.lmp", tmp, np_, decks=dc.DECKS, out=out)
    _, d = dc.granwave_io.read_dump(out)
    return d["id"].astype(int), np.column_stack([d[c] for c in COLUMNS])


with tempfile.TemporaryDirectory() as tmp:
    runs = {np_: forces(tmp, np_) for np_ in (1, 2)}
ids, serial = runs[1]
if "--record" in sys.argv[1:]:
    with open(REFERENCE, "w") as f:
        f.write("# id fx fy pe: pair hertz/lattice on tests/decks/hertz_lattice_forces.lmp "
                "(tests/checks/check_reference_forces.py --record)\n")
        for i, row in zip(ids, serial):
            f.write("%d %s\n" % (i, " ".join("%.17g" % v for v in row)))
    print("recorded %s (%d atoms)" % (REFERENCE, len(ids)))
    sys.exit(0)
ref = np.loadtxt(REFERENCE)
assert (ref[:, 0].astype(int) == ids).all(), "other atoms than the reference's"
scale = np.abs(ref[:, 1:]).max(axis=0)
for np_, (_, got) in runs.items():
    rel = np.abs(got - ref[:, 1:]) / scale
    bad = np.nonzero(rel.max(axis=1) > 1e-12)[0]
    print("np %d: %d atoms, largest difference from the reference %.2g of each column's "
          "largest (fx, fy, pe: %s)" % (np_, len(ids), rel.max(),
                                        ", ".join("%.2g" % v for v in rel.max(axis=0))))
    assert not len(bad), "forces changed at atoms %s: %s" % (
        ids[bad][:10].tolist(), [(got[k].tolist(), ref[k, 1:].tolist()) for k in bad[:3]])
print("PASS")
