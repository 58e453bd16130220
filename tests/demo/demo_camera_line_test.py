#!/usr/bin/env python3
"""Run under xvfb-run. hart-demo on SCENE at CAMERA; V is pressed in its window through the X
server's XTEST extension (libXtst, called with ctypes); the demo must print the camera on stdout
as a line of the scene file's "cameras", which for an untouched named camera is that camera's
line in a file hart-scenegen wrote, character for character. Then SIGTERM: it must exit 0.
Exits 77 (skipped) where libX11 or libXtst cannot be loaded.
  demo_camera_line_test.py DEMO SCENE.json CAMERA OUT_DIR
"""
import ctypes
import ctypes.util
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

SKIPPED = 77


def fail(message, out_dir):
    print(f"FAIL: {message}")
    for name in ("stdout", "stderr"):
        print(f"--- {name} ---")
        print((out_dir / name).read_text(errors="replace"))
    sys.exit(1)


def load_xtest():
    """libX11 and libXtst with the few functions used, or None."""
    try:
        x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
        xtst = ctypes.CDLL(ctypes.util.find_library("Xtst") or "libXtst.so.6")
    except OSError:
        return None
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XStringToKeysym.restype = ctypes.c_ulong
    x11.XStringToKeysym.argtypes = [ctypes.c_char_p]
    x11.XKeysymToKeycode.restype = ctypes.c_ubyte
    x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
    x11.XFlush.argtypes = [ctypes.c_void_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
    return x11, xtst


def press(libs, key):
    """One press and release of key, with the pointer over the window (no window manager: the
    window sits at the screen's corner, and focus follows the pointer when GLFW has not set it)."""
    x11, xtst = libs
    display = x11.XOpenDisplay(None)
    if not display:
        return False
    keycode = x11.XKeysymToKeycode(display, x11.XStringToKeysym(key.encode()))
    xtst.XTestFakeMotionEvent(display, -1, 40, 30, 0)
    xtst.XTestFakeKeyEvent(display, keycode, 1, 0)
    x11.XFlush(display)
    time.sleep(0.2)  # held over a frame or more
    xtst.XTestFakeKeyEvent(display, keycode, 0, 0)
    x11.XFlush(display)
    x11.XCloseDisplay(display)
    return True


def main():
    demo, scene, camera, out_dir = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3], pathlib.Path(sys.argv[4])
    libs = load_xtest()
    if libs is None:
        print("SKIP: libX11 or libXtst not found (apt-get install libxtst6)")
        return SKIPPED
    shutil.rmtree(out_dir, ignore_errors=True)
    out_dir.mkdir(parents=True)
    # The camera's own line in the file hart-scenegen wrote: sceneToJson's form, as V prints it.
    expected = [line.strip().rstrip(",") for line in scene.read_text().splitlines()
                if line.strip().startswith('{"name": "' + camera + '", ')]
    if len(expected) != 1:
        fail(f"no single camera line for {camera} in {scene}", out_dir)
    expected = expected[0]

    with open(out_dir / "stdout", "w") as stdout, open(out_dir / "stderr", "w") as stderr:
        # --seconds only as a safety net: the test closes it.
        demo_process = subprocess.Popen([demo, str(scene), "--camera", camera, "--size", "160x120", "--seconds", "600"],
                                        stdout=stdout, stderr=stderr)
    try:
        def wait_for(pattern, seconds, then=None):
            deadline = time.monotonic() + seconds
            while time.monotonic() < deadline:
                text = (out_dir / "stdout").read_text(errors="replace")
                if re.search(pattern, text, re.MULTILINE):
                    return text
                if demo_process.poll() is not None:
                    fail(f"hart-demo exited ({demo_process.returncode}) while waiting for {pattern!r}", out_dir)
                if then:
                    then()
                time.sleep(0.5)
            fail(f"no {pattern!r} on stdout after {seconds} s", out_dir)

        # Generous limits: lavapipe on 2 busy cores.
        wait_for(r"^hart-demo: .*: \d+ objects, window 160x120", 120)
        if not press(libs, "v"):
            fail("cannot open the display", out_dir)
        # Pressed again while waiting, in case the first press came before the window had focus.
        text = wait_for(r"^\{\"name\": ", 60, then=lambda: press(libs, "v"))
        printed = [line for line in text.splitlines() if line.startswith("{")]
        if printed[0] != expected:
            fail(f"printed {printed[0]!r}, expected the file's line {expected!r}", out_dir)
        demo_process.send_signal(signal.SIGTERM)
        status = demo_process.wait(timeout=60)
    finally:
        if demo_process.poll() is None:
            demo_process.kill()
            demo_process.wait()
    if status != 0:
        fail(f"hart-demo exited with {status}", out_dir)
    if "validation" in (out_dir / "stderr").read_text(errors="replace"):
        fail("validation messages", out_dir)
    print(f"PASS: V printed {expected}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
