#!/usr/bin/env python3
"""Fails when a file includes a header of a layer above its own, or names a project header
without its folder. The layers and what each may include are the table below; app/CMakeLists.txt
links the libraries in the same order, and each folder's README.md says the same in words."""
import pathlib
import re
import sys

# Each folder and the folders its files may include (its own always).
MAY_USE = {
    "app/util": set(),
    "app/gpu": {"util"},
    "app/options": {"util", "shaders"},
    "app/scene": {"util", "options", "shaders"},
    "app/measure": {"util", "shaders"},
    "app/accel": {"util", "gpu", "options", "scene", "shaders"},
    "app/render": {"util", "gpu", "options", "scene", "accel", "shaders"},
    "app/cli": {"util", "gpu", "options", "scene", "measure", "accel", "render", "scenegen", "shaders"},
    "app/demo": {"util", "gpu", "options", "scene", "measure", "accel", "render", "shaders"},
    "scenegen": {"util", "options", "scene", "shaders"},
    "tools": {"util"},
}
# Generated at build time into a build folder, not a layer.
GENERATED = {"git_commit.h"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def own_name(folder: str) -> str:
    return folder.split("/")[-1]


def check(root: pathlib.Path) -> list[str]:
    problems = []
    for folder, allowed in MAY_USE.items():
        for path in sorted((root / folder).glob("*")):
            if path.suffix not in (".h", ".cpp"):
                continue
            for included in INCLUDE.findall(path.read_text(encoding="utf-8")):
                where = f"{path.relative_to(root)}: #include \"{included}\""
                if included in GENERATED:
                    continue
                if "/" not in included:
                    problems.append(f"{where} does not name its folder")
                    continue
                prefix = included.split("/")[0]
                if prefix == own_name(folder):
                    continue
                if prefix not in allowed:
                    problems.append(f"{where} reaches {prefix}/, which {folder}/ may not use "
                                    f"(it may use: {', '.join(sorted(allowed)) or 'nothing'})")
    return problems


def self_test() -> int:
    """The check itself: a tree with one upward include and one bare include gives both."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for folder in MAY_USE:
            (root / folder).mkdir(parents=True)
        (root / "app/util/low.h").write_text('#include "render/renderer.h"\n#include "low_too.h"\n')
        (root / "app/render/high.h").write_text('#include "util/low.h"\n#include "shaders/gpu_types.h"\n')
        problems = check(root)
    expected = ["app/util/low.h: #include \"render/renderer.h\" reaches render/",
                "app/util/low.h: #include \"low_too.h\" does not name its folder"]
    ok = len(problems) == 2 and all(any(p.startswith(e) for p in problems) for e in expected)
    print("layering_check self-test: " + ("ok" if ok else "FAILED: " + repr(problems)))
    return 0 if ok else 1


def main() -> int:
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
    missing = [f for f in MAY_USE if not (root / f).is_dir()]
    if missing:
        print("layering_check: no such folder: " + ", ".join(missing), file=sys.stderr)
        return 1
    problems = check(root)
    for p in problems:
        print(p, file=sys.stderr)
    print(f"layering_check: {len(problems)} problem(s) in {len(MAY_USE)} folders")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
