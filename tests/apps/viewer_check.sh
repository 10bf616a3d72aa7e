#!/usr/bin/env bash
# Issue 19: the run viewer of the paper's rectangle run, checked in headless Chromium by
# tests/apps/viewer_browser.py. SKINSIM SOURCE_DIR. Exit 77 (CTest: skipped) only when no
# Chromium is installed (tools/setup.sh installs it). SKINSIM_UPDATE_DOCS=1 also writes the
# three screenshots into docs/ (docs/viewer.md).
set -euo pipefail
skinsim="$1"; root="$2"
chromium="${SKINSIM_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}"
if [ -z "$chromium" ]; then echo "viewer: no chromium installed: skipped"; exit 77; fi
fail() { echo "FAIL: $*"; exit 1; }
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
"$skinsim" run "$root/scenarios/paper/rectangle.yaml" -o "$tmp/run" --no-plot -q > /dev/null
page="$tmp/run/viewer.html"
[ -s "$page" ] || fail "skinsim run wrote no viewer.html"
# Self-contained: no file, script, style or image from elsewhere.
if grep -Eiq '<(script|link|img|iframe)[^>]*(src|href)=' "$page"; then fail "the page loads something"; fi
# `skinsim view` writes the same page again from the folder's files.
cp "$page" "$tmp/first.html"
"$skinsim" view "$tmp/run" > /dev/null
cmp -s "$tmp/first.html" "$page" || fail "skinsim view wrote another page than skinsim run"
python3 "$root/tests/apps/viewer_browser.py" "$chromium" "$tmp/run" ${SKINSIM_UPDATE_DOCS:+"$root/docs"}
