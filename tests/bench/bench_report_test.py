#!/usr/bin/env python3
"""ctest driver for tools/bench_report.py, run on copies of tests/data/bench_report/ in WORK.

    test_bench_report.py plots_from_fixed_results|plots_only|malformed_input_fails|page_sized_plots --script S --data D --work WORK

plots_from_fixed_results: the fixed results file gives report.md and every expected plot.
plots_only: --plots-only (as hart bench runs it) writes the same plots, names each on stdout,
and leaves report.md alone; without matplotlib it exits 3 with one line and writes nothing.
malformed_input_fails: each broken variant exits non-zero with one stderr line naming the
file and the field, and writes nothing.
page_sized_plots: a run of more views than one table page holds gives speedup.png and further
pages (speedup-2.png), each at most a page, all embedded in report.md; frame-time ticks are
plain round numbers that tell 40.8 from 45.8 ms.
"""

import argparse
import copy
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

# The fixture's views, worked out by hand: link close/normal, low normal, two random scenes,
# one scaling family (16 and 64 objects), and counterparts in both of the paper's tables.
EXPECTED_PLOTS = {
    "frame_time-link-close.png", "frame_time-link-normal.png", "frame_time-low-normal.png",
    "frame_time-random_uniform_16_s1_nonoverlapping-main.png",
    "frame_time-random_uniform_64_s1_nonoverlapping-main.png",
    "speedup.png", "paper_medians.png", "paper_best_2core.png",
    "scaling-random_uniform_N_s1_nonoverlapping-main.png",
}
# Report rows that must appear: (case id, cells that must follow it in its row). Speedups are
# median(none) / median(case) from the fixture's medians (10, 12.5, 8; 9, 4.5); paper numbers are
# the paper's reported link medians and its own code's best link times on 2 cores.
EXPECTED_ROW_CELLS = [
    ("link-close-none-600x600", ["bounds=none", "10.00", "1.00×"]),
    ("link-close-sphere-600x600", ["bounds=sphere", "12.50", "0.80×"]),
    ("link-close-box-600x600", ["bounds=box", "8.000", "1.25×"]),
    ("link-normal-box-600x600", ["bounds=box", "4.500", "2.00×"]),
    ("low-normal-none-bvh_box_pruned-600x600", ["bounds=none bvh=box/pruned", "3.000", "—"]),
]
EXPECTED_PAPER_ROWS = [
    "| link | close | none | 12.81 | link-close-none-600x600 | bounds=none | 10.00 | 0.781 |",
    "| link | normal | box | 9.45 | link-normal-box-600x600 | bounds=box | 4.500 | 0.476 |",
    "| low | normal | box BVH | 14.57 | low-normal-none-bvh_box_pruned-600x600 | bounds=none bvh=box/pruned | 3.000 | 0.206 |",
    "| link | close | none | 57 | link-close-box-600x600 | bounds=box | 8.000 | 0.140 |",
    "| low | normal | sphere BVH | 55.9 | low-normal-none-bvh_box_pruned-600x600 | bounds=none bvh=box/pruned | 3.000 | 0.054 |",
]


def set_at(doc, path, value):
    *parents, last = path
    for key in parents:
        doc = doc[key]
    doc[last] = value


def delete_at(doc, path):
    *parents, last = path
    for key in parents:
        doc = doc[key]
    del doc[last]


def edited(edit):
    def make(good):
        doc = copy.deepcopy(good)
        edit(doc)
        return json.dumps(doc)  # NaN and Infinity as Python writes them
    return make


def raw(text):
    return lambda good: text


