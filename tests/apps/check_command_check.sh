#!/usr/bin/env bash
# `skinsim check` (docs/verification.md): exit 0 and no finding on the reference, paper and
# worlds regression scenarios, exit 1 with the finding's id on each check's fault scenario, exit 2 with
# FILE:LINE:COL on a bad key; `skinsim timing` fails on a fault scenario with the finding in
# its report and timing.json, and `expect.timing_pass: false` turns that failure into exit 0.
set -u
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export SKINSIM_CACHE_DIR="$tmp/cache"
fail() { echo "FAIL: $*"; exit 1; }
passed=0

for f in "$root/scenarios/reference.yaml" "$root"/scenarios/paper/*.yaml "$root"/scenarios/worlds/*.yaml; do
  out="$("$skinsim" check "$f")"; rc=$?
  [ $rc -eq 0 ] || fail "$f: exit $rc: $out"
  echo "$out" | grep -q 'consistent, no finding' || fail "$f: $out"
  passed=$((passed + 1))
done

while read -r file id; do
  out="$("$skinsim" check "$root/scenarios/faults/$file")"; rc=$?
  [ $rc -eq 1 ] || fail "$file: exit $rc: $out"
  echo "$out" | grep -q "^$id " || fail "$file: no $id in: $out"
  passed=$((passed + 1))
done <<'LIST'
check_unpolled_module.yaml poll.unpolled-pair
check_dead_zone.yaml coverage.dead-zone
check_equal_vco_rates.yaml vco.rates-too-close
check_adc_reference.yaml adc.lsb-mismatch
check_velocity_scale.yaml planner.velocity-scale-mismatch
check_planner_geometry.yaml planner.geometry-mismatch
check_sharp_corner.yaml world.sharp-corner
LIST

# --set and --json; a finding from a --set alone.
out="$("$skinsim" check "$root/scenarios/reference.yaml" --set arm.servo.velocity_scale_deg_s=0.5 --json)"; rc=$?
[ $rc -eq 1 ] || fail "--set velocity scale: exit $rc"
echo "$out" | grep -q '"id": "planner.velocity-scale-mismatch"' || fail "--json: $out"
echo "$out" | grep -q '"consistent": false' || fail "--json consistent: $out"
passed=$((passed + 1))

# Bad input: the loader's FILE:LINE:COL, exit 2.
printf 'hardware:\n  adc:\n    vref: 5\n' > "$tmp/bad.yaml"
err="$("$skinsim" check "$tmp/bad.yaml" 2>&1 >/dev/null)"; rc=$?
[ $rc -eq 2 ] || fail "bad key: exit $rc"
echo "$err" | grep -q "bad.yaml:3:5: error: hardware.adc.vref: unknown key" || fail "bad key: $err"
passed=$((passed + 1))

# timing: the finding fails the verification and is in the report.
"$skinsim" timing "$root/scenarios/faults/check_unpolled_module.yaml" -o "$tmp/t" --runs 1 \
  --sim-time '0.3 s' --no-plot -q > "$tmp/t.txt"; rc=$?
[ $rc -eq 1 ] || fail "timing on the unpolled module: exit $rc: $(cat "$tmp/t.txt")"
grep -q 'FAILED: poll.unpolled-pair' "$tmp/t.txt" || fail "timing stdout: $(cat "$tmp/t.txt")"
grep -q 'poll.unpolled-pair' "$tmp/t/timing_report.md" || fail "timing_report.md lacks the finding"
grep -q '"consistency_findings": \[' "$tmp/t/timing.json" || fail "timing.json lacks the findings"
grep -q '"pass": false' "$tmp/t/timing.json" || fail "timing.json pass"
passed=$((passed + 1))
"$skinsim" timing "$root/scenarios/faults/check_unpolled_module.yaml" -o "$tmp/t2" --runs 1 \
  --sim-time '0.3 s' --no-plot -q --set expect.timing_pass=false > /dev/null; rc=$?
[ $rc -eq 0 ] || fail "timing with expect.timing_pass false: exit $rc"
passed=$((passed + 1))

echo "$passed passed, 0 failed: skinsim check and the checks in skinsim timing"
