#!/usr/bin/python3
"""Extreme cases that must run correctly (physics checked):
- Y = 1e12 Pa: a head-on collision started at its turning point, time step
  = fix stability/guard's dt_accurate, separates at Hertz's speed (restitution
  1 to 1e-4) and with the same relative error as at Y = 1e8 Pa;
- zero gravity, polydispersity with open gaps (P = 0.1), a single row, a
  single column, one atom (tests/decks/energy_ledger.lmp): the energy ledger
  closes (|R| / turnover < 5e-5, damped), U_g = 0 without gravity, the lattice keeps
  all its bonds and no non-bonded pair touches;
- fix gear5 constrain and fix wall/drive on an empty group change nothing.
usage: check_extreme.py INPUTS_DIR"""
import os
import re
import sys
import tempfile

import deckcheck as dc

inputs = sys.argv[1]


def ledger_rows(log):
    """thermo rows of energy_ledger.lmp: step pe K U_el U_g W E_n E_s R R_rel"""
    return [[float(v) for v in line.split()] for line in log.splitlines()
            if re.match(r"^\s*\d+\s+-?\d", line) and len(line.split()) == 10]


def stiff(tmp, **kw):
    log = dc.run("extreme.lmp", tmp, case="stiff", **kw)
    m = re.search(r"^stiff: dt (\S+) dt_stable (\S+) speed (\S+) exact (\S+) overlap (\S+)", log, re.M)
    dt, dt_stable, speed, exact, overlap = (float(v) for v in m.groups())
    print(m.group(0))
    assert dt < dt_stable and overlap < 0
    return speed / exact - 1


with tempfile.TemporaryDirectory() as tmp:
    for integ in ("gear5", "nve"):
        err = stiff(tmp, integ=integ)
        soft = stiff(tmp, integ=integ, Y=1e8)
        print("%s: restitution - 1 = %.3g at Y 1e12, %.3g at Y 1e8" % (integ, err, soft))
        assert abs(err) < (1e-4 if integ == "gear5" else 1e-3)
        assert abs(err - soft) < 1e-6

    bonds = None
    for name, kw in (("zero gravity", dict(g=0)), ("open gaps", dict(P=0.1, nrun=2000)),
                     ("single row", dict(NY=1)), ("single column", dict(NX=1, drive="none")),
                     ("one atom", dict(NX=1, NY=1, drive="none"))):
        # residual bounds measured at dt = 5e-7 s
        log = dc.run("energy_ledger.lmp", tmp, inputs=inputs, dt=5e-7, **kw)
        rows = ledger_rows(log)
        worst = max(abs(r[9]) for r in rows)
        froze = int(re.search(r"froze (\d+) bonds", log).group(1))
        print("%s: %d bonds, max |R|/turnover %.3g, final K %.3g J, U_g %.3g J"
              % (name, froze, worst, rows[-1][2], rows[-1][4]))
        assert worst < 5e-5 and "non-bonded pairs in contact" not in log
        if name == "zero gravity":
            assert all(r[4] == 0 for r in rows) and rows[-1][5] > 0
        if name in ("zero gravity", "open gaps"):
            bonds = bonds or froze
            assert froze == bonds == 249      # 12 x 8 triangular lattice
        if name == "single row":
            assert froze == 11 and rows[-1][5] > 0 and rows[-1][2] > 0
        if name == "one atom":
            assert froze == 0 and all(v == 0 for v in rows[-1][1:4] + rows[-1][5:])

    finals = []
    for empty in (1, 0):
        dc.run("extreme.lmp", tmp, inputs=inputs, case="empty", empty=empty)
        finals.append(dc.read_dump(os.path.join(tmp, "final.dump"))[1])
    diff = dc.scaled_diff(finals[0], finals[1])
    print("empty constrain / wall/drive groups: scaled difference %.3g" % diff)
    assert diff == 0.0
print("PASS")
