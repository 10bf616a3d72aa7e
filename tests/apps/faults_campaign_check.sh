#!/usr/bin/env bash
# The fault campaigns (issue 16 part 4, docs/verification.md "Fault campaigns"): runs a
# campaign study (default studies/faults-campaign.yaml) and checks that the fault-free base
# raises no alarm, that the four seeded timing faults of scenarios/faults/ and the seeded
# misses of issue 16 part 1 (as mutations of the base, when the study has them) are caught
# by the analysis, that every caught case names its cause with a time or numbers, and the
# score against the floors this build reached (ratchets: raise them as the checks improve).
#   faults_campaign_check.sh SKINSIM SOURCE_DIR [STUDY MIN_CASES MIN_CAUGHT MIN_FRACTION]
set -euo pipefail
skinsim="$1"; root="$2"
study="${3:-studies/faults-campaign.yaml}"; min_cases="${4:-77}"; min_caught="${5:-50}"
# 0.94 since the fresh design mutations joined (3 misses of 53 with a consequence).
min_fraction="${6:-0.94}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" study "$root/$study" -o "$tmp/out" -j 2 -q
python3 - "$tmp/out" "$study" "$min_cases" "$min_caught" "$min_fraction" <<'PY'
import csv, json, re, sys
out, study = sys.argv[1], sys.argv[2]
min_cases, min_caught, min_fraction = int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
t = json.load(open(out + "/summary.json"))["campaign"]
rows = list(csv.DictReader(open(out + "/results.csv")))
print(study, "campaign:", {k: v for k, v in t.items() if k != "not_caught"})
for r in rows:
    if r["class"] in ("missed", "consequence-free"):
        print(f"  {r['class']}: {r['change']}: {r['cause'][:150]}")
bad = []
if t["base"]["class"] != "no-alarm": bad.append("the base: " + t["base"]["class"] + ": " + t["base"]["text"])
if t["cases"] < min_cases: bad.append(f"{t['cases']} cases < {min_cases}")
seeded = {"controller.senscon.dwell_s=0.0025": "poll_within_servo_cycle",
          "controller.senscon.dwell_s=0.0001": "adc_after_settling",
          "hardware.costs[5].worst_s=0.0018": "planner_no_overrun",
          "controller.planner.max_speed_deg_s=40": "reaction_obstacle_to_motion",
          # issue 16 part 1: limits and budget from the configuration (docs/timing.md)
          "computers.puma.period=60 ms": "reaction_obstacle_to_motion",
          "computers.planner.period=40 ms": "planner_step_deadline",
          "controller.senscon.detect_code_threshold=123": "reaction_obstacle_to_motion",
          "controller.planner.reference_v=2": "reaction_obstacle_to_motion",
          "arm.servo.velocity_scale_deg_s=0.5": "reaction_obstacle_to_motion"}
caught = ("analysis", "monitor", "verdict")
for r in rows:
    if r["change"] in seeded and (r["class"] != "analysis" or not r["cause"].startswith(seeded[r["change"]])):
        bad.append(f"seeded {r['change']}: {r['class']}: {r['cause']}")
    if r["class"] in caught and not re.search(r"\d", r["cause"]):
        bad.append(f"case {r['index']} ({r['change']}): cause without numbers: {r['cause']}")
    if r["class"] not in caught + ("consequence-free", "missed", "no-alarm"):
        bad.append(f"case {r['index']} ({r['change']}): class {r['class']}")
found = {r["change"] for r in rows}
if "faults-campaign" in study:
    bad += [f"seeded {m} not in the campaign" for m in seeded if m not in found]
if t["caught_of_consequential"] < min_fraction:
    bad.append(f"caught of consequential {t['caught_of_consequential']:.3f} < {min_fraction}")
if t["caught"] < min_caught: bad.append(f"caught {t['caught']} < {min_caught}")
if bad:
    sys.exit("faults campaign: " + "; ".join(bad))
PY
