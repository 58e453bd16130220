#!/bin/bash
# from the repository root, after cmake --build build; mkdir -p out/motion first
for r in 1 2; do
  for m in 0 0.01 0.03; do
    build/hart bench --scenes tests/scenes/lp/trees.json tests/scenes/lp/molecule.json --configs "bvh=none traversal=ray" --motion $m --no-plots --out out/motion/r$r-m$m > out/motion/r$r-m$m.log 2>&1
    echo "r$r m$m rc $? $(date +%T)"
  done
done
