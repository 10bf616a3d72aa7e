#!/usr/bin/env bash
# Wall time of `skinsim run` as a user sees it (issue 17): the minimum of N runs of a
# scenario, with and without plots and viewer, with the receiver table cache warm (the
# tables already on disk) and cold (an empty SKINSIM_CACHE_DIR, so the tables are built),
# for one or more binaries run alternately (so a machine whose speed drifts treats them
# alike). Prints a table, simulated seconds per wall second, and the output folder's size.
#
#   bench/cli/time_run.sh [-n RUNS] [-s SCENARIO] [--cold] BINARY [BINARY...]
#   e.g. bench/cli/time_run.sh -n 5 /work/main/build/apps/skinsim build/apps/skinsim
set -euo pipefail

runs=5
scenario=scenarios/paper/rectangle.yaml
cold=0
bins=()
while [ $# -gt 0 ]; do
  case "$1" in
    -n) runs=$2; shift 2 ;;
    -s) scenario=$2; shift 2 ;;
    --cold) cold=1; shift ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) bins+=("$1"); shift ;;
  esac
done
[ ${#bins[@]} -gt 0 ] || { echo "usage: $0 [-n RUNS] [-s SCENARIO] [--cold] BINARY..." >&2; exit 2; }

work=$(mktemp -d /tmp/skinsim-time-run.XXXXXX)
trap 'rm -rf "$work"' EXIT

# variant name and its options
variants=("no plots:--no-plot --no-viewer" "no plots, viewer:--no-plot" "plots and viewer:")
now() { date +%s.%N; }

declare -A best simulated size
for ((r = 0; r < runs; ++r)); do
  for ((b = 0; b < ${#bins[@]}; ++b)); do
    for v in "${variants[@]}"; do
      name=${v%%:*}
      opts=${v#*:}
      cache_env=()
      if [ "$cold" = 1 ]; then
        rm -rf "$work/cache"
        mkdir -p "$work/cache"
        cache_env=(env "SKINSIM_CACHE_DIR=$work/cache")
      fi
      out="$work/out-$b"
      t0=$(now)
      # shellcheck disable=SC2086
      "${cache_env[@]}" "${bins[$b]}" run "$scenario" -o "$out" --force -q $opts >"$work/log" 2>&1 ||
        { cat "$work/log" >&2; echo "run failed: ${bins[$b]} $opts" >&2; exit 1; }
      t1=$(now)
      dt=$(echo "$t1 - $t0" | bc -l)
      key="$b|$name"
      if [ -z "${best[$key]:-}" ] || [ "$(echo "$dt < ${best[$key]}" | bc -l)" = 1 ]; then
        best[$key]=$dt
      fi
      simulated[$b]=$(sed -n 's/.* \([0-9.e+-]*\) s simulated in .*/\1/p' "$work/log")
      size[$key]=$(du -sb "$out" | cut -f1)
    done
  done
done

printf '%s, min of %d runs, %s cache\n' "$scenario" "$runs" "$([ "$cold" = 1 ] && echo cold || echo warm)"
printf '| binary | outputs | wall s | simulated s per wall s | folder MB |\n|---|---|---|---|---|\n'
for ((b = 0; b < ${#bins[@]}; ++b)); do
  for v in "${variants[@]}"; do
    name=${v%%:*}
    key="$b|$name"
    printf '| %s | %s | %.3f | %.0f | %.2f |\n' "${bins[$b]}" "$name" "${best[$key]}" \
      "$(echo "${simulated[$b]} / ${best[$key]}" | bc -l)" "$(echo "${size[$key]} / 1000000" | bc -l)"
  done
done
