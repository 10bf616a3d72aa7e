#!/usr/bin/env bash
# The generated worlds that showed each root cause of issue 15 (scenarios/worlds/, docs/
# controller.md) and the torus-mode world run through the whole co-simulation and must meet
# their expect: block.
set -euo pipefail
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
for f in "$root"/scenarios/worlds/*.yaml; do
  name="$(basename "$f" .yaml)"
  if ! "$skinsim" run "$f" -o "$tmp/$name" --no-plot > "$tmp/$name.log" 2>&1; then
    echo "$name: expectation not met"; cat "$tmp/$name.log"; exit 1
  fi
done
# Torus: the arm reached the target across the +-180 deg seam, i.e. its true shoulder angle
# ends at the target's lift -130 + 360 = 230 deg (within the 0.5 deg target tolerance and
# the servo's settling), not at -130 deg the long way round through 0.
awk -F, '/^[0-9]/ { last = $3 } END {
  deg = last * 180 / 3.141592653589793
  if (deg < 229 || deg > 231) { printf "torus-wrap: final theta1 %.2f deg, expected 230\n", deg; exit 1 }
}' "$tmp/torus-wrap/signals.csv"
