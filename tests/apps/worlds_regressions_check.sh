#!/usr/bin/env bash
# The generated worlds that showed each root cause of issue 15 (scenarios/worlds/, docs/
# controller.md) run through the whole co-simulation and must meet their expect: block.
set -euo pipefail
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
for f in "$root"/scenarios/worlds/*.yaml; do
  name="$(basename "$f" .yaml)"
  if ! "$skinsim" run "$f" -o "$tmp/$name" --no-plot > "$tmp/$name.log" 2>&1; then
    echo "$name: expectation not met"; cat "$tmp/$name.log"; exit 1
  fi
done
