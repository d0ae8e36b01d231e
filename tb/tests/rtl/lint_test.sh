#!/bin/sh
# normgen verilog with the given options, then the result through verilator --lint-only -Wall
# (any warning fails) and Icarus (-g2005, any warning fails).
set -eu
normgen=$1 out=$2; shift 2
rm -rf "$out"
"$normgen" verilog "$@" --out "$out" >/dev/null
cd "$out"
test "$(tail -n 1 files.f)" = ua18419_device.v
verilator --lint-only -Wall --top-module ua18419_device $(cat files.f)
# The compiled image goes beside the sources: iverilog makes its output executable, and as root
# "-o /dev/null" would chmod the system's /dev/null to 0755.
log=$(iverilog -g2005 -Wall -o lint.vvp $(cat files.f) 2>&1)
test -z "$log" || { echo "$log"; exit 1; }
