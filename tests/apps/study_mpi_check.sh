#!/usr/bin/env bash
# `skinsim study` gives byte-identical results.csv whatever the number of MPI processes and
# threads (a selftest study with seeded random samples, under `mpirun -n 1` and `-n 2` and
# without mpirun), byte-identical output folders (results.csv, summary.json, every case
# file) for co-simulation cases on 1 thread, 2 threads, 1, 2 and 3 MPI ranks (rank 0 hands
# the cases out as the ranks ask: which rank computes a case must not show), and a study
# killed mid-way resumes (here under `mpirun -n 2`) without recomputing the finished cases,
# to the same results as an uninterrupted run.
set -euo pipefail
skinsim="$1"; root="$2"; mpirun_bin="${3:-mpirun}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun="$mpirun_bin --oversubscribe"
export SKINSIM_CACHE_DIR="$tmp/cache"  # the receiver tables, built once for all processes
passed=0
echo "name: base" > "$tmp/base.yaml"
cat > "$tmp/selftest.yaml" <<'YAML'
study: {name: mpi-selftest, kind: selftest, base_scenario: base.yaml, seed: 11, samples: 3}
parameters:
  - {key: world.arm_albedo, values: [0.1, 0.5, 0.9]}
  - {key: computers.planner.phase, range: [0, 1e-3], steps: 5}
  - {key: arm.servo.velocity_scale_deg_s, random: {min: 0.2, max: 0.3}}
YAML
$mpirun -n 1 "$skinsim" study "$tmp/selftest.yaml" -o "$tmp/n1" -j 1 -q --no-plot >/dev/null
$mpirun -n 2 "$skinsim" study "$tmp/selftest.yaml" -o "$tmp/n2" -j 2 -q --no-plot >"$tmp/n2.out"
"$skinsim" study "$tmp/selftest.yaml" -o "$tmp/plain" -j 2 -q --no-plot >/dev/null
grep -q "2 MPI processes" "$tmp/n2.out" || { echo "not run on 2 ranks: $(cat "$tmp/n2.out")"; exit 1; }
[ "$(wc -l < "$tmp/n1/results.csv")" -eq 46 ] || { echo "expected 45 cases"; exit 1; }
cmp "$tmp/n1/results.csv" "$tmp/n2/results.csv"
cmp "$tmp/n1/results.csv" "$tmp/plain/results.csv"
passed=$((passed + 1))

# Interrupted, then resumed on 2 ranks: co-simulation cases (kind run, circuit fidelity,
# 0.2 s each: slow enough, about 0.2 s of CPU per case, to be killed after two of eight).
cases=8
cat > "$tmp/run.yaml" <<YAML
study: {name: mpi-run, kind: run, base_scenario: $root/scenarios/paper/rectangle.yaml, fidelity: circuit}
parameters:
  - {key: sim.max_time, values: [0.2 s]}
  - {key: computers.planner.phase, values: [0 s, 0.2 ms, 0.4 ms, 0.6 ms, 0.8 ms, 1.0 ms, 1.2 ms, 1.4 ms]}
YAML
"$skinsim" study "$tmp/run.yaml" -o "$tmp/ref" -j 2 -q --no-plot >/dev/null
# The same study on 1 thread and on 1, 2 and 3 ranks (3 x 2 threads: more workers than
# cores): the whole output folders are the same bytes.
"$skinsim" study "$tmp/run.yaml" -o "$tmp/t1" -j 1 -q --no-plot >/dev/null
$mpirun -n 1 "$skinsim" study "$tmp/run.yaml" -o "$tmp/r1" -j 1 -q --no-plot >/dev/null
$mpirun -n 2 "$skinsim" study "$tmp/run.yaml" -o "$tmp/r2" -j 1 -q --no-plot >"$tmp/r2.out"
$mpirun -n 3 "$skinsim" study "$tmp/run.yaml" -o "$tmp/r3" -j 2 -q --no-plot >"$tmp/r3.out"
grep -q "(8 computed, 0 resumed, 3 MPI processes: " "$tmp/r3.out" ||
  { echo "not run on 3 ranks: $(cat "$tmp/r3.out")"; exit 1; }
# Both ranks computed cases (rank 1 asks as soon as it is up; 8 cases of 0.2 s leave it
# time), and the counts add up.
split=$(sed -n 's/.*2 MPI processes: \([0-9]*\) \/ \([0-9]*\)).*/\1 \2/p' "$tmp/r2.out")
read -r on0 on1 <<< "$split"
[ -n "$split" ] && [ $((on0 + on1)) -eq 8 ] && [ "$on1" -ge 1 ] ||
  { echo "expected rank 1 to compute some of the 8 cases: $(cat "$tmp/r2.out")"; exit 1; }
for d in t1 r1 r2 r3; do
  diff -r "$tmp/ref" "$tmp/$d" > "$tmp/diff" ||
    { echo "outputs of $d differ from 2 threads:"; head -20 "$tmp/diff"; exit 1; }
done
[ "$(ls "$tmp/r3/cases" | grep -c '\.json$')" -eq 8 ] || { echo "expected 8 case files"; exit 1; }
passed=$((passed + 1))
"$skinsim" study "$tmp/run.yaml" -o "$tmp/cut" -j 1 -q --no-plot >/dev/null &
pid=$!
for _ in $(seq 1 600); do
  n=$(ls "$tmp/cut/cases" 2>/dev/null | grep -c '\.json$' || true)
  [ "$n" -ge 2 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -9 "$pid" 2>/dev/null || { echo "the study finished before it could be interrupted"; exit 1; }
wait "$pid" 2>/dev/null || true
[ ! -e "$tmp/cut/results.csv" ] || { echo "an interrupted study wrote results.csv"; exit 1; }
done_before=$(ls "$tmp/cut/cases" | grep -c '\.json$')
$mpirun -n 2 "$skinsim" study "$tmp/run.yaml" -o "$tmp/cut" -j 1 -q --no-plot --resume >"$tmp/resume.out"
grep -q "($((cases - done_before)) computed, $done_before resumed" "$tmp/resume.out" ||
  { echo "expected $done_before resumed: $(cat "$tmp/resume.out")"; exit 1; }
cmp "$tmp/ref/results.csv" "$tmp/cut/results.csv"
passed=$((passed + 1))
echo "$passed passed, 0 failed: results.csv identical for 1 and 2 MPI processes, whole outputs for 1-2 threads and 1-3 ranks, and after kill + resume ($done_before of $cases cases kept)"
