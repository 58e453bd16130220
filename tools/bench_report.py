#!/usr/bin/env python3
"""Plots and report.md for a `hart bench` output folder.

    tools/bench_report.py OUT_DIR [--paper-reference FILE] [--plots-only]

Reads OUT_DIR/results.json and the paper's numbers (tools/paper_reference.json), both validated
strictly: a malformed file fails with one line on stderr naming the file and the field, and
nothing is written. Then writes OUT_DIR/plots/*.png and OUT_DIR/report.md, each to a temporary
name and renamed; this report.md replaces the one `hart bench` wrote, with the plots embedded and
the paper's numbers beside hart's. With --plots-only (how `hart bench` runs it at the end of a
run) it writes the plots alone, names each on a line of its own ("plots/NAME.png"), and leaves
report.md to hart. Needs only python3 and matplotlib (Debian: python3-matplotlib); without
matplotlib it exits 3.
"""

import argparse
import io
import json
import math
import os
import re
import sys
from pathlib import Path

# What makes one case's configuration differ from another's on the same scene, camera and size.
CONFIG_FIELDS = ("bounds", "bvh", "traversal", "relaxation", "path", "csg_pruning")
# Fields results files from before a field existed lack, with the value they meant.
CONFIG_DEFAULTS = {"path": "fragment", "relaxation": "0", "csg_pruning": "grid"}
# Configuration fields that are numbers in results.json (kept as their text here).
NUMERIC_CONFIG_FIELDS = ("relaxation",)
# Display order of known values; others follow alphabetically.
VALUE_ORDER = {"bounds": ["none", "sphere", "box", "scene"], "bvh": ["none", "sphere", "box"],
               "traversal": ["none", "paper", "pruned", "nearest", "ray"], "path": ["fragment", "compute"],
               "csg_pruning": ["none", "grid"]}
PLOT_PREFIXES = ("frame_time-", "speedup", "paper_medians", "paper_best_2core", "scaling-")
# The largest figure, in inches at 100 dpi (1000 × 1300 pixels): a page, read without zooming.
# Tables of more rows or columns than fit continue on further pages (speedup-2.png, ...).
PAGE_WIDTH, PAGE_HEIGHT = 10, 13
TABLE_ROWS, TABLE_COLUMNS = 32, 10
# Exit status when matplotlib cannot be imported: hart bench says the plots were skipped, not failed.
NO_MATPLOTLIB_STATUS = 3


class InputError(Exception):
    """A malformed input file: reported as one line, `FILE: FIELD: what is wrong`."""

    def __init__(self, file, field, message):
        super().__init__(f"{file}: {field}: {message}" if field else f"{file}: {message}")


# ---------------------------------------------------------------------------------------------
# Validation: each check returns the value or raises InputError naming the field path.

def shown(value):
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return "a list"
    text = json.dumps(value)
    return text if len(text) <= 40 else text[:37] + "..."


class Checker:
    def __init__(self, file):
        self.file = file

    def fail(self, field, message):
        raise InputError(self.file, field, message)

    def obj(self, value, field):
        if not isinstance(value, dict):
            self.fail(field, f"expected an object, got {shown(value)}")
        return value

    def get(self, parent, key, field):
        path = f"{field}.{key}" if field else key
        if key not in parent:
            self.fail(path, "missing")
        return parent[key], path

    def string(self, parent, key, field):
        value, path = self.get(parent, key, field)
        if not isinstance(value, str) or not value:
            self.fail(path, f"expected a non-empty string, got {shown(value)}")
        return value

    def integer(self, parent, key, field, minimum):
        value, path = self.get(parent, key, field)
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            kind = "a positive integer" if minimum == 1 else f"an integer >= {minimum}"
            self.fail(path, f"expected {kind}, got {shown(value)}")
        return value

    def number(self, parent, key, field, positive=False, maximum=None):
        value, path = self.get(parent, key, field)
        return self.number_value(value, path, positive, maximum)

    def number_value(self, value, path, positive=False, maximum=None):
        ok = not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
        ok = ok and (value > 0 if positive else value >= 0) and (maximum is None or value <= maximum)
        if not ok:
            kind = "a positive number" if positive else "a number >= 0"
            if maximum is not None:
                kind += f" and <= {maximum}"
            self.fail(path, f"expected {kind}, got {shown(value)}")
        return float(value)

    def array(self, parent, key, field):
        value, path = self.get(parent, key, field)
        if not isinstance(value, list):
            self.fail(path, f"expected a list, got {shown(value)}")
        return value, path


def load_json(path):
    def no_duplicates(pairs):
        keys = [k for k, _ in pairs]
        for k in keys:
            if keys.count(k) > 1:
                raise ValueError(f"duplicate key {json.dumps(k)} in an object")
        return dict(pairs)

    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as e:
        raise InputError(path, "", f"cannot read: {e.strerror or e}") from None
    except UnicodeDecodeError as e:
        raise InputError(path, "", f"not UTF-8 text: {e.reason}") from None
    try:
        return json.loads(text, object_pairs_hook=no_duplicates)
    except ValueError as e:
        raise InputError(path, "", f"not valid JSON: {e}") from None


