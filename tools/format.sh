#!/usr/bin/env bash
# The C++ sources (model/, tb/, examples/) in the project's format (.clang-format), with the
# clang-format pinned in tools/requirements.txt.
#   tools/format.sh           reformat them in place
#   tools/format.sh --check   change nothing; list each file that is not formatted and exit 1
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=.venv/bin/clang-format
[[ -x $clang_format ]] || { echo "format: $clang_format missing: run tools/setup.sh" >&2; exit 2; }
mapfile -t files < <(find model tb examples -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
case "${1:-}" in
  "") "$clang_format" -i "${files[@]}"; echo "format: ${#files[@]} files formatted" ;;
  --check)
    bad=()
    for f in "${files[@]}"; do
      "$clang_format" --dry-run --Werror "$f" 2>/dev/null || bad+=("$f")
    done
    if ((${#bad[@]})); then
      printf 'format: not formatted: %s\n' "${bad[@]}" >&2
      echo "format: ${#bad[@]} of ${#files[@]} files differ from .clang-format: run tools/format.sh" >&2
      exit 1
    fi
    echo "format: ${#files[@]} files formatted as .clang-format says" ;;
  *) echo "usage: tools/format.sh [--check]" >&2; exit 2 ;;
esac
