#!/usr/bin/env python3
"""The layering of ARCHITECTURE.md section 6, checked on the project's includes (make lint).

Each source belongs to the folder of the table below that holds it (the longest match). A source
may include headers of its own folder and of folders in lower ranks; an include of a folder of
its own rank (daemon/ and tools/, or two fem/ libraries side by side) or of a higher one climbs
the layering and is refused. python/ (the Python module) sits above daemon/ and tools/, tests/
and bench/ above everything. Includes are resolved against the repository root
("fem/sim/insertion_step.hpp"); an include that names no folder of the table (a system header, a
test's own helper) is not the layering's business, but one that climbs out of its folder with
"../" is refused, as it would walk around the rule.

Usage: check_layers.py [ROOT]   (exit 0 clean, 1 with one line per forbidden include)
"""
import pathlib
import re
import subprocess
import sys

# Bottom to top. One rank, several folders: peers that may not include each other.
RANKS = [
    ["robot"],
    ["fem/mesh", "fem/solve", "fem/needle"],
    ["fem/gel"],
    ["fem/constraint"],
    ["fem/sim"],
    ["fem/inverse"],
    ["config"],
    ["runtime"],
    ["plant"],
    ["ipc"],
    ["app"],
    ["offline"],
    ["daemon", "tools"],
    ["python"],
    ["tests", "bench"],
]
RANK = {folder: rank for rank, folders in enumerate(RANKS) for folder in folders}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".cpp.in")


def folder_of(path: str):
    """The table's folder that holds path (the longest prefix), or None."""
    best = None
    for folder in RANK:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def sources(root: pathlib.Path):
    """The tracked sources under root (every source when root is not a git checkout)."""
    try:
        listed = subprocess.run(["git", "-C", str(root), "ls-files"], check=True,
                                capture_output=True, text=True).stdout.split()
        if listed:
            return [p for p in listed if p.endswith(SOURCE_SUFFIXES)]
    except (OSError, subprocess.CalledProcessError):
        pass
    return sorted(str(p.relative_to(root)) for p in root.rglob("*")
                  if p.is_file() and p.name.endswith(SOURCE_SUFFIXES))


def violations(root: pathlib.Path):
    for path in sources(root):
        own = folder_of(path)
        if own is None:
            continue
        text = (root / path).read_text(encoding="utf-8", errors="replace")
        for number, line in enumerate(text.splitlines(), start=1):
            match = INCLUDE.match(line)
            if not match:
                continue
            included = match.group(1)
            where = f"{path}:{number}"
            if included.startswith("../") or "/../" in included:
                yield f'{where}: #include "{included}" climbs out of {own}/ by a relative path'
                continue
            target = folder_of(included)
            if target is None or target == own:
                continue
            if RANK[target] > RANK[own]:
                yield (f'{where}: #include "{included}": {own}/ may not include {target}/, '
                       f"a layer above it")
            elif RANK[target] == RANK[own]:
                yield (f'{where}: #include "{included}": {own}/ and {target}/ are peers; what '
                       f"both need belongs in a layer below them")


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    found = list(violations(root))
    for line in found:
        print(line, file=sys.stderr)
    if found:
        order = " < ".join("{" + ", ".join(f) + "}" if len(f) > 1 else f[0] for f in RANKS)
        print(f"layers: {len(found)} forbidden include(s); the layers, bottom to top: {order}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
