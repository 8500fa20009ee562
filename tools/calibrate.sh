#!/bin/sh
# One calibration run (doc/calibration.md): packing, equilibration and pulse
# for a given Y and height, then the front analysis.
#   tools/calibrate.sh Y NY [NX] [workdir]   (run from the repository root)
set -e
Y=$1; NY=$2; NX=${3:-256}; W=${4:-/tmp/granwave-calib}
R=$(pwd); L=$R/build/lmp_granwave; I=$R/inputs
tag=Y${Y}_${NX}x${NY}; mkdir -p $W; cd $W
$L -in $I/in.packing -var inputs $I -var Y $Y -var NX $NX -var NY $NY -var out $tag.pack -log $tag.pack.log >/dev/null
/usr/bin/time -f "equilibrate wall %e s" $L -in $I/in.equilibrate -var inputs $I -var Y $Y -var in $tag.pack -var out $tag.eq -log $tag.eq.log >/dev/null
grep -E "settled|without drag" $tag.eq.log | grep -v print
/usr/bin/time -f "pulse wall %e s" $L -in $I/in.pulse -var inputs $I -var Y $Y -var in $tag.eq -var dumpdt 1e-4 -var tmax ${TMAX:-0.012} -var out $tag -log $tag.pulse.log >/dev/null
grep "front reached" $tag.pulse.log | grep -v print
/usr/bin/python3 $R/tools/front.py --Y $Y --nx $NX --dt 5e-7 --quiet $tag