STAT_FIELDS = ("min_ms", "p5_ms", "median_ms", "p95_ms", "max_ms")  # must be in this order
COUNT_FIELDS = ("hit_pixels", "miss_pixels")
RATE_FIELDS = ("mean_steps_hit", "mean_steps_miss", "steps_per_pixel", "sdf_evals_per_pixel",
               "bound_evals_per_pixel", "bvh_nodes_per_pixel")


def check_statistics(c, parent, key, field):
    value, path = c.get(parent, key, field)
    stats = c.obj(value, path)
    out = {"frames": c.integer(stats, "frames", path, 1)}
    for name in STAT_FIELDS + ("trimmed_mean_ms", "mean_ms"):
        out[name] = c.number(stats, name, path, positive=True)
    slack = 1e-9 * out["max_ms"]
    for lower, upper in zip(STAT_FIELDS, STAT_FIELDS[1:]):
        if out[lower] > out[upper] + slack:
            c.fail(f"{path}.{lower}", f"{out[lower]:g} is above {upper} {out[upper]:g} "
                                      "(expected min <= p5 <= median <= p95 <= max)")
    for name in ("trimmed_mean_ms", "mean_ms"):
        if not out["min_ms"] - slack <= out[name] <= out["max_ms"] + slack:
            c.fail(f"{path}.{name}", f"{out[name]:g} is outside [min_ms, max_ms]")
    return out


def check_frames(c, parent, key, field, count, count_path):
    values, path = c.array(parent, key, field)
    for i, v in enumerate(values):
        c.number_value(v, f"{path}[{i}]", positive=True)
    if len(values) != count:
        c.fail(path, f"has {len(values)} frames, but {count_path} is {count}")
    return [float(v) for v in values]


def check_relative_path(c, parent, key, field):
    value = c.string(parent, key, field)
    if value.startswith("/") or ".." in Path(value).parts:
        c.fail(f"{field}.{key}", f"expected a path inside the output folder, got {shown(value)}")
    return value


def check_case(c, value, field):
    raw = c.obj(value, field)
    case = {k: c.string(raw, k, field) for k in ("id", "scene", "camera") + CONFIG_FIELDS
            if k not in NUMERIC_CONFIG_FIELDS and (k not in CONFIG_DEFAULTS or k in raw)}
    for k in NUMERIC_CONFIG_FIELDS:
        if k in raw:
            case[k] = f"{c.number(raw, k, field):g}"
    for k, default in CONFIG_DEFAULTS.items():
        case.setdefault(k, default)
    for k in ("width", "height", "objects"):
        case[k] = c.integer(raw, k, field, 1)
    case["warmup_frames"] = c.integer(raw, "warmup_frames", field, 0)
    case["gpu"] = check_statistics(c, raw, "gpu", field)
    case["wall"] = check_statistics(c, raw, "wall", field)
    case["gpu_frame_ms"] = check_frames(c, raw, "gpu_frame_ms", field, case["gpu"]["frames"], f"{field}.gpu.frames")
    case["wall_frame_ms"] = check_frames(c, raw, "wall_frame_ms", field, case["wall"]["frames"], f"{field}.wall.frames")
    counters_value, counters_path = c.get(raw, "counters", field)
    counters = c.obj(counters_value, counters_path)
    case["counters"] = {k: c.integer(counters, k, counters_path, 0) for k in COUNT_FIELDS}
    case["counters"]["hit_ratio"] = c.number(counters, "hit_ratio", counters_path, maximum=1)
    case["counters"].update({k: c.number(counters, k, counters_path) for k in RATE_FIELDS})
    case["bounds_ms"] = c.number(raw, "bounds_ms", field)
    case["image"] = check_relative_path(c, raw, "image", field)
    case["heatmap"] = check_relative_path(c, raw, "heatmap", field)
    return case


def check_results(path):
    c = Checker(path)
    doc = load_json(path)
    if not isinstance(doc, dict):
        c.fail("", f"expected an object at the top level, got {shown(doc)}")
    run_value, run_path = c.get(doc, "run", "")
    raw_run = c.obj(run_value, run_path)
    run = {k: c.string(raw_run, k, "run") for k in
           ("suite", "command", "device", "driver", "vulkan_api", "hart_version", "hart_commit", "date")}
    run["cpu_count"] = c.integer(raw_run, "cpu_count", "run", 0)
    for k in ("frames_per_case", "min_frames_per_case", "warmup_frames"):
        if k in raw_run:
            run[k] = c.integer(raw_run, k, "run", 0)
    if "seconds_per_case" in raw_run:
        run["seconds_per_case"] = c.number(raw_run, "seconds_per_case", "run")

    raw_cases, cases_path = c.array(doc, "cases", "")
    if not raw_cases:
        c.fail(cases_path, "expected at least one case, got an empty list")
    cases = [check_case(c, v, f"cases[{i}]") for i, v in enumerate(raw_cases)]
    first_with_id, first_with_config = {}, {}
    for i, case in enumerate(cases):
        other = first_with_id.setdefault(case["id"], i)
        if other != i:
            c.fail(f"cases[{i}].id", f"{shown(case['id'])} is also the id of cases[{other}]")
        other = first_with_config.setdefault(view_key(case) + config_key(case), i)
        if other != i:
            c.fail(f"cases[{i}]", f"same scene, camera, size and ({', '.join(CONFIG_FIELDS)}) as cases[{other}]; "
                                  "if another field tells them apart, add it to CONFIG_FIELDS in tools/bench_report.py")
    return run, cases


