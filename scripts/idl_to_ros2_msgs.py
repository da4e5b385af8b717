#!/usr/bin/python3
"""The ROS 2 message package ros2/needlesteer_msgs/ from idl/needlesteer_msgs.idl.

The IDL is the source: idlc makes the daemon's C types from it. This script writes the .msg
files that make, through rosidl and a ROS 2 middleware, the same DDS types: package P, message M
is DDS type P::msg::dds_::M_ with the same members in the same order (ROS 2's naming, which
rmw_cyclonedds_cpp and rmw_fastrtps_cpp share). Each struct's leading comment becomes the file's
header, a member's comment the lines above it.

  idl_to_ros2_msgs.py IDL OUT_DIR           write OUT_DIR/<Message>.msg, one per struct
  idl_to_ros2_msgs.py --check IDL PACKAGE   exit 1, with a diff, unless PACKAGE's msg/ files,
                                            package.xml's name and CMakeLists.txt's list are
                                            what IDL makes
"""
import argparse
import difflib
import pathlib
import re
import sys
import xml.etree.ElementTree as ElementTree

# IDL's types and ROS 2's, both ways (rosidl's table, design.ros2.org "Interface definition").
PRIMITIVES = {
    "boolean": "bool", "octet": "byte", "char": "char", "float": "float32", "double": "float64",
    "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16", "int32": "int32",
    "uint32": "uint32", "int64": "int64", "uint64": "uint64",
}

TOKEN = re.compile(r"\s*(//[^\n]*|[A-Za-z_][A-Za-z0-9_]*(?:::[A-Za-z_][A-Za-z0-9_]*)*"
                   r"|<\s*\d+\s*>|\[\s*\d+\s*\]|[{};])")


class IdlError(Exception):
    pass


class Member:
    def __init__(self, idl_type, name, array, comments):
        self.idl_type, self.name, self.array, self.comments = idl_type, name, array, comments

    def msg_type(self, package):
        base = self.idl_type
        if base in PRIMITIVES:
            text = PRIMITIVES[base]
        elif base.startswith("string"):
            bound = base[len("string"):].strip("<> ")
            text = f"string<={bound}" if bound else "string"
        else:  # a nested type, pkg::msg::dds_::T_ -> pkg/T (T in the same package)
            parts = base.split("::")
            if len(parts) != 4 or parts[1:3] != ["msg", "dds_"] or not parts[3].endswith("_"):
                raise IdlError(f"member {self.name}: type {base} is not a ROS 2 message's "
                               "DDS type (<package>::msg::dds_::<Type>_)")
            text = parts[3][:-1] if parts[0] == package else f"{parts[0]}/{parts[3][:-1]}"
        return text + (f"[{self.array}]" if self.array else "")


class Struct:
    def __init__(self, module, name, comments):
        self.module, self.name, self.comments, self.members = module, name, comments, []


def tokens(text):
    position = 0
    while position < len(text):
        match = TOKEN.match(text, position)
        if not match:
            if text[position:].strip() == "":
                return
            line = text.count("\n", 0, position) + 1
            raise IdlError(f"line {line}: unexpected {text[position:position + 20]!r}")
        yield match.group(1)
        position = match.end()


def parse(text):
    """The structs of the IDL, each with its module path and comments."""
    structs, modules, comments, pending = [], [], [], []
    current = None
    stream = tokens(text)
    for token in stream:
        if token.startswith("//"):
            comments.append(token[2:].strip())
        elif token == "module":
            modules.append(next(stream))
            next(stream)  # {
            comments = []
        elif token == "struct":
            current = Struct(list(modules), next(stream), comments)
            next(stream)  # {
            comments = []
        elif token == "}":
            if current is None:
                modules.pop()
            else:
                structs.append(current)
                current = None
            next(stream)  # ;
            comments = []
        elif current is not None:
            pending.append(token)
            if token == ";":
                current.members.append(member(pending, comments, current.name))
                pending, comments = [], []
        else:
            raise IdlError(f"unexpected {token!r} outside a struct")
    return structs


