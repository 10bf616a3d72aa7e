#!/usr/bin/env bash
# The hostile-input corpus: every case of tests/apps/hostile/*.cases (format at the top of
# outputs.cases) runs skinsim in a fresh temporary folder and must end with the expected
# exit code, no signal death, no hang, a message on stderr for a refusal (exit 2 or 3) and
# no change at all in its folder for a refusal; no staging folder (*.tmp-*) may be left,
# and the source tree's scenarios, studies and corpus files must be unchanged at the end.
#   hostile_check.sh SKINSIM ROOT [FILE.cases ...]   (HOSTILE_VERBOSE=1: each case's message)
set -u
skinsim="$1"; root="$2"; shift 2
corpus=("$@")
[ ${#corpus[@]} -gt 0 ] || corpus=("$root"/tests/apps/hostile/*.cases)
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
export SKINSIM_CACHE_DIR="$work/cache"  # receiver tables, built once for all cases
S="$root"; F="$root/tests/apps/hostile/files"
export S F

# Paths, types and sizes of everything under $1, with the contents' hashes (no fifo read).
snapshot() {
  (cd "$1" && find . -mindepth 1 -printf '%p %y %s %l\n' | LC_ALL=C sort &&
    find . -type f -print0 | LC_ALL=C sort -z | xargs -0 -r sha256sum)
}
source_snapshot() { snapshot "$root/scenarios"; snapshot "$root/studies"; snapshot "$root/tests/apps/hostile"; }
src_before="$(source_snapshot)"

pass=0; fail=0; n=0
failed() { fail=$((fail + 1)); echo "FAIL $where: $*"; }
for file in "${corpus[@]}"; do
  lineno=0
  while IFS= read -r line || [ -n "$line" ]; do
    lineno=$((lineno + 1))
    case "$line" in '' | '#'*) continue ;; esac
    n=$((n + 1)); where="$(basename "$file"):$lineno"
    # EXIT :: ARGS [:: SETUP [:: STDERR_REGEX]], fields trimmed of surrounding blanks
    IFS=$'\x1f' read -r expect argstr setup pattern <<< "${line//::/$'\x1f'}"
    trim() { local v="$1"; v="${v#"${v%%[![:space:]]*}"}"; printf '%s' "${v%"${v##*[![:space:]]}"}"; }
    expect="$(trim "$expect")"; argstr="$(trim "$argstr")"; setup="$(trim "${setup:-}")"
    pattern="$(trim "${pattern:-}")"
    case "$expect" in '' | *[!0-9]*) failed "bad line (EXIT :: ARGS ...): $line"; continue ;; esac
    T="$work/case-$n"; mkdir -p "$T" "$work/tmp-$n"; export T
    if [ -n "$setup" ] && ! (cd "$T" && bash -c "$setup") > "$work/setup.log" 2>&1; then
      failed "setup failed: $setup: $(cat "$work/setup.log")"; continue
    fi
    before="$(snapshot "$T")"
    eval "args=($argstr)"
    (cd "$T" && TMPDIR="$work/tmp-$n" exec timeout -s KILL 60 "$skinsim" "${args[@]}") \
      < /dev/null > "$work/out.txt" 2> "$work/err.txt"
    rc=$?
    ok=1
    if [ $rc -eq 137 ]; then failed "killed after 60 s (a hang): ${args[*]}"; ok=0
    elif [ $rc -ge 128 ]; then failed "died of signal $((rc - 128)): ${args[*]}"; ok=0
    elif [ "$rc" != "$expect" ]; then
      failed "exit $rc, expected $expect: ${args[*]}"; sed 's/^/    /' "$work/err.txt" | head -5; ok=0
    fi
    if [ $ok -eq 1 ] && [ "$expect" -ge 2 ]; then
      [ -s "$work/err.txt" ] || { failed "refused without a message: ${args[*]}"; ok=0; }
      [ "$(snapshot "$T")" = "$before" ] || { failed "a refusal changed its folder: ${args[*]}"; ok=0; }
      if grep -q "internal error" "$work/err.txt"; then failed "internal error: $(head -1 "$work/err.txt")"; ok=0; fi
    fi
    if [ $ok -eq 1 ] && [ -n "$pattern" ] && ! grep -Eq -- "$pattern" "$work/err.txt"; then
      failed "stderr does not match /$pattern/: $(head -3 "$work/err.txt")"; ok=0
    fi
    left="$(find "$T" "$work/tmp-$n" -name '*.tmp-*' 2>/dev/null | head -3)"
    [ -z "$left" ] || { failed "staging left behind: $left"; ok=0; }
    [ -z "$(ls -A "$work/tmp-$n")" ] || { failed "files left in TMPDIR: $(ls -A "$work/tmp-$n" | head -3)"; ok=0; }
    [ $ok -eq 1 ] && pass=$((pass + 1))
    [ -n "${HOSTILE_VERBOSE:-}" ] && echo "$where: exit $rc: $(grep -v '^Run with --help' "$work/err.txt" | head -1 | cut -c1-160)"
    chmod -R u+rwX "$T" 2>/dev/null; rm -rf "$T" "$work/tmp-$n"
  done < "$file"
done
where="source tree"
[ "$(source_snapshot)" = "$src_before" ] || failed "scenarios/, studies/ or tests/apps/hostile/ changed"
echo "hostile inputs: $n cases, $pass passed, $fail failed"
[ $fail -eq 0 ] && [ $n -gt 0 ]
