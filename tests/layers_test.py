#!/usr/bin/env python3
"""The layer order of docs/ARCHITECTURE.md's ```layers block, as both its readers hold it.

scripts/check_layers.py: the repository is clean; a tree with deliberate violations (an include
that climbs a layer, one between the peers daemon/ and tools/, one between fem/ peers, a relative
climb, an offline/ source including the daemon) fails with one line for each, naming the file, the
line and the folders; a tree whose design document is missing, or whose block is garbled, fails
naming the file and the line.
cmake/Layers.cmake: a small project of the repository's folders configures when its links keep
to the layers, and fails naming the target, the library and both layers when one links a library
above it or a peer's; a garbled block fails the configure naming the file.
Usage: layers_test.py REPO_ROOT"""
import pathlib
import shutil
import subprocess
import sys
import tempfile

REPO = pathlib.Path(sys.argv[1]).resolve()
DESIGN = "docs/ARCHITECTURE.md"


def check(root: pathlib.Path):
    script = REPO / "scripts" / "check_layers.py"
    result = subprocess.run([sys.executable, str(script), str(root)], capture_output=True,
                            text=True)
    return result.returncode, result.stderr


def write(root: pathlib.Path, path: str, text: str):
    (root / path).parent.mkdir(parents=True, exist_ok=True)
    (root / path).write_text(text)


def expect(condition: bool, message: str):
    if not condition:
        print(f"FAILED: {message}", file=sys.stderr)
        sys.exit(1)


def with_design(tree: pathlib.Path, text=None):
    """The repository's design document in tree (or text in its place)."""
    write(tree, DESIGN, (REPO / DESIGN).read_text() if text is None else text)


def includes_checked():
    status, errors = check(REPO)
    expect(status == 0, f"the repository has forbidden includes:\n{errors}")
    with tempfile.TemporaryDirectory() as temporary:
        tree = pathlib.Path(temporary)
        with_design(tree)
        write(tree, "fem/sim/climbs.cpp",
              '#include "fem/sim/own.hpp"\n#include "fem/mesh/below.hpp"\n'
              '#include "runtime/compliance_source.hpp"\n')
        write(tree, "tools/needlectl/peer.cpp", '#include <vector>\n\n#include "daemon/daemon.hpp"\n')
        write(tree, "fem/mesh/sideways.hpp", '#include "fem/solve/sparse_cholesky.hpp"\n')
        write(tree, "fem/gel/relative.cpp", '#include "../inverse/objective.hpp"\n')
        write(tree, "offline/run.cpp",
              '#include "app/run_cli.hpp"\n#include "daemon/daemon.hpp"\n')
        write(tree, "daemon/fine.cpp",
              '#include "app/run_cli.hpp"\n#include "ipc/state.hpp"\n'
              '#include "robot/dh_link.hpp"\n')
        write(tree, "tools/needlesteer/fine.cpp", '#include "offline/insertion_run.hpp"\n')
        write(tree, "tests/any.cpp", '#include "daemon/daemon.hpp"\n#include "tools/cli/x.hpp"\n')
        status, errors = check(tree)
        lines = [line for line in errors.splitlines() if not line.startswith("layers:")]
        expect(status == 1, f"exit status {status} on the violations, expected 1:\n{errors}")
        expect(len(lines) == 5, f"expected 5 forbidden includes, got:\n{errors}")
        expect(any(l.startswith('fem/sim/climbs.cpp:3: #include "runtime/compliance_source.hpp"')
                   and "may not include runtime/" in l for l in lines), f"the climb:\n{errors}")
        expect(any(l.startswith("tools/needlectl/peer.cpp:3:") and "peers" in l for l in lines),
               f"the peers:\n{errors}")
        expect(any(l.startswith("fem/mesh/sideways.hpp:1:") and "peers" in l for l in lines),
               f"fem's peers:\n{errors}")
        expect(any(l.startswith("fem/gel/relative.cpp:1:") and "relative path" in l
                   for l in lines), f"the relative climb:\n{errors}")
        expect(any(l.startswith("offline/run.cpp:2:") and "may not include daemon/" in l
                   for l in lines), f"offline/ under the daemon:\n{errors}")
        expect(f"the layers of {DESIGN}, bottom to top: robot < " in errors,
               f"the summary names the order and where it is stated:\n{errors}")


