#!/usr/bin/env python3
"""ros2/needlesteer_msgs/ is the interface of idl/needlesteer_msgs.idl (scripts/idl_to_ros2_msgs.py
--check), and the check fails, naming what differs, on a package that is not: a member's type
changed, a message missing, one too many, the package renamed, a message not in its CMakeLists.
The messages' DDS members, read back from the .msg files as rosidl reads them, are the IDL's.
Usage: ros2_msgs_test.py REPO_ROOT"""
import pathlib
import re
import sys

import check_script_testing
from check_script_testing import edit, expect, run_check

REPO = pathlib.Path(sys.argv[1]).resolve()
SCRIPT = REPO / "scripts" / "idl_to_ros2_msgs.py"
IDL = REPO / "idl" / "needlesteer_msgs.idl"
PACKAGE = REPO / "ros2" / "needlesteer_msgs"


def check(package: pathlib.Path):
    return run_check([SCRIPT, "--check", IDL, package])


def refused(change, expected: str):
    """A copy of the package changed by change(copy) fails the check, the output naming it."""
    check_script_testing.refused({"needlesteer_msgs": PACKAGE},
                                 lambda copies: change(copies["needlesteer_msgs"]),
                                 lambda copies: check(copies["needlesteer_msgs"]), expected)


# rosidl's reading of a .msg file: "type name" lines, # comments; the DDS member types that
# rmw makes of them (design.ros2.org, "Interface definition"; float64[6] is double[6]).
MSG_TO_IDL = {"float64": "double", "float32": "float", "bool": "boolean", "byte": "octet"}


def dds_members_of_msg(text: str):
    members = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        msg_type, name = line.split()
        base, _, array = msg_type.partition("[")
        bound = re.fullmatch(r"string<=(\d+)", base)
        if bound:
            base = f"string<{bound.group(1)}>"
        elif "/" in base:
            package, message = base.split("/")
            base = f"{package}::msg::dds_::{message}_"
        else:
            base = MSG_TO_IDL.get(base, base)
        members.append((base, name, array.rstrip("]")))
    return members


def dds_members_of_idl(text: str, struct: str):
    body = re.search(r"struct " + struct + r" \{(.*?)\};", text, re.S).group(1)
    body = re.sub(r"//[^\n]*", "", body)
    members = []
    for declaration in filter(None, (d.strip() for d in body.split(";"))):
        idl_type, name = re.sub(r"<\s*(\d+)\s*>", r"<\1>", declaration).split()
        name, _, array = name.partition("[")
        members.append((idl_type, name, array.rstrip("]")))
    return members


code, output = check(PACKAGE)
expect(code == 0, f"ros2/needlesteer_msgs is not what the IDL makes:\n{output}")

idl_text = IDL.read_text()
structs = re.findall(r"struct (\w+)_ \{", idl_text)
messages = sorted(p.stem for p in (PACKAGE / "msg").glob("*.msg"))
expect(sorted(structs) == messages,
       f"messages {messages}, IDL structs {structs}")
for message in messages:
    from_msg = dds_members_of_msg((PACKAGE / "msg" / f"{message}.msg").read_text())
    from_idl = dds_members_of_idl(idl_text, f"{message}_")
    expect(from_msg == from_idl, f"{message}: the .msg makes {from_msg}, the IDL has {from_idl}")
expect(len(messages) == 9, f"9 messages expected, found {messages}")

refused(lambda p: edit(p / "msg" / "Setpoint.msg", "float64 progress", "float32 progress"),
        "Setpoint.msg")
refused(lambda p: (p / "msg" / "Status.msg").unlink(), "Status.msg: missing")
refused(lambda p: (p / "msg" / "Extra.msg").write_text("uint8 x\n"), "no struct Extra_")
refused(lambda p: edit(p / "package.xml", "<name>needlesteer_msgs</name>",
                       "<name>needlesteer</name>"), "package.xml: name needlesteer")
refused(lambda p: edit(p / "CMakeLists.txt", '  "msg/Status.msg"\n', ""), "CMakeLists.txt")
print(f"ros2/needlesteer_msgs: {len(messages)} messages, each the IDL's members; "
      "5 changed packages refused")
