#!/usr/bin/env python3
"""The table behind docs/results.md "Fastest by default": per view (scene, camera) of a hart bench
run, the case --accel auto takes (ray culling, under a box BVH unless the scene fits one leaf,
--path auto's choice) against the fastest
case of the run, by median and by minimum frame. Given several runs of the same matrix, each
case counts with its lowest median and lowest frame over the runs: made at different times, a
burst of load on a shared machine slows one of them, not all.

With --median-of-runs, each case counts with the median of its medians over the runs instead
(and the lowest frame): for runs repeated in rounds on a machine whose speed wanders, where the
lowest median favours whichever case happened to run in a quiet moment.

    default_vs_best.py [--median-of-runs] RESULTS.json [RESULTS.json ...] > table.md
"""
import statistics
import json
import sys

TILED_MIN_OBJECTS = 4  # kTiledPathMinObjects: --path auto takes the tiled path from here
ONE_LEAF = 4           # BvhBuildOptions::maxLeafSize: --accel auto builds no BVH for a scene this small


def default_case(cases):
    objects = cases[0]["objects"]
    path = "tiled" if objects >= TILED_MIN_OBJECTS else "fragment"
    bvh = "none" if objects <= ONE_LEAF else "box"
    for c in cases:
        if c["bvh"] == bvh and c["traversal"] == "ray" and c["path"] == path:
            return c
    return None


def describe(c):
    return f"bvh {c['bvh']}, {c['traversal']}, {c['path']}" + (f", bounds {c['bounds']}" if c["traversal"] != "ray" else "")


def merged_cases(paths, median_of_runs=False):
    """Every case id once, with its lowest median (or the median of its medians) and lowest frame over the runs."""
    merged, medians = {}, {}
    for path in paths:
        for c in json.load(open(path))["cases"]:
            kept = merged.setdefault(c["id"], c)
            medians.setdefault(c["id"], []).append(c["gpu"]["median_ms"])
            if kept is not c:
                kept["gpu"]["median_ms"] = min(kept["gpu"]["median_ms"], c["gpu"]["median_ms"])
                kept["gpu"]["min_ms"] = min(kept["gpu"]["min_ms"], c["gpu"]["min_ms"])
    if median_of_runs:
        for case_id, c in merged.items():
            c["gpu"]["median_ms"] = statistics.median(medians[case_id])
    return merged.values()


def work(c):
    """Machine-independent: SDF + bound evaluations + BVH nodes per pixel."""
    return sum(c["counters"][k] for k in ("sdf_evals_per_pixel", "bound_evals_per_pixel", "bvh_nodes_per_pixel"))


def main(args):
    median_of_runs = "--median-of-runs" in args
    paths = [a for a in args if a != "--median-of-runs"]
    if not paths:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 1
    print("| view | objects | default median ms | fastest median ms (configuration) | default / fastest | by min frame | work / fastest's |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    views = {}
    for c in merged_cases(paths, median_of_runs):
        views.setdefault((c["scene"], c["camera"]), []).append(c)
    worst = 0.0
    within = 0
    for (scene, camera), cases in views.items():
        d = default_case(cases)
        if d is None:
            print(f"| {scene} {camera} | — | no default case in the run | | | |")
            continue
        best = min(cases, key=lambda c: c["gpu"]["median_ms"])
        best_min = min(c["gpu"]["min_ms"] for c in cases)
        ratio = d["gpu"]["median_ms"] / best["gpu"]["median_ms"]
        ratio_min = d["gpu"]["min_ms"] / best_min
        worst = max(worst, min(ratio, ratio_min))
        within += ratio <= 1.2
        work_ratio = work(d) / work(best) if work(best) > 0 else float("nan")
        print(f"| {scene} {camera} | {d['objects']} | {d['gpu']['median_ms']:.2f} | {best['gpu']['median_ms']:.2f} ({describe(best)}) "
              f"| {ratio:.2f} | {ratio_min:.2f} | {work_ratio:.2f} |")
    print(f"\nWithin 1.2x of the fastest by median: {within} of {len(views)} views. "
          f"Worst view, by the better of the two measures: {worst:.2f}x the fastest.")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