# (name, results.json text from the good document, or None for no file; expected stderr fragment)
MALFORMED = [
    ("missing_file", None, "results.json: cannot read: No such file or directory"),
    ("not_json", raw('{"run": {'), "results.json: not valid JSON: "),
    ("duplicate_key", raw('{"run": {}, "run": {}, "cases": []}'), 'results.json: not valid JSON: duplicate key "run"'),
    ("top_level_list", raw("[]"), "results.json: expected an object at the top level, got a list"),
    ("run_missing_device", edited(lambda d: delete_at(d, ["run", "device"])), "results.json: run.device: missing"),
    ("run_commit_number", edited(lambda d: set_at(d, ["run", "hart_commit"], 7)),
     "results.json: run.hart_commit: expected a non-empty string, got 7"),
    ("cases_empty", edited(lambda d: set_at(d, ["cases"], [])),
     "results.json: cases: expected at least one case, got an empty list"),
    ("case_not_object", edited(lambda d: set_at(d, ["cases", 2], 5)), "results.json: cases[2]: expected an object, got 5"),
    ("negative_median", edited(lambda d: set_at(d, ["cases", 3, "gpu", "median_ms"], -1)),
     "results.json: cases[3].gpu.median_ms: expected a positive number, got -1"),
    ("null_median", edited(lambda d: set_at(d, ["cases", 7, "gpu", "median_ms"], None)),
     "results.json: cases[7].gpu.median_ms: expected a positive number, got null"),
    ("nan_p95", edited(lambda d: set_at(d, ["cases", 0, "gpu", "p95_ms"], float("nan"))),
     "results.json: cases[0].gpu.p95_ms: expected a positive number, got NaN"),
    ("infinite_wall_max", edited(lambda d: set_at(d, ["cases", 2, "wall", "max_ms"], float("inf"))),
     "results.json: cases[2].wall.max_ms: expected a positive number, got Infinity"),
    ("zero_frame_time", edited(lambda d: set_at(d, ["cases", 1, "gpu_frame_ms", 4], 0)),
     "results.json: cases[1].gpu_frame_ms[4]: expected a positive number, got 0"),
    ("frame_count_mismatch", edited(lambda d: d["cases"][2]["gpu_frame_ms"].pop()),
     "results.json: cases[2].gpu_frame_ms: has 9 frames, but cases[2].gpu.frames is 10"),
    ("percentiles_out_of_order", edited(lambda d: set_at(d, ["cases", 4, "gpu", "p5_ms"], 100)),
     "results.json: cases[4].gpu.p5_ms: 100 is above median_ms 4.5"),
    ("width_string", edited(lambda d: set_at(d, ["cases", 0, "width"], "600")),
     'results.json: cases[0].width: expected a positive integer, got "600"'),
    ("frames_bool", edited(lambda d: set_at(d, ["cases", 5, "gpu", "frames"], True)),
     "results.json: cases[5].gpu.frames: expected a positive integer, got true"),
    ("counter_missing", edited(lambda d: delete_at(d, ["cases", 6, "counters", "sdf_evals_per_pixel"])),
     "results.json: cases[6].counters.sdf_evals_per_pixel: missing"),
    ("hit_ratio_above_one", edited(lambda d: set_at(d, ["cases", 0, "counters", "hit_ratio"], 1.5)),
     "results.json: cases[0].counters.hit_ratio: expected a number >= 0 and <= 1, got 1.5"),
    ("image_outside_folder", edited(lambda d: set_at(d, ["cases", 0, "image"], "../x.png")),
     'results.json: cases[0].image: expected a path inside the output folder, got "../x.png"'),
    ("duplicate_id", edited(lambda d: set_at(d, ["cases", 1, "id"], d["cases"][0]["id"])),
     'results.json: cases[1].id: "link-close-none-600x600" is also the id of cases[0]'),
    ("duplicate_configuration", edited(lambda d: set_at(d, ["cases", 1, "bounds"], "none")),
     "results.json: cases[1]: same scene, camera, size and (bounds, bvh, traversal, relaxation, path, csg_pruning) as cases[0]"),
]


def run_report(script, out_dir, *extra, env=None):
    return subprocess.run([sys.executable, str(script), str(out_dir), *extra], capture_output=True, text=True, env=env)


def png_size(path):
    data = path.read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        return None
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


# No figure is larger than a page read without zooming: 10 × 13 inches at 100 dpi.
MAX_PLOT_SIZE = (1000, 1300)


def too_big(plots):
    return [f"plots/{p.name}: {png_size(p)} is larger than a page {MAX_PLOT_SIZE}" for p in sorted(plots.glob("*.png"))
            if png_size(p) and (png_size(p)[0] > MAX_PLOT_SIZE[0] or png_size(p)[1] > MAX_PLOT_SIZE[1])]


