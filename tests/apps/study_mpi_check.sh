#!/usr/bin/env bash
# `skinsim study` gives byte-identical results.csv whatever the number of MPI processes and
# threads (a selftest study with seeded random samples, under `mpirun -n 1` and `-n 2` and
# without mpirun), and a study killed mid-way resumes (here under `mpirun -n 2`) without
# recomputing the finished cases, to the same results as an uninterrupted run.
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
echo "$passed passed, 0 failed: results.csv identical for 1 and 2 MPI processes and after kill + resume ($done_before of $cases cases kept)"
