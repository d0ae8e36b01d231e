#!/bin/sh
# --model rtl's cache (docs/rtl.md). missing: without verilator on PATH, one line on standard
# error and exit 3. failing: a compiler that fails (CXX=false), one line naming the build log,
# exit 3, no entry. concurrent: two runs building the same entry (and Verilator's runtime) at
# once both pass and leave one complete entry and one runtime, no build directory.
# damaged: a truncated device.so in a copy of the populated cache CACHE is found before dlopen
# (no SIGBUS) and rebuilt; in a read-only copy it is refused in one line naming the entry and
# NORMGEN_RTL_CACHE. read-only: a read-only populated cache runs and gains no file; a read-only
# cache without the entry is one line naming the directory and NORMGEN_RTL_CACHE.
# signal: SIGTERM while the compiler builds an entry ends the compiler's process group too and
# leaves no build directory in the cache and no scratch in TMPDIR.
# usage: model_cache_test.sh NORMGEN WORK missing|failing|concurrent|damaged|read-only|signal [CACHE]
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
    # The first use says what it waits for (and where it builds), then the one-line error.
    [ "$(wc -l <"$work/err")" -eq 2 ] || fail "expected two lines on stderr: $(cat "$work/err")"
    head -n 1 "$work/err" | grep -q "^normgen: building the Verilated device (first use of this configuration, about 15 s) into $work/cache/[0-9a-f]*$" ||
        fail "no build message first: $(cat "$work/err")"
    tail -n 1 "$work/err" >"$work/error"
    grep -q "^normgen run: internal error: --model rtl: compiling the Verilated device failed (false, log: .*build.log)" "$work/error" ||
        fail "$(cat "$work/err")"
    log=$(sed 's/.*log: \(.*\))$/\1/' "$work/error")
    [ -f "$log" ] || fail "no build log at '$log'"
    [ "$(find "$work/cache" -name device.so | wc -l)" -eq 0 ] || fail "a failed build left a library"
    echo "PASS: $(cat "$work/err")"
    exit 0
fi
if [ "$mode" = damaged ] || [ "$mode" = read-only ]; then
    fixture=$4
    cp -r "$fixture" "$work/cache" || fail "no populated cache at '$fixture'"
    find "$work/cache" -name '.build-*' -prune -exec rm -rf {} +
    chmod -R a+rX "$work" && chmod 777 "$work" && mkdir -m 777 "$work/tmp"
    # As root, write bits do not stop a write: the read-only runs are those of nobody.
    as_reader() { if [ "$(id -u)" -eq 0 ]; then setpriv --reuid=nobody --regid=nogroup --clear-groups "$@"; else "$@"; fi; }
    read_only() { chmod -R a-w "$work/cache"; }
fi
if [ "$mode" = damaged ]; then
    [ -n "$(find "$work/cache" -name device.so.sum)" ] || fail "the populated cache has no device.so with a recorded sum"
    for library in "$work"/cache/*/device.so; do head -c 5000 "$library" >"$work/short" && cp "$work/short" "$library"; done
    read_only
    as_reader env TMPDIR="$work/tmp" NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 --rows 0 \
        >"$work/out" 2>"$work/err"
    code=$?
    [ "$code" -eq 3 ] || fail "read-only, damaged: exit $code, expected 3: $(cat "$work/err")"
    [ "$(wc -l <"$work/err")" -eq 1 ] || fail "expected one line on stderr: $(cat "$work/err")"
    grep -q "the cache entry '$work/cache/[0-9a-f]*/device.so' is damaged .*NORMGEN_RTL_CACHE" "$work/err" || fail "$(cat "$work/err")"
    library=$(sed "s/.*the cache entry '\([^']*\)'.*/\1/" "$work/err")
    chmod -R u+w "$work/cache"
    TMPDIR="$work/tmp" NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 --rows 0 >"$work/out" 2>"$work/err" ||
        fail "writable, damaged: exit $?: $(cat "$work/err")"
    grep -q "^result: PASS" "$work/out" || fail "the rebuilt device did not pass"
    [ "$(wc -c <"$library")" -gt 5000 ] || fail "the damaged library was not rebuilt"
    [ -z "$(ls -A "$work/tmp")" ] || fail "scratch left in TMPDIR: $(ls -A "$work/tmp")"
    [ -z "$(find "$work/cache" -maxdepth 1 -name '.*' ! -name . )" ] || fail "left in the cache: $(ls -A "$work/cache")"
    echo "PASS: damaged entry refused read-only, rebuilt when writable"
    exit 0
fi
if [ "$mode" = read-only ]; then
    read_only
    before=$(ls -AR "$work/cache" | md5sum)
    as_reader env TMPDIR="$work/tmp" NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 --rows 0 \
        >"$work/out" 2>"$work/err" || fail "read-only populated cache: exit $?: $(cat "$work/err")"
    grep -q "^result: PASS" "$work/out" || fail "no PASS from the read-only cache"
    [ "$(ls -AR "$work/cache" | md5sum)" = "$before" ] || fail "the read-only cache changed"
    [ -z "$(ls -A "$work/tmp")" ] || fail "scratch left in TMPDIR: $(ls -A "$work/tmp")"
    as_reader env TMPDIR="$work/tmp" NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 --rows 0 \
        --width 9 --cos-width 9 >"$work/out" 2>"$work/err"
    code=$?
    [ "$code" -eq 3 ] || fail "read-only, no entry: exit $code, expected 3: $(cat "$work/err")"
    [ "$(wc -l <"$work/err")" -eq 1 ] || fail "expected one line on stderr: $(cat "$work/err")"
    grep -q "the cache directory '$work/cache' is not writable .*NORMGEN_RTL_CACHE" "$work/err" || fail "$(cat "$work/err")"
    chmod -R u+w "$work/cache"
    echo "PASS: read-only populated cache runs; without the entry: $(cat "$work/err")"
    exit 0
fi
if [ "$mode" = signal ]; then
    mkdir "$work/tmp"
    TMPDIR="$work/tmp" NORMGEN_RTL_CACHE="$work/cache" "$normgen" run --model rtl --pixels 4 --width 10 --cos-width 10 \
        >"$work/out" 2>"$work/err" &
    pid=$! child=
    for _ in $(seq 1 1200); do
        if ls -d "$work"/cache/.build-* >/dev/null 2>&1; then child=$(pgrep -P $pid | head -1); [ -n "$child" ] && break; fi
        sleep 0.05
    done
    [ -n "$child" ] || { kill $pid; fail "no build started"; }
    descendants() { for p in $(pgrep -P "$1"); do echo "$p"; descendants "$p"; done; }
    helpers=$(descendants $pid)
    kill -TERM $pid
    wait $pid
    code=$?
    [ "$code" -eq 143 ] || fail "exit $code, expected 143 (SIGTERM)"
    sleep 1
    for p in $helpers; do
        state=$(ps -o stat= -p "$p")
        case "$state" in ''|Z*) ;; *) fail "helper $p still running: $(ps -o args= -p "$p")" ;; esac
    done
    [ -z "$(ls -A "$work/cache" | grep '^\.build-')" ] || fail "a build directory was left: $(ls -A "$work/cache")"
    [ -z "$(ls -A "$work/tmp")" ] || fail "scratch left in TMPDIR: $(ls -A "$work/tmp")"
    echo "PASS: SIGTERM during the build of an entry: compiler ended, no build directory left"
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
