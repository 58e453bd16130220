#!/usr/bin/env python3
"""A `hart bench` cut short (--fault interrupt: SIGINT after two finished cases; --fault device-lost:
the device lost at the N-th queue submission) resumed with --resume ends with the same cases, in
the same order, with the same counters, as an uninterrupted run."""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

COUNTERS = ("hit_pixels", "steps_per_pixel", "sdf_evals_per_pixel", "bound_evals_per_pixel", "bvh_nodes_per_pixel")


def cases(out):
    try:
        return json.loads((out / "results.json").read_text())["cases"]
    except (FileNotFoundError, json.JSONDecodeError, KeyError):
        return []


def fail(message):
    print(f"bench_resume_test: {message}", file=sys.stderr)
    sys.exit(1)


def interrupt(run, resumed, total):
    """SIGINT once two cases are on disk: exit 130, a hint to resume, the finished cases kept."""
    process = subprocess.Popen(run + ["--out", str(resumed)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while len(cases(resumed)) < 2:
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            fail("the run ended or stalled before two cases were written")
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    if process.returncode != 130:
        fail(f"an interrupted run exits {process.returncode}, expected 130: {stderr}")
    if "--resume" not in stderr.strip().splitlines()[-1]:
        fail(f"the interrupted run does not say how to resume: {stderr}")
    kept = len(cases(resumed))
    if not 2 <= kept < total:
        fail(f"the interrupted run kept {kept} of {total} cases")
    return kept


def lose_device(run, resumed, total, submission):
    """The device lost at one submission: exit 1, the error and a hint to resume, earlier cases kept."""
    env = dict(os.environ, HART_FAIL_DEVICE_LOST=str(submission))
    result = subprocess.run(run + ["--out", str(resumed)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, timeout=300)
    last = result.stderr.strip().splitlines()[-1] if result.stderr.strip() else ""
    if result.returncode != 1:
        fail(f"a run that lost its device exits {result.returncode}, expected 1: {result.stderr}")
    if "device was lost" not in last or "--resume" not in last:
        fail(f"the last line does not name the lost device and how to resume: {last}")
    kept = len(cases(resumed))
    if not 1 <= kept < total:
        fail(f"the run that lost its device kept {kept} of {total} cases")
    return kept


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hart", required=True)
    parser.add_argument("--work", required=True, type=Path)
    parser.add_argument("--fault", choices=("interrupt", "device-lost"), default="interrupt")
    parser.add_argument("--submission", type=int, default=12, help="device-lost: the queue submission that fails")
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    whole, resumed = args.work / "whole", args.work / "resumed"
    # Interrupt: half a second per case, so that the signal lands while cases remain. Device lost:
    # a fixed number of frames, so that the failing submission falls in the same case every run.
    timing = ["--seconds", "0.5"] if args.fault == "interrupt" else ["--frames", "2"]
    run = [args.hart, "bench", "--suite", "quick", *timing, "--warmup", "0", "--validation"]
    subprocess.run(run + ["--out", str(whole)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    expected = cases(whole)

    if args.fault == "interrupt":
        kept = interrupt(run, resumed, len(expected))
    else:
        kept = lose_device(run, resumed, len(expected), args.submission)

    subprocess.run([args.hart, "bench", "--resume", str(resumed)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    got = cases(resumed)
    if [c["id"] for c in got] != [c["id"] for c in expected]:
        fail(f"resumed cases {[c['id'] for c in got]} differ from {[c['id'] for c in expected]}")
    for a, b in zip(got, expected):
        for k in COUNTERS:
            if a["counters"][k] != b["counters"][k]:
                fail(f"{a['id']}: {k} is {a['counters'][k]} resumed, {b['counters'][k]} uninterrupted")
    rows = (resumed / "results.csv").read_text().splitlines()
    if len(rows) != len(expected) + 1:
        fail(f"results.csv has {len(rows) - 1} rows for {len(expected)} cases")
    print(f"bench_resume_test: {args.fault} after {kept} of {len(expected)} cases; resumed run matches the uninterrupted one")


if __name__ == "__main__":
    main()
