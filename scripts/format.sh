#!/usr/bin/env bash
# The C++ sources in VTK's style (.clang-format at the top level).
#   bash scripts/format.sh                 reformat every tracked .h/.cxx in place
#   bash scripts/format.sh --check [PROG]  list the files that differ; exit 1 if any (ctest
#                                          FractureFormat runs this)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
format=${1:-clang-format}
mapfile -t files < <(git ls-files '*.h' '*.cxx' '*.txx')
if [ "$check" -eq 0 ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
differ=()
for f in "${files[@]}"; do
  "$format" --dry-run --Werror "$f" >/dev/null 2>&1 || differ+=("$f")
done
if [ ${#differ[@]} -gt 0 ]; then
  echo "Not in VTK's style (.clang-format): ${differ[*]}"
  echo "Fix: bash scripts/format.sh"
  exit 1
fi
echo "format: ${#files[@]} C++ files in VTK's style"
