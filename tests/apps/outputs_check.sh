#!/usr/bin/env bash
# Outputs that used to be lost after the work was done (issue 21): a world without
# obstacles (infinite clearance, written as null), invalid UTF-8 in the scenario's name
# (written as U+FFFD), and the marker every output folder carries (docs/cli.md).
set -u
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export SKINSIM_CACHE_DIR="$tmp/cache"
fail() { echo "FAIL: $*"; exit 1; }

"$skinsim" run "$root/scenarios/reference.yaml" -o "$tmp/ref" -q --no-plot --set sim.max_time=2 > "$tmp/ref.txt"
rc=$?; [ $rc -le 1 ] || fail "no-obstacle run: exit $rc"
grep -q '"min_clearance_m": null' "$tmp/ref/summary.json" || fail "min_clearance_m: $(grep min_clearance "$tmp/ref/summary.json")"
grep -q 'no obstacle' "$tmp/ref.txt" || fail "run line: $(cat "$tmp/ref.txt")"
# The settings that change results are scenario keys: in summary.json and in scenario_hash.
grep -q '"arm_rk4_substeps": 2,' "$tmp/ref/summary.json" || fail "default arm_rk4_substeps: $(grep arm_rk4 "$tmp/ref/summary.json")"
"$skinsim" run "$root/scenarios/reference.yaml" -o "$tmp/exact" -q --no-plot --set sim.max_time=0.05 \
  --set sim.arm_rk4_substeps=0 --set sim.optics_reuse_below_m=0 --fidelity circuit > /dev/null
rc=$?; [ $rc -le 1 ] || fail "reference-approximation run: exit $rc"
for kv in '"arm_rk4_substeps": 0,' '"optics_reuse_below_m": 0.0,' '"fidelity": "circuit",'; do
  grep -qF "$kv" "$tmp/exact/summary.json" || fail "summary.json lacks $kv"
done
hash() { grep '"scenario_hash"' "$1/summary.json"; }
[ "$(hash "$tmp/ref")" != "$(hash "$tmp/exact")" ] || fail "scenario_hash ignores sim.*"
[ "$(cat "$tmp/ref/.skinsim-output")" = "skinsim run" ] || fail "marker of run"

"$skinsim" run "$root/tests/apps/hostile/files/bad-utf8-name.yaml" -o "$tmp/utf8" -q --no-plot > /dev/null
rc=$?; [ $rc -le 1 ] || fail "invalid UTF-8 name: exit $rc"
grep -q "\"scenario\": \"bad $(printf '\xef\xbf\xbd\xef\xbf\xbd') name\"" "$tmp/utf8/summary.json" ||
  fail "scenario name in summary.json: $(grep '"scenario"' "$tmp/utf8/summary.json")"

"$skinsim" cspace "$root/scenarios/paper/rectangle.yaml" -o "$tmp/c" --step-deg 10 --no-plot > /dev/null || fail "cspace"
[ "$(cat "$tmp/c/.skinsim-output")" = "skinsim cspace" ] || fail "marker of cspace"
[ "$(ls "$tmp" | grep -c tmp-)" -eq 0 ] || fail "staging left"
# The same folder again, then by another command only with --force.
"$skinsim" cspace "$root/scenarios/paper/rectangle.yaml" -o "$tmp/c" --step-deg 10 --no-plot > /dev/null || fail "cspace again"
"$skinsim" response "$root/scenarios/paper/rectangle.yaml" -o "$tmp/c" --no-plot > /dev/null 2>&1 && fail "response over a cspace folder without --force"
"$skinsim" response "$root/scenarios/paper/rectangle.yaml" -o "$tmp/c" --no-plot --force > /dev/null || fail "response --force"
[ -e "$tmp/c/response.csv" ] && [ ! -e "$tmp/c/cspace.csv" ] || fail "response replaced the cspace folder"
# Issue 19: summary.json's format version; progress only on a terminal or with --progress
# (this script's stderr is a pipe: no carriage returns unless asked, never with -q).
grep -q '"format_version": 1,' "$tmp/ref/summary.json" || fail "summary.json has no format_version"
"$skinsim" run "$root/scenarios/reference.yaml" -o "$tmp/p" --no-plot --no-viewer --set sim.max_time=0.5 \
  > /dev/null 2> "$tmp/p.err"