def check_reference(path):
    c = Checker(path)
    doc = c.obj(load_json(path), "")
    ref = {"width": c.integer(doc, "width", "", 1), "height": c.integer(doc, "height", "", 1)}
    sources_value, sources_path = c.get(doc, "sources", "")
    sources = c.obj(sources_value, sources_path)
    for key in sources:
        c.string(sources, key, sources_path)
    for table, has_match in (("reported", True), ("best_on_2_cores", False)):
        entries, table_path = c.array(doc, table, "")
        ref[table] = []
        for i, value in enumerate(entries):
            field = f"{table_path}[{i}]"
            raw = c.obj(value, field)
            entry = {k: c.string(raw, k, field) for k in ("scene", "camera", "paper_config", "source")}
            entry["median_ms"] = c.number(raw, "median_ms", field, positive=True)
            if entry["source"] not in sources:
                c.fail(f"{field}.source", f"{shown(entry['source'])} is not a key of sources")
            if has_match:
                match_value, match_path = c.get(raw, "match", field)
                match = c.obj(match_value, match_path)
                for k in match:
                    if k not in CONFIG_FIELDS:
                        c.fail(f"{match_path}.{k}", f"not one of {', '.join(CONFIG_FIELDS)}")
                    c.string(match, k, match_path)
                entry["match"] = match
            ref[table].append(entry)
    return ref


# ---------------------------------------------------------------------------------------------
# Grouping: configurations, baselines, scaling families and paper counterparts.

def view_key(case):
    return (case["scene"], case["camera"], case["width"], case["height"])


def config_key(case):
    return tuple(case[f] for f in CONFIG_FIELDS)


def config_sort_key(case):
    def rank(field):
        order = VALUE_ORDER.get(field, [])
        value = case[field]
        return (order.index(value), "") if value in order else (len(order), value)
    return tuple(rank(f) for f in CONFIG_FIELDS)


def config_label(case):
    label = f"bounds={case['bounds']}"
    if case["bvh"] != "none":
        label += f" bvh={case['bvh']}" + (f"/{case['traversal']}" if case["traversal"] != "none" else "")
    elif case["traversal"] != "none":
        label += f" traversal={case['traversal']}"
    if case["relaxation"] != "0":
        label += f" relaxation={case['relaxation']}"
    if case["path"] != "fragment":
        label += f" path={case['path']}"
    return label


def table_label(case):
    """config_label on short lines, for a table's column heading."""
    return config_label(case).replace(" ", "\n").replace("/", "/\n")


def is_baseline(case):
    return case["bounds"] == "none" and case["bvh"] == "none" and case["traversal"] == "none" and case["path"] == "fragment" and case["relaxation"] == "0"


def baselines(cases):
    """The bounds=none, bvh=none case of each scene, camera and size (traversal none preferred)."""
    out = {}
    for case in sorted(cases, key=lambda c: c["traversal"] != "none"):
        if is_baseline(case):
            out.setdefault(view_key(case), case)
    return out


def speedup(case, base):
    base_case = base.get(view_key(case))
    return base_case["gpu"]["median_ms"] / case["gpu"]["median_ms"] if base_case else None


def scaling_families(cases):
    """Cases whose scene names differ only in the object count (random_uniform_64_s1 ...), per
    camera and size, where at least two counts occur: {(name with N, camera, w, h): [cases]}."""
    families = {}
    for case in cases:
        name = re.sub(rf"(?<!\d){case['objects']}(?!\d)", "N", case["scene"])
        families.setdefault((name, case["camera"], case["width"], case["height"]), []).append(case)
    return {k: v for k, v in families.items() if len({c["objects"] for c in v}) >= 2}


def paper_pairs(cases, ref):
    """(paper entry, hart case) for every case that has a counterpart among the paper's medians."""
    pairs = []
    for entry in ref["reported"]:
        for case in cases:
            if (case["scene"], case["camera"], case["width"], case["height"]) == \
                    (entry["scene"], entry["camera"], ref["width"], ref["height"]) and \
                    all(case[k] == v for k, v in entry["match"].items()):
                pairs.append((entry, case))
    return pairs


def best_pairs(cases, ref):
    """(paper's best on 2 cores, hart's fastest case) per scene and camera that both have."""
    pairs = []
    for entry in ref["best_on_2_cores"]:
        mine = [c for c in cases if view_key(c) == (entry["scene"], entry["camera"], ref["width"], ref["height"])]
        if mine:
            pairs.append((entry, min(mine, key=lambda c: c["gpu"]["median_ms"])))
    return pairs


