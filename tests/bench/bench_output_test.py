#!/usr/bin/env python3
"""What `hart bench` prints and writes at the end, on the quick suite at 16x16 with a --seconds too
short for 10 frames:

    bench_output_test.py plain|terminal|no_brute_force|plots|plots_skipped --hart HART --work DIR [--python PY]

plain: stderr not a terminal: one plain line per finished case (no carriage return, no escape
  sequence), every case timed for at least 10 frames; on stdout the fastest configuration of each
  view with its speedup over brute force, then "wrote DIR/results.json, DIR/results.csv,
  DIR/report.md"; report.md has the summary and a row per case; --no-plots leaves plots/ unmade.
terminal: stderr a terminal: a status line rewritten in place while a case runs, and at the end one
  line per floor and one per case still on the screen, then the summary.
no_brute_force: a run without brute-force cases says "—" for their speedup.
plots: with a python3 that has matplotlib (--python, as $HART_PYTHON), plots/ is made by
  tools/bench_report.py, report.md embeds each plot, and the last line names them.
plots_skipped: without a python3 ($HART_PYTHON naming none), or with a matplotlib that does not
  import, one line says why the plots were skipped and report.md is written all the same; a
  script that fails is a warning on stderr, and the run still succeeds.
"""
import argparse
import fcntl
import json
import os
import pty
import re
import shutil
import struct
import subprocess
import sys
import termios
from pathlib import Path

TINY = ["--suite", "quick", "--width", "16", "--height", "16", "--seconds", "0.01", "--warmup", "0"]
CASE_LINE = re.compile(r"^hart bench: \[(\d+)/(\d+)\] (\S+): median [0-9.]+ ms \[p5 [0-9.]+, p95 [0-9.]+\], (\d+) frames, case ")


def fail(failures, message):
    failures.append(message)


def run(hart, out, *extra, env=None):
    shutil.rmtree(out, ignore_errors=True)
    return subprocess.run([hart, "bench", *TINY, "--out", str(out), *extra], stdin=subprocess.DEVNULL,
                          capture_output=True, text=True, env=env, timeout=300)


def cases(out):
    return json.loads((out / "results.json").read_text(encoding="utf-8"))["cases"]


def label(case):
    text = f"bounds={case['bounds']}"
    if case["bvh"] != "none":
        text += f" bvh={case['bvh']}" + (f"/{case['traversal']}" if case["traversal"] != "none" else "")
    elif case["traversal"] != "none":
        text += f" traversal={case['traversal']}"
    if case["path"] != "fragment":
        text += f" path={case['path']}"
    return text


def expected_summary(results):
    """Per view (scene, camera): its fastest case and its speedup text, as the run should print them."""
    views = {}
    for case in results:
        views.setdefault((case["scene"], case["camera"]), []).append(case)
    rows = []
    for (scene, camera), members in views.items():
        fastest = min(members, key=lambda c: c["gpu"]["median_ms"])
        brute = [c for c in members if (c["bounds"], c["bvh"], c["traversal"]) == ("none", "none", "none")]
        speedup = f"{brute[0]['gpu']['median_ms'] / fastest['gpu']['median_ms']:.2f}×" if brute else "—"
        rows.append((scene, camera, label(fastest), fastest, speedup))
    return rows


def check_summary(stdout, out, results, failures, plots_line=None):
    lines = stdout.splitlines()
    if not any(l.startswith("Fastest configuration per view") for l in lines):
        fail(failures, f"stdout has no summary table: {stdout!r}")
    for scene, camera, config, fastest, speedup in expected_summary(results):
        row = next((l for l in lines if l.split()[:2] == [scene, camera]), None)
        if row is None:
            fail(failures, f"no summary row for {scene} {camera}: {stdout!r}")
            continue
        cells = [c for c in re.split(r"\s{2,}", row.strip())]
        frames = str(fastest["gpu"]["frames"])
        if config not in cells or frames not in cells or cells[-1] != speedup or " ms" not in row or "–" not in row:
            fail(failures, f"summary row for {scene} {camera} should show {config}, median, p5–p95, {frames} frames, {speedup}: {row!r}")
    wrote = f"wrote {out}/results.json, {out}/results.csv, {out}/report.md"
    if plots_line:
        wrote += plots_line
    if not lines or lines[-1] != wrote:
        fail(failures, f"the last line of stdout should be {wrote!r}: {lines[-1:]!r}")


