#!/usr/bin/python3
"""inputs/in.pulse says whether its front reached the far wall: on a
settled 32 x 8 packing, a pulse run to the arrival check prints "front
reached the far wall" and every row's .speed entry has passed 1 (the
front went through the 20-80 % fit window); the same pulse stopped at
tmax = 2e-4 s, when the front is about a third of the way, prints a
WARNING instead, never the arrival line, and marks the rows whose front
did not pass 80 % of the width with passed 0; tools/report's depth
profile (analysis.depth_profile) then refuses to fit with too few rows.

usage: check_pulse_arrival.py INPUTS_DIR TOOLS_DIR   (GRANWAVE_LMP as deckcheck)"""
import os
import sys
import tempfile

import deckcheck as dc

inputs, tools = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(tools)), "python"))
from granwave import analysis  # noqa: E402

with tempfile.TemporaryDirectory() as tmp:
    dc.settle(tmp, inputs, NX=32, NY=8)
    for tmax, arrives in ((0.0234, True), (2e-4, False)):
        out = "p%g" % tmax
        log = dc.run(os.path.join(inputs, "in.pulse"), tmp, 1, inputs=inputs, out=out, tmax=tmax,
                     **{"in": "equilibrated.restart"})
        reached = [l for l in log.splitlines() if l.startswith("front reached the far wall")]
        warned = [l for l in log.splitlines() if l.startswith("WARNING: in.pulse stopped at tmax")]
        row, v, err, n, passed = dc.granwave_io.read_speed(os.path.join(tmp, out + ".speed"))
        print("tmax %g: %s; passed in %d of %d rows" % (tmax, (reached or warned)[0],
                                                          passed.sum(), len(passed)))
        assert bool(reached) == arrives and bool(warned) != arrives, log[-1500:]
        if arrives:
            assert passed.all(), passed
            prof = analysis.depth_profile(v, 1e-3, passed)
            assert prof["rows_not_passed"] == [], prof
        else:
            assert not passed.any(), passed
            try:
                analysis.depth_profile(v, 1e-3, passed)
                raise AssertionError("a depth profile of rows whose front never passed")
            except ValueError as e:
                print("depth profile refused: %s" % e)
print("PASS")