def fresh(work, name):
    folder = work / name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    return folder


def plots_from_fixed_results(args):
    failures = []
    out = fresh(args.work, "out")
    shutil.copy(args.data / "results.json", out / "results.json")
    result = run_report(args.script, out)
    if result.returncode != 0:
        return [f"exit status {result.returncode}, stderr:\n{result.stderr}"]

    plots = out / "plots"
    written = {p.name for p in plots.iterdir()}
    if written != EXPECTED_PLOTS:
        failures.append(f"plots: missing {sorted(EXPECTED_PLOTS - written)}, unexpected {sorted(written - EXPECTED_PLOTS)}")
    for name in sorted(EXPECTED_PLOTS & written):
        size = png_size(plots / name)
        if not size or min(size) < 100:
            failures.append(f"plots/{name}: not a PNG of at least 100x100 pixels ({size})")
    failures += too_big(plots)
    leftovers = sorted(p.name for p in out.iterdir() if p.name not in ("results.json", "report.md", "plots"))
    if leftovers:
        failures.append(f"unexpected files in the output folder: {leftovers}")

    report = (out / "report.md").read_text(encoding="utf-8")
    lines = report.splitlines()
    for name in EXPECTED_PLOTS:
        if f"](plots/{name})" not in report:
            failures.append(f"report.md does not embed plots/{name}")
    for fragment in ("test device", "test driver 1.0", "0000000", "2026-12-14T12:00:00Z",
                     "hand-written test data for tools/bench_report.py", "CPU times on other machines"):
        if fragment not in report:
            failures.append(f"report.md lacks {fragment!r}")
    for case_id, cells in EXPECTED_ROW_CELLS:
        row = next((l for l in lines if l.startswith(f"| {case_id} |")), None)
        if row is None:
            failures.append(f"report.md has no row for {case_id}")
            continue
        got = [c.strip() for c in row.strip("|").split("|")]
        missing = [c for c in cells + [f"[image](images/{case_id}.png) · [heatmap](heatmaps/{case_id}.png)"]
                   if c not in got]
        if missing:
            failures.append(f"report.md row for {case_id} lacks {missing}: {row}")
    for row in EXPECTED_PAPER_ROWS:
        if row not in lines:
            failures.append(f"report.md lacks the paper row {row}")

    # A second run replaces plots of an earlier one that it no longer makes, and nothing else.
    (plots / "frame_time-gone-close.png").write_bytes(b"old")
    (plots / "notes.txt").write_text("kept")
    result = run_report(args.script, out)
    again = {p.name for p in plots.iterdir()}
    if result.returncode != 0 or again != EXPECTED_PLOTS | {"notes.txt"}:
        failures.append(f"second run: exit {result.returncode}, plots {sorted(again)}")
    return failures


def plots_only(args):
    failures = []
    out = fresh(args.work, "out")
    shutil.copy(args.data / "results.json", out / "results.json")
    hart_report = "# hart bench report\n(written by hart bench)\n"
    (out / "report.md").write_text(hart_report, encoding="utf-8")
    result = run_report(args.script, out, "--plots-only")
    if result.returncode != 0:
        return [f"exit status {result.returncode}, stderr:\n{result.stderr}"]
    written = {p.name for p in (out / "plots").iterdir()}
    if written != EXPECTED_PLOTS:
        failures.append(f"plots: missing {sorted(EXPECTED_PLOTS - written)}, unexpected {sorted(written - EXPECTED_PLOTS)}")
    named = result.stdout.splitlines()
    if sorted(named) != sorted(f"plots/{name}" for name in EXPECTED_PLOTS):
        failures.append(f"stdout should name each plot on a line, plots/NAME.png: {result.stdout!r}")
    if (out / "report.md").read_text(encoding="utf-8") != hart_report:
        failures.append("report.md was rewritten")

    # A python3 whose matplotlib does not import: exit 3 (hart bench: plots skipped), one line, nothing written.
    bare = fresh(args.work, "no_matplotlib")
    shutil.copy(args.data / "results.json", bare / "results.json")
    fake = fresh(args.work, "fake_site") / "matplotlib"
    fake.mkdir()
    (fake / "__init__.py").write_text('raise ImportError("matplotlib hidden by the test")\n')
    env = dict(os.environ, PYTHONPATH=str(fake.parent))
    result = run_report(args.script, bare, "--plots-only", env=env)
    if result.returncode != 3 or result.stderr.count("\n") != 1 or "matplotlib is not importable" not in result.stderr:
        failures.append(f"without matplotlib: exit {result.returncode} (expected 3), stderr {result.stderr!r}")
    leftovers = sorted(p.name for p in bare.iterdir() if p.name != "results.json")
    if leftovers:
        failures.append(f"without matplotlib, it wrote {leftovers}")
    return failures


