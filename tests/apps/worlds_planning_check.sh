#!/usr/bin/env bash
# Planning on generated worlds through the whole co-simulation (issue 15, docs/worlds.md):
# runs a study of kind worlds and checks its tally against the floor this build reached
# (docs/experiments.md, "Random worlds"): at least MIN_CORRECT correct verdicts and at most
# MAX_CONTACT cases that touched an obstacle, MAX_TIMEOUT leg timeouts, no errors. The
# floors are ratchets: raise them as the planner improves; a drop is a regression.
#   worlds_planning_check.sh SKINSIM STUDY.yaml MIN_CORRECT MAX_CONTACT MAX_TIMEOUT
set -euo pipefail
skinsim="$1"; study="$2"; min_correct="$3"; max_contact="$4"; max_timeout="$5"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" study "$study" -o "$tmp/out" -j 2 -q
python3 - "$tmp/out/summary.json" "$min_correct" "$max_contact" "$max_timeout" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["tally"]
min_correct, max_contact, max_timeout = map(int, sys.argv[2:5])
print("tally:", {k: v for k, v in t.items() if k != "failures"})
for f in t["failures"]:
    print("  failed:", f["world"], "expected", f["expected"], "got", f["got"])
bad = []
if t["correct"] < min_correct: bad.append(f"correct {t['correct']} < {min_correct}")
if t["contact"] > max_contact: bad.append(f"contact {t['contact']} > {max_contact}")
if t["timeout"] > max_timeout: bad.append(f"timeout {t['timeout']} > {max_timeout}")
if t["error"] > 0: bad.append(f"error {t['error']}")
if bad:
    sys.exit("worlds planning: " + "; ".join(bad))
PY
