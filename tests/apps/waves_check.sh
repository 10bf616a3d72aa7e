#!/usr/bin/env bash
# Issue 19 part 3: the waveforms of a short rectangle run (digital.vcd or digital.vcd.gz,
# digital.gtkw, digital.fst) checked by tests/apps/waves_check.py. SKINSIM SOURCE_DIR.
set -euo pipefail
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
# The default (digital.vcd.gz, no FST) and --full-traces (digital.vcd and digital.fst).
for full in "" --full-traces; do
  "$skinsim" run "$root/scenarios/paper/rectangle.yaml" -o "$tmp/run" --no-plot --no-viewer -q \
    --set sim.max_time=6 $full > /dev/null || [ $? -eq 1 ]
  python3 "$root/tests/apps/waves_check.py" "$tmp/run"
done
