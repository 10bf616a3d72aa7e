#!/usr/bin/env bash
# SIGINT/SIGTERM stop `run`, `timing` and `study` cleanly (docs/cli.md): exit 130/143, a
# one-line message, no staging folder (*.tmp-*) left, a previous output folder intact, and
# a study keeps its finished cases, says where it stopped (incomplete.json) and resumes.
set -u
skinsim="$1"; root="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export SKINSIM_CACHE_DIR="$tmp/cache" TMPDIR="$tmp/tmpdir"
mkdir -p "$TMPDIR"
set -m  # background jobs get the default SIGINT action (not ignored), as from a terminal
fail() { echo "FAIL: $*"; exit 1; }
rect="$root/scenarios/paper/rectangle.yaml"
snapshot() { (cd "$1" && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum); }
no_staging() {
  local left; left="$(find "$tmp" -name '*.tmp-*' | head -3)"
  [ -z "$left" ] || fail "$1: staging left behind: $left"
  [ -z "$(ls -A "$TMPDIR")" ] || fail "$1: files left in TMPDIR: $(ls -A "$TMPDIR")"
}

# interrupt SIG EXIT WAIT_CMD CMD...: starts CMD, runs WAIT_CMD until it succeeds (or 1 s
# passes for 'sleep'), sends SIG, and checks the exit code, the message and the time to stop.
interrupt() {
  local sig="$1" want="$2" wait_cmd="$3"; shift 3
  "$@" > "$tmp/stdout.txt" 2> "$tmp/stderr.txt" &
  local pid=$!
  for _ in $(seq 1 600); do
    eval "$wait_cmd" && break
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2> /dev/null || fail "finished before the signal: $* ($(tail -2 "$tmp/stderr.txt"))"
  local t0; t0=$(date +%s%N)
  kill -"$sig" "$pid"
  wait "$pid"; local rc=$?
  local ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  [ "$rc" -eq "$want" ] || fail "exit $rc after SIG$sig, expected $want: $*; $(tail -3 "$tmp/stderr.txt")"
  [ "$ms" -lt 10000 ] || fail "took $ms ms to stop after SIG$sig: $*"
  grep -q "^skinsim: interrupted by SIG$sig" "$tmp/stderr.txt" ||
    fail "no message after SIG$sig: $(tail -3 "$tmp/stderr.txt")"
  [ "$(grep -c 'interrupted by' "$tmp/stderr.txt")" -eq 1 ] || fail "message not one line"
  echo "SIG$sig: $* -> exit $rc in $ms ms"
}

# A previous run folder, kept intact by the interrupted runs into the same -o.
"$skinsim" run "$rect" -o "$tmp/out" --no-plot -q --set sim.max_time=0.05 > /dev/null
before="$(snapshot "$tmp/out")"
interrupt INT 130 'sleep 1; true' "$skinsim" run "$rect" -o "$tmp/out" --no-plot --fidelity circuit
[ "$(snapshot "$tmp/out")" = "$before" ] || fail "SIGINT: the previous run folder changed"
grep -q "nothing written to $tmp/out" "$tmp/stderr.txt" || fail "SIGINT message: $(tail -1 "$tmp/stderr.txt")"
no_staging "run SIGINT"
interrupt TERM 143 'sleep 1; true' "$skinsim" run "$rect" -o "$tmp/out" --no-plot -q --fidelity circuit
[ "$(snapshot "$tmp/out")" = "$before" ] || fail "SIGTERM: the previous run folder changed"
no_staging "run SIGTERM"
interrupt TERM 143 'sleep 1; true' "$skinsim" run "$rect" -o "$tmp/new" --no-plot -q --fidelity circuit
[ ! -e "$tmp/new" ] || fail "an interrupted run created its output folder"
no_staging "run into a new folder"

# timing: runs in parallel, each writing traces under TMPDIR; all removed.
interrupt INT 130 'sleep 1; true' "$skinsim" timing "$rect" -o "$tmp/timing" --runs 4 --threads 2 \
  --sim-time '60 s' --no-plot -q
[ ! -e "$tmp/timing" ] || fail "an interrupted timing created its output folder"
no_staging "timing"

# study: stopped after two finished cases; they are kept, the stop is recorded; resume.
cat > "$tmp/run.yaml" <<YAML
study: {name: signal-run, kind: run, base_scenario: $rect, fidelity: circuit}
parameters:
  - {key: sim.max_time, values: [0.2 s]}
  - {key: computers.planner.phase, values: [0 s, 0.1 ms, 0.2 ms, 0.3 ms, 0.4 ms, 0.5 ms, 0.6 ms, 0.7 ms, 0.8 ms, 0.9 ms, 1.0 ms, 1.1 ms]}
YAML
cases_done() { ls "$tmp/study/cases" 2> /dev/null | grep -c '\.json$'; }
interrupt TERM 143 '[ "$(cases_done)" -ge 2 ]' "$skinsim" study "$tmp/run.yaml" -o "$tmp/study" -j 1 -q --no-plot
kept=$(cases_done)
[ "$kept" -ge 2 ] && [ "$kept" -lt 12 ] || fail "study: $kept cases kept"
[ ! -e "$tmp/study/results.csv" ] || fail "an interrupted study wrote results.csv"
grep -q '"stopped_by": "SIGTERM"' "$tmp/study/incomplete.json" || fail "incomplete.json: $(cat "$tmp/study/incomplete.json")"
grep -q "\"finished_cases\": $kept" "$tmp/study/incomplete.json" || fail "incomplete.json finished_cases: $(cat "$tmp/study/incomplete.json"), $kept case files"
grep -q "$kept of 12 cases finished" "$tmp/stderr.txt" || fail "study message: $(tail -1 "$tmp/stderr.txt")"
no_staging "study"
"$skinsim" study "$tmp/run.yaml" -o "$tmp/study" -j 2 -q --no-plot > "$tmp/resume.txt" || fail "resume failed"
grep -q "$kept resumed" "$tmp/resume.txt" || fail "resume: $(cat "$tmp/resume.txt")"
[ -e "$tmp/study/results.csv" ] && [ ! -e "$tmp/study/incomplete.json" ] || fail "resumed study: results or incomplete.json"
echo "signals: all checks passed"