def in_order(cases):
    """Cases by scene and camera in run order, then size, then configuration."""
    scene_rank, camera_rank = {}, {}
    for c in cases:
        scene_rank.setdefault(c["scene"], len(scene_rank))
        camera_rank.setdefault(c["camera"], len(camera_rank))
    return sorted(cases, key=lambda c: (scene_rank[c["scene"]], camera_rank[c["camera"]], c["width"] * c["height"],
                                        c["width"], config_sort_key(c)))


def nice_log_ticks(lo, hi):
    """Round values between lo and hi for a log axis, 3 to 8 of them where a 1-3 or 1-2-5 ladder
    (or a finer one) has that many, else evenly spaced round values: 40 42 44 46, never 10^x."""
    ladders = ((1,), (1, 3), (1, 2, 5), (1, 1.5, 2, 3, 5, 7), (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8))
    best = None
    for ladder in ladders:  # the finest ladder that gives at most 8 ticks
        ticks = [m * 10 ** e for e in range(math.floor(math.log10(lo)) - 1, math.ceil(math.log10(hi)) + 1)
                 for m in ladder if lo <= m * 10 ** e <= hi]
        if len(ticks) > 8:
            break
        if len(ticks) >= 3:
            best = ticks
    if best:
        return [float(f"{t:.6g}") for t in best]
    step = 10 ** math.floor(math.log10((hi - lo) / 4))
    step *= next(m for m in (1, 2, 5, 10) if (hi - lo) / (step * m) <= 6)
    return [float(f"{i * step:.6g}") for i in range(math.ceil(lo / step), math.floor(hi / step) + 1)]


