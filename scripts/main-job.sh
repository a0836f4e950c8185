#!/usr/bin/env bash
# The main job: set up, build, then simulate the bundled `glass` scene (tetrahedralize,
# simulate, render) into $1 (default out/): out/glass.pvd with its frames, summary.json,
# glass.png (last frame), PNGs of the first, middle and last frames, glass.ogv (animation)
# and glass.vdb (the last frame's fragments as OpenVDB level sets).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(bash "$root/scripts/build.sh" | tail -n 1)
out=${1:-$root/out}
mkdir -p "$out"
PYTHONPATH="$build/lib/python3/dist-packages" xvfb-run -a /usr/bin/python3 -m fracture \
  simulate glass --out "$out"
