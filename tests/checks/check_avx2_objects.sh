#!/bin/bash
# The AVX2 units (src/*_avx2.cpp) may define nothing the baseline build
# also compiles: every weak symbol they define must be an instantiation
# for double4 (__vector(4)), found nowhere else. An inline function
# emitted out of line there, compiled with AVX2, could be the copy the
# linker keeps for everyone, and stop a CPU without AVX2.
# usage: check_avx2_objects.sh OBJECT...
set -euo pipefail
status=0
for obj in "$@"; do
  entry=$(nm -C --defined-only "$obj" | awk '$2 == "T"' | wc -l)
  shared=$(nm -C --defined-only "$obj" | awk '$2 ~ /^[WVu]$/' | grep -v '__vector(4)' || true)
  if [ "$entry" -eq 0 ]; then
    echo "FAIL $obj: no entry point defined"
    status=1
  elif [ -n "$shared" ]; then
    echo "FAIL $obj defines shared symbols compiled for AVX2:"
    echo "$shared"
    status=1
  else
    echo "ok   $obj: $entry entry point(s), no shared symbol"
  fi
done
exit $status
