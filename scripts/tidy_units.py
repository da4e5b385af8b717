#!/usr/bin/env python3
"""clang-tidy over the translation units of a build's compile database (part of scripts/lint).

In a unity build (make's default, CMAKE_UNITY_BUILD) the units are a target's unity batches (CMake's
batches of up to 8 sources) together, one unit a target: the Eigen, Catch2 and spdlog headers that
dominate clang-tidy's time (its matchers run over their declarations too) are then parsed and
matched once per target rather than once per file or batch (the daemon library's three batches:
76 s together, 120 s one by one). Each target's unit is linted as a copy named
UnifiedSource-<target>.cxx (in BUILD_DIR/lint, with its own compile database): the static analyzer
(clang-analyzer-*) looks at the functions of the main file only, except in the .cpp files that a
file of that name includes (clang's support for unified sources). A batch lives in the build tree,
where clang-tidy would not find the project's configuration, so each unit gets the project's
.clang-tidy with the checks that apply to its first source (tests/.clang-tidy for the tests), and
its sources' diagnostics are shown through the header filter (HeaderFilterRegex covers .cpp).
tests/install_consumer/ is built against the installed package, by tests/install_test.sh, not here.
What a unit loses: misc-unused-using-decls and misc-unused-alias-decls look at the main file only
(they are off). Every tracked .cpp must be in a unit.

Usage: tidy_units.py BUILD_DIR; exits 1 when clang-tidy reports anything or a source is in no unit.
"""
import concurrent.futures
import json
import os
import re
import subprocess
import sys

# bugprone-reserved-identifier's work, done by clang as it parses (.clang-tidy): as warnings, not
# the errors of the build's -Werror, so that a NOLINT can take the few that must be (glibc's names).
RESERVED_IDENTIFIERS = [f"--extra-arg=-W{flag}" for flag in (
    "reserved-identifier", "reserved-macro-identifier",
    "no-error=reserved-identifier", "no-error=reserved-macro-identifier")]
UNITY_BATCH = re.compile(r"/Unity/unity_\d+_cxx\.cxx$")


# Built by another build than this one: the consumer of the installed package (tests/install_test.sh
# builds it against a staging root).
OTHER_BUILDS = ("tests/install_consumer/",)


def tracked_sources(root):
    listing = subprocess.run(["git", "ls-files", "*.cpp"], cwd=root, capture_output=True,
                             text=True, check=True).stdout.split()
    return {os.path.join(root, name) for name in listing if not name.startswith(OTHER_BUILDS)}


def target_of(batch_path):
    """The target of a batch: .../CMakeFiles/T.dir/Unity/unity_N_cxx.cxx is T's."""
    return os.path.basename(os.path.dirname(os.path.dirname(batch_path)))[:-len(".dir")]


def batch_number(batch_path):
    return int(re.search(r"unity_(\d+)_cxx", batch_path).group(1))


def unified_copy(target, text, lint_dir):
    """The target's batches as one file named for clang's unified-source support:
    LINT_DIR/UnifiedSource-T.cxx."""
    copy = os.path.join(lint_dir, f"UnifiedSource-{target}.cxx")
    with open(copy, "w", encoding="utf-8") as stream:
        stream.write(text)
    return copy


def units_of(database, tracked, lint_dir):
    """(unit, its first source of ours) for each unit, and the tracked sources in no unit; writes
    the units' compile database (and the targets' copies) to lint_dir. A target's batches share
    its compile command: the unit takes the first batch's."""
    units, covered, lint_entries = {}, set(), []
    batches = {}  # target: [(batch number, its text, its sources, its database entry)]
    with open(database, encoding="utf-8") as stream:
        entries = json.load(stream)
    os.makedirs(lint_dir, exist_ok=True)
    for entry in entries:
        path = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
        if path in tracked:
            units[path] = path
            covered.add(path)
            lint_entries.append(entry)
        elif UNITY_BATCH.search(path):
            with open(path, encoding="utf-8") as batch:
                text = batch.read()
            included = re.findall(r'^#include "([^"]+)"', text, re.MULTILINE)
            sources = [os.path.normpath(f) for f in included if os.path.normpath(f) in tracked]
            if sources:
                batches.setdefault(target_of(path), []).append(
                    (batch_number(path), text, sources, entry))
    for target, parts in batches.items():
        parts.sort(key=lambda part: part[0])
        unit = unified_copy(target, "".join(part[1] for part in parts), lint_dir)
        first = parts[0][3]
        units[unit] = parts[0][2][0]
        for part in parts:
            covered.update(part[2])
        lint_entries.append({"directory": first["directory"], "file": unit,
                             "command": first["command"].replace(first["file"], unit)})
    with open(os.path.join(lint_dir, "compile_commands.json"), "w", encoding="utf-8") as stream:
        json.dump(lint_entries, stream, indent=1)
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
               "--checks=" + checks, "--extra-arg=-Wno-unknown-warning-option",
               *RESERVED_IDENTIFIERS, unit]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    noise = re.compile(r"^\d+ warnings? generated\.$")
    report = [line for line in (result.stdout + result.stderr).splitlines()
              if not noise.match(line)]
    return result.returncode, "\n".join(report)


def main():
    build_dir = sys.argv[1]
    root = os.getcwd()
    lint_dir = os.path.join(build_dir, "lint")
    units, missing = units_of(os.path.join(build_dir, "compile_commands.json"),
                              tracked_sources(root), lint_dir)
    if missing:
        sys.exit("lint: in no translation unit of " + build_dir + "/compile_commands.json "
                 "(not built by any target?): " + " ".join(os.path.relpath(m) for m in missing))
    cache = {}
    # The largest units first, so that none is left to run alone at the end.
    jobs = sorted(((unit, checks_for(source, cache)) for unit, source in units),
                  key=lambda job: -os.path.getsize(job[0]))
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count()) as pool:
        for (unit, _), (status, report) in zip(jobs, pool.map(lambda job: tidy(lint_dir, *job),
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
