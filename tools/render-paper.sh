#!/usr/bin/env bash
# The main job until `hart bench` lands: every paper scene and camera at the paper's 600x600,
# as a PNG in the paper's look plus a stats file counted on the device. Usage: render-paper.sh [OUT]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-out/paper}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
"$root/build/hart-scenegen" paper --out "$out/scenes"
printf '%-12s %-7s %10s %10s %12s\n' scene camera hit_pixels gpu_ms evals/pixel
for scene in link octahedron box_frame hex_prism pyramid mandelbulb low medium high; do
  for camera in close normal; do
    "$root/build/hart" render "$out/scenes/$scene.json" --camera "$camera" \
      --out "$out/${scene}_${camera}.png" --stats "$out/${scene}_${camera}.json"
    python3 - "$out/${scene}_${camera}.json" "$scene" "$camera" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]:<12} {sys.argv[3]:<7} {s['hit_pixels']:>10} {s['gpu_ms']:>10.1f} {s['sdf_evals_per_pixel']:>12.1f}")
PY
  done
done
echo "images and stats in $out"
