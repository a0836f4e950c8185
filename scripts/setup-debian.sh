#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds, tests and runs with.
# Idempotent: on a machine that already has them it is a quick no-op.
set -euo pipefail
packages=(
  paraview paraview-dev python3-paraview qtbase5-dev libqt5svg5-dev qttools5-dev
  libqt5opengl5-dev qtxmlpatterns5-dev-tools libutfcpp-dev libhdf5-dev libavformat-dev
  libavcodec-dev libavutil-dev libswscale-dev libswresample-dev libgl2ps-dev libnetcdf-dev
  libgdal-dev libglew-dev libtheora-dev libogg-dev liblz4-dev libdouble-conversion-dev
  libtiff-dev mpi-default-dev libtet1.5-dev tetgen libeigen3-dev libopenvdb-dev
  libboost-iostreams-dev libtbb-dev xvfb xauth mesa-utils python3-pytest python3-numpy
  cmake ninja-build g++ libopenvdb-tools python3-openvdb openmpi-bin calculix-ccx
  clang-format
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
