#!/usr/bin/env bash
# build_ms of the CSG pruning grid (hart render --stats csg_grid.build_ms), fastest of 5 runs each,
# alternating the variants; columns: variant scene fastest_ms runs_ms... cells words
set -euo pipefail
base=$1; new=$2
variants=("before:$base:" "after-4096:$new:--csg-cells 4096" "after-16384:$new:--csg-cells 16384" "after-32768:$new:" "after-65536:$new:--csg-cells 65536")
for i in 1 2 3 4 5; do
  for v in "${variants[@]}"; do
    IFS=: read -r name bin flags <<<"$v"
    for s in trees molecule; do
      $bin render tests/scenes/lp/$s.json --width 16 --height 9 --out /tmp/bt.png --stats /tmp/bt.json $flags >/dev/null 2>&1
      python3 -c "import json;g=json.load(open('/tmp/bt.json'))['csg_grid'];print('$name $s', round(g['build_ms'],1), g['cells'], g['words'])"
    done
  done
done
