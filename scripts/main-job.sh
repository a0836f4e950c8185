#!/usr/bin/env bash
# The main job: set up, build, then run the bundled scene and write results and pictures
# to $1 (default out/). Until the simulation lands this tetrahedralizes the bowl, writes
# its VTU and a clipped rendering, and prints a one-line JSON summary.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(bash "$root/scripts/build.sh" | tail -n 1)
out=${1:-$root/out}
mkdir -p "$out"
PYTHONPATH="$build/lib/python3/dist-packages" xvfb-run -a /usr/bin/python3 -m fracture \
  tetrahedralize bowl --relative-max-volume 5e-4 --out "$out/bowl.vtu" --png "$out/bowl.png"
