#!/usr/bin/env python3
"""scripts/check_layers.py: the repository is clean, and a tree with deliberate violations (an
include that climbs a layer, the offline run that includes a program's header, one between the
peers daemon/ and tools/, a relative climb) fails with one line for each, naming the file, the line
and the folders. Usage: layers_test.py REPO_ROOT"""
import pathlib
import subprocess
import sys
import tempfile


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


REPO = pathlib.Path(sys.argv[1]).resolve()

status, errors = check(REPO)
expect(status == 0, f"the repository has forbidden includes:\n{errors}")

with tempfile.TemporaryDirectory() as temporary:
    tree = pathlib.Path(temporary)
    write(tree, "fem/sim/climbs.cpp",
          '#include "fem/sim/own.hpp"\n#include "fem/mesh/below.hpp"\n'
          '#include "runtime/compliance_source.hpp"\n')
    write(tree, "tools/needlesteer/peer.cpp",
          '#include <vector>\n\n#include "daemon/daemon.hpp"\n')
    write(tree, "offline/climbs.cpp",
          '#include "app/run_cli.hpp"\n#include "tools/needlesteer/commands.hpp"\n')
    write(tree, "fem/mesh/sideways.hpp", '#include "fem/solve/sparse_cholesky.hpp"\n')
    write(tree, "fem/gel/relative.cpp", '#include "../inverse/objective.hpp"\n')
    write(tree, "daemon/fine.cpp",
          '#include "app/run_cli.hpp"\n#include "ipc/state.hpp"\n#include "robot/dh_link.hpp"\n')
    write(tree, "tests/any.cpp", '#include "daemon/daemon.hpp"\n#include "offline/x.hpp"\n')
    status, errors = check(tree)
    lines = [line for line in errors.splitlines() if not line.startswith("layers:")]
    expect(status == 1, f"exit status {status} on the violations, expected 1")
    expect(len(lines) == 5, f"expected 5 forbidden includes, got:\n{errors}")
    expect(any(l.startswith('fem/sim/climbs.cpp:3: #include "runtime/compliance_source.hpp"')
               and "may not include runtime/" in l for l in lines), f"the climb:\n{errors}")
    expect(any(l.startswith('offline/climbs.cpp:2: #include "tools/needlesteer/commands.hpp"')
               and "may not include tools/" in l for l in lines), f"offline's climb:\n{errors}")
    expect(any(l.startswith("tools/needlesteer/peer.cpp:3:") and "peers" in l for l in lines),
           f"the peers:\n{errors}")
    expect(any(l.startswith("fem/mesh/sideways.hpp:1:") and "peers" in l for l in lines),
           f"fem's peers:\n{errors}")
    expect(any(l.startswith("fem/gel/relative.cpp:1:") and "relative path" in l for l in lines),
           f"the relative climb:\n{errors}")
print("layers: the repository is clean and the 5 deliberate violations are refused")
