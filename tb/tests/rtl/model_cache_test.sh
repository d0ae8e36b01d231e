#!/bin/sh
# --model rtl's cache (docs/rtl.md). missing: without verilator on PATH, one line on standard
# error and exit 3. failing: a compiler that fails (CXX=false), one line naming the build log,
# exit 3, no entry. concurrent: two runs building the same entry (and Verilator's runtime) at
# once both pass and leave one complete entry and one runtime, no build directory.
# usage: model_cache_test.sh NORMGEN WORK missing|failing|concurrent
normgen=$1 work=$2 mode=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
if [ "$mode" = missing ]; then
    PATH=/nonexistent NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 >"$work/out" 2>"$work/err"
    code=$?
    [ "$code" -eq 3 ] || fail "exit $code, expected 3"
    [ "$(wc -l <"$work/err")" -eq 1 ] || fail "expected one line on stderr: $(cat "$work/err")"
    grep -q "^normgen run: internal error: --model rtl: verilator not found on PATH" "$work/err" || fail "$(cat "$work/err")"
    grep -q "^result:" "$work/out" && fail "a result was printed"
    echo "PASS: $(cat "$work/err")"
    exit 0
fi
if [ "$mode" = failing ]; then
    CXX=false NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 --width 8 --cos-width 8 >"$work/out" 2>"$work/err"
    code=$?
    [ "$code" -eq 3 ] || fail "exit $code, expected 3"
    [ "$(wc -l <"$work/err")" -eq 1 ] || fail "expected one line on stderr: $(cat "$work/err")"
    grep -q "^normgen run: internal error: --model rtl: compiling the Verilated device failed (false, log: .*build.log)" "$work/err" ||
        fail "$(cat "$work/err")"
    log=$(sed 's/.*log: \(.*\))$/\1/' "$work/err")
    [ -f "$log" ] || fail "no build log at '$log'"
    [ "$(find "$work/cache" -name device.so | wc -l)" -eq 0 ] || fail "a failed build left a library"
    echo "PASS: $(cat "$work/err")"
    exit 0
fi
[ "$mode" = concurrent ] || fail "unknown mode '$mode'"
run() { NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 6 --rows 0 --width 8 --cos-width 8 >"$work/out_$1" 2>&1; echo $? >"$work/code_$1"; }
run a & run b & wait
for k in a b; do
    [ "$(cat "$work/code_$k")" -eq 0 ] || fail "run $k: exit $(cat "$work/code_$k"): $(tail -3 "$work/out_$k")"
    grep -q "^result: PASS" "$work/out_$k" || fail "run $k did not pass"
done
entries=$(find "$work/cache" -mindepth 1 -maxdepth 1 ! -name 'runtime-*' | wc -l)
runtimes=$(find "$work/cache" -mindepth 1 -maxdepth 1 -name 'runtime-*' | wc -l)
[ "$entries" -eq 1 ] && [ "$runtimes" -eq 1 ] || fail "expected one entry and one runtime, found: $(ls -a "$work/cache")"
[ -f "$(find "$work/cache" -mindepth 1 -maxdepth 1 ! -name 'runtime-*')/device.so" ] || fail "the entry has no device.so"
[ -f "$(find "$work/cache" -mindepth 1 -maxdepth 1 -name 'runtime-*')/verilated_threads.o" ] || fail "incomplete runtime"
echo "PASS: two concurrent builds, one entry, one runtime"