def check_report(out, results, failures, plots=()):
    path = out / "report.md"
    if not path.is_file():
        fail(failures, "report.md was not written")
        return
    report = path.read_text(encoding="utf-8")
    for fragment in ("# hart bench report", "## Fastest per view", "| per case | 0.01 s and at least 10 frames timed, after 0 warm-up frames |"):
        if fragment not in report:
            fail(failures, f"report.md lacks {fragment!r}")
    for case in results:
        if f"| {case['id']} | {label(case)} |" not in report:
            fail(failures, f"report.md has no row for {case['id']}")
    for scene, camera, config, fastest, speedup in expected_summary(results):
        if f"| {scene} | {camera} | 16x16 | {config} |" not in report or f"| {fastest['gpu']['frames']} | {speedup} |" not in report:
            fail(failures, f"report.md's summary lacks {scene} {camera}: {config}, {speedup}")
    for plot in plots:
        if f"](plots/{plot})" not in report:
            fail(failures, f"report.md does not embed plots/{plot}")
    if not plots and "## Plots" in report:
        fail(failures, "report.md has a plots section, though no plot was made")


def check_frames(results, failures):
    for case in results:
        if case["gpu"]["frames"] < 10:
            fail(failures, f"{case['id']}: {case['gpu']['frames']} frames, expected at least 10 (--min-frames' default)")


def plain(args):
    failures = []
    out = args.work / "plain"
    done = run(args.hart, out, "--no-plots")
    if done.returncode != 0:
        return [f"exit {done.returncode}: {done.stderr}"]
    results = cases(out)
    if "\r" in done.stderr or "\x1b" in done.stderr:
        fail(failures, f"stderr is not a terminal, yet has carriage returns or escapes: {done.stderr!r}")
    lines = [l for l in done.stderr.splitlines() if l.startswith("hart bench: [")]
    if len(lines) != len(results):
        fail(failures, f"{len(lines)} progress lines for {len(results)} cases: {done.stderr!r}")
    for i, (line, case) in enumerate(zip(lines, results)):
        m = CASE_LINE.match(line)
        if not m or m.groups()[:3] != (str(i + 1), str(len(results)), case["id"]) or int(m.group(4)) != case["gpu"]["frames"]:
            fail(failures, f"progress line {i + 1} should be case {case['id']}'s: {line!r}")
    check_frames(results, failures)
    check_summary(done.stdout, out, results, failures)
    check_report(out, results, failures)
    if (out / "plots").exists():
        fail(failures, "--no-plots made plots/")
    if "plots" in done.stdout.replace(str(out), "OUT"):  # the folder's own path may hold the word
        fail(failures, f"--no-plots, yet stdout speaks of plots: {done.stdout!r}")
    return failures


def visible_lines(raw):
    """What a terminal shows of output: per line, what follows its last carriage return."""
    shown = []
    for line in raw.replace("\r\n", "\n").split("\n"):
        shown.append(line.split("\r")[-1].replace("\x1b[K", ""))
    return [l for l in shown if l]


def terminal(args):
    failures = []
    out = args.work / "terminal"
    shutil.rmtree(out, ignore_errors=True)
    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 200, 0, 0))
    # Cases of 0.3 s, so that the status line is drawn while they are timed.
    tiny = [("0.3" if previous == "--seconds" else a) for previous, a in zip([None] + TINY, TINY)]
    command = [args.hart, "bench", *tiny, "--no-plots", "--out", str(out)]
    process = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=follower)
    os.close(follower)
    raw = b""
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:  # EIO: the last writer closed the terminal
            break
        if not chunk:
            break
        raw += chunk
    os.close(leader)
    stdout = process.stdout.read().decode("utf-8")
    if process.wait(timeout=300) != 0:
        return [f"exit {process.returncode}: {raw.decode('utf-8', 'replace')}"]
    text = raw.decode("utf-8")
    results = cases(out)
    status = [s for s in text.replace("\r\n", "\n").split("\r\x1b[K") if re.match(r"\[\d+/\d+\] about .* left \| \S+: timing \d+ frames", s)]
    if not status:
        fail(failures, f"no status line with the time left was drawn: {text!r}")
    shown = [l for l in visible_lines(text) if not l.startswith("hart: warning")]
    # The floors come first, one line each (hart bench times them before the first case).
    floors = [l for l in shown if l.startswith("hart bench: floor ")]
    if len(floors) != 2 or shown[:2] != floors:
        fail(failures, f"the screen should start with one line per floor, constant and rays: {shown!r}")
    shown = shown[len(floors):]
    ids = [CASE_LINE.match(l).group(3) if CASE_LINE.match(l) else l for l in shown]
    if ids != [c["id"] for c in results]:
        fail(failures, f"the screen should show one line per case, in order, and nothing else: {shown!r}")
    check_summary(stdout, out, results, failures)
    return failures


