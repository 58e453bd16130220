#!/bin/bash
# counters and times of the molecule and trees at growing grids, ray culling, default view
cd /work/main
export XDG_RUNTIME_DIR=/tmp/xdg
for c in 32768 262144 2097152; do
  build/hart bench --scenes tests/scenes/lp/trees.json tests/scenes/lp/molecule.json --configs "bvh=none traversal=ray" --csg-cells $c --frames 6 --warmup 2 --no-plots --out /tmp/grid/c$c > /tmp/grid/c$c.log 2>&1
  echo "cells $c rc $?"
done
