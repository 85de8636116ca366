#!/usr/bin/env bash
# Checks that the C and C++ sources are formatted as .clang-format says, changing nothing.
#
#   bash scripts/format-check.sh [FILE...]
#
# Without arguments: every .c/.cc/.cpp/.h/.hpp file under src/ include/ tests/
# benchmarks/ fuzz/ (not shaders, not tests/node_modules). Runs Debian's clang-format 14
# (scripts/bootstrap.sh installs it) with --dry-run -Werror: prints each difference as a
# warning naming file and line, and exits 1 if there is any, 2 if clang-format is missing.
# To apply the style instead: the same file list with `clang-format -i`.
set -euo pipefail
cd "$(dirname "$0")/.."

CLANG_FORMAT="${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format || true)}"
if [ -z "$CLANG_FORMAT" ]; then
  echo "format-check: clang-format not found (bash scripts/bootstrap.sh deps installs it)" >&2
  exit 2
fi

if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(find src include tests benchmarks fuzz -name node_modules -prune -o -type f \
    \( -name '*.c' -o -name '*.cc' -o -name '*.cpp' -o -name '*.h' -o -name '*.hpp' \) -print | sort)
fi
[ ${#files[@]} -gt 0 ] || { echo "format-check: no C/C++ files found" >&2; exit 2; }

if "$CLANG_FORMAT" --style=file --dry-run -Werror "${files[@]}"; then
  echo "format-check: ${#files[@]} files match .clang-format"
else
  echo "format-check: files differ from .clang-format (see above)" >&2
  exit 1
fi
