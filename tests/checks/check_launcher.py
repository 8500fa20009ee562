#!/usr/bin/python3
"""lmp_granwave must behave as the lmp of the LAMMPS it is built with: same
command-line flags, same numbers on a stock deck, serial and under mpirun.

usage: check_launcher.py LMP_GRANWAVE LMP DECK [MPIRUN ...]"""
import os
import re
import subprocess
import sys
import tempfile

launcher, lmp, deck, mpirun = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]


def final_numbers(cmd, logfile):
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    with open(logfile) as f:
        log = f.read()
    m = re.search(r"^FINAL_PE (\S+) FINAL_KE (\S+)$", log, re.M)
    assert m, "no FINAL line in log file " + logfile
    assert "FINAL_PE" not in out, "-screen none was ignored"
    assert "variable nsteps index 20" not in log, "-echo log had no effect"
    printed = [line for line in log.splitlines() if line.startswith(("LOOP", "FINAL"))]
    return float(m.group(1)), float(m.group(2)), log, printed


with tempfile.TemporaryDirectory() as tmp:
    results = {}
    for name, exe in (("lmp", lmp), ("granwave", launcher)):
        log = os.path.join(tmp, name + ".log")
        cmd = mpirun + [exe, "-in", deck, "-var", "nsteps", "20", "-log", log,
                        "-screen", "none", "-echo", "log", "-nocite"]
        results[name] = final_numbers(cmd, log)
        assert "run 20" in results[name][2], "-var nsteps 20 was not applied"
    ref, got = results["lmp"], results["granwave"]
    print("lmp:      pe %.15g ke %.15g" % ref[:2])
    print("granwave: pe %.15g ke %.15g" % got[:2])
    # same library, same deck, same flags: bitwise identical
    assert ref[:2] == got[:2], "launcher and lmp disagree"
    assert ref[3] == got[3], "printed output differs: %s vs %s" % (ref[3], got[3])
    # the echoed triple-quoted text, then what print wrote: the region of the
    # & continued line existed, the loop ran twice
    assert got[3][1] == "LOOP begins: two runs of 20 steps", got[3]
    assert [line.split()[1] for line in got[3][2:4]] == ["1", "2"], got[3]
print("PASS")
