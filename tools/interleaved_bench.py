#!/usr/bin/env python3
"""Times two hart builds against each other on a noisy machine: runs `hart bench` with the same
arguments alternately with each binary (A B, then B A, ... so slow drifts of the machine's load
fall on both), then prints per case the median over rounds of each side's median GPU ms, the
ratio B / A, the median of each round's B / A, the ratio of each side's fastest frame, and
whether the counters agree: `hart bench --compare` of the first two runs with no tolerance
(counters do not depend on the machine, so a difference means the builds do different work).

    interleaved_bench.py --a OLD/hart --b NEW/hart --rounds 3 --out DIR -- --suite quick --frames 5

Everything after `--` goes to `hart bench` (not --out: each run writes DIR/a-1, DIR/b-1, ...).
Writes DIR/summary.txt (the printed table) and DIR/compare.txt (the comparison). Exit 0; 3 when
a counter differs; 1 when a run fails; 2 on bad arguments.
Only the standard library: runs wherever the tests run.
"""
import argparse
import json
import shutil
import os
import statistics
import subprocess
import sys
from pathlib import Path

def fail(message, status):
    print(f"interleaved_bench.py: {message}", file=sys.stderr)
    sys.exit(status)


def parse_args(argv):
    if "--" not in argv:
        fail("expected `-- HART_BENCH_ARGS...` after the options", 2)
    split = argv.index("--")
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.error = lambda message: fail(message, 2)  # one line, not argparse's usage block
    parser.add_argument("--a", required=True, help="hart executable A (the baseline)")
    parser.add_argument("--b", required=True, help="hart executable B (the change)")
    parser.add_argument("--rounds", type=int, default=3, help="runs of each binary (default 3)")
    parser.add_argument("--out", required=True, help="folder for every run's results and summary.txt")
    args = parser.parse_args(argv[:split])
    args.bench = argv[split + 1:]
    for side in ("a", "b"):
        path = getattr(args, side)
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            fail(f"--{side} {path}: not an executable file", 2)
    if args.rounds < 1:
        fail(f"--rounds {args.rounds}: expected 1 or more", 2)
    if "--out" in args.bench or "--resume" in args.bench:
        fail("hart bench arguments: leave out --out and --resume (each run gets its own folder)", 2)
    return args


def run(binary, bench_args, out_dir):
    # The run folders are this script's own: a second call replaces them (hart bench refuses a
    # folder that holds files, and an older build may not know --force).
    shutil.rmtree(out_dir, ignore_errors=True)
    command = [binary, "bench", *bench_args, "--out", str(out_dir)]
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        last = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
        fail(f"{' '.join(command)}: {last}", 1)
    with open(out_dir / "results.json", encoding="utf-8") as f:
        return {case["id"]: case for case in json.load(f)["cases"]}


def compare_counters(binary, out):
    """hart bench --compare of run a-1 (old) and b-1 (new) with no tolerance: (its verdict line, differ)."""
    command = [binary, "bench", "--compare", str(out / "a-1" / "results.json"), "--against", str(out / "b-1" / "results.json"),
               "--counter-tolerance", "0", "--hit-tolerance", "0"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode not in (0, 3):
        last = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
        fail(f"{' '.join(command)}: {last}", 1)
    (out / "compare.txt").write_text(done.stdout, encoding="utf-8")
    verdict = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else "no comparison printed"
    return verdict, done.returncode == 3


def summarize(runs_a, runs_b, counter_verdict):
    """Per case three estimates of B / A, since no one of them survives every kind of noise: the
    ratio of the medians over rounds of each side's median frame; the median over rounds of that
    round's B / A (A and B ran minutes apart at most, so a slow drift cancels); and the ratio of
    each side's fastest frame in any round (on a shared machine whose slowdowns come in bursts,
    the fastest frame is the one least disturbed, and it moved least between repeated runs)."""
    lines = [f"{'case':<64} {'A ms':>8} {'B ms':>8} {'B/A':>6} {'paired':>6} {'A min':>8} {'B min':>8} {'B/A min':>7}"]
    ratios, fastest_ratios = [], []
    for case_id in runs_a[0]:
        if not all(case_id in r for r in runs_a + runs_b):
            continue
        a = statistics.median(r[case_id]["gpu"]["median_ms"] for r in runs_a)
        b = statistics.median(r[case_id]["gpu"]["median_ms"] for r in runs_b)
        paired = statistics.median(rb[case_id]["gpu"]["median_ms"] / ra[case_id]["gpu"]["median_ms"] for ra, rb in zip(runs_a, runs_b))
        a_min = min(r[case_id]["gpu"]["min_ms"] for r in runs_a)
        b_min = min(r[case_id]["gpu"]["min_ms"] for r in runs_b)
        ratios.append(b / a)
        fastest_ratios.append(b_min / a_min)
        lines.append(f"{case_id:<64} {a:8.2f} {b:8.2f} {b / a:6.3f} {paired:6.3f} {a_min:8.2f} {b_min:8.2f} {b_min / a_min:7.3f}")
    if not ratios:
        fail("the two builds ran no case in common", 1)
    lines.append(f"{len(ratios)} case(s); B/A median {statistics.median(ratios):.3f}, range {min(ratios):.3f}-{max(ratios):.3f}; "
                 f"counters: {counter_verdict}")
    lines.append(f"fastest frames: B/A median {statistics.median(fastest_ratios):.3f}, "
                 f"range {min(fastest_ratios):.3f}-{max(fastest_ratios):.3f}")
    return "\n".join(lines) + "\n"


def main():
    args = parse_args(sys.argv[1:])
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs_a, runs_b = [], []
    for r in range(1, args.rounds + 1):
        order = [("a", args.a, runs_a), ("b", args.b, runs_b)]
        if r % 2 == 0:
            order.reverse()
        for side, binary, runs in order:
            runs.append(run(binary, args.bench, out / f"{side}-{r}"))
    counter_verdict, differing = compare_counters(args.b, out)
    text = summarize(runs_a, runs_b, counter_verdict)
    sys.stdout.write(text)
    temporary = out / "summary.txt.tmp"
    temporary.write_text(text, encoding="utf-8")
    temporary.replace(out / "summary.txt")
    if differing:
        sys.exit(3)


if __name__ == "__main__":
    main()
