#!/usr/bin/env bash
# Writes the seed corpus of cli_fuzz (fuzz/corpus/cli/) from the ARGS of every case of the
# hostile-input corpus (tests/apps/hostile/*.cases): the shell words one a line, with $S,
# $F and $T kept for the harness to place in its sandbox (fuzz/cli_harness.h). Run it again
# after adding cases; the files are named by the case's file and line.
set -euo pipefail
cd "$(dirname "$0")/.."
out=fuzz/corpus/cli
mkdir -p "$out"
rm -f "$out"/hostile-*
S='$S' F='$F' T='$T'
for file in tests/apps/hostile/*.cases; do
  lineno=0
  while IFS= read -r line || [ -n "$line" ]; do
    lineno=$((lineno + 1))
    case "$line" in '' | '#'*) continue ;; esac
    IFS=$'\x1f' read -r _ argstr _ <<< "${line//::/$'\x1f'}"
    eval "args=($argstr)"
    [ ${#args[@]} -gt 0 ] || continue
    printf '%s\n' "${args[@]}" > "$out/hostile-$(basename "$file" .cases)-$lineno"
  done < "$file"
done
echo "$(ls "$out" | wc -l) seeds in $out"
