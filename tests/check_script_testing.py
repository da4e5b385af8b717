"""What the tests of the repository's checking scripts share (ros2_msgs_test.py,
ros2_dds_idl_test.py): a check is run as a program, an expectation that fails ends the test with
its message, and copies of trees, changed, must be refused with the change named."""
import pathlib
import shutil
import subprocess
import sys
import tempfile


def run_check(command):
    """The exit status and the output of the check `command` (a list, run with this Python)."""
    result = subprocess.run([sys.executable, *map(str, command)], capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def expect(condition: bool, message: str):
    if not condition:
        print(f"FAILED: {message}", file=sys.stderr)
        sys.exit(1)


def edit(path: pathlib.Path, old: str, new: str):
    text = path.read_text()
    expect(old in text, f"{path} has no {old!r}")
    path.write_text(text.replace(old, new, 1))


def refused(trees, change, check, expected: str):
    """Copies of `trees` ({name: folder}), changed by change(copies), fail check(copies) with an
    output that names `expected`; copies has the same names, for the copied folders."""
    with tempfile.TemporaryDirectory() as folder:
        copies = {name: pathlib.Path(folder) / name for name in trees}
        for name, tree in trees.items():
            shutil.copytree(tree, copies[name])
        change(copies)
        code, output = check(copies)
        expect(code != 0, f"a tree changed ({expected}) passed the check:\n{output}")
        expect(expected in output, f"the check's output does not name {expected!r}:\n{output}")
