#!/usr/bin/python3
"""The commands of tools/ on input they cannot use: a missing file, a
directory, a file that is not a dump, an option out of its range. Each ends
with one ERROR line (exit 1) or argparse's usage error (exit 2) that names
the file or the option, never a traceback.
usage: check_tools_bad_input.py TOOLS_DIR"""
import os
import subprocess
import sys
import tempfile

tools = sys.argv[1]
with tempfile.TemporaryDirectory() as tmp:
    binary = os.path.join(tmp, "packing.restart")
    open(binary, "wb").write(b"\xdc\x00\xff LAMMPS restart")
    nope = os.path.join(tmp, "nope")
    cases = [
        (["dispersion.py", nope + ".dump"], 1, "cannot read %s.dump" % nope),
        (["dispersion.py", tmp], 1, "cannot read %s: Is a directory" % tmp),
        (["linear_compare.py", nope + ".dump"], 1, "cannot read %s.dump" % nope),
        (["modes.py", nope], 1, "cannot read %s.txt" % nope),
        (["regime.py", "report", nope], 1, "cannot read %s" % nope),
        (["gaps.py", nope], 1, nope),
        (["gaps.py", binary], 1, "%s: not a text dump" % binary),
        (["gaps.py", "--every", "0", binary], 2, "--every and --nx must be at least 1"),
        (["gaps.py", "--nx", "-3", binary], 2, "--every and --nx must be at least 1"),
    ]
    for args, rc, text in cases:
        p = subprocess.run(["/usr/bin/python3", os.path.join(tools, args[0])] + args[1:],
                           capture_output=True, text=True)
        err = p.stdout + p.stderr
        print("%-45s rc %d: %s" % (" ".join(args)[:45].replace(tmp, "TMP"), p.returncode,
                                   err.strip().splitlines()[-1].replace(tmp, "TMP")[:90]))
        assert "Traceback" not in err, err
        assert p.returncode == rc and text in err, (args, p.returncode, err)
print("PASS")
