#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the default test suite.
# Long studies carry the CTest label "long" and are excluded here (run them with
# `ctest --test-dir build -L long`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
# Receiver envelope tables are built from circuit runs once and cached here (keyed by a
# hash of the receiver parameters), so the many runs of the suite do not rebuild them.
export SKINSIM_CACHE_DIR="$PWD/build/cache"

# Fuzz the scenario loader for 60 s (libFuzzer, clang; only the fuzz target is built).
# Seeds: every scenario, fuzz/seeds and all past crashes. A crash, hang or failed print/load
# round trip stops the script and leaves its input in tests/scenario/fuzz_regressions/,
# which scenario_tests then replays (keep the file: it is a regression test).
# The optimised SUNDIALS that tools/setup.sh built; CMake stops if it is missing.
sundials=(-DSKINSIM_SUNDIALS_ROOT="$PWD/build/_deps/sundials")
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${sundials[@]}" \
  -DSKINSIM_FUZZ=ON -DSKINSIM_BUILD_TESTS=OFF -DSKINSIM_BUILD_BENCH=OFF
cmake --build build-fuzz -j"$(nproc)" --target scenario_fuzz cli_fuzz
mkdir -p build-fuzz/corpus
build-fuzz/fuzz/scenario_fuzz -max_total_time=60 -timeout=10 -max_len=20000 \
  -artifact_prefix=tests/scenario/fuzz_regressions/ \
  build-fuzz/corpus scenarios fuzz/seeds tests/scenario/fuzz_regressions 2>&1 | tail -n 5

# Fuzz the whole command line (fuzz/cli_harness.h: every subcommand in-process, in a
# sandbox, each input at most 0.05 s simulated and 3 s of wall time before its clean stop):
# every seed runs once (about 280, 1-2 min on 2 cores), then mutations up to 60 s in all. Seeds: the hostile corpus's arguments (fuzz/corpus/cli, fuzz/make_cli_seeds.sh)
# and past failures, kept in fuzz/corpus/cli-crashes/ (apps_tests replays them). The
# harness works in its own folder, so every path given here is absolute.
mkdir -p build-fuzz/cli-corpus
build-fuzz/fuzz/cli_fuzz -max_total_time=60 -timeout=60 -rss_limit_mb=4096 -max_len=4000 \
  -close_fd_mask=1 -artifact_prefix="$PWD/fuzz/corpus/cli-crashes/" "$PWD/build-fuzz/cli-corpus" \
  "$PWD/fuzz/corpus/cli" "$PWD/fuzz/corpus/cli-crashes" 2>&1 | tail -n 5

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${sundials[@]}"
cmake --build build -j"$(nproc)"
ctest --test-dir build -j"$(nproc)" --output-on-failure -LE long --timeout 900
