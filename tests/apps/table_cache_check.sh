#!/usr/bin/env bash
# The receiver envelope tables' and calibration's cache from the command line: written by
# default to $XDG_CACHE_HOME/skinsim, else ~/.cache/skinsim, unless SKINSIM_CACHE_DIR says
# otherwise; read back by the next run (same outputs, files untouched); --no-cache builds
# fresh tables and calibrates afresh (same outputs) and leaves no cache behind.
set -u
skinsim="$1"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# rx ENV... -- ARGS...: the envelope receiver bench (tables built on first use) under env.
rx() {
  local envs=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done
  shift
  env "${envs[@]}" "$skinsim" receiver --fidelity envelope --pulse-photocurrent-a 1e-7 \
    --ambient-a 1e-6 --duration-s 0.01 --sample-period-s 1e-3 "$@" > /dev/null ||
    fail "receiver $*: exit $?"
}

rx -u SKINSIM_CACHE_DIR XDG_CACHE_HOME="$tmp/xdg" HOME="$tmp/home" -- -o "$tmp/a"
files=("$tmp"/xdg/skinsim/receiver_envelope_*.txt)
[ ${#files[@]} -eq 1 ] && [ -f "${files[0]}" ] || fail "no table in \$XDG_CACHE_HOME/skinsim: $(ls -R "$tmp")"
[ ! -e "$tmp/home/.cache" ] || fail "wrote ~/.cache although XDG_CACHE_HOME is set"
# The IC4 gain's calibration (lock threshold and gain) is cached beside the table.
cals=("$tmp"/xdg/skinsim/receiver_calibration_*.txt)
[ ${#cals[@]} -ge 2 ] && [ -f "${cals[0]}" ] || fail "no calibration in \$XDG_CACHE_HOME/skinsim: $(ls -R "$tmp")"
stamps() { stat -c %Y.%i "${files[0]}" "${cals[@]}"; }
before=$(stamps)
sleep 1
rx -u SKINSIM_CACHE_DIR XDG_CACHE_HOME="$tmp/xdg" HOME="$tmp/home" -- -o "$tmp/b"
[ "$(stamps)" = "$before" ] || fail "the warm run rewrote the table or the calibration"
# A corrupt calibration file is ignored, recomputed (same outputs) and rewritten.
echo garbage > "${cals[0]}"
rx -u SKINSIM_CACHE_DIR XDG_CACHE_HOME="$tmp/xdg" HOME="$tmp/home" -- -o "$tmp/e"
cmp -s "$tmp/a/receiver.csv" "$tmp/e/receiver.csv" || fail "run with a corrupt calibration file differs"
grep -q '^receiver-calibration-v' "${cals[0]}" || fail "the corrupt calibration file was not rewritten"
cmp -s "$tmp/a/receiver.csv" "$tmp/b/receiver.csv" || fail "warm run differs from cold run"

rx -u SKINSIM_CACHE_DIR -u XDG_CACHE_HOME HOME="$tmp/home" -- -o "$tmp/c" --no-cache
[ ! -e "$tmp/home/.cache" ] || fail "--no-cache wrote a cache: $(ls -R "$tmp/home")"
cmp -s "$tmp/a/receiver.csv" "$tmp/c/receiver.csv" || fail "--no-cache run differs from the cached one"
rx -u XDG_CACHE_HOME SKINSIM_CACHE_DIR="$tmp/own" HOME="$tmp/home" -- -o "$tmp/d"
ls "$tmp"/own/receiver_envelope_*.txt > /dev/null 2>&1 || fail "SKINSIM_CACHE_DIR not used"
[ ! -e "$tmp/home/.cache" ] || fail "wrote ~/.cache although SKINSIM_CACHE_DIR is set"
cmp -s "$tmp/a/receiver.csv" "$tmp/d/receiver.csv" || fail "SKINSIM_CACHE_DIR run differs"
echo "table cache: XDG, warm read, --no-cache and SKINSIM_CACHE_DIR ok"
