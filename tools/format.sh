#!/usr/bin/env bash
# The C++ sources (model/, tb/, examples/) in the project's format (.clang-format), with the
# clang-format pinned in tools/requirements.txt. tools/format-pending.txt lists the files not yet
# formatted: a file leaves it when a change touches it, and the list only shrinks.
#   tools/format.sh FILE...        format these files, and take them off the pending list
#   tools/format.sh --since REV    the same for every source file changed since git revision REV
#   tools/format.sh --check        change nothing; exit 1 naming each file off the list that is not
#                                  formatted, or on the list and no longer in the tree
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=.venv/bin/clang-format
pending=tools/format-pending.txt
[[ -x $clang_format ]] || { echo "format: $clang_format missing: run tools/setup.sh" >&2; exit 2; }
sources() { find model tb examples -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort; }
is_source() { [[ $1 =~ ^(model|tb|examples)/.*\.(cpp|hpp)$ ]]; }

format_files() {
  local files=() f
  for f in "$@"; do
    is_source "$f" || { echo "format: not a C++ source of model/, tb/ or examples/: $f" >&2; exit 2; }
    [[ -f $f ]] && files+=("$f")
  done
  ((${#files[@]})) && "$clang_format" -i "${files[@]}"
  if [[ -f $pending ]]; then
    grep -vxF -f <(printf '%s\n' "$@") "$pending" > "$pending.new" || true
    mv "$pending.new" "$pending"
  fi
  echo "format: ${#files[@]} files formatted; $(grep -vc '^#' "$pending" 2>/dev/null || echo 0) pending"
}

case "${1:-}" in
  --check)
    bad=() gone=() checked=0
    declare -A waiting=()
    if [[ -f $pending ]]; then
      while read -r f; do [[ -z $f || $f == \#* ]] || waiting[$f]=1; done < "$pending"
    fi
    for f in "${!waiting[@]}"; do [[ -f $f ]] || gone+=("$f"); done
    while read -r f; do
      [[ -n ${waiting[$f]:-} ]] && continue
      checked=$((checked + 1))
      "$clang_format" --dry-run --Werror "$f" 2>/dev/null || bad+=("$f")
    done < <(sources)
    ((${#gone[@]})) && printf 'format: on %s but not in the tree: %s\n' "$pending" "${gone[@]}" >&2
    ((${#bad[@]})) && printf 'format: not formatted: %s\n' "${bad[@]}" >&2
    if ((${#bad[@]} + ${#gone[@]})); then
      echo "format: run tools/format.sh on the files named (it also updates $pending)" >&2
      exit 1
    fi
    echo "format: $checked files formatted as .clang-format says; ${#waiting[@]} pending" ;;
  --since)
    rev=${2:?usage: tools/format.sh --since REV}
    mapfile -t changed < <(git diff --name-only --diff-filter=d "$rev" -- model tb examples | grep -E '\.(cpp|hpp)$' || true)
    format_files "${changed[@]}" ;;
  ""|-h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; [[ -n ${1:-} ]] || exit 2 ;;
  *) format_files "$@" ;;
esac