def no_brute_force(args):
    failures = []
    out = args.work / "no_brute_force"
    done = run(args.hart, out, "--configs", "bounds=box", "--no-plots")
    if done.returncode != 0:
        return [f"exit {done.returncode}: {done.stderr}"]
    results = cases(out)
    if any((c["bounds"], c["bvh"], c["traversal"]) == ("none", "none", "none") for c in results):
        fail(failures, "--configs bounds=box ran a brute-force case")
    check_summary(done.stdout, out, results, failures)
    check_report(out, results, failures)
    return failures


def plots(args):
    failures = []
    if not args.python:
        return ["--python: a python3 with matplotlib is needed"]
    out = args.work / "plots"
    env = dict(os.environ, HART_PYTHON=args.python)
    done = run(args.hart, out, env=env)
    if done.returncode != 0:
        return [f"exit {done.returncode}: {done.stderr}"]
    results = cases(out)
    made = sorted(p.name for p in (out / "plots").glob("*.png")) if (out / "plots").is_dir() else []
    if not made:
        return [f"no plots were made: {done.stdout!r} {done.stderr!r}"]
    check_summary(done.stdout, out, results, failures, plots_line=f", {out}/plots/ ({len(made)} plots)")
    check_report(out, results, failures, plots=made)
    if "plots skipped" in done.stdout or "plots failed" in done.stderr:
        fail(failures, f"plots were made, yet a line says otherwise: {done.stdout!r} {done.stderr!r}")
    return failures


def plots_skipped(args):
    failures = []
    out = args.work / "skipped"
    missing = args.work / "no-such-python3"
    variants = [
        ("no python3", dict(os.environ, HART_PYTHON=str(missing)), f"plots skipped: HART_PYTHON={missing} is not an executable file"),
    ]
    if args.python:
        fake = args.work / "fake_site" / "matplotlib"
        shutil.rmtree(fake.parent, ignore_errors=True)
        fake.mkdir(parents=True)
        (fake / "__init__.py").write_text('raise ImportError("matplotlib hidden by the test")\n')
        variants.append(("no matplotlib", dict(os.environ, HART_PYTHON=args.python, PYTHONPATH=str(fake.parent)),
                         "plots skipped: bench_report: matplotlib is not importable by"))
    for name, env, expected in variants:
        done = run(args.hart, out, env=env)
        if done.returncode != 0:
            fail(failures, f"{name}: exit {done.returncode}: {done.stderr}")
            continue
        results = cases(out)
        before = len(failures)
        check_summary(done.stdout, out, results, failures)
        check_report(out, results, failures)
        skipped = [l for l in done.stdout.splitlines() if l.startswith("plots skipped: ")]
        if len(skipped) != 1 or not skipped[0].startswith(expected):
            fail(failures, f"{name}: expected one line starting {expected!r}: {done.stdout!r}")
        if (out / "plots").exists():
            fail(failures, f"{name}: plots/ was made")
        failures[before:] = [f"{name}: {f}" for f in failures[before:]]

    # A python3 that fails (here /bin/false): a warning, not a failed run; its results and report stand.
    done = run(args.hart, out, env=dict(os.environ, HART_PYTHON="/bin/false"))
    warning = f"hart: warning: plots failed: /bin/false "
    if done.returncode != 0 or not any(l.startswith(warning) and l.endswith("--plots-only exited 1") for l in done.stderr.splitlines()):
        fail(failures, f"a failing script: exit {done.returncode} (expected 0), no line {warning!r}...: {done.stderr!r}")
    elif "plots skipped" in done.stdout or not (out / "report.md").is_file():
        fail(failures, f"a failing script: stdout {done.stdout!r}, report.md written: {(out / 'report.md').is_file()}")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("test", choices=["plain", "terminal", "no_brute_force", "plots", "plots_skipped"])
    parser.add_argument("--hart", required=True)
    parser.add_argument("--work", required=True, type=Path)
    parser.add_argument("--python", help="a python3 with matplotlib (plots, plots_skipped)")
    args = parser.parse_args()
    args.work.mkdir(parents=True, exist_ok=True)
    failures = globals()[args.test](args)
    for failure in failures:
        print(f"FAIL {failure}")
    print(f"bench_output_test {args.test}: {'FAILED' if failures else 'passed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
