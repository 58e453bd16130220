#!/usr/bin/env python3
"""A `hart bench` cut short (--fault interrupt: SIGINT after two finished cases; --fault device-lost:
the device lost at the N-th queue submission) resumed with --resume ends with the same cases, in
the same order, with the same counters, as an uninterrupted run; resumed again, it says all its
cases are done. --fault early-interrupt: SIGINT during the first case leaves no folder and no
hint to resume it."""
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


def wait_until(process, condition, seconds, poll, what):
    """Polls condition() every poll seconds; fails, killing the process, if it ends or seconds pass first."""
    deadline = time.monotonic() + seconds
    while not condition():
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            fail(f"the run ended or stalled before {what}")
        time.sleep(poll)


def interrupt(run, resumed, total):
    """SIGINT once two cases are on disk: exit 130, a hint to resume, the finished cases kept."""
    process = subprocess.Popen(run + ["--out", str(resumed)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wait_until(process, lambda: len(cases(resumed)) >= 2, 120, 0.05, "two cases were written")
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


def catches_sigint(pid):
    """Whether the process has installed its SIGINT handler (bit 2 of SigCgt in /proc/PID/status)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    caught = next(line.split()[1] for line in status.splitlines() if line.startswith("SigCgt:"))
    return int(caught, 16) & (1 << (signal.SIGINT - 1)) != 0


def interrupt_first_case(run, out):
    """SIGINT once hart catches it, during a first case of a minute: exit 130, a line saying nothing
    was finished, and neither results.json nor a hint to resume a folder that does not exist."""
    process = subprocess.Popen(run + ["--out", str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wait_until(process, lambda: catches_sigint(process.pid), 60, 0.02, "it caught SIGINT")
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    lines = stderr.strip().splitlines()
    last = lines[-1] if lines else ""
    if process.returncode != 130:
        fail(f"a run interrupted in its first case exits {process.returncode}, expected 130: {stderr}")
    if (out / "results.json").exists():
        fail(f"{out / 'results.json'} was written, though no case finished")
    if "--resume" in last or "nothing was written" not in last:
        fail(f"the last line should say nothing was written, without a hint to resume: {last}")
    print(f"bench_resume_test: early-interrupt: {last}")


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
    parser.add_argument("--fault", choices=("interrupt", "device-lost", "early-interrupt"), default="interrupt")
    parser.add_argument("--submission", type=int, default=12, help="device-lost: the queue submission that fails")
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    whole, resumed = args.work / "whole", args.work / "resumed"
    if args.fault == "early-interrupt":
        interrupt_first_case([args.hart, "bench", "--suite", "quick", "--seconds", "60", "--warmup", "0", "--validation", "--no-plots"],
                             resumed)
        return
    # Interrupt: half a second per case, so that the signal lands while cases remain. Device lost:
    # a fixed number of frames, so that the failing submission falls in the same case every run.
    timing = ["--seconds", "0.5"] if args.fault == "interrupt" else ["--frames", "2"]
    # --no-plots: the plots are not what this test is about, and take seconds of matplotlib per run.
    run = [args.hart, "bench", "--suite", "quick", *timing, "--warmup", "0", "--validation", "--no-plots"]
    subprocess.run(run + ["--out", str(whole)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    expected = cases(whole)

    if args.fault == "interrupt":
        kept = interrupt(run, resumed, len(expected))
    else:
        kept = lose_device(run, resumed, len(expected), args.submission)

    subprocess.run([args.hart, "bench", "--resume", str(resumed), "--no-plots"], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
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
    # Resumed once more, a finished folder runs nothing and says so.
    again = subprocess.run([args.hart, "bench", "--resume", str(resumed)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           text=True, timeout=60)
    done = f"hart bench: all {len(expected)} case(s) in {resumed} were already done; nothing to run\n"
    if again.returncode != 0 or again.stderr != done:
        fail(f"resuming a finished folder exits {again.returncode} with {again.stderr!r}, expected 0 with {done!r}")
    print(f"bench_resume_test: {args.fault} after {kept} of {len(expected)} cases; resumed run matches the uninterrupted one")


if __name__ == "__main__":
    main()
