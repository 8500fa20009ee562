#!/usr/bin/python3
"""lmp_granwave keeps its styles across `clear`: a deck that runs the same
granwave scene twice with clear in between gives identical results.
usage: check_clear.py INPUTS_DIR"""
import sys
import tempfile

import deckcheck as dc

with tempfile.TemporaryDirectory() as tmp:
    dc.run("clear_restyle.lmp", tmp, inputs=sys.argv[1], decks=dc.DECKS)
    _, first = dc.read_dump(tmp + "/clear_1.dump")
    _, second = dc.read_dump(tmp + "/clear_2.dump")
    assert len(first) > 0 and (first == second).all(), "second scene after clear differs"
print("PASS: %d atoms, identical after clear" % len(first))
