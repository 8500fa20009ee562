#!/usr/bin/python3
"""fix gear5 continuity checks on tests/decks/gear5_scene.lmp, each run in its
own launcher process:
  restart:  run 2N  ==  run N, write_restart | new process: read_restart, run N
            (bitwise: the deck rebuilds neighbour lists every step)
  sorting:  atom_modify sort 20  ==  no sorting
  mpi:      mpirun -np 2 (atoms migrating between the ranks)  ==  serial,
            and a serial first half continued on 2 ranks
Also: the constrained bottom row never moves in y, and atoms did cross the
rank boundary.

usage: check_gear5_scene.py LMP_GRANWAVE DECK MPIRUN..."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "python"))
from granwave import io as granwave_io  # noqa: E402  (the one dump reader)

launcher, deck, mpirun = sys.argv[1], sys.argv[2], sys.argv[3:]


def run(out, mode, sort=0, nprocs=1):
    cmd = (mpirun + ["-np", str(nprocs)] if nprocs > 1 else []) + [
        launcher, "-in", deck, "-log", os.path.join(out, "log." + mode), "-screen", "none",
        "-nocite", "-var", "mode", mode, "-var", "sort", str(sort), "-var", "out", out]
    subprocess.run(cmd, check=True)


def read_dump(path):
    """{atom ID: [the other columns]} of a dump (tools/granwave_io.read_dump)."""
    _, d = granwave_io.read_dump(path)
    columns = [c for c in d if c != "id"]
    return {int(t): [float(d[c][k]) for c in columns] for k, t in enumerate(d["id"])}


def by_initial_position(out, final):
    """create_atoms numbers atoms differently on 2 ranks: key them by their
    initial lattice position (as written by the run that created them)"""
    path = os.path.join(out, "initial.dump")
    if not os.path.exists(path):
        return final
    key = {tag: (round(x, 7), round(y, 7)) for tag, (x, y) in read_dump(path).items()}
    return {serial_tag[key[tag]]: values for tag, values in final.items()}


def max_rel_diff(a, b):
    """per column: largest |a-b| / (|b| + floor); x, y ~1e-3 m, v ~1 m/s,
    accelerations ~1e3 m/s^2"""
    assert a.keys() == b.keys(), "different atoms"
    floors = [1e-3, 1e-3, 1.0, 1.0, 1e3, 1e3]
    worst = [0.0] * len(floors)
    for tag in a:
        for k, (p, q) in enumerate(zip(a[tag], b[tag])):
            worst[k] = max(worst[k], abs(p - q) / (abs(q) + floors[k]))
    return worst


def scenario(name, runs):
    out = os.path.join(tmp, name)
    os.mkdir(out)
    for mode, sort, nprocs in runs:
        run(out, mode, sort, nprocs)
    return out


with tempfile.TemporaryDirectory() as tmp:
    ref_dir = scenario("reference", [("full", 0, 1)])
    ref = read_dump(os.path.join(ref_dir, "final.dump"))
    initial = read_dump(os.path.join(ref_dir, "initial.dump"))
    serial_tag = {(round(x, 7), round(y, 7)): tag for tag, (x, y) in initial.items()}
    assert len(serial_tag) == len(initial)

    # per column x y vx vy ax ay. Sorting and MPI change the order of the
    # force sums (round-off; accelerations are differences of much larger
    # contact forces). A serial restart changes nothing: bitwise.
    roundoff = [1e-14, 1e-14, 1e-13, 1e-13, 5e-12, 5e-12]
    checks = {
        "restart": ([("first", 0, 1), ("second", 0, 1)], [0.0] * 6),
        "sorting": ([("full", 20, 1)], roundoff),
        "np2": ([("full", 0, 2)], roundoff),
        "restart_serial_then_np2": ([("first", 0, 1), ("second", 0, 2)], roundoff),
    }
    failed = False
    for name, (runs, tol) in checks.items():
        out = scenario(name, runs)
        got = by_initial_position(out, read_dump(os.path.join(out, "final.dump")))
        diff = max_rel_diff(got, ref)
        ok = all(d <= t for d, t in zip(diff, tol))
        failed |= not ok
        print("%-24s max rel diff x y vx vy ax ay: %s %s"
              % (name, " ".join("%.1e" % d for d in diff), "ok" if ok else "FAIL"))

    # scene sanity: the constrained bottom row kept y bitwise, the packing
    # drifted across x = L/2 (the rank boundary with 2 ranks)
    ybottom = [tag for tag in initial if initial[tag][1] < 0.3e-3]
    moved_y = [t for t in ybottom if ref[t][1] != initial[t][1] or ref[t][3] != 0.0]
    half = 4e-3
    crossed = sum(1 for t in ref if (initial[t][0] - half) * (ref[t][0] - half) < 0)
    print("bottom row: %d atoms, %d moved in y; %d atoms crossed x = L/2"
          % (len(ybottom), len(moved_y), crossed))
    if len(ybottom) < 8 or moved_y or crossed < 4:
        failed = True
print("FAIL" if failed else "PASS")
sys.exit(1 if failed else 0)
