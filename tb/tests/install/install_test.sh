#!/usr/bin/env bash
# normgen as a package (docs/install.md): installs the build into a scratch prefix (`install`) or
# unpacks the CPack .deb into a scratch root (`deb`), then builds examples/ against it with
# nothing from the build tree on the include or link path, and runs them.
#   install_test.sh install|deb BUILD_DIR SOURCE_DIR
set -euo pipefail
mode=$1 build=$(cd "$2" && pwd) source=$(cd "$3" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/normgen-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

case $mode in
  install)
    cmake --install "$build" --prefix "$scratch/installed-here" > "$scratch/install.log"
    mv "$scratch/installed-here" "$scratch/p"  # relocatable: used from where it was moved to
    prefix=$scratch/p ;;
  deb)
    (cd "$scratch" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/pkg" > cpack.log) ||
      { cat "$scratch/cpack.log"; fail "cpack -G DEB"; }
    deb=$(ls "$scratch"/pkg/*.deb)
    dpkg-deb --field "$deb" Depends | grep -q 'libsystemc' || fail "the .deb does not depend on libsystemc: $(dpkg-deb --field "$deb" Depends)"
    dpkg -x "$deb" "$scratch/root"
    prefix=$scratch/root/usr ;;
  *) fail "mode '$mode': install or deb" ;;
esac

# What is installed: the executable, the libraries, headers only under include/normgen/, the
# CMake package and normgen.pc; no file names the build or the source tree.
[ -x "$prefix/bin/normgen" ] || fail "no bin/normgen"
config=$(find "$prefix" -name normgenConfig.cmake)
[ "$config" = "$prefix/lib/cmake/normgen/normgenConfig.cmake" ] || fail "normgenConfig.cmake at '$config'"
[ -f "$prefix/lib/cmake/normgen/normgenConfigVersion.cmake" ] || fail "no normgenConfigVersion.cmake"
[ -f "$prefix/lib/pkgconfig/normgen.pc" ] || fail "no normgen.pc"
for layer in ref pin tlm rtl; do
  [ -f "$prefix/lib/libnormgen_$layer.a" ] || fail "no libnormgen_$layer.a"
done
stray=$(find "$prefix" \( -name '*.hpp' -o -name '*.h' \) ! -path "$prefix/include/normgen/*")
[ -z "$stray" ] || fail "headers outside include/normgen/: $stray"
for header in ref/line_setup.hpp ref/device_config.hpp tlm/normals_tlm_model.hpp tlm/register_map.hpp pin/device.hpp pin/pin_bundle.hpp; do
  [ -f "$prefix/include/normgen/$header" ] || fail "no include/normgen/$header"
done
[ ! -e "$prefix/include/normgen/explore" ] || fail "the explorer's headers are not public but were installed"
if grep -rlI -e "$build" -e "$source" "$prefix" > "$scratch/named"; then fail "installed files name the build or source tree: $(cat "$scratch/named")"; fi

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
find "$prefix/include/normgen" -name '*.hpp' | sort > "$scratch/headers"
# Every installed header compiles on its own with what normgen.pc gives (once: the .deb holds the
# same files, checked below by the examples).
cflags=$(pkg-config --cflags normgen)
# shellcheck disable=SC2086
[ "$mode" = deb ] || xargs -P 2 -I{} sh -c 'echo "#include \"{}\"" | c++ $0 -fsyntax-only -x c++ - || { echo "not self-contained: {}"; exit 255; }' "$cflags" < "$scratch/headers" ||
  fail "an installed header does not compile on its own"

# The examples, each a project of the user's own: find_package(normgen) and nothing else.
for example in tlm_platform pin_device; do
  cmake -S "$source/examples/$example" -B "$scratch/$example" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$scratch/$example.configure.log" ||
    { cat "$scratch/$example.configure.log"; fail "configure $example"; }
  cmake --build "$scratch/$example" -- -v > "$scratch/$example.build.log" 2>&1 || { cat "$scratch/$example.build.log"; fail "build $example"; }
  if grep -e "-I$build" -e "-I$source" -e "$build/model" -e "$build/tb" "$scratch/$example.build.log"; then fail "$example was built with the build tree on a path"; fi
done
(cd "$scratch" && ./tlm_platform/tlm_platform --csv > tlm.out) || { cat "$scratch/tlm.out"; fail "tlm_platform failed"; }
(cd "$scratch" && ./pin_device/pin_device "$scratch/pins" > pin.out) || { cat "$scratch/pin.out"; fail "pin_device failed"; }
grep -q '\$var .* pin_34_valid' "$scratch/pins.vcd" || fail "pin_device.vcd has no pin 34"
cat "$scratch/tlm.out" "$scratch/pin.out"

# The platform's first line, code for code, is what the installed `normgen ref` computes.
"$prefix/bin/normgen" ref --na 0,0,1 --nb 1,0,0 --pixels 8 --csv "$scratch/ref.csv" --quiet
# The CSV's codes are W-bit register patterns, the burst's are sign-extended: compared modulo 2^W.
width=$(sed -n 's/^# width=//p' "$scratch/ref.csv")
grep -v '^#' "$scratch/ref.csv" | awk -F, 'NR > 1 && $1 >= 2 { print $1 "," $2 "," $3 "," $4 }' > "$scratch/ref.codes"
awk -F, -v w="$width" 'function wrap(v) { return v < 0 ? v + 2 ^ w : v }
  /^t,x_code/ { on = 1; next } on && /^[0-9]/ { print $1 "," wrap($2) "," wrap($3) "," wrap($4) } on && !/^[0-9]/ { on = 0 }' \
  "$scratch/tlm.out" > "$scratch/tlm.codes"
[ -s "$scratch/tlm.codes" ] || fail "tlm_platform --csv printed no rows"
diff "$scratch/ref.codes" "$scratch/tlm.codes" || fail "the platform's line differs from normgen ref"

# pkg-config users: the pin example built by hand from normgen.pc.
[ "$mode" = deb ] && { echo "PASS: deb: both examples, normgen ref equal"; exit 0; }
# shellcheck disable=SC2046
c++ -o "$scratch/pin_by_pc" "$source"/examples/pin_device/*.cpp $(pkg-config --cflags --libs normgen) || fail "build with pkg-config normgen"
(cd "$scratch" && ./pin_by_pc "$scratch/pins_pc" > /dev/null) || fail "the pkg-config build failed"
echo "PASS: $mode: $(wc -l < "$scratch/headers") headers, both examples, normgen ref equal, pkg-config"
