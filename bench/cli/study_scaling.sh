#!/usr/bin/env bash
# Study scaling as a user meets it (issue 17 part 4, docs/performance.md): wall time of
# `skinsim study bench/cli/study_scaling.yaml` (48 whole rectangle runs, about 0.15 s CPU each) with 1 worker
# thread, 2 worker threads, and 2 MPI ranks of 1 thread each; efficiency = T1 / (N x TN).
# Run it on an otherwise idle machine: the figure is about the runner, and other load on
# the cores shows up as lost efficiency. Minimum of REPEAT runs (default 3).
#   bench/cli/study_scaling.sh [build/apps/skinsim] [REPEAT]
set -eu
skinsim="${1:-build/apps/skinsim}"
repeat="${2:-3}"
here="$(cd "$(dirname "$0")" && pwd)"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export SKINSIM_CACHE_DIR="$tmp/cache"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Warm the receiver table cache once, so that no variant pays for building it.
"$skinsim" run "$here/../../scenarios/paper/rectangle.yaml" -o "$tmp/warm" --no-plot --no-viewer -q --force > /dev/null

# Minimum wall time (s) of `repeat` runs of the command in "$@".
best() {
  local b="" t0 t1 w
  for _ in $(seq "$repeat"); do
    rm -rf "$tmp/out"
    t0=$(date +%s.%N)
    "$@" > /dev/null 2> "$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
    t1=$(date +%s.%N)
    w=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
    if [ -z "$b" ] || awk -v w="$w" -v b="$b" 'BEGIN { exit !(w < b) }'; then b=$w; fi
    echo "  $* : $w s" >&2
  done
  echo "$b"
}
study=("$skinsim" study "$here/study_scaling.yaml" -o "$tmp/out" --force --no-plot -q)
t1=$(best "${study[@]}" -j 1)
t2=$(best "${study[@]}" -j 2)
mpi=""
if command -v mpirun > /dev/null; then
  mpi=$(best mpirun -n 2 "${study[@]}" -j 1)
fi
printf '| workers | wall (s, min of %s) | speed-up | efficiency |\n|---|---|---|---|\n' "$repeat"
printf '| 1 thread | %.2f | 1 | 100 %% |\n' "$t1"
row() { awk -v n="$1" -v t1="$t1" -v t="$2" \
  'BEGIN { printf "| %s | %.2f | %.2f | %.0f %% |\n", n, t, t1 / t, 100 * t1 / (2 * t) }'; }
row "2 threads" "$t2"
[ -z "$mpi" ] || row "2 MPI ranks x 1 thread" "$mpi"
