#!/usr/bin/env python3
"""Checks a `hart bench` output folder: results.json has every field for every case, every timed
frame is positive and finite, each case's image and heatmap exist as PNGs (the heatmap with its
colour-bar strip below), run.floors has both trivial passes for every size and kind of pass of the
cases, and results.csv has
the documented columns, every counter as a column under its results.json name, and one row per
case that agrees with results.json. Prints every problem and exits 1 if there is one.

    check_bench_results.py OUT_DIR (--frames N | --min-frames N) [--suite NAME]

--frames N: the run was asked for exactly N frames per case; --min-frames N: for seconds per case
and at least N frames, which every case must have (and run.settings.min_frames must say).
"""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

RUN_FIELDS = ["suite", "command", "device", "driver", "vulkan_api", "cpu_count", "hart_version", "hart_commit",
              "date", "seconds_per_case", "min_frames_per_case", "frames_per_case", "warmup_frames"]
CASE_FIELDS = ["id", "scene", "camera", "bounds", "bvh", "traversal", "path", "width", "height", "objects", "warmup_frames",
               "gpu", "wall", "gpu_frame_ms", "wall_frame_ms", "counters", "bounds_ms", "image", "heatmap"]
STATISTICS = ["frames", "median_ms", "trimmed_mean_ms", "mean_ms", "p5_ms", "p95_ms", "min_ms", "max_ms"]
COUNTERS = ["pixels", "hit_pixels", "miss_pixels", "hit_ratio", "step_limit_pixels", "non_finite_pixels",
            "mean_steps_hit", "mean_steps_miss", "steps_per_pixel", "sdf_evals_per_pixel", "sdf_evals_per_pixel_hit",
            "sdf_evals_per_pixel_miss", "bound_evals_per_pixel", "bvh_nodes_per_pixel"]
CSV_COLUMNS = ["scene", "camera", "bounds", "bvh", "traversal", "path", "width", "height", "frames", "median_ms",
               "trimmed_mean_ms", "wall_median_ms", "hit_pixels", "steps_per_pixel", "sdf_evals_per_pixel",
               "bvh_nodes_per_pixel", "simd32_step_efficiency", "bvh_build_ms"]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def positive_finite(value):
    return is_number(value) and math.isfinite(value) and value > 0


