#!/usr/bin/env python3
"""Fits the cost model of `--bounds auto` (app/auto_bounds.h) to a `hart bench --suite paper` run:
what a march step, a bound evaluation and one SDF evaluation of each primitive type cost.

Over the brute-force single-shape cases (6 shapes x none/sphere/box x close/normal) it fits
GPU median ms = step * steps + bound * bound_evals + cost[type] * sdf_evals per pixel by least
squares on relative error, and prints the constants in units of the median analytic primitive's
evaluation, with the fit's residuals. The numbers in app/auto_bounds.h (kMarchStepCost,
kBoundEvaluationCost) and app/primitive_table.cpp (evaluationCost) come from:

    bash tools/run-paper-bench.sh out/paper
    /usr/bin/python3 tools/fit-eval-costs.py out/paper/results.json
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

BVH_SCENES = {"low", "medium", "high"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, help="results.json of hart bench --suite paper")
    args = parser.parse_args()
    cases = [c for c in json.loads(args.results.read_text())["cases"]
             if c["bvh"] == "none" and c["traversal"] == "none" and c.get("relaxation", 0) == 0
             and c.get("path", "fragment") == "fragment" and c["bounds"] in ("none", "sphere", "box")
             and c["scene"] not in BVH_SCENES]
    types = sorted({c["scene"] for c in cases})
    if len(cases) < len(types) + 3:
        sys.exit(f"fit-eval-costs: {args.results}: {len(cases)} brute-force single-shape cases, too few to fit")
    rows, times = [], []
    for c in cases:
        k = c["counters"]
        row = [k["steps_per_pixel"], k["bound_evals_per_pixel"]] + [0.0] * len(types)
        row[2 + types.index(c["scene"])] = k["sdf_evals_per_pixel"]
        rows.append(row)
        times.append(c["gpu"]["median_ms"])
    a, t = np.array(rows), np.array(times)
    fit, *_ = np.linalg.lstsq(a / t[:, None], np.ones_like(t), rcond=None)  # relative error
    residual = (a @ fit - t) / t
    unit = np.median([fit[2 + i] for i, name in enumerate(types) if name != "mandelbulb"])
    print(f"{len(t)} cases; |relative residual| median {np.median(np.abs(residual)):.3f}, max {np.max(np.abs(residual)):.3f}")
    print(f"kMarchStepCost = {fit[0] / unit:.2f}, kBoundEvaluationCost = {fit[1] / unit:.2f}")
    for i, name in enumerate(types):
        print(f"evaluationCost {name} = {fit[2 + i] / unit:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
