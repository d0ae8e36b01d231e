#!/usr/bin/env bash
# clang-tidy (.clang-tidy, the version pinned in tools/requirements.txt) over C++ sources, with
# the compile commands of a configured build tree.
#   tools/lint.sh BUILD_DIR [FILE...]   default FILEs: every model/ layer's sources (ref, render, explore,
#   pin, tlm, rtl, system)
# Exit 0 when no check fires, 1 when one does, 2 on bad use.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: tools/lint.sh BUILD_DIR [FILE...]}; shift
clang_tidy=.venv/bin/clang-tidy
[[ -x $clang_tidy ]] || { echo "lint: $clang_tidy missing: run tools/setup.sh" >&2; exit 2; }
[[ -f $build/compile_commands.json ]] || { echo "lint: no $build/compile_commands.json: configure that build first" >&2; exit 2; }
files=("$@")
((${#files[@]})) || mapfile -t files < <(find model -name '*.cpp' | sort)
# GCC's own headers (quadmath.h) are not on clang's path.
gcc_include=$(gcc -print-file-name=include)
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 "$clang_tidy" -p "$build" --quiet \
  --extra-arg="-isystem$gcc_include" && echo "lint: ${#files[@]} files, no finding" || { echo "lint: findings above" >&2; exit 1; }
