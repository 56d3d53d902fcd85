#!/usr/bin/env bash
# Installs the Debian 12 packages MetaVol needs, only those that are missing.
# Safe to re-run; runs apt-get update at most once, non-interactively.
set -euo pipefail
packages=(
  cmake g++ make pkg-config          # toolchain
  libvtk9-dev libvtk9-qt-dev         # isosurfaces, 3D view
  qtbase5-dev libqt5opengl5-dev      # GUI
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev  # mesh volume cross-check, intervals, TOMS748, big ints
  nlohmann-json3-dev libcli11-dev    # scene files, command line
  libtbb-dev libeigen3-dev           # parallel subdivision, vectors
  libgtest-dev libbenchmark-dev      # tests and benchmarks
  xvfb xauth libgl1-mesa-dri openbox # windows under Xvfb on llvmpipe, openbox decorating them
  clang libclang-rt-14-dev           # libFuzzer and sanitizers
  dpkg-dev file                      # cpack -G DEB: dpkg-shlibdeps finds the runtime dependencies
  clang-format clang-tidy            # scripts/lint.sh: style (CI) and static checks
  blender                            # the Blender round trip's test (tests/blender), headless
  pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python module (python/), for Debian's Python
  python3-pytest jupyter-nbconvert python3-ipykernel python3-matplotlib  # its tests and the example notebook
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
