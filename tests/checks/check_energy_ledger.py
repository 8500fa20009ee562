#!/usr/bin/python3
"""fix energy/ledger on tests/decks/energy_ledger.lmp (granwave engine,
polydisperse 12 x 8 packing relaxing under gravity, left wall driven):
- no damping: the residual is the integrator's energy error, below 1e-5 of
  the energy turned over, and smaller at dt/2;
- damping: residual below 5e-5 of the turnover, both dissipations > 0;
- the step drive's work is the elastic energy jump it causes at t = 0;
- restart (new process) continues the ledger; mpirun -np 2 equals serial.
usage: check_energy_ledger.py INPUTS_DIR"""
import sys
import tempfile

import deckcheck as dc

inputs = sys.argv[1]


def thermo(log):
    """rows of the thermo table(s): step pe K U_el U_g W E_n E_s R R_rel"""
    rows, inside = [], False
    for line in log.splitlines():
        if line.split()[:2] == ["Step", "PotEng"]:
            inside = True
        elif inside and line.split() and line.split()[0].isdigit():
            rows.append([float(v) for v in line.split()])
        else:
            inside = False
    return rows


def ledger(tmp, np_=1, **kw):
    # Y of the bounds' measurement (sine, no damping: 9.4e-6 at dt 5e-7), not
    # the scene's calibrated in.params value (8.2e7 Pa gives 1.06e-5)
    kw.setdefault("Y", 1e8)
    return thermo(dc.run("energy_ledger.lmp", tmp, np_, inputs=inputs, **kw))


def max_rel_residual(rows):
    return max(abs(r[9]) for r in rows)


with tempfile.TemporaryDirectory() as tmp:
    for drive in ("step", "sine"):
        coarse = max_rel_residual(ledger(tmp, drive=drive, gamma_n=0, gamma_s=0, dt=5e-7))
        fine = max_rel_residual(ledger(tmp, drive=drive, gamma_n=0, gamma_s=0, dt=2.5e-7,
                                       nrun=800))
        print("%s, no damping: max |R|/turnover %.3g (dt 5e-7), %.3g (dt 2.5e-7)"
              % (drive, coarse, fine))
        assert coarse < 1e-5 and fine < coarse

        rows = ledger(tmp, drive=drive)
        last = rows[-1]
        print("%s, damped: max |R|/turnover %.3g; W %.4g E_n %.4g E_s %.4g J"
              % (drive, max_rel_residual(rows), last[5], last[6], last[7]))
        assert max_rel_residual(rows) < 5e-5
        assert last[6] > 0 and last[7] > 0

    # the step's work: elastic energy with the wall moved minus without
    pe_before = ledger(tmp, drive="none", nrun=0)[0][1]
    first = ledger(tmp, drive="step", nrun=0)[0]
    jump = first[1] - pe_before
    print("step work %.10g J, elastic energy jump %.10g J" % (first[5], jump))
    assert abs(first[5] - jump) < 1e-12 * abs(jump) and jump > 0

    for drive in ("step", "sine"):
        full = ledger(tmp, drive=drive, phase="full")[-1]
        ledger(tmp, drive=drive, phase="first")
        second = ledger(tmp, drive=drive, phase="second")[-1]
        np2 = ledger(tmp, 2, drive=drive, phase="full")[-1]
        scale = max(abs(v) for v in full[2:9])
        restart = max(abs(a - b) for a, b in zip(full[2:9], second[2:9])) / scale
        parallel = max(abs(a - b) for a, b in zip(full[2:9], np2[2:9])) / scale
        print("%s: restart max diff %.3g, np2 vs serial %.3g (relative to %.3g J)"
              % (drive, restart, parallel, scale))
        assert restart < 1e-12 and parallel < 1e-10
print("PASS")
