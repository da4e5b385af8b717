#!/usr/bin/env python3
"""clang-tidy over the translation units of a build's compile database (part of scripts/lint).

In a unity build (make's default, CMAKE_UNITY_BUILD) the units are CMake's batches of up to 8
sources: the Eigen, Catch2 and spdlog headers that dominate clang-tidy's time are then parsed and
matched once per batch rather than once per file. A batch lives in the build tree, where clang-tidy
would not find the project's configuration, so each unit gets the project's .clang-tidy with the
checks that apply to its first source (tests/.clang-tidy for the tests), and its sources'
diagnostics are shown through the header filter (.clang-tidy HeaderFilterRegex covers .cpp). Every tracked .cpp must be in a unit.

Usage: tidy_units.py BUILD_DIR; exits 1 when clang-tidy reports anything or a source is in no unit.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys

UNITY_BATCH = re.compile(r"/Unity/unity_\d+_cxx\.cxx$")


def tracked_sources(root):
    listing = subprocess.run(["git", "ls-files", "*.cpp"], cwd=root, capture_output=True,
                             text=True, check=True).stdout.split()
    return {os.path.join(root, name) for name in listing}


def units_of(database, tracked):
    """(unit, its first source of ours) for each unit, and the tracked sources in no unit."""
    units, covered = {}, set()
    with open(database, encoding="utf-8") as stream:
        entries = json.load(stream)
    for entry in entries:
        path = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
        if path in tracked:
            sources = [path]
        elif UNITY_BATCH.search(path):
            with open(path, encoding="utf-8") as batch:
                included = re.findall(r'^#include "([^"]+)"', batch.read(), re.MULTILINE)
            sources = [os.path.normpath(f) for f in included if os.path.normpath(f) in tracked]
        else:
            continue
        if sources:
            units[path] = sources[0]
            covered.update(sources)
    return sorted(units.items()), sorted(tracked - covered)


def checks_for(source, cache):
    """The checks that apply to `source`: its folder's .clang-tidy over the project's (the dumped
    configuration's other options are not passed on: clang-tidy 14 dumps a default it then
    refuses, and the folders' files change only the checks)."""
    folder = os.path.dirname(source)
    if folder not in cache:
        dumped = subprocess.run(["clang-tidy", "--dump-config", source], capture_output=True,
                                text=True, check=True).stdout
        line = re.search(r"^Checks:\s+(\".*\")$", dumped, re.MULTILINE)
        cache[folder] = json.loads(line.group(1)).replace("\n", "") + ",-bugprone-suspicious-include"
    return cache[folder]


def tidy(build_dir, unit, checks):
    command = ["clang-tidy", "-p", build_dir, "--quiet", "--config-file=.clang-tidy",
               "--checks=" + checks, "--extra-arg=-Wno-unknown-warning-option", unit]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    noise = re.compile(r"^\d+ warnings? generated\.$")
    report = [line for line in (result.stdout + result.stderr).splitlines()
              if not noise.match(line)]
    return result.returncode, "\n".join(report)


def main():
    build_dir = sys.argv[1]
    root = os.getcwd()
    units, missing = units_of(os.path.join(build_dir, "compile_commands.json"),
                              tracked_sources(root))
    if missing:
        sys.exit("lint: in no translation unit of " + build_dir + "/compile_commands.json "
                 "(not built by any target?): " + " ".join(os.path.relpath(m) for m in missing))
    cache = {}
    jobs = [(unit, checks_for(source, cache)) for unit, source in units]
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count()) as pool:
        for (unit, _), (status, report) in zip(jobs, pool.map(lambda job: tidy(build_dir, *job),
                                                               jobs)):
            if report:
                print(report, flush=True)
            if status != 0:
                failed += 1
                print("lint: clang-tidy failed on " + os.path.relpath(unit), file=sys.stderr)
    print(f"{len(units)} translation units tidy" if failed == 0 else f"{failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
