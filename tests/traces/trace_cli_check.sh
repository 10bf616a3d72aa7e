#!/usr/bin/env bash
# Exit codes and outputs of `skinsim trace diff` (run by CTest with the binary's path).
set -u
SKINSIM="$1"
WORK="$2"
rm -rf "$WORK" && mkdir -p "$WORK/golden" "$WORK/same" "$WORK/diff"
fail() { echo "FAIL: $*"; exit 1; }
csv() {  # csv DIR VALUE_AT_ROW_2
  printf '# skinsim signal trace v1\n# types: int,real\ntime_ns,q_rad\n0,0.1\n1000,%s\n2000,0.3\n' "$2" > "$1/joints.csv"
  printf '# skinsim event trace v1\n10 0 planner step 0 0\n' > "$1/events.events"
}
csv "$WORK/golden" 0.2; csv "$WORK/same" 0.2; csv "$WORK/diff" 0.25

"$SKINSIM" trace diff "$WORK/golden" "$WORK/same" -o "$WORK/same.json" > "$WORK/out.txt"; rc=$?
[ $rc -eq 0 ] || fail "identical folders: exit $rc, expected 0"
grep -q '"result": "same"' "$WORK/same.json" || fail "report of identical folders"

"$SKINSIM" trace diff "$WORK/golden" "$WORK/diff" -o "$WORK/diff.json" > "$WORK/out.txt"; rc=$?
[ $rc -eq 1 ] || fail "different folders: exit $rc, expected 1"
grep -q '"result": "different"' "$WORK/diff.json" || fail "report of different folders"
grep -q 'first: t=1000 ns golden=0.2 run=0.25' "$WORK/out.txt" || fail "text report: $(cat "$WORK/out.txt")"

printf 'signals:\n  q_rad: {abs: 0.1}\n' > "$WORK/tol.yaml"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/diff" --tolerances "$WORK/tol.yaml" -q; rc=$?
[ $rc -eq 0 ] || fail "within tolerance: exit $rc, expected 0"

printf 'signals:\n  q_rad: {abs: nope}\n' > "$WORK/bad.yaml"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/diff" --tolerances "$WORK/bad.yaml" 2> "$WORK/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "bad tolerance file: exit $rc, expected 2"
grep -q 'bad.yaml:2:16: signals.q_rad.abs must be a number' "$WORK/err.txt" || fail "tolerance error text: $(cat "$WORK/err.txt")"

# A trace file the golden lacks: a difference, not one with --only-golden-files.
mkdir -p "$WORK/extra"; csv "$WORK/extra" 0.2
printf '# types: int,int\ntime_ns,hit\n0,0\n1000,0\n' > "$WORK/extra/more.csv"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/extra" -q; rc=$?
[ $rc -eq 1 ] || fail "extra run file: exit $rc, expected 1"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/extra" --only-golden-files > "$WORK/out.txt"; rc=$?
[ $rc -eq 0 ] || fail "extra run file with --only-golden-files: exit $rc, expected 0"
grep -q 'not compared (not in the golden): more.csv' "$WORK/out.txt" || fail "ignored list: $(cat "$WORK/out.txt")"

# A row the run lacks is reported as a row of the golden only, not as a zero delta.
mkdir -p "$WORK/rows"; csv "$WORK/rows" 0.2
printf '# skinsim signal trace v1\n# types: int,real\ntime_ns,q_rad\n0,0.1\n2000,0.3\n' > "$WORK/rows/joints.csv"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/rows" > "$WORK/out.txt"; rc=$?
[ $rc -eq 1 ] || fail "missing row: exit $rc, expected 1"
grep -q 'first: t=1000 ns golden=0.2: only in golden (nearest run sample t=0 ns run=0.1)' "$WORK/out.txt" ||
  fail "missing row text: $(cat "$WORK/out.txt")"

"$SKINSIM" trace diff "$WORK/golden" "$WORK/missing" 2> /dev/null; rc=$?
[ $rc -eq 2 ] || fail "missing folder: exit $rc, expected 2"

rm "$WORK/diff/events.events"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/diff" --tolerances "$WORK/tol.yaml" -q; rc=$?
[ $rc -eq 1 ] || fail "missing file: exit $rc, expected 1"

printf 'time_ns,q_rad\n0,1\n-5,2\n' > "$WORK/diff/joints.csv"
"$SKINSIM" trace diff "$WORK/golden" "$WORK/diff" 2> "$WORK/err.txt"; rc=$?
[ $rc -eq 2 ] || fail "unparseable trace: exit $rc, expected 2"
grep -q 'joints.csv:3:1: time goes backwards' "$WORK/err.txt" || fail "parse error text: $(cat "$WORK/err.txt")"

"$SKINSIM" trace hash "$WORK/golden" | grep -q '^trace_sha256 [0-9a-f]\{64\}$' || fail "trace hash"
echo "trace CLI: all checks passed"
