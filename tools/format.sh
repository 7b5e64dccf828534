#!/usr/bin/env bash
# Applies .clang-format (clang-format 14, Debian 12) to every C++ file of the tree, or with --check
# lists the files whose formatting differs and exits 1 (the CTest `clang_format_clean`).
# The files are git's (tracked, and untracked but not ignored) in a clone, else every *.cpp / *.hpp /
# *.h outside build trees.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
format=${CLANG_FORMAT:-clang-format}
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  # Tracked and new (not ignored) files: a file about to be added is formatted and checked too.
  mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h' | sort -u)
else
  mapfile -t files < <(find . \( -path './build*' -o -path './out' -o -path './.git' -o -path '*/node_modules' \) -prune -o \
                            \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | sort)
fi
if [ "${1:-}" = "--check" ]; then
  # One run over every file; clang-format names each file that would change.
  if ! out=$("$format" --dry-run --Werror "${files[@]}" 2>&1); then
    echo "not formatted (run tools/format.sh):"
    grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<< "$out" | cut -d: -f1 | sort -u
    exit 1
  fi
  echo "${#files[@]} files formatted as .clang-format says"
else
  "$format" -i "${files[@]}"
fi
