#!/bin/sh
# One calibration run (doc/calibration.md): packing, equilibration and pulse
# for a given Y and height, then the front analysis.
#   tools/calibrate.sh Y NY [NX] [workdir]   (run from the repository root)
# The front analysis takes the time step from the pulse's log.
set -e
case "$1" in
  -h|--help|"") sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'; [ -n "$1" ]; exit $? ;;
esac
[ -n "$2" ] || { echo "ERROR: give Y (Pa) and NY (rows); see tools/calibrate.sh --help" >&2; exit 1; }
Y=$1; NY=$2; NX=${3:-256}; W=${4:-/tmp/granwave-calib}
R=$(pwd); L=$R/build/lmp_granwave; I=$R/inputs
tag=Y${Y}_${NX}x${NY}; mkdir -p $W; cd $W
$L -in $I/in.packing -var inputs $I -var Y $Y -var NX $NX -var NY $NY -var out $tag.pack -log $tag.pack.log >/dev/null
/usr/bin/time -f "equilibrate wall %e s" $L -in $I/in.equilibrate -var inputs $I -var Y $Y -var in $tag.pack -var out $tag.eq -log $tag.eq.log >/dev/null
grep -E "settled|without drag" $tag.eq.log | grep -v print
/usr/bin/time -f "pulse wall %e s" $L -in $I/in.pulse -var inputs $I -var Y $Y -var in $tag.eq -var dumpdt 1e-4 -var tmax ${TMAX:-0.012} -var out $tag -log $tag.pulse.log >/dev/null
grep -E "front reached|WARNING: in.pulse stopped" $tag.pulse.log | grep -v print
/usr/bin/python3 $R/tools/front.py --Y $Y --log $tag.pulse.log --quiet $tag