def safe_name(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("._") or "x"


def size_text(w, h):
    return f"{w}x{h}"


# ---------------------------------------------------------------------------------------------
# Plots: each is rendered to PNG bytes first, so a failure leaves no half-written folder.

class Plotter:
    def __init__(self, run, cases):
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            from matplotlib.colors import LogNorm
            from matplotlib.ticker import FixedLocator, FuncFormatter, LogFormatter, MaxNLocator, NullFormatter
        except ImportError as e:
            print(f"bench_report: matplotlib is not importable by {sys.executable} ({e}): install python3-matplotlib "
                  "(tools/install-deps.sh) or run the script with the python3 that has it (Debian: /usr/bin/python3)",
                  file=sys.stderr)
            sys.exit(NO_MATPLOTLIB_STATUS)
        self.plt = plt
        self.LogNorm, self.FixedLocator = LogNorm, FixedLocator
        self.no_labels = NullFormatter
        self.whole_numbers = lambda: MaxNLocator(integer=True)
        self.plain = FuncFormatter(lambda v, _: f"{v:g}")  # 20, not 2x10^1, on log axes
        self.minor = lambda: LogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.5))  # minors only on short axes
        self.run = run
        labels = sorted({config_label(c): config_sort_key(c) for c in cases}.items(), key=lambda kv: kv[1])
        palette = plt.get_cmap("tab10").colors
        self.colors = {label: palette[i % len(palette)] for i, (label, _) in enumerate(labels)}
        self.figures = {}  # file name -> (PNG bytes, (kind, scene or family name), alt text)

    def footnote(self, fig, text=""):
        machine = f"hart {self.run['hart_commit']} on {self.run['device']}, {self.run['date']}"
        fig.text(0.01, 0.01, f"{text}\n{machine}" if text else machine, fontsize=7, color="0.35", va="bottom")

    def title(self, fig, text, height):
        # Placed by hand: tight_layout below keeps the top 0.4 inch free for it.
        fig.text(0.5, 1 - 0.12 / height, text, fontsize=11, ha="center", va="top")

    def plain_log(self, ax, axis):
        getattr(ax, f"set_{axis}scale")("log")
        getattr(ax, f"{axis}axis").set_major_formatter(self.plain)
        getattr(ax, f"{axis}axis").set_minor_formatter(self.minor())
        ax.tick_params(axis=axis, which="minor", labelsize=7)

    def save(self, fig, stem, kind, alt):
        name, n = f"{stem}.png", 1
        while name in self.figures:  # two names that safe_name() made equal
            n += 1
            name = f"{stem}-{n}.png"
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=100)
        self.plt.close(fig)
        self.figures[name] = (buffer.getvalue(), kind, alt)

    def frame_times(self, view, cases, with_size):
        scene, camera, w, h = view
        fig, ax = self.plt.subplots(figsize=(8, 4.5))
        for case in cases:
            frames = case["gpu_frame_ms"]
            label = f"{config_label(case)} (median {case['gpu']['median_ms']:.3g} ms)"
            ax.plot(range(1, len(frames) + 1), frames, label=label, color=self.colors[config_label(case)],
                    linewidth=1, marker="o" if len(frames) < 3 else None)
        ax.set(title=f"{scene}, camera {camera}, {w}×{h}: GPU time of every timed frame",
               xlabel="timed frame (after warm-up)", ylabel="GPU ms (timestamp queries, log scale)")
        # Log scale: configurations 10% apart stay apart however fast the slowest one is.
        lo = min(f for c in cases for f in c["gpu_frame_ms"]) / 1.1
        hi = max(f for c in cases for f in c["gpu_frame_ms"]) * 1.1
        ax.set_yscale("log")
        ax.set_ylim(lo, hi)
        ax.yaxis.set_major_locator(self.FixedLocator(nice_log_ticks(lo, hi)))
        ax.yaxis.set_major_formatter(self.plain)
        ax.yaxis.set_minor_formatter(self.no_labels())
        ax.xaxis.set_major_locator(self.whole_numbers())
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout(rect=(0, 0.05, 1, 1))
        self.footnote(fig)
        name = f"frame_time-{safe_name(scene)}-{safe_name(camera)}" + (f"-{size_text(w, h)}" if with_size else "")
        self.save(fig, name, ("frame", scene), f"GPU frame time over the run, {scene} {camera}")

    def speedups(self, cases, base):
        """A view × configuration table of speedups over the view's none case, coloured on a log scale."""
        cells = {}
        for case in in_order(cases):
            if not is_baseline(case) and view_key(case) in base:
                value = speedup(case, base)
                cells[(view_key(case), config_sort_key(case), table_label(case))] = \
                    (value, f"{value:.3g}×")
        if not cells:
            return
        self.table_pages(cells, "speedup", "Speedup over bounds=none of the same scene, camera and size (GPU medians)",
                         "speedup: median(none) ÷ median(case)", "RdBu", ("speedup", None), "Speedup over none per case",
                         "Blue: faster than none; red: slower. A grey cell: that configuration did not run on that view.")

    def table_pages(self, cells, stem, title, bar_label, cmap, kind, alt, note, groups=None):
        """cells: {(view, column sort key, column label): (value, text)}: rows are views in run order,
        columns configurations; one figure per TABLE_ROWS × TABLE_COLUMNS block, so none is taller or
        wider than a page. Colours are log-scaled and centred on 1 (no change), with a colour bar.
        groups: {(column sort key, column label): heading}: a heading over each run of columns that
        share it, the column labels then go below the table."""
        views = list(dict.fromkeys(v for v, _, _ in cells))
        columns = sorted({(k, label) for _, k, label in cells})
        several_sizes = len({(w, h) for _, _, w, h in views}) > 1
        values = [v for v, _ in cells.values()]
        span = max(max(values), 1 / min(values), 1.5)  # symmetric about 1 on a log scale
        norm = self.LogNorm(1 / span, span)
        pages = [(r, c) for r in range(0, len(views), TABLE_ROWS) for c in range(0, len(columns), TABLE_COLUMNS)]
        for page, (r0, c0) in enumerate(pages):
            rows, cols = views[r0:r0 + TABLE_ROWS], columns[c0:c0 + TABLE_COLUMNS]
            width = min(PAGE_WIDTH, 3.2 + 0.8 * len(cols))  # inches: row labels and colour bar, then the columns
            height = min(PAGE_HEIGHT, 3.4 + 0.3 * len(rows))  # title, column labels, footnote, then the rows
            fig, ax = self.plt.subplots(figsize=(width, height))
            grid = [[cells.get((v, k, label), (math.nan, ""))[0] for k, label in cols] for v in rows]
            image = ax.imshow(grid, cmap=cmap, norm=norm, aspect="auto")
            ax.set_facecolor("0.8")  # cells without a value
            for i, v in enumerate(rows):
                for j, (k, label) in enumerate(cols):
                    if (v, k, label) in cells:
                        value, text = cells[(v, k, label)]
                        shade = image.cmap(norm(value))
                        dark = 0.299 * shade[0] + 0.587 * shade[1] + 0.114 * shade[2] < 0.5
                        ax.text(j, i, text, ha="center", va="center", fontsize=7, color="white" if dark else "black")
            ax.set_xticks(range(len(cols)))
            ax.set_xticklabels([label for _, label in cols], fontsize=7)
            if groups:
                runs = []  # [heading, first column, last column]
                for j, column in enumerate(cols):
                    if runs and runs[-1][0] == groups[column]:
                        runs[-1][2] = j
                    else:
                        runs.append([groups[column], j, j])
                for heading, first, last in runs:
                    ax.text((first + last) / 2, -0.75, heading.replace(": ", ":\n") if first == last else heading,
                            ha="center", va="bottom", fontsize=7)
                    ax.plot([first - 0.42, last + 0.42], [-0.65, -0.65], color="0.3", linewidth=1, clip_on=False)
                ax.set_ylim(len(rows) - 0.5, -0.5)  # the lines above must not widen the table
            else:
                ax.xaxis.tick_top()
            ax.set_yticks(range(len(rows)))
            ax.set_yticklabels([f"{s} {c}" + (f" {size_text(w, h)}" if several_sizes else "") for s, c, w, h in rows],
                               fontsize=8)
            ax.set_xticks([x - 0.5 for x in range(1, len(cols))], minor=True)
            ax.set_yticks([y - 0.5 for y in range(1, len(rows))], minor=True)
            ax.grid(which="minor", color="white", linewidth=1)
            ax.tick_params(which="minor", length=0)
            bar = fig.colorbar(image, ax=ax, fraction=0.05, pad=0.02)
            bar.set_label(bar_label, fontsize=8)
            bar.ax.yaxis.set_major_locator(self.FixedLocator(nice_log_ticks(1 / span, span)))
            bar.ax.yaxis.set_major_formatter(self.plain)
            bar.ax.yaxis.set_minor_formatter(self.no_labels())
            bar.ax.tick_params(labelsize=7)
            part = f" ({page + 1} of {len(pages)})" if len(pages) > 1 else ""
            self.title(fig, title + part, height)
            fig.tight_layout(rect=(0, 0.45 / height, 1, 1 - 0.4 / height))
            self.footnote(fig, note)
            self.save(fig, stem, kind, alt + part)

    def paper_ratios(self, pairs, paper_configs):
        """pairs: (paper entry, hart case); a view × (paper configuration, hart configuration) table of
        hart's median ÷ the paper's, coloured on a log scale."""
        order = list(dict.fromkeys(paper_configs))
        cells, groups = {}, {}
        for entry, case in pairs:
            ratio = case["gpu"]["median_ms"] / entry["median_ms"]
            column = ((order.index(entry["paper_config"]),) + config_sort_key(case), table_label(case))
            cells[(view_key(case),) + column] = (ratio, f"{ratio:.2g}")
            groups[column] = f"paper: {entry['paper_config']}"
        if not cells:
            return
        self.table_pages(cells, "paper_medians", "hart's median ÷ the paper's reported median",
                         "hart median ÷ paper median", "RdBu_r", ("paper", None),
                         "hart's medians beside the paper's reported medians",
                         "Below 1 (blue) hart takes less time. The paper's are CPU times on another machine (whole "
                         "main-loop iterations,\nthe paper's sections 6.2 and 6.3), not GPU times; report.md has "
                         "both medians in ms. Columns: the paper's configuration above, hart's below; grey: no such pair.",
                         groups)

    def beside_paper(self, rows, stem, title, mine_label, paper_label, note, target=False):
        """rows: (row label, hart ms, paper ms); horizontal bars, log time axis."""
        if not rows:
            return
        height = 2.2 + 0.36 * len(rows)  # inches: title, legend and footnote, then the rows
        fig, ax = self.plt.subplots(figsize=(10, height))
        ys = range(len(rows))
        ax.barh([y - 0.2 for y in ys], [r[1] for r in rows], 0.4, color="tab:blue", label=mine_label)
        ax.barh([y + 0.2 for y in ys], [r[2] for r in rows], 0.4, color="0.65", label=paper_label)
        for y, (_, mine, paper) in zip(ys, rows):
            ax.annotate(f"{mine:.3g} ms, {mine / paper:.2g}× the paper's {paper:g} ms", (max(mine, paper), y),
                        va="center", fontsize=7, xytext=(4, 0), textcoords="offset points")
        if target:
            ax.plot([r[2] / 2 for r in rows], [y - 0.2 for y in ys], linestyle="none", marker="|", markersize=14,
                    markeredgewidth=2, color="black", label="target: half the paper's time")
        ax.set_yticks(list(ys))
        ax.set_yticklabels([r[0] for r in rows], fontsize=8)
        ax.invert_yaxis()
        self.plain_log(ax, "x")
        values = [v for r in rows for v in r[1:]] + ([r[2] / 2 for r in rows] if target else [])
        ax.set_xlim(min(values) / 1.5, max(values) * 6)  # room for the labels right of the bars
        ax.set_xlabel("median ms per frame (log scale)")
        ax.grid(axis="x", alpha=0.3, which="both")
        ax.set_ylim(len(rows) - 0.4, -0.6)
        self.title(fig, title, height)
        fig.legend(loc="lower center", bbox_to_anchor=(0.5, 0.45 / height), ncol=3, fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0.8 / height, 1, 1 - 0.4 / height))
        self.footnote(fig, note)
        self.save(fig, stem, ("paper", None), title)

    def scaling(self, family, cases, with_size):
        name, camera, w, h = family
        fig, (left, right) = self.plt.subplots(1, 2, figsize=(10, 4.5))
        by_config = {}
        for case in sorted(cases, key=lambda c: (config_sort_key(c), c["objects"])):
            by_config.setdefault(config_label(case), []).append(case)
        for label, members in by_config.items():
            n = [c["objects"] for c in members]
            left.plot(n, [c["gpu"]["median_ms"] for c in members], marker="o", color=self.colors[label], label=label)
            shown_evals = [(c["objects"], c["counters"]["sdf_evals_per_pixel"]) for c in members
                           if c["counters"]["sdf_evals_per_pixel"] > 0]
            hidden = len(members) - len(shown_evals)
            right.plot([p[0] for p in shown_evals], [p[1] for p in shown_evals], marker="o", color=self.colors[label],
                       label=label + (f" ({hidden} at zero, not shown)" if hidden else ""))
        left.set(title="GPU frame time (median)", xlabel="objects N", ylabel="ms")
        right.set(title="SDF evaluations per pixel", xlabel="objects N", ylabel="evaluations / pixel")
        counts = sorted({c["objects"] for c in cases})
        for ax in (left, right):
            self.plain_log(ax, "x")
            self.plain_log(ax, "y")
            ax.set_xticks(counts)  # ticks at the scene sizes that were run
            ax.xaxis.set_minor_formatter(self.no_labels())
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.suptitle(f"Scaling: {name}, camera {camera}, {w}×{h}")
        fig.tight_layout(rect=(0, 0.05, 1, 1))
        self.footnote(fig)
        file = f"scaling-{safe_name(name)}-{safe_name(camera)}" + (f"-{size_text(w, h)}" if with_size else "")
        self.save(fig, file, ("scaling", name), f"Frame time and SDF evaluations per pixel against N, {name}")


