#!/usr/bin/env bash
# `skinsim worlds generate` and a small study of kind worlds end to end (docs/worlds.md,
# docs/studies.md): reproducible files (same seed -> same bytes, world i independent of the
# set), each loading with `skinsim validate`, impossible requests exit 2 writing nothing,
# and a 3-world study (2 deg oracle grid, for speed) with a 1 s and a 60 s leg timeout whose cases carry the generated
# worlds' labels, the tally columns and summary, and a gallery plot per failed case.
set -euo pipefail
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" worlds generate --seed 7 --count 3 --step-deg 2 -o "$tmp/a" -q > /dev/null
"$skinsim" worlds generate --seed 7 --count 3 --step-deg 2 -o "$tmp/b" -q --threads 1 > /dev/null
diff -r "$tmp/a" "$tmp/b"
"$skinsim" worlds generate --seed 7 --first 1 --count 2 --step-deg 2 -o "$tmp/c" -q > /dev/null
cmp "$tmp/a/world-0001.yaml" "$tmp/c/world-0001.yaml"
cmp "$tmp/a/world-0002.yaml" "$tmp/c/world-0002.yaml"
for f in "$tmp"/a/world-*.yaml; do "$skinsim" validate "$f" > /dev/null; done
[ "$(wc -l < "$tmp/a/worlds.csv")" -eq 4 ] || { echo "worlds.csv: expected 3 rows"; exit 1; }
for bad in "--obstacles 0..0" "--obstacles 3..2" "--obstacles 1..9" "--count 0"; do
  rc=0
  if [[ "$bad" == "--count 0" ]]; then
    "$skinsim" worlds generate --seed 7 --count 0 -o "$tmp/bad" -q 2> /dev/null || rc=$?
  else
    "$skinsim" worlds generate --seed 7 --count 2 $bad -o "$tmp/bad" -q 2> /dev/null || rc=$?
  fi
  [ "$rc" -eq 2 ] || { echo "worlds generate $bad: expected exit 2, got $rc"; exit 1; }
  [ ! -e "$tmp/bad" ] || { echo "worlds generate $bad wrote $tmp/bad"; exit 1; }
done

cat > "$tmp/study.yaml" <<YAML
study: {name: worlds-check, kind: worlds, base_scenario: $root/scenarios/reference.yaml}
worlds: {seed: 7, count: 3, step_deg: 2}
parameters:
  - {key: host.leg_timeout, values: [1 s, 60 s]}
YAML
"$skinsim" study "$tmp/study.yaml" -o "$tmp/out" -j 2 -q
csv="$tmp/out/results.csv"
col() { head -1 "$csv" | tr ',' '\n' | sed 's/ \[.*\]$//' | grep -n -x "$1" | cut -d: -f1; }
for c in world correct wrong_verdict timeout contact min_clearance_m time_to_verdict_s \
         path_length_rad bound_rad path_bound_ratio world_id expected got outcome; do
  [ -n "$(col "$c")" ] || { echo "results.csv: no column $c"; exit 1; }
done
[ "$(($(wc -l < "$csv") - 1))" -eq 6 ] || { echo "expected 6 cases"; exit 1; }
# Each case's expected label is its world's label in the generated set.
awk -F, -v id="$(col world_id)" -v ex="$(col expected)" -v to="$(col timeout)" \
    -v lt="$(col host.leg_timeout)" '
  FNR == 1 { next }
  FILENAME ~ /worlds.csv$/ { label[$1] = $3; next }
  label[$id] != $ex { print "case " $1 ": expected " $ex ", the set says " label[$id]; bad = 1 }
  $lt == 1 && $to != 1 { print "case " $1 ": a 1 s leg did not time out"; bad = 1 }
  END { exit bad }' "$tmp/a/worlds.csv" "$csv"
python3 - "$tmp/out" <<'PY'
import json, os, sys
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
t = s["tally"]
n = t["correct"] + t["wrong"] + t["timeout"] + t["contact"] + t["error"]
assert n == t["cases"] == 6, t
assert t["timeout"] >= 3, t
for k in ("worst_path_bound_ratio", "min_clearance_m", "max_time_to_verdict_s"):
    assert k in t, k
assert len(s["gallery"]) == len(t["failures"]) == 6 - t["correct"], s["gallery"]
for g in s["gallery"]:
    assert os.path.getsize(os.path.join(out, g)) > 1000, g
PY
echo "worlds: generate and a 6-case study ok"
