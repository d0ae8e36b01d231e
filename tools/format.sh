#!/usr/bin/env bash
# The C++ sources (model/, tb/, examples/) in the project's format (.clang-format), with the
# clang-format pinned in tools/requirements.txt.
#   tools/format.sh FILE...        format these files
#   tools/format.sh --since REV    the same for every source file changed since git revision REV
#   tools/format.sh --check        change nothing; exit 1 naming each source that is not formatted
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=.venv/bin/clang-format
[[ -x $clang_format ]] || { echo "format: $clang_format missing: run tools/setup.sh" >&2; exit 2; }
sources() { find model tb examples -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort; }
is_source() { [[ $1 =~ ^(model|tb|examples)/.*\.(cpp|hpp)$ ]]; }

format_files() {
  local f
  for f in "$@"; do
    is_source "$f" || { echo "format: not a C++ source of model/, tb/ or examples/: $f" >&2; exit 2; }
    [[ -f $f ]] || { echo "format: no such file: $f" >&2; exit 2; }
  done
  if (($#)); then "$clang_format" -i "$@"; fi
  echo "format: $# files formatted"
}

case "${1:-}" in
  --check)
    bad=() checked=0
    while read -r f; do
      checked=$((checked + 1))
      "$clang_format" --dry-run --Werror "$f" 2>/dev/null || bad+=("$f")
    done < <(sources)
    if ((${#bad[@]})); then
      printf 'format: not formatted: %s\n' "${bad[@]}" >&2
      echo "format: run tools/format.sh on the files named" >&2
      exit 1
    fi
    echo "format: $checked files formatted as .clang-format says" ;;
  --since)
    rev=${2:?usage: tools/format.sh --since REV}
    git rev-parse -q --verify "$rev^{commit}" >/dev/null || { echo "format: not a git revision: $rev" >&2; exit 2; }
    mapfile -t changed < <(git diff --name-only --diff-filter=d "$rev" -- model tb examples | grep -E '\.(cpp|hpp)$' || true)
    format_files "${changed[@]}" ;;
  ""|-h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; [[ -n ${1:-} ]] || exit 2 ;;
  *) format_files "$@" ;;
esac
