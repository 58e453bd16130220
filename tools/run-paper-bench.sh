#!/usr/bin/env bash
# README's main job: the paper's experiment as one run. Times every case of the paper suite on
# the GPU (lavapipe here), counts the work per pixel, and writes results, images, heatmaps,
# plots and report.md into OUT. Usage: run-paper-bench.sh [OUT] [SECONDS_PER_CASE] [HART BENCH FLAGS...]
# (e.g. --force to replace an earlier run in OUT, which hart bench otherwise refuses).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-out/paper}
seconds=${2:-2}
shift $(( $# < 2 ? $# : 2 ))
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
# hart bench writes report.md (its tables) itself; bench_report.py below replaces it with the
# fuller one, plots embedded and the paper's numbers beside hart's, so hart skips its own plots.
"$root/build/hart" bench --suite paper --seconds "$seconds" --out "$out" --no-plots "$@"
# Debian's matplotlib is in /usr/bin/python3, which a pyenv or venv python3 on PATH may hide.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" "$root/tools/bench_report.py" "$out"
echo "report: $out/report.md (results.json, results.csv, images/, heatmaps/, plots/)"
