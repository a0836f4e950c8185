#!/usr/bin/env bash
# Installs what is missing (Debian 12), then configures and builds into $FRACTURE_BUILD_DIR
# (default: build/ in the checkout). FRACTURE_SANITIZE=1 builds with ASan + UBSan instead
# (default directory build-asan/).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup-debian.sh"
options=(-DCMAKE_BUILD_TYPE=Release)
default_dir="$root/build"
if [ "${FRACTURE_SANITIZE:-0}" = 1 ]; then
  options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFRACTURE_ENABLE_SANITIZERS=ON)
  default_dir="$root/build-asan"
fi
build=${FRACTURE_BUILD_DIR:-$default_dir}
cmake -S "$root" -B "$build" -G Ninja "${options[@]}" >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build"
echo "$build"
