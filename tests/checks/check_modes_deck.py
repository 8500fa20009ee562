#!/usr/bin/python3
"""inputs/in.modes as shipped, on a settled 16 x 8 packing (mono and poly,
in.packing + in.equilibrate): each of its two dumps has the 2 N shape
columns of its N modes (not the 2 that a wildcard c_ID[*] would give);
the shapes are M-orthonormal (phi_i^T M phi_j = delta_ij to 1e-7, the dump's 9 digits); every
component that in.engine holds (the bottom row's y, the walls' x, of which
the left wall's is the drive's) is 0 in every mode; frequencies ascend and
match on 2 ranks to 1e-9; tools/modes.py reads both outputs.

usage: check_modes_deck.py INPUTS_DIR TOOLS_DIR   (GRANWAVE_LMP, GRANWAVE_MPIRUN)"""
import os
import subprocess
import sys
import tempfile

import numpy as np

import deckcheck as dc

inputs, tools = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(tools)), "python"))
from granwave import modes  # noqa: E402

NMODES, D, RHO = 6, 1e-3, 2500.0
for disperse in ("mono", "poly"):
    with tempfile.TemporaryDirectory() as tmp:
        dc.settle(tmp, inputs, NX=16, NY=8, disperse=disperse)
        tables = {}
        for np_ in (1, 2):
            out = "modes%d" % np_
            dc.run(os.path.join(inputs, "in.modes"), tmp, np_, inputs=inputs, nmodes=NMODES,
                   out=out, **{"in": "equilibrated.restart"})
            for which in ("near", "lowest"):
                prefix = os.path.join(tmp, "%s.%s" % (out, which))
                freq, _ = modes.read_table(prefix + ".txt")
                _, c = dc.granwave_io.read_dump(prefix + ".dump")
                phi = modes.shapes(c, len(freq))
                mass = RHO * np.pi / 6 * c["diameter"] ** 3
                gram = np.einsum("icb,b,jcb->ij", phi, mass, phi)
                err = np.abs(gram - np.eye(NMODES)).max()
                x, y = c["x"], c["y"]
                bottom = y < y.min() + 0.1 * D
                wall = (x < x.min() + 0.6 * D) | (x > x.max() - 0.6 * D)
                held = np.abs(phi[:, 1, bottom]).max() + np.abs(phi[:, 0, wall]).max()
                print("%s np %d %s: %s Hz, |Gram - 1| %.2e, held components %.1e"
                      % (disperse, np_, which, np.round(freq, 3), err, held))
                assert err < 1e-7 and held == 0.0 and np.all(np.diff(freq) > 0)
                tables[np_, which] = freq
                if np_ == 1:
                    subprocess.run([sys.executable, os.path.join(tools, "modes.py"), prefix],
                                   check=True, capture_output=True)
        for which in ("near", "lowest"):
            assert np.allclose(tables[1, which], tables[2, which], rtol=1e-9, atol=0), which
print("PASS")
