#!/usr/bin/env bash
# Installs every Debian package skinsim needs to build, test and plot, and builds an
# optimised SUNDIALS from its Debian source (tools/build_sundials.sh); chromium is for the
# run viewer's browser test (tests/apps/viewer_check.sh); gtkwave for vcd2fst (digital.fst)
# and fst2vcd (tests/apps/waves_check.sh).
# Safe to run twice: apt-get install is idempotent, the SUNDIALS build is cached.
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential dpkg-dev cmake ninja-build pkg-config git
  clang clang-tidy clang-format libclang-rt-14-dev
  libsundials-dev libeigen3-dev libode-dev libyaml-cpp-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox ngspice zlib1g-dev libdeflate-dev python3
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  chromium gtkwave
)
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${PACKAGES[@]}"
# SUNDIALS again, from the same version's Debian source with optimisation, into the build
# tree (build/_deps/sundials, where CMake looks first); skipped when already built.
bash "$(dirname "$0")/build_sundials.sh" "$(dirname "$0")/../build/_deps/sundials"