# ---------------------------------------------------------------------------------------------
# report.md

def paper_ms(v):
    return f"{v:g}"


def ms(v):
    return f"{v:.1f}" if v >= 100 else f"{v:.2f}" if v >= 10 else f"{v:.3f}"


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in rows]
    return lines


def embed(name, alt):
    return f"![{alt}](plots/{name})"


def paper_caveat(run):
    return (f"The paper's numbers are **CPU times on other machines**: its own implementation timed over whole "
            f"main-loop iterations (UI, statistics passes and presentation included). hart's are GPU timestamps "
            f"around the draw on {run['device']}. Read the ratios as a scale, not as a like-for-like result. "
            f"Sources: tools/paper_reference.json.")


def write_report(run, cases, ref, plots):
    base = baselines(cases)
    lines = ["# hart bench report", ""]
    timing = (f"{run['frames_per_case']} frames" if run.get("frames_per_case") else
              f"{run['seconds_per_case']:g} s" if "seconds_per_case" in run else "as recorded per case")
    min_frames = f" and at least {run['min_frames_per_case']} frames" if run.get("min_frames_per_case") and \
        not run.get("frames_per_case") else ""
    meta = [("suite", run["suite"]), ("device", run["device"]), ("driver", run["driver"]),
            ("Vulkan", run["vulkan_api"]), ("CPUs", run["cpu_count"]), ("date", run["date"]),
            ("commit", f"hart {run['hart_version']} ({run['hart_commit']})"),
            ("command", f"`{run['command'].replace('`', '')}`"),
            ("per case", f"{timing}{min_frames} timed" +
             (f" after {run['warmup_frames']} warm-up frames" if "warmup_frames" in run else ""))]
    lines += table(["run", ""], meta)
    lines += ["", "Times are GPU milliseconds between timestamp queries around the draw, over the timed frames; "
              "the trimmed mean drops 5% at each end (the paper's statistic). Counters come from a separate, untimed "
              "counting pass. Speedup vs none = median of the bounds=none, bvh=none case of the same scene, camera "
              "and size ÷ this case's median.", ""]
    speedup_pages = [embed(name, alt) for name, (kind, alt) in plots.items() if kind == ("speedup", None)]
    if speedup_pages:
        lines += ["## Speedup over none", ""] + speedup_pages + [""]

    lines += ["## Cases by scene", ""]
    ordered = in_order(cases)
    for scene in dict.fromkeys(c["scene"] for c in ordered):
        members = [c for c in ordered if c["scene"] == scene]
        counts = sorted({c["objects"] for c in members})
        lines += [f"### {scene} ({', '.join(map(str, counts))} object{'s' if counts != [1] else ''})", ""]
        rows = []
        for c in members:
            s = speedup(c, base)
            k = c["counters"]
            rows.append([c["id"], config_label(c), c["gpu"]["frames"], ms(c["gpu"]["median_ms"]),
                         ms(c["gpu"]["trimmed_mean_ms"]), ms(c["gpu"]["p5_ms"]), ms(c["gpu"]["p95_ms"]),
                         k["hit_pixels"], f"{k['steps_per_pixel']:.2f}", f"{k['sdf_evals_per_pixel']:.2f}",
                         f"{s:.2f}×" if s is not None else "—",
                         f"[image]({c['image']}) · [heatmap]({c['heatmap']})"])
        lines += table(["case", "configuration", "frames", "median ms", "trimmed mean ms", "p5 ms", "p95 ms",
                        "hit pixels", "steps/pixel", "evals/pixel", "speedup vs none", "files"], rows)
        lines.append("")
        lines += [embed(name, alt) for name, (scene_of, alt) in plots.items() if scene_of == ("frame", scene)]
        lines.append("")

    scaling = [(name, alt) for name, (kind, alt) in plots.items() if kind[0] == "scaling"]
    if scaling:
        lines += ["## Scaling", "", "Log–log: median GPU frame time and SDF evaluations per pixel against the "
                  "object count N, one line per configuration.", ""]
        lines += [embed(name, alt) for name, alt in scaling] + [""]

    reported, best = paper_pairs(cases, ref), best_pairs(cases, ref)
    lines += ["## Beside the paper", ""]
    if not reported and not best:
        lines += [f"No case of this run has a counterpart in the paper (its cases are the paper's scenes and "
                  f"cameras at {ref['width']}×{ref['height']}; run `hart bench --suite paper`).", ""]
    else:
        lines += [paper_caveat(run), ""]
    if reported:
        lines += ["### The paper's reported medians (its author's machine)", ""]
        lines += table(["scene", "camera", "paper config", "paper median ms", "hart case", "hart configuration",
                        "hart median ms", "hart / paper"],
                       [[e["scene"], e["camera"], e["paper_config"], paper_ms(e["median_ms"]), c["id"], config_label(c),
                         ms(c["gpu"]["median_ms"]), f"{c['gpu']['median_ms'] / e['median_ms']:.3f}"]
                        for e, c in reported])
        lines += [""] + [embed(name, alt) for name, (kind, alt) in plots.items()
                         if kind == ("paper", None) and name.startswith("paper_medians")] + [""]
    if best:
        lines += ["### The paper's own code on a 2-core machine, best configuration per case", ""]
        lines += table(["scene", "camera", "paper best config", "paper median ms", "hart fastest case",
                        "hart configuration", "hart median ms", "hart / paper"],
                       [[e["scene"], e["camera"], e["paper_config"], paper_ms(e["median_ms"]), c["id"], config_label(c),
                         ms(c["gpu"]["median_ms"]), f"{c['gpu']['median_ms'] / e['median_ms']:.3f}"]
                        for e, c in best])
        lines += ["", embed("paper_best_2core.png", plots["paper_best_2core.png"][1]), ""]
    return "\n".join(lines).rstrip() + "\n"


