#!/usr/bin/python3
"""The decks of examples/ run as they are and give their expected log
excerpts (examples/*/log.*: the thermo table and the final print lines),
serial and on 2 ranks. Numbers are compared, not text (LAMMPS versions
align thermo columns differently): to 1e-9 relative serial, 1e-7 on 2 ranks
(the order of the sums over ghosts differs). Their drives' parameters are
-var settable: another frequency runs its own whole cycles.

usage: check_examples.py LMP EXAMPLES_DIR [--write]   (--write: make the
excerpts anew from serial runs, to commit after a deliberate change)"""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "python"))
from granwave import pipeline  # noqa: E402  (the one LAMMPS command line; GRANWAVE_MPIRUN its mpirun)

RUNS = [("pulse2d", "in.pulse2d", {}, "log.pulse2d"),
        ("drive2d", "in.drive2d", {}, "log.drive2d"),
        ("fcc3d", "in.fcc3d", {}, "log.fcc3d.step"),
        ("fcc3d", "in.fcc3d", {"drive": "sine"}, "log.fcc3d.sine")]


def shown(variables):
    """the -var arguments of a run, as typed"""
    return " ".join("-var %s %s" % kv for kv in variables.items())


NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def excerpt(log):
    """Thermo tables (header to Loop time) and print output after the last run."""
    keep, on = [], False
    lines = open(log).read().splitlines()
    for line in lines:
        if line.lstrip().startswith("Step "):
            on = True
        elif line.startswith("Loop time"):
            on = False
        if on:
            keep.append(" ".join(line.split()))
    last_loop = max(i for i, line in enumerate(lines) if line.startswith("Loop time"))
    for line in lines[last_loop:]:
        if line.startswith(("front speed", "lock-in over", "fcc3d ")):
            keep.append(line)
    return keep


def same(want, got, rtol):
    if len(want) != len(got):
        return "%d lines, expected %d" % (len(got), len(want))
    for a, b in zip(want, got):
        ta, tb = a.replace(",", " ").replace(":", " ").split(), b.replace(",", " ").replace(":", " ").split()
        if len(ta) != len(tb):
            return "line %r, expected %r" % (b, a)
        for x, y in zip(ta, tb):
            if NUMBER.match(x) and NUMBER.match(y):
                if abs(float(x) - float(y)) > rtol * max(abs(float(x)), 1e-30):
                    return "%s instead of %s in line %r" % (y, x, a)
            elif x != y:
                return "%r instead of %r" % (y, x)
    return None


def main():
    lmp, examples = sys.argv[1], sys.argv[2]
    write = "--write" in sys.argv[3:]
    bad = 0
    for folder, deck, variables, expected in RUNS:
        for np_ in ((1,) if write else (1, 2)):
            with tempfile.TemporaryDirectory() as tmp:
                cmd = pipeline.lammps_command(lmp, os.path.join(examples, folder, deck),
                                              "log.lammps", variables, np_)
                proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
                if proc.returncode != 0:
                    print("FAIL %s %s np %d: exit %d\n%s" % (folder, shown(variables), np_,
                                                             proc.returncode, proc.stderr[-800:]))
                    bad += 1
                    continue
                got = excerpt(os.path.join(tmp, "log.lammps"))
            path = os.path.join(examples, folder, expected)
            if write:
                with open(path, "w") as f:
                    f.write("# expected excerpt of: lmp -in %s %s\n" % (deck, shown(variables)))
                    f.write("\n".join(got) + "\n")
                print("wrote", path)
                continue
            want = [line for line in open(path).read().splitlines() if not line.startswith("#")]
            why = same(want, got, 1e-9 if np_ == 1 else 1e-7)
            print("%s %s %s np %d: %s" % ("FAIL" if why else "ok  ", folder, shown(variables),
                                          np_, why or "as expected"))
            bad += why is not None
    # the drives' parameters on the command line: another frequency runs
    # its cycles, 2 of start-up and the rest locked in
    for folder, deck, variables, line in (
            ("drive2d", "in.drive2d", {"freq": 3000}, "lock-in over 4 cycles"),
            ("fcc3d", "in.fcc3d", {"drive": "sine", "freq": 3000, "cycles": 5}, "t = 0.001667")):
        with tempfile.TemporaryDirectory() as tmp:
            proc = subprocess.run(pipeline.lammps_command(lmp, os.path.join(examples, folder, deck),
                                                          "log.lammps", variables),
                                  cwd=tmp, capture_output=True, text=True)
            text = open(os.path.join(tmp, "log.lammps")).read()
        why = None if proc.returncode == 0 and line in text else "exit %d, no %r" % (
            proc.returncode, line)
        print("%s %s %s: %s" % ("FAIL" if why else "ok  ", folder, shown(variables),
                                why or line))
        bad += why is not None
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
