#!/usr/bin/env bash
# Regenerates the fault campaign's table in docs/verification.md (between the
# "campaign:begin" and "campaign:end" markers) from a run of studies/faults-campaign.yaml.
#   tools/verification_table.sh [SKINSIM [RUN_DIR]]   (default build/apps/skinsim; from the
#   repository root; RUN_DIR: a finished run of the campaign study, used instead of a new one)
set -euo pipefail
skinsim="${1:-build/apps/skinsim}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
out="${2:-$tmp/out}"
[ -n "${2:-}" ] || "$skinsim" study studies/faults-campaign.yaml -o "$out" -j 2 -q
python3 - docs/verification.md "$out/campaign.md" <<'PY'
import sys
doc, table = sys.argv[1], open(sys.argv[2]).read()
text = open(doc).read()
begin, end = "<!-- campaign:begin -->\n", "<!-- campaign:end -->"
i, j = text.index(begin) + len(begin), text.index(end)
open(doc, "w").write(text[:i] + table + text[j:])
PY