# ---------------------------------------------------------------------------------------------

def render_plots(run, cases, ref):
    """{file name: (PNG bytes, (kind, scene or family name), alt text)}"""
    plotter = Plotter(run, cases)
    views = {}
    for case in in_order(cases):
        views.setdefault(view_key(case), []).append(case)
    for view, members in views.items():
        sizes = {(w, h) for s, c, w, h in views if (s, c) == view[:2]}
        plotter.frame_times(view, members, len(sizes) > 1)
    plotter.speedups(cases, baselines(cases))
    plotter.paper_ratios(paper_pairs(cases, ref), [e["paper_config"] for e in ref["reported"]])
    rows = [(f"{e['scene']} {e['camera']}: paper {e['paper_config']} / hart {config_label(c)}", c["gpu"]["median_ms"],
             e["median_ms"]) for e, c in best_pairs(cases, ref)]
    plotter.beside_paper(
        rows, "paper_best_2core", "Best configuration per case: hart beside the paper's own code on 2 cores",
        f"hart fastest (GPU, {run['device']})", "paper's code, its best (CPU, 2-core machine)",
        "The paper's are CPU times of its own code on a 2-core machine, not on this one unless run side by side.",
        target=True)
    families = scaling_families(cases)
    for family, members in families.items():
        sizes = {(w, h) for n, c, w, h in families if (n, c) == family[:2]}
        plotter.scaling(family, members, len(sizes) > 1)
    return plotter.figures


