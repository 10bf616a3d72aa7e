#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds skinsim, and runs the main job:
# the paper's rectangle experiment (Fig. 15/16), writing traces and plots to out/rectangle/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
export SKINSIM_CACHE_DIR="${SKINSIM_CACHE_DIR:-$PWD/build/cache}"  # receiver envelope tables
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSKINSIM_SUNDIALS_ROOT="$PWD/build/_deps/sundials"  # the optimised one tools/setup.sh built
cmake --build build -j"$(nproc)" --target skinsim
./build/apps/skinsim run scenarios/paper/rectangle.yaml -o out/rectangle
echo "rectangle experiment: out/rectangle/cspace_path.png (Fig. 16a), workspace.png,"
echo "  summary.json, the traces (signals.csv, planner.csv, adc_samples.csv, trace.events, digital.vcd)"
echo "  and viewer.html (open it in a browser: the run played back, docs/viewer.md)"
