#!/usr/bin/env bash
# Everything a fresh Debian 12 machine needs before hart runs: packages, configure, build.
# Builds into build/ with warnings as errors; safe to run again (each step does only what changed).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHART_WERROR=ON
cmake --build "$root/build" -j "$(nproc)"
