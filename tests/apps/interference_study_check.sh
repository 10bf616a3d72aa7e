#!/usr/bin/env bash
# Runs the CI-size interference study (studies/interference-ci.yaml) through
# `skinsim study` and checks its results table against what the bench must show
# (docs/interference.md): no coupling at the non-facing angle (error exactly 0), the facing
# pair hit at every frequency difference, the beat smaller 3 kHz away than at 0-100 Hz, the
# plots drawn, a resume that recomputes nothing and reproduces the table byte for byte, and
# the same table from one worker thread as from two.
set -euo pipefail
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" study "$root/studies/interference-ci.yaml" -o "$tmp/out" -j 2 -q
csv="$tmp/out/results.csv"
test -f "$tmp/out/summary.json"
ls "$tmp/out/plots/"*line_error_counts_max.* >/dev/null
ls "$tmp/out/plots/"*map_error_counts_max.* >/dev/null
# Column numbers by header name (the units in brackets are ignored).
col() { head -1 "$csv" | tr ',' '\n' | sed 's/ \[.*\]$//' | grep -n -x "$1" | cut -d: -f1; }
t2=$(col interference.theta2_deg); df=$(col interference.df_hz); err=$(col error_counts_max)
path=$(col light_path)
rows=$(($(wc -l < "$csv") - 1))
[ "$rows" -eq 8 ] || { echo "expected 8 cases, got $rows"; exit 1; }
awk -F, -v t2="$t2" -v df="$df" -v err="$err" -v path="$path" '
  NR == 1 { next }
  $t2 == 150 && ($err != 0 || $path != "none") { print "theta2 150: expected no light and error 0, got " $err; bad = 1 }
  $t2 == 153 && ($err <= 1 || $path != "direct") { print "theta2 153 df " $df ": expected a direct hit, got error " $err; bad = 1 }
  $t2 == 153 && $df <= 100 { low = low > $err ? low : $err }
  $t2 == 153 && $df == 3000 { far = $err }
  END {
    if (!(far < 0.5 * low)) { print "expected the 3 kHz beat below half the 0-100 Hz error: " far " vs " low; bad = 1 }
    exit bad
  }' "$csv"
cp "$csv" "$tmp/first.csv"
out=$("$skinsim" study "$root/studies/interference-ci.yaml" -o "$tmp/out" --resume -q 2>&1 || true)
echo "$out" | grep -q "0 computed" || { echo "resume recomputed cases: $out"; exit 1; }
cmp "$csv" "$tmp/first.csv"
# One worker thread gives the same table as two.
"$skinsim" study "$root/studies/interference-ci.yaml" -o "$tmp/one" -j 1 -q --no-plot
cmp "$tmp/one/results.csv" "$tmp/first.csv"
echo "interference study: 8 cases ok"
