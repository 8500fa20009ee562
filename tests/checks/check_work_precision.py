#!/usr/bin/python3
"""Runs bench/work-precision --quick and asserts the observed orders
(doc/accuracy.md): Gear-5 >= 4 on the loaded chain, velocity Verlet 2 there;
every integrator between 1.8 and 3 on the undamped collision (contact onset
makes a(t) only C^1), about 1 on the damped collision and the pulse (the
damping force jumps at contact onset); pair granular + fix nve gives the
errors of hertz/lattice + fix nve; Gear-5 continuing the equilibrated
restart (in.pulse's path) gives the pulse of Gear-5 started from the set-up
forces, because the wall/drive step restarts its derivative history; the
ledger, sampled every step, closes to 1e-4 of the turnover at the end.
usage: check_work_precision.py BENCH_SCRIPT"""
import csv
import os
import subprocess
import sys
import tempfile

with tempfile.TemporaryDirectory() as out:
    subprocess.run([sys.executable, sys.argv[1], "--quick", "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    orders = {(r["problem"], r["metric"], r["integrator"]): float(r["order"])
              for r in csv.DictReader(open(os.path.join(out, "orders.csv")))}
    runs = list(csv.DictReader(open(os.path.join(out, "work-precision.csv"))))
    ledger = list(csv.DictReader(open(os.path.join(out, "ledger.csv"))))
    assert os.path.getsize(os.path.join(out, "work-precision.png")) > 0
    assert os.path.getsize(os.path.join(out, "ledger.png")) > 0
for key, value in sorted(orders.items()):
    print("%-16s %-10s %-14s %.2f" % (key + (value,)))


def check(problem, metric, integ, lo, hi):
    value = orders[(problem, metric, integ)]
    assert lo <= value <= hi, (problem, metric, integ, value, lo, hi)


for g in ("gear5_20", "gear5_16"):
    check("chain", "error", g, 4.0, 7.0)
    check("collision", "error", g, 1.8, 3.0)
    check("pulse", "energy_err", g, 1.5, 2.6)
for integ in ("nve", "granular"):
    check("chain", "error", integ, 1.9, 2.1)
    check("collision", "error", integ, 1.9, 2.1)
    check("pulse", "front_err", integ, 0.7, 1.4)
for integ in ("gear5_20", "gear5_16", "nve", "granular"):
    check("collision_damped", "error", integ, 0.5, 1.5)
check("pulse", "front_err", "gear5_restart", 0.8, 1.3)

# same force law: the stock peer stack has the errors of hertz/lattice + fix nve
errors = {(r["problem"], r["integrator"], r["steps"]): r for r in runs}
for (problem, integ, steps), row in errors.items():
    if integ == "granular":
        mine = errors[(problem, "nve", steps)]
        for metric in ("error", "front_err", "energy_err"):
            if row.get(metric):
                a, b = float(row[metric]), float(mine[metric])
                assert abs(a - b) <= 1e-6 * b + 1e-12, (problem, steps, metric, a, b)

# Gear-5 from the set-up forces vs continuing the restart's state: before the
# step reset the history, the restart path was 25 times worse (1.13e-2 D)
fresh = float(errors[("pulse", "gear5_20", "600")]["front_err"])
restarted = float(errors[("pulse", "gear5_restart", "600")]["front_err"])
print("pulse front error at dt 5e-7: gear5 %.3e D, gear5 from the restart state %.3e D"
      % (fresh, restarted))
assert fresh < 1e-3 and abs(restarted - fresh) <= 1e-9 * fresh

for scene in ("step", "sine"):
    final = [r for r in ledger if r["scene"] == scene][-1]
    print("ledger %s: t = %s s, residual / turnover %s" % (scene, final["time"], final["relative"]))
    assert abs(float(final["relative"])) < 1e-4
print("PASS")
