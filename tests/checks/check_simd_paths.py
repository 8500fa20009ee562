#!/usr/bin/python3
"""The AVX2 loops (four bonds, two atoms per vector) give the bits of the
SSE2 loops (GRANWAVE_NO_AVX2=1): tests/decks/simd_paths.lmp, x, v, f and
gear5's accelerations compared exactly, serial and on 2 ranks (np 2
against serial to round-off, as the sums over ghosts are ordered
differently).
usage: check_simd_paths.py INPUTS_DIR"""
import sys
import tempfile

import numpy as np

import deckcheck as dc

inputs = sys.argv[1]
with open("/proc/cpuinfo") as f:
    has_avx2 = " avx2" in f.read()
with tempfile.TemporaryDirectory() as tmp:
    dumps = {}
    for np_ in (1, 2):
        for path, env in (("avx2", {}), ("sse2", {"GRANWAVE_NO_AVX2": "1"})):
            out = "%s_np%d.dump" % (path, np_)
            dc.run("simd_paths.lmp", tmp, np_, env=env, inputs=inputs, out=out)
            dumps[out] = dc.read_dump(tmp + "/" + out)[1]
    moved = float(np.abs(dumps["sse2_np1.dump"][:, 3:5]).max())
    assert moved > 1e-6, "the pulse did not move anything: the check would be empty"
    for np_ in (1, 2):
        same = np.array_equal(dumps["avx2_np%d.dump" % np_], dumps["sse2_np%d.dump" % np_])
        print("np %d: AVX2 and SSE2 runs %s" % (np_, "bitwise equal" if same else "DIFFER"))
        assert same, "np %d" % np_
    parallel = dc.scaled_diff(dumps["avx2_np2.dump"], dumps["avx2_np1.dump"])
    print("np 2 vs serial: max scaled diff %.3g" % parallel)
    # 3.6e-12 measured (also before the packed loops): 300 steps after a
    # step next to held atoms amplify the rank-dependent summation order
    assert parallel < 1e-10, "np 2 differs from serial beyond round-off"
print("PASS (%s)" % ("AVX2 compared" if has_avx2 else "no AVX2 on this CPU: SSE2 paths only"))
