#!/usr/bin/env python3
"""The layering of ARCHITECTURE.md section 6, checked on the project's includes (make lint).

The layer order is read from the ```layers block of docs/ARCHITECTURE.md, where it is stated
once (cmake/Layers.cmake reads the same block to check the build's links): one layer a line, the
highest first, peers on one line, "#" starting a comment. Each source belongs to the block's
folder that holds it (the longest match). A source may include headers of its own folder and of
folders in lower layers; an include of a peer's folder (daemon/ and tools/, or two fem/ libraries
side by side) or of a higher layer's climbs the layering and is refused. Includes are resolved
against the repository root ("fem/sim/insertion_step.hpp"); an include that names no folder of
the block (a system header, a test's own helper) is not the layering's business, but one that
climbs out of its folder with "../" is refused, as it would walk around the rule.

Usage: check_layers.py [ROOT]   (exit 0 clean, 1 with one line per forbidden include, 2 when the
block is missing or garbled, naming the file)
"""
import pathlib
import re
import subprocess
import sys

DESIGN = "docs/ARCHITECTURE.md"
FENCE = "```layers"
FOLDER = re.compile(r"[a-z][a-z0-9_]*(/[a-z][a-z0-9_]*)*")


class LayersError(Exception):
    """The design document has no well-formed layer block; the message names the file."""


def read_layers(root: pathlib.Path):
    """The layers of ROOT/docs/ARCHITECTURE.md's block, bottom first, each a list of peers."""
    try:
        lines = (root / DESIGN).read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise LayersError(f"{DESIGN}: {error.strerror}: the layer order is read from its "
                          f"{FENCE} block") from error
    opening = [number for number, line in enumerate(lines) if line == FENCE]
    if not opening:
        raise LayersError(f"{DESIGN}: no {FENCE} block (section 6): the layer order is stated "
                          f"there")
    if len(opening) > 1:
        raise LayersError(f"{DESIGN}:{opening[1] + 1}: a second {FENCE} block: the layer order "
                          f"is stated once")
    start = opening[0]
    end = next((n for n in range(start + 1, len(lines)) if lines[n].startswith("```")), None)
    if end is None:
        raise LayersError(f"{DESIGN}:{start + 1}: the {FENCE} block is not closed")
    layers, seen = [], set()
    for number in range(start + 1, end):
        peers = lines[number].split("#", 1)[0].split()
        for folder in peers:
            if not FOLDER.fullmatch(folder):
                raise LayersError(f"{DESIGN}:{number + 1}: the {FENCE} block holds '{folder}': "
                                  f"not a folder name")
            if folder in seen:
                raise LayersError(f"{DESIGN}:{number + 1}: the {FENCE} block lists {folder} twice")
            seen.add(folder)
        if peers:
            layers.append(peers)
    if len(layers) < 2:
        raise LayersError(f"{DESIGN}:{start + 1}: the {FENCE} block holds fewer than two layers")
    return layers[::-1]


INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".cpp.in")


def folder_of(path: str, rank: dict):
    """The block's folder that holds path (the longest prefix), or None."""
    best = None
    for folder in rank:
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


def violations(root: pathlib.Path, layers):
    rank = {folder: number for number, peers in enumerate(layers) for folder in peers}
    for path in sources(root):
        own = folder_of(path, rank)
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
            target = folder_of(included, rank)
            if target is None or target == own:
                continue
            if rank[target] > rank[own]:
                yield (f'{where}: #include "{included}": {own}/ may not include {target}/, '
                       f"a layer above it")
            elif rank[target] == rank[own]:
                yield (f'{where}: #include "{included}": {own}/ and {target}/ are peers; what '
                       f"both need belongs in a layer below them")


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    try:
        layers = read_layers(root)
    except LayersError as error:
        print(f"layers: {error}", file=sys.stderr)
        return 2
    found = list(violations(root, layers))
    for line in found:
        print(line, file=sys.stderr)
    if found:
        order = " < ".join("{" + ", ".join(f) + "}" if len(f) > 1 else f[0] for f in layers)
        print(f"layers: {len(found)} forbidden include(s); the layers of {DESIGN}, bottom to "
              f"top: {order}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
