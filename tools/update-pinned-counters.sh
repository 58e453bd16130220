#!/usr/bin/env bash
# Re-records the counters that bench.pinned_* tests hold every change to, at 200x200:
#   tests/pinned/paper_counters.json  the paper suite (its default configurations, fragment path);
#   tests/pinned/tiled_counters.json  the scaling suite's walls of 16 to 10^5 objects on the tiled
#                                     path with both BVH kinds (the list pass's walk and the rays);
#   tests/pinned/csg_counters.json    the csg suite's LipschitzPruning scenes with the default
#                                     pruning grid (the grid's cells and programs decide the work).
# Run it through `cmake --build BUILD --target update-pinned-counters` (or directly:
# tools/update-pinned-counters.sh BUILD [paper|tiled|csg ...], only those named if any), read the
# diff, and commit it with a message that says why the work changed.
set -euo pipefail
build=${1:?usage: tools/update-pinned-counters.sh BUILD_DIR [paper|tiled|csg ...]}
shift
wanted=("$@")
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# pin FILE BENCH_ARGS...: runs hart bench with BENCH_ARGS and writes their counters to FILE.
# Counters do not depend on frame counts or timing; one frame per case keeps the tests short.
# tests/bench_tests.cmake runs each test with the bench_args recorded in its file.
pin() {
    local pinned=$1
    shift
    local name
    name=$(basename "$pinned" _counters.json)
    if ((${#wanted[@]})) && [[ " ${wanted[*]} " != *" $name "* ]]; then return; fi
    rm -rf "$out/run"
    "$build/hart" bench "$@" --out "$out/run" --validation --no-plots
    python3 - "$out/run/results.json" "$pinned" "$@" <<'PY'
import json, sys
results_path, pinned_path, *bench_args = sys.argv[1:]
results = json.load(open(results_path))
run = results["run"]
counters = ["hit_pixels", "steps_per_pixel", "sdf_evals_per_pixel", "bound_evals_per_pixel", "bvh_nodes_per_pixel"]
pinned_run = {"pinned_by": "tools/update-pinned-counters.sh", "bench_args": bench_args,
              **{k: run[k] for k in ("suite", "device", "driver", "hart_version", "hart_commit", "date")}}
cases = [{**{k: c[k] for k in ("id", "scene", "camera", "bounds", "bvh", "traversal", "width", "height")},
          "counters": {k: c["counters"][k] for k in counters}} for c in results["cases"]]
# One case per line, so a diff shows which cases changed.
lines = ",\n".join("  " + json.dumps(c) for c in cases)
with open(pinned_path, "w") as f:
    f.write('{\n "run": ' + json.dumps(pinned_run, indent=1).replace("\n", "\n ") + ',\n "cases": [\n' + lines + "\n ]\n}\n")
print(f"updated {pinned_path}: {len(cases)} cases")
PY
}

frame=(--width 200 --height 200 --frames 1 --warmup 0)
pin "$root/tests/pinned/paper_counters.json" --suite paper "${frame[@]}"
# The walls up to 10^5 objects: the 10^6 and 2 * 10^6 ones would take minutes of a test run.
pin "$root/tests/pinned/tiled_counters.json" --suite scaling --configs "bvh=box,sphere traversal=ray path=tiled" --max-objects 100000 "${frame[@]}"
pin "$root/tests/pinned/csg_counters.json" --suite csg --configs "csg_pruning=grid" "${frame[@]}"