def member(tokens_of_member, comments, struct):
    """One member: `type name;`, `type name[N];` or `string<N> name;`."""
    parts = tokens_of_member[:-1]
    if len(parts) >= 2 and parts[1].startswith("<"):
        parts = [parts[0] + parts[1].replace(" ", "")] + parts[2:]
    if len(parts) not in (2, 3):
        raise IdlError(f"struct {struct}: cannot read member {' '.join(tokens_of_member)}")
    array = parts[2].strip("[] ") if len(parts) == 3 else ""
    return Member(parts[0], parts[1], array, comments)


def trailing_comments(text):
    """IDL text with each trailing `member; // comment` moved above its member."""
    moved = []
    for line in text.splitlines():
        code, separator, comment = line.partition("//")
        if separator and code.strip():
            indent = code[:len(code) - len(code.lstrip())]
            moved += [f"{indent}//{comment}", code.rstrip()]
        else:
            moved.append(line)
    return "\n".join(moved)


def messages(idl_text):
    """The package name and {Message.msg: text} of the IDL's message structs."""
    # An include brings another package's types (ROS 2's time stamp): not this package's messages.
    own_text = re.sub(r'^\s*#include\s+"[^"]+"\s*$', "", idl_text, flags=re.MULTILINE)
    structs = [s for s in parse(trailing_comments(own_text)) if s.module[1:] == ["msg", "dds_"]]
    packages = {s.module[0] for s in structs}
    if len(packages) != 1:
        raise IdlError(f"expected the messages of one package, found {sorted(packages)}")
    package = packages.pop()
    files = {}
    for struct in structs:
        if not struct.name.endswith("_"):
            raise IdlError(f"struct {struct.name}: a ROS 2 DDS type name ends with '_'")
        lines = [f"# {c}".rstrip() for c in struct.comments]
        lines += ["# Generated from idl/needlesteer_msgs.idl by scripts/idl_to_ros2_msgs.py: "
                  "edit the IDL."]
        for m in struct.members:
            lines += [f"# {c}".rstrip() for c in m.comments]
            lines.append(f"{m.msg_type(package)} {m.name}")
        files[f"{struct.name[:-1]}.msg"] = "\n".join(lines) + "\n"
    return package, files


def differences(package_dir, package, files):
    """What differs between the package directory and what the IDL makes (empty: nothing)."""
    found = []
    msg_dir = package_dir / "msg"
    present = {p.name for p in msg_dir.glob("*.msg")} if msg_dir.is_dir() else set()
    for name in sorted(present - files.keys()):
        found.append(f"{msg_dir / name}: no struct {name[:-4]}_ in the IDL")
    for name, text in sorted(files.items()):
        path = msg_dir / name
        if name not in present:
            found.append(f"{path}: missing")
            continue
        old = path.read_text()
        if old != text:
            found += difflib.unified_diff(old.splitlines(), text.splitlines(), str(path),
                                          f"{path} (from the IDL)", lineterm="")
    name = ElementTree.parse(package_dir / "package.xml").getroot().findtext("name")
    if name != package:
        found.append(f"{package_dir / 'package.xml'}: name {name}, the IDL's module is {package} "
                     "(the DDS type names come from it)")
    listed = set(re.findall(r'"msg/([A-Za-z0-9]+\.msg)"',
                            (package_dir / "CMakeLists.txt").read_text()))
    if listed != files.keys():
        found.append(f"{package_dir / 'CMakeLists.txt'}: lists {sorted(listed)}, "
                     f"the IDL makes {sorted(files)}")
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare with a package directory instead of writing")
    parser.add_argument("idl", type=pathlib.Path)
    parser.add_argument("out", type=pathlib.Path, help="OUT_DIR, or the PACKAGE with --check")
    arguments = parser.parse_args()
    try:
        package, files = messages(arguments.idl.read_text())
    except IdlError as error:
        sys.exit(f"{arguments.idl}: {error}")
    if arguments.check:
        found = differences(arguments.out, package, files)
        for line in found:
            print(line)
        if found:
            sys.exit(f"{arguments.out} is not what {arguments.idl} makes: run "
                     f"scripts/idl_to_ros2_msgs.py {arguments.idl} {arguments.out / 'msg'}")
        print(f"{arguments.out}: {len(files)} messages of package {package}, as the IDL makes")
        return
    arguments.out.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (arguments.out / name).write_text(text)


if __name__ == "__main__":
    main()
