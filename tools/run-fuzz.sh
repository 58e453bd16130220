#!/usr/bin/env bash
# Fuzzes the scene-file loader for SECONDS (default 60; CI runs 60, run longer by hand) with
# libFuzzer, from a seed corpus of every valid and invalid scene in tests/scenes. Findings are
# written to build-fuzz/findings/ and fail the run. Needs clang and libclang-rt (install-deps.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build=$root/build-fuzz
CXX=clang++ CC=clang cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHART_FUZZ=ON \
  -DBUILD_TESTING=OFF >/dev/null
cmake --build "$build" --target hart_scene_fuzzer -j "$(nproc)"
corpus=$build/corpus
mkdir -p "$corpus" "$build/findings"
cp "$root"/tests/scenes/good/*.json "$root"/tests/scenes/bad/*.json "$root"/tests/fuzz/seeds/* "$corpus"/ 2>/dev/null || true
# -rss_limit_mb: a scene claiming a huge object count must be refused, not allocated;
# -timeout: no input may take a second; -max_len: scene files of up to 64 KiB.
"$build/tests/fuzz/hart_scene_fuzzer" "$corpus" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=1 -max_len=65536 \
  -artifact_prefix="$build/findings/" -print_final_stats=1
echo "run-fuzz: no finding in ${seconds} s"
