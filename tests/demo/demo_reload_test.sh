#!/usr/bin/env bash
# Run under xvfb-run. hart-demo on a copy of GOOD; the copy is overwritten with a bad file: the
# demo must report the error once on stderr (naming the file), keep running on the last good
# scene, then reload when the file is good again (NEXT, another scene), and exit 0 when told to
# close (SIGTERM, as Esc or closing the window would). Generous limits: lavapipe on 2 busy cores.
#   demo_reload_test.sh DEMO GOOD.json NEXT.json OUT_DIR
set -u
demo=$1 good=$2 next=$3 out=$4
rm -rf "$out" && mkdir -p "$out" || exit 1
scene=$out/scene.json
cp "$good" "$scene" || exit 1
expected_objects=$(grep -o '"type"' "$next" | wc -l)

fail() {
  echo "FAIL: $*"
  echo "--- stdout ---"; cat "$out/stdout"
  echo "--- stderr ---"; cat "$out/stderr"
  kill "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  exit 1
}

# Waits up to $3 seconds for a line matching $1 (an extended regex) in file $2, while the demo runs.
wait_for() {
  local deadline=$((SECONDS + $3))
  while ((SECONDS < deadline)); do
    grep -Eq -- "$1" "$2" && return 0
    kill -0 "$pid" 2>/dev/null || fail "hart-demo exited while waiting for '$1' in $(basename "$2")"
    sleep 0.2
  done
  fail "no '$1' in $(basename "$2") after $3 s"
}

# --seconds only as a safety net: the test closes it.
"$demo" "$scene" --size 160x120 --seconds 600 >"$out/stdout" 2>"$out/stderr" &
pid=$!
wait_for "^hart-demo: .*scene\.json: 1 objects, window 160x120" "$out/stdout" 120

# Each edit is written beside the file and renamed over it, as editors save, so the demo never
# reads a half-written file (which would be a second, different error).
printf '{"name": "broken", "objects": [' >"$out/edit.json" && mv "$out/edit.json" "$scene"
wait_for "^hart-demo: .*scene\.json: not valid JSON: .*; keeping the last good scene$" "$out/stderr" 60
sleep 1 # still drawing the last good scene, not exiting
kill -0 "$pid" 2>/dev/null || fail "hart-demo exited after the bad edit"

cp "$next" "$out/edit.json" && mv "$out/edit.json" "$scene"
wait_for "^hart-demo: reloaded .*scene\.json: $expected_objects objects$" "$out/stdout" 120

kill -TERM "$pid"
deadline=$((SECONDS + 60))
while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.2; done
kill -0 "$pid" 2>/dev/null && fail "hart-demo did not close within 60 s of SIGTERM"
wait "$pid"
status=$?
((status == 0)) || fail "hart-demo exited with $status"
errors=$(grep -c "keeping the last good scene" "$out/stderr")
((errors == 1)) || fail "the error was reported $errors times, expected once"
grep -q "validation" "$out/stderr" && fail "validation messages"
echo "PASS: reported the bad edit, kept running, reloaded $expected_objects objects, exited 0"
