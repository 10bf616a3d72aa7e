#!/usr/bin/env bash
# Runs scenarios/paper/NAME.yaml and compares it with traces/golden/NAME/ (the files the
# golden keeps: signals.csv, planner.csv; --only-golden-files) within
# traces/golden/tolerances.yaml. The run must also meet its expect: block (exit status 0).
set -euo pipefail
skinsim="$1"; root="$2"; name="$3"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" run "$root/scenarios/paper/$name.yaml" -o "$tmp/run" --no-plot -q
"$skinsim" trace diff "$root/traces/golden/$name" "$tmp/run" --only-golden-files \
  --tolerances "$root/traces/golden/tolerances.yaml" -o "$tmp/report.json"
