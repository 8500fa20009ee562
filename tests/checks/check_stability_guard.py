#!/usr/bin/python3
"""fix stability/guard on tests/decks/stability_guard.lmp:
- at dt 5e-7 (the scenes' dt) no warning; the advice line reports
  omega_max dt ~ 0.11;
- at dt 4e-6, above the (conservative) estimate but below the measured
  limit (blow-up at 4.5e-6), the run warns with the numbers and completes
  with a bounded residual;
- no damping over a long run (20000 steps, 10 ms): the energy drift of
  Gear-5 stays bounded, and is reported.
usage: check_stability_guard.py INPUTS_DIR"""
import re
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
print("PASS")
