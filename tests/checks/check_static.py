#!/usr/bin/python3
"""inputs/in.static on settled 16 x 8 packings (mono and poly, in.packing +
in.equilibrate): its minimisation brings the largest force component from
the settled state's to below its ftol (1e-13 N); left to itself for 2000
steps (tests/decks/static_rest.lmp), the static state's most energetic
bead carries 1e-6 of the settled state's largest kinetic energy or less,
and no more than 1e-24 J (a 1e-6 D pulse brings ~1e-15 J per bead); the
same bounds with in.static and the rest run on 2 ranks; stopped by
-var maxiter 10, it says 10 iterations (not the restart's step count) and
warns.

usage: check_static.py INPUTS_DIR   (GRANWAVE_LMP, GRANWAVE_MPIRUN)"""
import os
import re
import sys
import tempfile

import deckcheck as dc

inputs = sys.argv[1]


def largest_ke(tmp, restart, np_=1):
    log = dc.run("static_rest.lmp", tmp, np_, inputs=inputs, **{"in": restart})
    return float(re.findall(r"^rest: largest kinetic energy (\S+) J", log, re.M)[-1])


for disperse in ("mono", "poly"):
    with tempfile.TemporaryDirectory() as tmp:
        dc.settle(tmp, inputs, NX=16, NY=8, disperse=disperse)
        states = {}
        for np_ in (1, 2):
            log = dc.run(os.path.join(inputs, "in.static"), tmp, np_, inputs=inputs,
                         out="static%d.restart" % np_, **{"in": "equilibrated.restart"})
            m = re.findall(r"^static: largest force component (\S+) N \(before: (\S+) N\)", log,
                           re.M)[-1]
            after, before = float(m[0]), float(m[1])
            assert after <= 1e-13 < before, (after, before)
            states[np_] = (after, before)
        # stopped by maxiter: its iterations counted from the restart's step on
        log = dc.run(os.path.join(inputs, "in.static"), tmp, 1, inputs=inputs, maxiter=10,
                     out="short.restart", **{"in": "equilibrated.restart"})
        assert re.search(r"^static: .* after 10 iterations$", log, re.M), log[-2000:]
        assert "WARNING: in.static: the largest force" in log
        settled, static = largest_ke(tmp, "equilibrated.restart"), largest_ke(tmp, "static1.restart")
        static2 = largest_ke(tmp, "static2.restart", 2)
        print("%s: largest force %.3g -> %.3g N; after 2000 steps the most energetic bead: settled "
              "%.3g J, static %.3g J (np 2: %.3g J)" % (disperse, states[1][1], states[1][0],
                                                       settled, static, static2))
        assert static <= 1e-6 * settled and static < 1e-24, (settled, static)
        assert static2 < 1e-24
print("PASS")
