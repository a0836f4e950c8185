#!/bin/sh
# The kernels build and pass their unit tests without ParaView: configure SOURCE with
# FRACTURE_KERNELS_ONLY=ON into DIR, build it and run its tests.
# Usage: kernels_alone.sh CMAKE CTEST SOURCE DIR
set -e
cmake=$1 ctest=$2 source=$3 dir=$4
if ! { "$cmake" -S "$source" -B "$dir" -G Ninja -DFRACTURE_KERNELS_ONLY=ON \
         -DCMAKE_BUILD_TYPE=Release && "$cmake" --build "$dir"; } >"$dir.log" 2>&1; then
  tail -n 30 "$dir.log"
  echo "ERROR: the kernels alone (FRACTURE_KERNELS_ONLY) did not configure or build; see $dir.log"
  exit 1
fi
grep -q "^ParaView_DIR" "$dir/CMakeCache.txt" && { echo "ERROR: the kernels-only tree looked for ParaView"; exit 1; }
cd "$dir"
"$ctest" --output-on-failure
