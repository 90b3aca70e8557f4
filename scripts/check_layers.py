#!/usr/bin/env python3
"""Checks the include rules of docs/architecture.md (the design's table of layers): each folder of
include/htamp/ includes only the folders its layer may use (robots/<name>/ also the concept headers
of walking/ and humanoid/, for the static_assert beside each model), only backends/fcl/ includes
<fcl/...>, no folder reaches into another folder's detail/, and no robot is named in include/htamp/
outside robots/ and the umbrella header. Exits 1 and lists every violation."""
import pathlib, re, sys

ROOT = pathlib.Path(__file__).resolve().parent.parent / "include" / "htamp"
# Folder -> the folders its headers may include (itself always).
ALLOWED = {
    "core": {"core"},
    "kinematics": {"core"},
    "constraints": {"core", "kinematics"},
    "ik": {"core", "kinematics", "constraints"},
    "collision": {"core", "kinematics"},
    "backends": {"core", "kinematics", "collision"},
    "planning": {"core"},
    "task": {"core"},
    "walking": {"core", "kinematics", "constraints", "ik", "collision", "planning"},
    "humanoid": {"core", "kinematics", "constraints", "ik", "collision", "planning", "task", "walking", "io"},
    "robots": {"core", "kinematics", "constraints", "ik", "collision"},
    "io": {"core", "kinematics", "constraints", "ik"},  # ik: the seed file (io/seeds.hpp)
}
# Single headers of other layers a folder may include besides ALLOWED.
ALLOWED_FILES = {
    "robots": {"htamp/walking/concepts.hpp", "htamp/humanoid/concepts.hpp"},
}
# Headers at the top of include/htamp/ (no layer): what they may include.
TOP_LEVEL = {"htamp.hpp": None, "config.hpp": set(), "version.hpp": set()}  # None: anything
ROBOT_NAMES = re.compile(r"drc-?hubo|jvrc", re.IGNORECASE)

inc = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
bad = []
for path in sorted([*ROOT.rglob("*.hpp"), *ROOT.rglob("*.ipp")]):
    rel = path.relative_to(ROOT)
    layer = rel.parts[0] if len(rel.parts) > 1 else None
    if layer is not None and layer not in ALLOWED:
        bad.append(f"include/htamp/{rel}: folder {layer}/ is not in the design's table of layers")
        continue
    text = path.read_text()
    if layer != "robots" and str(rel) != "htamp.hpp":
        for n, line in enumerate(text.splitlines(), 1):
            if ROBOT_NAMES.search(line):
                bad.append(f"include/htamp/{rel}:{n}: names a robot (robots belong in robots/<name>/)")
    for n, line in enumerate(text.splitlines(), 1):
        m = inc.match(line)
        if not m:
            continue
        target = m.group(1)
        where = f"include/htamp/{rel}:{n}"
        if target.startswith("fcl/") and not str(rel).startswith("backends/fcl/"):
            bad.append(f"{where}: only backends/fcl/ may include <{target}>")
        if not target.startswith("htamp/"):
            continue
        parts = pathlib.PurePosixPath(target).parts[1:]
        if len(parts) < 2:
            if layer is not None and parts[0] not in ("config.hpp", "version.hpp"):
                bad.append(f"{where}: {layer}/ may not include {target}")
            continue
        if layer is None:
            allowed = TOP_LEVEL.get(str(rel), set())
            if allowed is not None and parts[0] not in allowed:
                bad.append(f"{where}: {rel} may not include {target}")
        elif parts[0] != layer and parts[0] not in ALLOWED[layer] and target not in ALLOWED_FILES.get(layer, set()):
            bad.append(f"{where}: {layer}/ may not include {target}")
        if "detail" in parts:
            owner = parts[: parts.index("detail")]
            if tuple(rel.parts[: len(owner)]) != tuple(owner):
                bad.append(f"{where}: {target} is private to {'/'.join(owner)}/")
if bad:
    print("include-layer violations:\n  " + "\n  ".join(bad))
    sys.exit(1)
print(f"include-layer rules hold, no robot named outside robots/ ({sum(1 for _ in ROOT.rglob('*.hpp'))} headers, {sum(1 for _ in ROOT.rglob('*.ipp'))} .ipp files)")
