#!/usr/bin/python3
"""The measures of Sec. IV (tools/drive.py) on synthetic lock-in maps with a
planted answer: a 60-degree phase line, peaks on a known decline, an
expansion profile with a fault, a velocity field made from the phases,
identical and unrelated windows, a purely vertical phase structure.
usage: check_drive_analysis.py TOOLS_DIR"""
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import drive  # noqa: E402

D = 1e-3
NR, NC = 64, 96
rng = np.random.default_rng(7)
r, c = np.mgrid[0:NR, 0:NC]
X = (c + 0.5 * (r % 2)) * D
Y = r * np.sqrt(3) / 2 * D


def grid(**fields):
    g = dict(x=X.copy(), y=Y.copy(), vx=np.zeros((NR, NC)), ax_amp=np.ones((NR, NC)),
             ax_phase=np.zeros((NR, NC)), ay_amp=np.ones((NR, NC)), ay_phase=np.zeros((NR, NC)))
    g["c_disp[2]"] = np.zeros((NR, NC))
    g.update(fields)
    return g


def close(a, b, tol, what):
    print("%-52s %12.6g  (planted %g, tol %g)" % (what, a, b, tol))
    assert abs(a - b) <= tol, what


# lattice bookkeeping: every neighbour pair is one diameter apart
i, j = drive.neighbour_pairs(NR, NC)
dist = np.hypot(X.ravel()[i] - X.ravel()[j], Y.ravel()[i] - Y.ravel()[j])
assert len(i) == NR * (NC - 1) + 2 * (NR - 1) * NC - (NR - 1), len(i)
close(dist.max() / D, 1, 1e-12, "neighbour distance max / D")
close(dist.min() / D, 1, 1e-12, "neighbour distance min / D")

# a sharp phase shift of 2.5 rad along a line descending to the right at 60
# degrees through (70 D, 40 rows), small noise elsewhere
p0 = np.array([70 * D, 40 * np.sqrt(3) / 2 * D])
normal = np.array([np.sin(np.radians(60)), np.cos(np.radians(60))])
side = ((X - p0[0]) * normal[0] + (Y - p0[1]) * normal[1]) > 0
phase = drive.wrap(np.where(side, 2.0, -0.5) + rng.uniform(-0.3, 0.3, (NR, NC)))
jumps = drive.phase_jumps(grid(ax_phase=phase), D)
line = jumps["line"]
close(line["angle"], -60, 1.5, "phase line angle (deg)")
close(line["spread"], 0, 0.05, "phase line spread across / along")
assert line["length"] > 40 * D and line["x"] > 0.5 * NC * D, line
# no line in a smooth field
assert drive.phase_jumps(grid(ax_phase=0.01 * X / D), D)["n_jumps"] == 0

# peaks: a decline over 20 D, a row factor, 2 % noise and five peaks 6x the trend
decline = np.exp(-c / 20.0) * (1 + 0.5 * r / NR)
amp = decline * (1 + 0.02 * rng.standard_normal((NR, NC)))
planted = [(10, 5), (30, 20), (50, 40), (20, 60), (45, 80)]
for pr, pc in planted:
    amp[pr, pc] *= 6
pk = drive.peaks(amp)
print("peaks found:", [(p["row"], p["column"], round(p["residual"], 2)) for p in pk["peaks"]])
assert sorted((p["row"], p["column"]) for p in pk["peaks"]) == sorted(planted)
assert pk["ipr_residual"] > 1.05 and drive.peaks(decline)["ipr_residual"] < 1 + 1e-9
close(drive.decline(pk["profile"])["decay_length"], 20, 0.5, "decay length (D)")
close(drive.decline(decline[1:, 1:-1].mean(axis=0))["far_near"], np.exp(-(NC - 3) / 20), 1e-9,
      "far / near of the column means")
moved = [dict(row=p["row"] + 10, column=p["column"]) for p in pk["peaks"]]
assert drive.peak_persistence(pk["peaks"], pk["peaks"]) == 1
assert drive.peak_persistence(pk["peaks"], moved) == 0

# expansion: rising by up to 1e-3 D near the wall, sinking opposite, and a
# fault of 0.02 D along the same 60-degree line
dy = 1e-3 * D * (1 - 2 * c / (NC - 1)) * (r / NR) + np.where(side, -0.02 * D, 0)
g = grid(**{"c_disp[2]": dy})
ex = drive.expansion(g, D)
assert ex["near"] > 0 > ex["far"] and ex["rising"] < 0.75, ex
fa = drive.faults(g, D)
close(fa["largest"][0]["offset"], 0.02, 1e-3, "largest neighbour offset (D)")
close(fa["line"]["angle"], -60, 3, "fault line angle (deg)")
whole = drive.expansion(grid(**{"c_disp[2]": 1e-3 * D * (r / NR) * (1 + 0.1 * c / NC)}), D)
assert whole["rising"] == 1 and whole["first_sinking"] == -1

# velocity from the phases (v = -A cos(phi) / omega), and unrelated noise
A = 1 + 0.3 * rng.random((NR, NC))
phi = rng.uniform(-np.pi, np.pi, (NR, NC))
vel = grid(ax_amp=A, ax_phase=phi, vx=-A * np.cos(phi) / (2 * np.pi * 100))
close(drive.velocity_phase(vel, 100)["corr"], 1, 1e-12, "velocity / phase correlation")
vel["vx"] = rng.standard_normal((NR, NC))
close(drive.velocity_phase(vel, 100)["corr"], 0, 0.05, "correlation with noise")

# standing wave: a window against itself and against an unrelated one
g1 = grid(ax_amp=A, ax_phase=phi)
s = drive.map_similarity(g1, g1)
close(s["amplitude_corr"], 1, 1e-12, "same window: amplitude correlation")
close(s["phase_cos"], 1, 1e-12, "same window: mean cos of phase difference")
g2 = grid(ax_amp=1 + 0.3 * rng.random((NR, NC)), ax_phase=rng.uniform(-np.pi, np.pi, (NR, NC)))
close(drive.map_similarity(g1, g2)["phase_cos"], 0, 0.05, "unrelated windows: phase")

# vertical structure: a phase that depends on the column only
v = drive.verticality(np.broadcast_to(2 * np.pi * c / NC, (NR, NC)).copy())
close(v["vertical"], 1, 1e-12, "verticality of a column-only phase")
assert v["horizontal"] < 0.1, v
close(drive.phase_roughness(np.zeros((NR, NC))), 0, 0, "roughness of a uniform phase")
print("all planted answers found")
