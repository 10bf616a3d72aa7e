#!/usr/bin/env bash
# `cmake --install` gives a package another project finds with find_package(skinsim):
# install into a temporary prefix, build tests/apps/consumer against it, run it; and the
# Python package there imports and runs (PYTHON: the interpreter it was built for).
set -euo pipefail
build="$1"; root="$2"; python="${3:-/usr/bin/python3}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$root/tests/apps/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
out="$("$tmp/consumer/consumer")"
[ "$out" = "0.8641 0.0000" ] || { echo "consumer printed '$out'"; exit 1; }
site="$tmp/prefix/lib/python3/dist-packages"
got="$(cd "$tmp" && PYTHONPATH="$site" "$python" -c '
import os, sys, skinsim
sim = skinsim.Simulation(sys.argv[1], set={"sim.max_time": 0.05}, traces=False)
print(os.path.dirname(skinsim.__file__), sim.finish()["sim_time_s"])' "$root/scenarios/paper/rectangle.yaml")"
[ "$got" = "$site/skinsim 0.05" ] || { echo "the installed Python package gave '$got'"; exit 1; }
echo "2 passed, 0 failed: find_package(skinsim) and import skinsim from an installed prefix"
