#!/usr/bin/env bash
# Builds SUNDIALS, the version of the installed libsundials-dev, from Debian's own source
# package with optimisation (Release, -O2) into PREFIX (default build/_deps/sundials), where
# CMake finds it before the system copy (CMakeLists.txt, SKINSIM_SUNDIALS_ROOT). Debian's
# libraries are compiled without optimisation (its debian/rules replaces CMAKE_C_FLAGS and
# sets no build type), which made CVODE's small vector and matrix loops most of its cost.
# Only what skinsim links is built: CVODE with the serial N_Vector, the dense SUNMatrix,
# the dense SUNLinearSolver and the Newton / fixed-point nonlinear solvers, static and PIC.
# Skipped when PREFIX already holds a build of the same Debian version.
# Usage: tools/build_sundials.sh [PREFIX]   (run by tools/setup.sh; needs root or sudo
# once, to add a deb-src entry to apt's sources when none serves this release).
set -euo pipefail
prefix=$(realpath -m "${1:-$(dirname "$0")/../build/_deps/sundials}")  # before the cd
cd "$(dirname "$0")/.."
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
die() {
  echo "tools/build_sundials.sh: error: $*" >&2
  exit 1
}

version=$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null) ||
  die "libsundials-dev is not installed (tools/setup.sh installs it first)"
stamp="$prefix/skinsim-sundials-version"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ]; then
  echo "SUNDIALS $version (optimised) already built in $prefix"
  exit 0
fi

# The source package must come from the machine's own apt sources: derive deb-src entries
# from the enabled deb entries of this Debian release (no other host is named).
has_source() { apt-cache showsrc sundials 2>/dev/null | grep -qxF "Version: $version"; }
add_deb_src() {
  local codename
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  [ -n "$codename" ] || die "no VERSION_CODENAME in /etc/os-release"
  local d=/etc/apt/sources.list.d deb822 oneline
  # deb822 stanzas whose Types has deb and whose Suites are this release's, as deb-src.
  deb822=$(find "$d" -maxdepth 1 -name '*.sources' ! -name 'skinsim-deb-src.sources' \
    -exec awk -v cn="$codename" '
      function flush() { if (deb && rel && n) { for (i = 1; i <= n; i++) print l[i]; print "" }
                         n = 0; deb = 0; rel = 0 }
      /^[[:space:]]*$/ { flush(); next }
      /^[[:space:]]*#/ { next }
      tolower($1) == "types:" { for (i = 2; i <= NF; i++) if ($i == "deb") deb = 1
                                l[++n] = "Types: deb-src"; next }
      tolower($1) == "suites:" { for (i = 2; i <= NF; i++)
                                   if ($i == cn || index($i, cn "-") == 1) rel = 1 }
      tolower($1) == "enabled:" && tolower($2) == "no" { deb = 0; n = -1000 }
      { l[++n] = $0 }
      END { flush() }' {} +)
  # One-line entries (sources.list, *.list) of this release, as deb-src.
  oneline=$(cat /etc/apt/sources.list "$d"/*.list 2>/dev/null |
    awk -v cn="$codename" '$1 == "deb" { s = ($2 ~ /^\[/) ? 4 : 3
      while ($2 ~ /^\[/ && $2 !~ /\]$/ && s <= NF) s++   # options with spaces
      if ($s == cn || index($s, cn "-") == 1) { sub(/^deb/, "deb-src"); print } }' || true)
  [ -n "$deb822$oneline" ] ||
    die "no enabled deb entry for Debian $codename in apt's sources to derive a deb-src entry from"
  echo "tools/build_sundials.sh: adding deb-src entries for $codename (from apt's own sources)"
  [ -z "$deb822" ] || printf '%s\n' "$deb822" | $SUDO tee "$d/skinsim-deb-src.sources" >/dev/null
  [ -z "$oneline" ] || printf '%s\n' "$oneline" | $SUDO tee "$d/skinsim-deb-src.list" >/dev/null
  $SUDO apt-get update
}
has_source || add_deb_src
has_source || die "apt has no source package sundials=$version even with deb-src entries"

work="$prefix-src"
rm -rf "$work" "$prefix"
mkdir -p "$work"
(cd "$work" && apt-get source --only-source "sundials=$version") ||
  die "apt-get source sundials=$version failed (network, or the version left the archive)"
src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'sundials-*' | head -n 1)
[ -n "$src" ] || die "apt-get source left no sundials-* folder in $work"

# The index size and precision are SUNDIALS' defaults, as in Debian's build (the headers
# installed here are the ones skinsim compiles against).
log="$work/build.log"
failed() { tail -n 30 "$log" >&2; die "$1 SUNDIALS failed (log: $log)"; }
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF \
  -DBUILD_KINSOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DBUILD_BENCHMARKS=OFF \
  -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF -DENABLE_LAPACK=OFF \
  -DENABLE_KLU=OFF -DENABLE_SUPERLUMT=OFF -DENABLE_HYPRE=OFF -DENABLE_PETSC=OFF \
  -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF \
  -DSUNDIALS_INDEX_SIZE=64 -DSUNDIALS_PRECISION=double >"$log" 2>&1 || failed configuring
cmake --build "$work/build" -j"$(nproc)" >>"$log" 2>&1 || failed building
cmake --install "$work/build" >>"$log" 2>&1 || failed installing
echo "$version" >"$stamp"  # last: a half-finished build is redone next time
rm -rf "$work"
echo "SUNDIALS $version (optimised) built in $prefix"