def write_atomically(path, data):
    temporary = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        temporary.write_bytes(data)
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)


def main():
    parser = argparse.ArgumentParser(description="Plots and report.md for a `hart bench --out` folder.")
    parser.add_argument("out_dir", type=Path, help="the folder holding results.json")
    parser.add_argument("--paper-reference", type=Path, default=Path(__file__).resolve().parent / "paper_reference.json",
                        help="the paper's numbers (default: tools/paper_reference.json)")
    parser.add_argument("--plots-only", action="store_true",
                        help="write plots/ only and name each plot on stdout, leaving report.md alone (hart bench's own)")
    args = parser.parse_args()
    try:
        run, cases = check_results(args.out_dir / "results.json")
        ref = check_reference(args.paper_reference)
    except InputError as e:
        print(e, file=sys.stderr)
        return 1

    rendered = render_plots(run, cases, ref)
    report = None if args.plots_only else write_report(run, cases, ref, {n: (kind, alt) for n, (_, kind, alt) in rendered.items()})
    plots_dir = args.out_dir / "plots"
    plots_dir.mkdir(exist_ok=True)
    for name, (png, _, _) in rendered.items():
        write_atomically(plots_dir / name, png)
    for old in plots_dir.glob("*.png"):  # plots of an earlier run that this one no longer has
        if old.name not in rendered and old.name.startswith(PLOT_PREFIXES):
            old.unlink()
    if args.plots_only:
        for name in rendered:
            print(f"plots/{name}")
        return 0
    write_atomically(args.out_dir / "report.md", report.encode("utf-8"))
    print(f"bench_report: wrote {args.out_dir / 'report.md'} and {len(rendered)} plots in {plots_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
