#!/usr/bin/env bash
# Installs every Debian package skinsim needs to build, test and plot (chromium: the
# run viewer's browser test, tests/apps/viewer_check.sh).
# Safe to run twice: apt-get install is idempotent.
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  clang clang-tidy clang-format libclang-rt-14-dev
  libsundials-dev libeigen3-dev libode-dev libyaml-cpp-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox ngspice zlib1g-dev python3
  libopenmpi-dev openmpi-bin
  chromium
)
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${PACKAGES[@]}"
