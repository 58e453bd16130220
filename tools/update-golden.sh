#!/usr/bin/env bash
# Re-renders every golden image. Run through `cmake --build build --target update-golden`, look at
# the images, and commit them with a message that says why they changed.
set -euo pipefail
hart=$1 scenegen=$2 golden_dir=$3 size=$4
scenes=$(mktemp -d)
trap 'rm -rf "$scenes"' EXIT
"$scenegen" paper --out "$scenes"
mkdir -p "$golden_dir/lit"
for scene in link octahedron box_frame hex_prism pyramid mandelbulb low medium high; do
  for camera in close normal; do
    # Brute force (no bounds), in the paper's look and in lit shading (tests/golden_tests.cmake says why).
    for shading in paper lit; do
      out="$golden_dir/${scene}_${camera}.png"
      [ "$shading" = lit ] && out="$golden_dir/lit/${scene}_${camera}.png"
      "$hart" render "$scenes/$scene.json" --camera "$camera" --width "$size" --height "$size" \
        --accel paper --bounds none --shading "$shading" --out "$out"
      echo "updated $out"
    done
  done
done
# CSG scenes (tests/cli/csg_tests.cmake): brute force in lit shading, at the same size.
tests_dir=$(cd "$(dirname "$0")/../tests" && pwd)
mkdir -p "$golden_dir/csg"
for case in csg:good/csg.json:front csg:good/csg.json:close lp_test:lp/test.json:default \
            lp_trees:lp/trees.json:default lp_molecule:lp/molecule.json:default; do
  IFS=: read -r stem file camera <<< "$case"
  out="$golden_dir/csg/${stem}_${camera}.png"
  "$hart" render "$tests_dir/scenes/$file" --camera "$camera" --width "$size" --height "$size" \
    --accel paper --bounds none --csg-pruning none --shading lit --warmup 0 --out "$out"
  echo "updated $out"
done
