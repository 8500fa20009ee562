#!/usr/bin/python3
"""fix stability/guard on tests/decks/stability_guard.lmp:
- at dt 5e-7 (the scenes' dt) no warning; the advice line reports
  omega_max dt ~ 0.11;
- at dt 4e-6, above the (conservative) estimate but below the measured
  limit (blow-up at 4.5e-6), the run warns with the numbers and completes
  with a bounded residual;
- no damping over a long run (20000 steps, 10 ms): the energy drift of
  Gear-5 stays bounded, and is reported;
- a settled packing at rest (in.static, no drive), whose turnover is below
  the round-off of its energies, does not trip the energy check.
usage: check_stability_guard.py INPUTS_DIR"""
import os
import re
import shutil
import sys
import tempfile

import deckcheck as dc

inputs = sys.argv[1]


def last_residual(log):
    rows = [line.split() for line in log.splitlines()
            if re.match(r"^\s*\d+\s+-?\d", line) and len(line.split()) == 10]
    return float(rows[-1][9])


with tempfile.TemporaryDirectory() as tmp:
    # the advice and drift bounds below were measured at dt = 5e-7 s
    log = dc.run("stability_guard.lmp", tmp, inputs=inputs, dt=5e-7)
    advice = re.search(r"omega_max dt = ([0-9.e-]+)\)", log)
    print(advice.group(0))
    assert "WARNING: Fix stability/guard" not in log
    assert 0.09 < float(advice.group(1)) < 0.13

    log = dc.run("stability_guard.lmp", tmp, inputs=inputs, dt=4e-6, nrun=1000)
    warning = re.search(r"WARNING: Fix stability/guard: dt = 4e-06 exceeds the gear5 stable "
                        r"estimate ([0-9.e-]+) at step 0", log)
    print(warning.group(0), "; final |R|/turnover %.3g" % abs(last_residual(log)))
    assert warning and abs(last_residual(log)) < 1e-2

    log = dc.run("stability_guard.lmp", tmp, inputs=inputs, dt=5e-7, gamma_n=0, gamma_s=0,
                 nrun=20000, every=100)
    drift = last_residual(log)
    print("no damping, 20000 steps at dt 5e-7: residual / turnover %.3g" % drift)
    assert abs(drift) < 1e-5

    # a settled packing at rest (in.static, no drive) turns over less energy
    # than the round-off of what it holds: the energy check must not trip
    dc.settle(tmp, inputs, ("in.packing", "in.equilibrate", "in.static"), NX=16, NY=8)
    shutil.copy(os.path.join(tmp, "static.restart"), os.path.join(tmp, "half.restart"))
    log = dc.run("stability_guard.lmp", tmp, inputs=inputs, phase="second", drive="none",
                 nrun=600)
    print("at rest, 300 steps: residual / turnover %.3g" % last_residual(log))
    assert not re.search(r"^ERROR", log, re.M) and abs(last_residual(log)) < 1e-3
print("PASS")