GARBLED = {
    "missing": (None, f"{DESIGN}: "),
    "no block": ("# Design\n\nNo layers here.\n", f"{DESIGN}: no ```layers block"),
    "not closed": ("# Design\n\n```layers\napp\nrobot\n",
                   f"{DESIGN}:3: the ```layers block is not closed"),
    "stated twice": ("```layers\napp\nrobot\n```\n\n```layers\napp\nrobot\n```\n",
                     f"{DESIGN}:6: a second ```layers block"),
    "a folder twice": ("```layers\napp  # top\nconfig\napp\n```\n", f"{DESIGN}:4: the ```layers "
                       "block lists app twice"),
    "not a folder": ("```layers\napp\n| robot |\n```\n",
                     f"{DESIGN}:3: the ```layers block holds '|'"),
    "one layer": ("```layers\napp robot\n```\n", f"{DESIGN}:1: the ```layers block holds fewer"),
}


def garbled_design_refused():
    for case, (text, wanted) in GARBLED.items():
        with tempfile.TemporaryDirectory() as temporary:
            tree = pathlib.Path(temporary)
            if text is not None:
                with_design(tree, text)
            write(tree, "app/a.cpp", '#include "robot/dh_link.hpp"\n')
            status, errors = check(tree)
            expect(status == 2, f"{case}: exit status {status}, expected 2:\n{errors}")
            expect(wanted in errors, f"{case}: expected '{wanted}' in:\n{errors}")


# A project of the repository's folders on cmake/Library.cmake: each library one source.
PROJECT = """cmake_minimum_required(VERSION 3.25)
project(layers_check LANGUAGES CXX)
list(APPEND CMAKE_MODULE_PATH {cmake})
include(Warnings)
include(Library)
add_subdirectory(robot)
add_subdirectory(fem/sim)
add_subdirectory(config)
add_subdirectory(daemon)  # links needlesteer_cli before tools/ defines it
add_subdirectory(offline)
add_subdirectory(tools)
"""
LIBRARIES = {
    "robot": "needlesteer_library(needlesteer_robot SOURCES a.cpp)",
    "fem/sim": "needlesteer_library(needlesteer_sim SOURCES a.cpp PUBLIC needlesteer_robot {sim})",
    "config": "needlesteer_library(needlesteer_config SOURCES a.cpp PUBLIC needlesteer_sim)",
    "daemon": "needlesteer_library(needlesteer_daemon SOURCES a.cpp\n"
              "  PUBLIC needlesteer_config {daemon})",
    "offline": "needlesteer_library(needlesteer_offline SOURCES a.cpp PUBLIC needlesteer_config)",
    "tools": "needlesteer_library(needlesteer_cli FOLDER cli SOURCES cli/a.cpp\n"
             "  PUBLIC needlesteer_offline)\n"
             "needlesteer_program(needlesteer FOLDER needlesteer SOURCES needlesteer/a.cpp\n"
             "  LIBS needlesteer_cli needlesteer_offline needlesteer_robot)",
}


def configure(design=None, **links):
    """cmake's exit status and output on the project, with the extra links of `links`."""
    with tempfile.TemporaryDirectory() as temporary:
        tree = pathlib.Path(temporary)
        with_design(tree, design)
        write(tree, "CMakeLists.txt", PROJECT.format(cmake=REPO / "cmake"))
        for folder, text in LIBRARIES.items():
            write(tree, f"{folder}/CMakeLists.txt",
                  text.format(sim=links.get("sim", ""), daemon=links.get("daemon", "")) + "\n")
            for source in ("a.cpp", "cli/a.cpp", "needlesteer/a.cpp"):
                write(tree, f"{folder}/{source}", "int f();\n")
        result = subprocess.run([shutil.which("cmake") or "cmake", "-S", str(tree), "-B",
                                 str(tree / "build")], capture_output=True, text=True)
        return result.returncode, result.stdout + result.stderr


def links_checked():
    status, output = configure()
    expect(status == 0, f"links that keep to the layers were refused:\n{output}")
    status, output = configure(sim="needlesteer_config", daemon="needlesteer_cli")
    expect(status != 0, f"links that climb the layers configured:\n{output}")
    output = " ".join(output.split())  # cmake wraps its messages
    climb = ("needlesteer_sim (fem/sim/, layer fem/sim) links needlesteer_config (config/, layer "
             "config): a layer above its own")
    peers = ("needlesteer_daemon (daemon/, layer daemon) links needlesteer_cli (tools/cli/, layer "
             "tools): peers")
    expect(climb in output, f"expected '{climb}' in:\n{output}")
    expect(peers in output, f"expected '{peers}' in:\n{output}")
    expect(output.count(" links ") == 2, f"expected 2 refused links, got:\n{output}")
    status, output = configure(design="```layers\napp\nrobot\n")
    expect(status != 0 and "ARCHITECTURE.md: the ```layers block is not closed" in output,
           f"a garbled block configured, or was not named:\n{output}")


includes_checked()
garbled_design_refused()
links_checked()
print("layers: the repository is clean; check_layers.py refuses 5 deliberate violations and 7 "
      "garbled design documents; the build refuses a climbing and a peer link")
