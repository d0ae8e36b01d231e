#!/bin/sh
# tools/synth.py on one small configuration: Yosys must keep every storage bit of the patent's
# blocks (registers 3/4/7/8/11/12 at W, register 13 at C, counter 14 at K = 16, flip-flops 39
# and 41) and map the three multipliers to DSP48s.
set -eu
normgen=$1 work=$2 python=$3
w=8 c=10
"$python" "$(dirname "$0")/../../../tools/synth.py" --normgen "$normgen" --config $w,$c,nearest --work "$work" \
    --csv "$work/synth.csv" 2>/dev/null
"$python" - "$work/synth.csv" $w $c <<'PY'
import csv, sys
row = next(csv.DictReader(open(sys.argv[1])))
w, c = int(sys.argv[2]), int(sys.argv[3])
want = 6 * w + c + 16 + 2
assert int(row["flip_flops"]) == want, f"flip_flops {row['flip_flops']}, want {want}"
assert int(row["xc7_dsp48"]) == 3, f"xc7_dsp48 {row['xc7_dsp48']}, want 3"
assert int(row["depth"]) > 0 and float(row["formula_over_synthesis"]) > 0
PY