def malformed_input_fails(args):
    failures = []
    good = json.loads((args.data / "results.json").read_text(encoding="utf-8"))
    variants = [(name, make(good) if make else None, expected) for name, make, expected in MALFORMED]

    broken_reference = json.loads((args.script.parent / "paper_reference.json").read_text(encoding="utf-8"))
    broken_reference["reported"][0]["median_ms"] = "12.81"
    reference = fresh(args.work, "reference") / "paper_reference.json"
    reference.write_text(json.dumps(broken_reference))
    variants.append(("paper_reference_string_median", json.dumps(good),
                     'paper_reference.json: reported[0].median_ms: expected a positive number, got "12.81"'))

    for name, text, expected in variants:
        out = fresh(args.work, name)
        if text is not None:
            (out / "results.json").write_text(text)
        extra = ["--paper-reference", str(reference)] if name.startswith("paper_reference") else []
        result = run_report(args.script, out, *extra)
        problems = []
        if result.returncode == 0:
            problems.append("exit status 0")
        if not result.stderr.endswith("\n") or result.stderr.count("\n") != 1:
            problems.append("stderr is not exactly one line")
        if expected not in result.stderr:
            problems.append(f"stderr lacks {expected!r}")
        written = sorted(p.name for p in out.iterdir() if p.name != "results.json")
        if written:
            problems.append(f"wrote {written}")
        if problems:
            failures.append(f"{name}: {'; '.join(problems)}\n    stderr: {result.stderr!r}")
    return failures


def page_sized_plots(args):
    failures = []
    good = json.loads((args.data / "results.json").read_text(encoding="utf-8"))
    link = [c for c in good["cases"] if c["scene"] == "link" and c["camera"] == "close"]
    doc = dict(good, cases=[])
    for i in range(40):  # 40 views of the link close cases: more rows than one table page
        for case in link:
            doc["cases"].append(dict(case, scene=f"shape{i}", id=case["id"].replace("link", f"shape{i}")))
    out = fresh(args.work, "out")
    (out / "results.json").write_text(json.dumps(doc), encoding="utf-8")
    result = run_report(args.script, out)
    if result.returncode != 0:
        return [f"exit status {result.returncode}, stderr:\n{result.stderr}"]
    pages = sorted(p.name for p in (out / "plots").glob("speedup*.png"))
    if pages != ["speedup-2.png", "speedup.png"]:
        failures.append(f"expected the speedup table on two pages, got {pages}")
    report = (out / "report.md").read_text(encoding="utf-8")
    failures += [f"report.md does not embed plots/{name}" for name in pages if f"](plots/{name})" not in report]
    failures += too_big(out / "plots")

    sys.path.insert(0, str(args.script.parent))
    from bench_report import nice_log_ticks
    ticks = nice_log_ticks(40.8 / 1.1, 45.8 * 1.1)
    if len(ticks) < 3 or not any(40.8 < t < 45.8 for t in ticks) or any(t != round(t, 3) for t in ticks):
        failures.append(f"frame-time ticks for 40.8 to 45.8 ms: {ticks}")
    return failures


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("test", choices=["plots_from_fixed_results", "plots_only", "malformed_input_fails", "page_sized_plots"])
    parser.add_argument("--script", type=Path, required=True)
    parser.add_argument("--data", type=Path, required=True)
    parser.add_argument("--work", type=Path, required=True)
    args = parser.parse_args()
    failures = globals()[args.test](args)
    for failure in failures:
        print(f"FAIL {failure}")
    print(f"{args.test}: {'FAILED' if failures else 'passed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