[ ! -s "$tmp/p.err" ] || fail "progress into a pipe: $(od -c "$tmp/p.err" | head -2)"
[ ! -e "$tmp/p/viewer.html" ] || fail "--no-viewer wrote viewer.html"
"$skinsim" run "$root/scenarios/reference.yaml" -o "$tmp/p" --no-plot --progress --set sim.max_time=0.5 \
  > /dev/null 2> "$tmp/p.err"
grep -q $'\rskinsim run: simulated' "$tmp/p.err" || fail "--progress: $(od -c "$tmp/p.err" | head -2)"
[ -s "$tmp/p/viewer.html" ] || fail "run wrote no viewer.html"
"$skinsim" run "$root/scenarios/reference.yaml" -o "$tmp/p" --no-plot --progress -q --set sim.max_time=0.5 \
  > /dev/null 2> "$tmp/p.err"
[ ! -s "$tmp/p.err" ] || fail "-q with --progress: $(cat "$tmp/p.err")"
# The ngspice deck writes its waveform beside itself, wherever ngspice starts.
rx=(receiver --pulse-photocurrent-a 1e-7 --ambient-a 0 --duration-s 1e-4 --sample-period-s 1e-5)
mkdir -p "$tmp/wd"
(cd "$tmp/wd" && "$skinsim" "${rx[@]}" -o deck) || fail "receiver -o deck"
for f in receiver.csv receiver.params.json receiver.cir .skinsim-output; do
  [ -f "$tmp/wd/deck/$f" ] || fail "receiver -o DIR wrote no $f: $(ls -A "$tmp/wd/deck")"
done
grep -qx "wrdata $tmp/wd/deck/receiver.out v(nout) v(nv1) v(nv2)" "$tmp/wd/deck/receiver.cir" ||
  fail "wrdata line: $(grep wrdata "$tmp/wd/deck/receiver.cir")"
if command -v ngspice > /dev/null; then
  (cd / && ngspice -b "$tmp/wd/deck/receiver.cir" > /dev/null 2>&1) || fail "ngspice on the deck"
  [ -s "$tmp/wd/deck/receiver.out" ] || fail "ngspice wrote no $tmp/wd/deck/receiver.out"
  # --compare-spice: the difference printed, exit 1 (outputs still written) beyond tolerance.
  cmp=(receiver --pulse-photocurrent-a 1e-6 --ambient-a 2e-6 --duration-s 2e-3 --sample-period-s 5e-5)
  "$skinsim" "${cmp[@]}" -o "$tmp/cmp" --compare-spice > "$tmp/cmp.txt" || fail "--compare-spice: exit $?"
  grep -Eq '^receiver vs ngspice: max \|dV\| of analog out [0-9.]+ mV .*tolerance 10 mV\): within$' "$tmp/cmp.txt" ||
    fail "--compare-spice said: $(cat "$tmp/cmp.txt")"
  grep -q '"max_abs_dv_mV"' "$tmp/cmp/receiver.params.json" || fail "no compare_spice in the params"
  "$skinsim" "${cmp[@]}" -o "$tmp/cmp" --compare-spice --spice-tolerance-mv 0.001 > "$tmp/cmp.txt"
  [ $? -eq 1 ] && grep -q "BEYOND" "$tmp/cmp.txt" || fail "tolerance 0.001 mV: $(cat "$tmp/cmp.txt")"
fi
# The old form is refused with a hint; a folder not made by skinsim is refused (exit 2).
"$skinsim" "${rx[@]}" -o "$tmp/old.csv" > /dev/null 2> "$tmp/old.err"
[ $? -eq 2 ] && grep -q "takes a folder now" "$tmp/old.err" || fail "old -o FILE.csv: $(cat "$tmp/old.err")"
"$skinsim" "${rx[@]}" --scenario "$root/scenarios/reference.yaml" -o "$tmp/o2" > /dev/null 2> "$tmp/old.err"
[ $? -eq 2 ] && grep -q "give the scenario first" "$tmp/old.err" || fail "old --scenario: $(cat "$tmp/old.err")"
mkdir -p "$tmp/mine" && echo keep > "$tmp/mine/notes.txt"
"$skinsim" "${rx[@]}" -o "$tmp/mine" --force > /dev/null 2>&1
[ $? -eq 2 ] && [ -f "$tmp/mine/notes.txt" ] && [ ! -e "$tmp/mine/receiver.csv" ] || fail "receiver over a folder of yours"
"$skinsim" "${rx[@]}" "$root/scenarios/reference.yaml" -o "$tmp/wd/deck" > /dev/null || fail "receiver over its own folder"
echo "outputs: all checks passed"
