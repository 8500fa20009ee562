#!/usr/bin/python3
"""The commands of tools/ on input they cannot use: a missing file, a
directory, a file that is not a dump, an empty dump, one cut short, an
option out of its range (0, negative, nan). Each ends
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
    empty = os.path.join(tmp, "empty.dump")
    open(empty, "w").close()
    # a dump cut short: 4 atoms announced, 2 rows
    cut = os.path.join(tmp, "cut.dump")
    open(cut, "w").write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS ff ff pp\n"
                         "0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y\n1 0 0\n2 1 0\n")
    afile = os.path.join(tmp, "afile")
    open(afile, "w").write("a file\n")
    stub = os.path.join(tmp, "failing_lmp")
    open(stub, "w").write("#!/bin/sh\necho 'ERROR: a failing LAMMPS'\nexit 1\n")
    os.chmod(stub, 0o755)
    corrupt = os.path.join(tmp, "corrupt")
    os.makedirs(corrupt)
    open(os.path.join(corrupt, "made.json"), "w").write("{bad")
    open(os.path.join(corrupt, "results.json"), "w").write("{bad")
    cases = [
        (["paper", "test", "--interval", "0"], 2, "--interval: 0 must be a finite number > 0"),
        (["paper", "test", "--out", afile], 1, "cannot create the output directory %s" % afile),
        (["paper", "test", "--lmp", tmp], 1, "%s is not an executable" % tmp),
        (["paper", "test", "--out", corrupt, "--lmp", stub], 1,
         "made.json is not a JSON record (Expecting property name enclosed in double quotes: "
         "line 1 column 2 (char 1)); remove it, and its runs are made again"),
        (["scan", afile, "--out", corrupt, "--lmp", stub], 1,
         "made.json is not a JSON record (Expecting"),
        (["paper", "test", "--matrix", corrupt, corrupt], 1,
         "results.json is not a JSON record (Expecting property name enclosed in double "
         "quotes: line 1 column 2 (char 1)); tools/paper test --report-only --out %s redraws it"
         % corrupt),
        (["paper", "test", "--out", os.path.join(tmp, "fails"), "--lmp", stub], 1,
         "_16x8_g9.81 failed (exit 1), see"),
        (["packings", "--np", "0"], 2, "--np: 0 must be at least 1"),
        (["packings", "--duration", "0.01"], 2, "--duration: at least 0.02 s"),
        (["regime.py", "run", nope, "--in", nope, "--frontat", "0"], 2,
         "--frontat: 0 must be a finite number > 0"),
        (["regime.py", "run", nope, "--in", nope, "--amplitudes", "0.01,abc"], 2,
         "abc is not a number (in '0.01,abc')"),
        (["front.py", "--Y", "8.2e7", "--dt", "1e-6", os.path.join(tmp, "cut")], 1,
         "ERROR: 0 dumps"),
        (["dispersion.py", nope + ".dump"], 1, "cannot open %s.dump" % nope),
        (["dispersion.py", tmp], 1, "cannot open %s: Is a directory" % tmp),
        (["dispersion.py", empty], 1, "%s: not a LAMMPS text dump" % empty),
        (["dispersion.py", cut], 1, "%s: not a LAMMPS text dump of a fixed set of atoms (2 of its 4" % cut),
        (["dispersion.py", "--D", "0", cut], 2, "--D: 0 must be a finite number > 0"),
        (["dispersion.py", "--rho", "0", cut], 2, "--rho: 0 must be a finite number > 0"),
        (["dispersion.py", "--dt", "nan", cut], 2, "--dt: nan must be a finite number > 0"),
        (["dispersion.py", "--dt=-1e-6", cut], 2, "--dt: -1e-6 must be a finite number > 0"),
        (["dispersion.py", "--Y", "0", cut], 2, "--Y: 0 must be a finite number > 0"),
        (["dispersion.py", "--bands", "0", cut], 2, "--bands: 0 must be at least 1"),
        (["linear_compare.py", nope + ".dump"], 1, "cannot open %s.dump" % nope),
        (["linear_compare.py", empty], 1, "%s: not a LAMMPS text dump" % empty),
        (["modes.py", nope], 1, "cannot open %s.txt" % nope),
        (["modes.py", "--freq", "0", nope], 2, "--freq: 0 must be a finite number > 0"),
        (["modes.py", "--D", "0", nope], 2, "--D: 0 must be a finite number > 0"),
        (["modes.py", "--localised", "0", nope], 2, "--localised: 0 must be at least 1"),
        (["front.py", "--Y", "0", nope], 2, "--Y: 0 must be a finite number > 0"),
        (["regime.py", "report", nope], 1, "cannot open %s" % nope),
        (["regime.py", "run", nope, "--in", nope, "--tmax", "0"], 2,
         "--tmax: 0 must be a finite number > 0"),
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
