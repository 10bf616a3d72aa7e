#!/usr/bin/env bash
# Study scaling as a user meets it (issue 17 part 4, docs/performance.md): wall time of
# `skinsim study bench/cli/study_scaling.yaml` (48 whole rectangle runs, about 0.15 s CPU each) with 1 worker
# thread, 2 worker threads, 1 MPI rank and 2 MPI ranks of 1 thread each; efficiency =
# T1 / (N x TN), the MPI rows also against the 1-rank run (mpirun's own start-up in both).
# The variants run alternately, REPEAT rounds, and each row is the minimum.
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

# Wall time (s) of one run of the command in "$@".
once() {
  local t0 t1
  rm -rf "$tmp/out"
  t0=$(date +%s.%N)
  "$@" > /dev/null 2> "$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }'
}
min() { awk -v w="$1" -v b="$2" 'BEGIN { if (b == "" || w < b) print w; else print b }'; }
study=("$skinsim" study "$here/study_scaling.yaml" -o "$tmp/out" --force --no-plot -q)
have_mpi=""
command -v mpirun > /dev/null && have_mpi=1
t1="" t2="" m1="" m2=""
for _ in $(seq "$repeat"); do
  w=$(once "${study[@]}" -j 1); t1=$(min "$w" "$t1"); echo "  1 thread: $w s" >&2
  w=$(once "${study[@]}" -j 2); t2=$(min "$w" "$t2"); echo "  2 threads: $w s" >&2
  [ -n "$have_mpi" ] || continue
  w=$(once mpirun -n 1 "${study[@]}" -j 1); m1=$(min "$w" "$m1"); echo "  1 rank: $w s" >&2
  w=$(once mpirun -n 2 "${study[@]}" -j 1); m2=$(min "$w" "$m2"); echo "  2 ranks: $w s" >&2
done
printf '| workers | wall (s, min of %s) | speed-up | efficiency |\n|---|---|---|---|\n' "$repeat"
printf '| 1 thread | %.2f | 1 | 100 %% |\n' "$t1"
row() { awk -v n="$1" -v t1="$3" -v t="$2" \
  'BEGIN { printf "| %s | %.2f | %.2f | %.0f %% |\n", n, t, t1 / t, 100 * t1 / (2 * t) }'; }
row "2 threads" "$t2" "$t1"
if [ -n "$have_mpi" ]; then
  printf '| 1 MPI rank (`mpirun -n 1`) | %.2f | %.2f | %.0f %% |\n' "$m1" \
    "$(awk -v a="$t1" -v b="$m1" 'BEGIN { print a / b }')" "$(awk -v a="$t1" -v b="$m1" 'BEGIN { print 100 * a / b }')"
  row "2 MPI ranks x 1 thread, against 1 thread" "$m2" "$t1"
  row "2 MPI ranks x 1 thread, against 1 rank" "$m2" "$m1"
fi