def check_case(case, index, frames, at_least, out_dir, problems):
    """frames: the exact frame count every case must have, or with at_least its minimum."""
    where = f"cases[{index}] ({case.get('id', '?')})"
    if at_least and isinstance(case.get("gpu", {}).get("frames"), int) and case["gpu"]["frames"] >= frames:
        frames = case["gpu"]["frames"]  # the count it has, which the checks below hold the rest to
    for field in CASE_FIELDS:
        if field not in case:
            problems.append(f"{where}: field {field} missing")
    for section in ("gpu", "wall"):
        stats = case.get(section, {})
        for field in STATISTICS:
            if not positive_finite(stats.get(field)):
                problems.append(f"{where}: {section}.{field} is {stats.get(field)!r}, expected positive and finite")
        if stats.get("frames") != frames:
            expected = f"at least {frames}" if at_least else frames
            problems.append(f"{where}: {section}.frames is {stats.get('frames')!r}, expected {expected}")
        if all(positive_finite(stats.get(f)) for f in ("min_ms", "median_ms", "max_ms")) and \
                not stats["min_ms"] <= stats["median_ms"] <= stats["max_ms"]:
            problems.append(f"{where}: {section} min_ms <= median_ms <= max_ms does not hold")
    for series in ("gpu_frame_ms", "wall_frame_ms"):
        values = case.get(series)
        if not isinstance(values, list) or len(values) != frames:
            problems.append(f"{where}: {series} should hold {frames} frames, got {values!r}")
            continue
        for i, value in enumerate(values):
            if not positive_finite(value):
                problems.append(f"{where}: {series}[{i}] is {value!r}, expected positive and finite")
    counters = case.get("counters", {})
    for field in COUNTERS:
        value = counters.get(field)
        if field not in counters:
            problems.append(f"{where}: counters.{field} missing")
        elif not is_number(value) or not math.isfinite(value) or value < 0:
            problems.append(f"{where}: counters.{field} is {value!r}, expected a finite number >= 0")
    if all(is_number(counters.get(f)) for f in ("pixels", "hit_pixels", "miss_pixels")):
        if counters["pixels"] != case.get("width", 0) * case.get("height", 0):
            problems.append(f"{where}: counters.pixels {counters['pixels']} is not width x height")
        if counters["hit_pixels"] + counters["miss_pixels"] != counters["pixels"]:
            problems.append(f"{where}: hit_pixels + miss_pixels != pixels")
    sizes = {}
    for field in ("image", "heatmap"):
        path = out_dir / str(case.get(field, ""))
        if not path.is_file() or path.read_bytes()[:8] != PNG_SIGNATURE:
            problems.append(f"{where}: {field} {path} is not a PNG file")
        else:
            data = path.read_bytes()
            sizes[field] = (int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big"))
    # The heatmap carries its colour bar in a strip below the case's image: as wide, and taller.
    if "image" in sizes and "heatmap" in sizes:
        (iw, ih), (hw, hh) = sizes["image"], sizes["heatmap"]
        if hw != iw or hh <= ih:
            problems.append(f"{where}: heatmap is {hw}x{hh}, expected {iw} wide and taller than the image's {ih} "
                            "(its colour-bar strip)")


def check_motion(case, index, amplitude, problems):
    """A moving run's case records its motion and what moving the leaves took each timed frame; a still one none."""
    where = f"cases[{index}] ({case.get('id')})"
    motion = case.get("motion")
    if amplitude == 0.0:
        if motion is not None:
            problems.append(f"{where}: motion {motion!r} in a still run")
        return
    if not isinstance(motion, dict):
        problems.append(f"{where}: motion missing in a run of --motion {amplitude}")
        return
    if not math.isclose(motion.get("amplitude", -1), amplitude, rel_tol=1e-6) or not math.isclose(motion.get("frame_step_s", 0), 1 / 60):
        problems.append(f"{where}: motion amplitude {motion.get('amplitude')!r} and frame_step_s {motion.get('frame_step_s')!r}, "
                        f"expected {amplitude} and 1/60")
    if not isinstance(motion.get("moving_leaves"), int) or motion["moving_leaves"] <= 0:
        problems.append(f"{where}: motion.moving_leaves is {motion.get('moving_leaves')!r}, expected a count > 0")
    frames = case.get("gpu", {}).get("frames")
    moves = motion.get("move_frame_ms")
    if not isinstance(moves, list) or len(moves) != frames or not all(is_number(m) and math.isfinite(m) and m >= 0 for m in moves):
        problems.append(f"{where}: motion.move_frame_ms should hold {frames} times >= 0, got {moves!r}")
    if motion.get("move", {}).get("frames") != frames:
        problems.append(f"{where}: motion.move.frames is {motion.get('move', {}).get('frames')!r}, expected {frames}")


def check_csv(path, cases, problems):
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    header = rows[0].keys() if rows else []
    for column in CSV_COLUMNS:
        if column not in header:
            problems.append(f"{path}: column {column} missing")
    if len(rows) != len(cases):
        problems.append(f"{path}: {len(rows)} rows for {len(cases)} cases")
        return
    for row, case in zip(rows, cases):
        for column, expected in (("scene", case.get("scene")), ("camera", case.get("camera")), ("bounds", case.get("bounds")),
                                 ("width", str(case.get("width"))), ("hit_pixels", str(case.get("counters", {}).get("hit_pixels")))):
            if column in row and row[column] != expected:
                problems.append(f"{path}: row {case.get('id')}: {column} is {row[column]!r}, results.json says {expected!r}")
        for column in ("median_ms", "trimmed_mean_ms", "steps_per_pixel", "sdf_evals_per_pixel"):
            try:
                if column in row and not math.isfinite(float(row[column])):
                    raise ValueError
            except ValueError:
                problems.append(f"{path}: row {case.get('id')}: {column} is {row[column]!r}, expected a finite number")
        # Every counter is a column under its results.json name, holding the same value (%.6g).
        for name, value in case.get("counters", {}).items():
            if name not in row:
                problems.append(f"{path}: counter {name} of results.json has no column")
                continue
            try:
                same = is_number(value) and math.isclose(float(row[name]), value, rel_tol=1e-5, abs_tol=1e-9)
            except ValueError:
                same = False
            if not same:
                problems.append(f"{path}: row {case.get('id')}: {name} is {row[name]!r}, results.json says {value!r}")


def check_floors(run, cases, frames, at_least, problems):
    """run.floors: both trivial passes, constant and rays, for every size and kind of pass (fragment,
    or compute for the compute and tiled paths) that the cases ran, each timed as a case is."""
    wanted = {(c.get("width"), c.get("height"), "fragment" if c.get("path") == "fragment" else "compute") for c in cases}
    found = set()
    for index, floor in enumerate(run.get("floors", [])):
        where = f"run.floors[{index}]"
        key = (floor.get("width"), floor.get("height"), floor.get("path"))
        if key not in wanted:
            problems.append(f"{where}: {key} is no size and kind of pass of a case")
        if floor.get("pass") not in ("constant", "rays"):
            problems.append(f"{where}: pass is {floor.get('pass')!r}, expected constant or rays")
        found.add(key + (floor.get("pass"),))
        gpu = floor.get("gpu", {})
        for field in STATISTICS:
            if not positive_finite(gpu.get(field)):
                problems.append(f"{where}: gpu.{field} is {gpu.get(field)!r}, expected positive and finite")
        count = gpu.get("frames")
        if not isinstance(count, int) or (count < frames if at_least else count != frames):
            problems.append(f"{where}: gpu.frames is {count!r}, expected {'at least ' if at_least else ''}{frames}")
        if not isinstance(floor.get("gpu_frame_ms"), list) or len(floor["gpu_frame_ms"]) != count:
            problems.append(f"{where}: gpu_frame_ms does not hold its {count!r} frames")
    for key in sorted(wanted):
        for pass_ in ("constant", "rays"):
            if key + (pass_,) not in found:
                problems.append(f"run.floors: no {pass_} pass for {key}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", type=Path)
    count = parser.add_mutually_exclusive_group(required=True)
    count.add_argument("--frames", type=int, help="timed frames per case the run was asked for (--frames)")
    count.add_argument("--min-frames", type=int, help="timed frames per case at least (a run of --seconds and --min-frames)")
    parser.add_argument("--suite", help="the suite the run should record")
    parser.add_argument("--motion", type=float, default=0.0,
                        help="the --motion amplitude of the run: every case must record its moving leaves and the host time to move them")
    parser.add_argument("--paths", default="fragment",
                        help="comma-separated trace paths every configuration must have run on, each once")
    args = parser.parse_args()

    problems = []
    results = json.loads((args.out_dir / "results.json").read_text())
    run = results.get("run", {})
    for field in RUN_FIELDS:
        if field not in run:
            problems.append(f"run: field {field} missing")
    if args.suite and run.get("suite") != args.suite:
        problems.append(f"run.suite is {run.get('suite')!r}, expected {args.suite!r}")
    at_least = args.min_frames is not None
    frames = args.min_frames if at_least else args.frames
    # frames_per_case is 0 for a run timed by seconds, min_frames_per_case 0 for one of exact frames.
    for field, expected in (("frames_per_case", 0 if at_least else frames), ("min_frames_per_case", frames if at_least else 0)):
        if run.get(field) != expected:
            problems.append(f"run.{field} is {run.get(field)!r}, expected {expected}")
    if at_least and run.get("settings", {}).get("min_frames") != frames:
        problems.append(f"run.settings.min_frames is {run.get('settings', {}).get('min_frames')!r}, expected {frames}")
    cases = results.get("cases", [])
    if not cases:
        problems.append("results.json has no cases")
    ids = [c.get("id") for c in cases]
    if len(set(ids)) != len(ids):
        problems.append(f"case ids are not unique: {ids}")
    for index, case in enumerate(cases):
        check_case(case, index, frames, at_least, args.out_dir, problems)
        check_motion(case, index, args.motion, problems)
    if not all(is_number(v) and math.isclose(v, args.motion) for v in (run.get("motion"), run.get("settings", {}).get("motion"))):
        problems.append(f"run.motion and run.settings.motion should be {args.motion}, got {run.get('motion')!r} and "
                        f"{run.get('settings', {}).get('motion')!r}")
    paths = args.paths.split(",")
    configurations = {}
    for case in cases:
        key = tuple(case.get(k) for k in ("scene", "camera", "bounds", "bvh", "traversal", "relaxation", "width", "height"))
        configurations.setdefault(key, []).append(case.get("path"))
    for key, found in configurations.items():
        if sorted(found) != sorted(paths):
            problems.append(f"configuration {key} ran on paths {found}, expected each of {paths} once")
    check_csv(args.out_dir / "results.csv", cases, problems)
    check_floors(run, cases, frames, at_least, problems)

    for problem in problems:
        print(f"{args.out_dir}: {problem}", file=sys.stderr)
    if problems:
        sys.exit(1)
    print(f"{args.out_dir}: {len(cases)} case(s), every field present, {'at least ' if at_least else ''}{frames} positive "
          "finite frame(s) each")


if __name__ == "__main__":
    main()
