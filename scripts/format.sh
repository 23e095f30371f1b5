#!/usr/bin/env bash
# Lays out C++ sources as .clang-format says (Debian 12's clang-format 14: apt-get install
# clang-format).
#   scripts/format.sh [FILE...]           rewrite the files (default: every tracked C/C++ file)
#   scripts/format.sh --check [FILE...]   change nothing; list the files that would change, with
#                                         the number of lines, and exit 1 if there are any
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format > /dev/null || { echo "format.sh: clang-format not found (apt-get install clang-format)" >&2; exit 2; }

check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.c')
fi

if [ $check -eq 0 ]; then
  clang-format -i --style=file "${files[@]}"
  exit 0
fi
changed=0
lines=0
for f in "${files[@]}"; do
  n=$(clang-format --style=file "$f" | diff "$f" - | grep -c '^>' || true)
  if [ "$n" -gt 0 ]; then
    echo "$f: $n lines"
    changed=$((changed + 1))
    lines=$((lines + n))
  fi
done
if [ $changed -gt 0 ]; then
  echo "format.sh: $changed of ${#files[@]} files ($lines lines) differ from .clang-format" >&2
  exit 1
fi
