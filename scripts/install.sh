#!/usr/bin/env bash
# Installs what grainczm needs from Debian 12's packages (skipping what is
# already there), then configures and builds it (Release) in build/.
# Usage: bash scripts/install.sh        (as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake git
  libdeal.ii-dev          # deal.II 9.4 with Trilinos, MPI, p4est, HDF5, gmsh, CGAL
  gmsh libgmsh-dev        # meshing, C++ API
  libeigen3-dev           # fits of the lab measurements
  libhdf5-dev             # statistics output
  numdiff                 # tolerant comparison of outputs
  openmpi-bin             # mpirun: runs on more than one process
  libopenblas0-serial     # BLAS and LAPACK for MUMPS's factorizations: the
                          # implicit solver's steps 1.6 times as fast as on
                          # the reference BLAS (doc/performance.md)
  libgtest-dev            # unit tests
  clang-format            # scripts/check_format.sh
  python3 python3-matplotlib  # plots (scripts/plot_*.py)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" ||
    missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install.sh: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "install.sh: all packages present"
fi

jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 ||
  { cat build.log; exit 1; }
cmake --build build -j "$jobs" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "install.sh: built build/grainczm (log: build.log)"
