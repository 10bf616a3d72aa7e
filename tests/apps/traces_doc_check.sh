#!/usr/bin/env bash
# Issue 19 part 5: docs/traces.md lists exactly the files and CSV columns of a rectangle
# run (with plots and the viewer), and the other commands' CSVs keep the name_unit style.
set -euo pipefail
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" run "$root/scenarios/paper/rectangle.yaml" -o "$tmp/run" -q > /dev/null
python3 "$root/tests/apps/traces_doc_check.py" "$root/docs/traces.md" "$tmp/run"
"$skinsim" response "$root/scenarios/reference.yaml" -o "$tmp/resp" --no-plot > /dev/null
"$skinsim" cspace "$root/scenarios/paper/rectangle.yaml" -o "$tmp/cs" --step-deg 30 > /dev/null
"$skinsim" receiver --pulse-photocurrent-a 1e-7 --ambient-a 0 --duration-s 1e-4 \
  --sample-period-s 1e-5 -o "$tmp/rx" > /dev/null
"$skinsim" worlds generate --seed 1 --count 1 -o "$tmp/wg" > /dev/null 2>&1
python3 - "$tmp" <<'PY'
import csv, re, sys
unit = re.compile(r"^[a-z][a-z0-9_]*?(_(ns|s|m|in|rad|rad_s|deg|V|A|Hz|Nm|count))?$")
for f in ("resp/response.csv", "cs/cspace.csv", "rx/receiver.csv", "wg/worlds.csv"):
    with open(sys.argv[1] + "/" + f) as fh:
        header = next(csv.reader(l for l in fh if not l.startswith("#")))
    bad = [c for c in header if not unit.match(c)]
    if bad:
        sys.exit("FAIL: %s: columns not in the name_unit style: %s" % (f, bad))
print("CSV style: response, cspace, receiver, worlds headers are name_unit")
PY
