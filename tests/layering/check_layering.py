#!/usr/bin/env python3
"""Fails when a library header or source includes a header of a higher layer.

The layers, lowest first (docs/architecture.md): core -> math -> frames -> env -> vocabulary ->
forces / daveml -> dynamics -> sim / analysis / sensors / guidance / autopilot -> loop -> io -> assembly -> ensemble / verify -> apps, python.
An area may include its own headers and those of the layers below it; the areas of layer 7 share it. Run: check_layering.py <source dir>.
"""
import pathlib
import re
import sys

RANK = {"core": 0, "math": 1, "frames": 2, "env": 3, "vocabulary": 4, "forces": 5, "daveml": 5, "dynamics": 6,
        "sim": 7, "analysis": 7, "sensors": 7, "guidance": 7, "autopilot": 7, "loop": 8, "sitl": 8, "io": 9,
        "assembly": 10, "ensemble": 11, "verify": 11}
INCLUDE = re.compile(r'^\s*#\s*include\s+"uavdyn/([a-z_]+)/')


def area_of(path: pathlib.Path, root: pathlib.Path) -> str:
    parts = path.relative_to(root).parts
    if parts[0] == "include":
        return parts[2]
    return parts[1]  # src/<area>/...


def self_test() -> int:
    """The check must be able to fail: an upward include in a made-up tree is reported."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        tree = pathlib.Path(d)
        (tree / "include" / "uavdyn" / "forces").mkdir(parents=True)
        (tree / "src" / "math").mkdir(parents=True)
        (tree / "include" / "uavdyn" / "forces" / "x.hpp").write_text('#include "uavdyn/dynamics/model.hpp"\n')
        (tree / "src" / "math" / "y.cpp").write_text('#include "uavdyn/math/types.hpp"\n')
        if check(tree) != 1:
            print("self-test: the upward include forces -> dynamics was not reported")
            return 1
    print("self-test: an upward include is reported")
    return 0


def main() -> int:
    if sys.argv[1] == "--self-test":
        return self_test()
    return check(pathlib.Path(sys.argv[1]).resolve())


def check(root: pathlib.Path) -> int:
    files = list((root / "include" / "uavdyn").rglob("*.hpp")) + list((root / "src").rglob("*.[ch]pp"))
    problems = []
    for f in files:
        area = area_of(f, root)
        if area not in RANK:
            problems.append(f"{f.relative_to(root)}: area '{area}' has no layer (add it to this script and docs/architecture.md)")
            continue
        for n, line in enumerate(f.read_text().splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = m.group(1)
            if target not in RANK:
                problems.append(f"{f.relative_to(root)}:{n}: includes unknown area '{target}'")
            elif RANK[target] > RANK[area]:
                problems.append(f"{f.relative_to(root)}:{n}: {area} (layer {RANK[area]}) includes {target} "
                                f"(layer {RANK[target]}): an upward include")
    for p in problems:
        print(p)
    print(f"{len(files)} files checked, {len(problems)} layering problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
