#!/bin/sh
# normgen run --model rtl end to end: the same per-pixel CSV as --model pin (but its model line),
# PASS, and a VCD of the 20 pins (and the decimal copies of the 10 fixed-point ones) beside a
# GTKWave session that shows exactly those.
# usage: run_cli_test.sh NORMGEN WORK (NORMGEN_RTL_CACHE set by ctest)
normgen=$1 work=$2
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
line="--na 0.3,-0.2,0.9 --nb -0.5,0.8,0.1 --pixels 40 --repeat 3"
"$normgen" run --model pin $line --csv "$work/pin.csv" >"$work/pin.txt" || fail "pin run: $(tail -2 "$work/pin.txt")"
"$normgen" run --model rtl $line --csv "$work/rtl.csv" --vcd "$work/rtl" >"$work/rtl.txt" 2>"$work/rtl.err" ||
    fail "rtl run: $(tail -2 "$work/rtl.txt") $(cat "$work/rtl.err")"
grep -q "^result: PASS (0 error(s))" "$work/rtl.txt" || fail "rtl did not pass"
grep -q "^# model=rtl" "$work/rtl.csv" || fail "the rtl CSV does not say model=rtl"
grep -v "^# model=" "$work/pin.csv" >"$work/pin.rows"
grep -v "^# model=" "$work/rtl.csv" >"$work/rtl.rows"
cmp -s "$work/pin.rows" "$work/rtl.rows" || fail "CSVs differ: $(diff "$work/pin.rows" "$work/rtl.rows" | head -4)"
[ "$(grep -c '\$var wire' "$work/rtl.vcd")" -eq 20 ] || fail "the VCD does not have the 20 pins"
[ "$(grep -c '\$var real' "$work/rtl.vcd")" -eq 10 ] || fail "the VCD does not have the 10 decimal copies"
[ -f "$work/rtl.gtkw" ] || fail "no GTKWave session"
# Every trace of the session ("+{alias} SystemC.device.NAME[...]") names a $var of the VCD.
grep '^+{' "$work/rtl.gtkw" | sed 's/^+{[^}]*} SystemC\.device\.//; s/\[.*//' | sort -u >"$work/gtkw.names"
grep '\$var' "$work/rtl.vcd" | awk '{print $5}' | sort -u >"$work/vcd.names"
missing=$(comm -23 "$work/gtkw.names" "$work/vcd.names")
[ -z "$missing" ] || fail "the session names signals the VCD lacks: $(echo $missing | head -c 200)"
[ "$(grep -c . "$work/gtkw.names")" -eq 30 ] || fail "the session does not show the 20 pins and 10 copies"
echo "PASS: $(grep -c . "$work/rtl.rows") CSV lines equal, 20 pins and 10 copies traced, the session shows those 30"
