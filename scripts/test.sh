#!/usr/bin/env bash
# The test command: set up, build, and run the whole suite (C++ kernels, C++ filters and
# baseline images, pytest, pvpython with the plugin) through ctest under xvfb-run.
# FRACTURE_SANITIZE=1 runs the same suite on an AddressSanitizer + UBSan build.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(bash "$root/scripts/build.sh" | tail -n 1)
if [ "${FRACTURE_SANITIZE:-0}" = 1 ]; then
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
fi
cd "$build"
# -noreset: Xvfb otherwise resets whenever its last client leaves, and a test that connects
# in that moment fails ("bad X server connection"); parallel tests open and close many.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j 2 "$@"
