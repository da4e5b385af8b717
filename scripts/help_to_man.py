#!/usr/bin/python3
"""A manual page (roff, man(7) macros) from what a program's --help prints (CLI11's layout).

  help_to_man.py PROGRAM --section N --source "needlesteer 0.1.0" --date DATE
                 [--see-also PAGE(N)]... [--doc-dir DIR --doc FILE...] -o OUT[.gz]

The page has NAME and DESCRIPTION from the help's description (its first line is the NAME line;
a leading "PROGRAM: " is dropped there), SYNOPSIS from its Usage line, ARGUMENTS and OPTIONS from
its option groups, SUBCOMMANDS from `PROGRAM SUBCOMMAND --help` of each listed subcommand (and so
on down), EXIT STATUS when the help has a group of that title, and SEE ALSO (the other pages,
the documentation's files in DIR). DATE is the release
date as debian/changelog writes it (RFC 2822), so that the page is the same from every build. An
OUT ending in .gz is written gzip-compressed at the highest level, without a name or time stamp
(gzip -9n, what Debian asks of manual pages).
"""
import argparse
import dataclasses
import email.utils
import gzip
import pathlib
import re
import subprocess
import sys

# CLI11 indents a group's entries by two spaces; a description starts in column 30 (CLI11's
# default width of the name column), on the name's line unless the name fills the column, and its
# further lines are indented to that column.
ENTRY = re.compile(r"^  (\S.*)$")
CONTINUATION = re.compile(r"^   +(\S.*)$")
DESCRIPTION_COLUMN = 30
GROUP_TITLE = re.compile(r"^(\S.*):$")
EXIT_STATUS_TITLE = re.compile(r"^exit status(es)?$", re.IGNORECASE)
SECTION_TITLES = {"1": "User Commands", "8": "System Administration"}


@dataclasses.dataclass
class Entry:
    """An option, positional or subcommand: its name column and its description's lines."""
    name: str
    text: list


@dataclasses.dataclass
class Group:
    title: str
    entries: list


@dataclasses.dataclass
class Help:
    """What one --help says, in its order: description, Usage, groups, then the footer."""
    description: list
    usage: str
    groups: list
    footer: list

    def group(self, title):
        return next((g for g in self.groups if g.title == title), None)


class HelpError(Exception):
    pass


def split_entry(line, next_line):
    """An entry's line as name and description. The name column ends at two spaces or more; a
    name one space short of the column is followed by its description at the column; a longer
    name is alone on its line, its description below (next_line continues it)."""
    name, gap, description = line.strip().partition("  ")
    at_column = (len(line) > DESCRIPTION_COLUMN and line[DESCRIPTION_COLUMN - 1] == " "
                 and line[DESCRIPTION_COLUMN] != " ")
    if not gap and at_column and not CONTINUATION.match(next_line):
        name, description = line[:DESCRIPTION_COLUMN].strip(), line[DESCRIPTION_COLUMN:]
    return Entry(name, [description.strip()] if description.strip() else [])


def parse_help(text):
    """The parts of CLI11's help text (CLI/Formatter.hpp: make_help)."""
    description, usage, groups, footer = [], None, [], []
    group = None
    lines = text.splitlines()
    for line, next_line in zip(lines, lines[1:] + [""]):
        if usage is None:
            if line.startswith("Usage:"):
                usage = line[len("Usage:"):].strip()
            elif line.strip():
                description.append(line.strip())
            continue
        if not line.strip():
            group = None
            if footer and footer[-1]:
                footer.append("")  # the footer's paragraphs
        elif (title := GROUP_TITLE.match(line)) and not line.startswith(" "):
            group = Group(title[1], [])
            groups.append(group)
        elif group is not None and ENTRY.match(line):
            group.entries.append(split_entry(line, next_line))
        elif group is not None and group.entries and (more := CONTINUATION.match(line)):
            group.entries[-1].text.append(more[1])
        else:
            group = None
            footer.append(line.strip())
    if usage is None:
        raise HelpError("no 'Usage:' line")
    return Help(description, usage, groups, footer[:-1] if footer[-1:] == [""] else footer)


def escaped(text):
    """Text for a roff line: backslashes and hyphens escaped (an option's '-' is a minus sign to
    copy), and a leading '.' or "'" kept from reading as a request."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    return "\\&" + text if text.startswith((".", "'")) else text


def entry_heading(name):
    """'-o,--out TEXT:DIR' as bold names, then the italic argument."""
    flags, _, argument = name.partition(" ")
    heading = ", ".join(f"\\fB{escaped(flag)}\\fR" for flag in flags.split(","))
    return heading + (f" \\fI{escaped(argument)}\\fR" if argument else "")


def tagged_paragraphs(entries, skip=()):
    lines = []
    for entry in entries:
        if entry.name in skip:
            continue
        lines += [".TP", entry_heading(entry.name)] + [escaped(t) for t in entry.text]
    return lines


def option_sections(help_text):
    """ARGUMENTS and OPTIONS (other option groups as subsections of OPTIONS) as roff lines."""
    lines = []
    positionals = help_text.group("Positionals")
    if positionals:
        lines += [".SH ARGUMENTS"] + tagged_paragraphs(positionals.entries)
    option_groups = [g for g in help_text.groups
                     if g.title not in ("Positionals", "Subcommands")
                     and not EXIT_STATUS_TITLE.match(g.title)]
    if option_groups:
        lines.append(".SH OPTIONS")
    for group in option_groups:
        if group.title != "Options":
            lines.append(f".SS {escaped(group.title)}")
        lines += tagged_paragraphs(group.entries)
    return lines


def run_help(program, path):
    result = subprocess.run([program, *path, "--help"], capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise HelpError(f"{' '.join([program, *path, '--help'])} exited with {result.returncode}: "
                        f"{result.stderr.strip()}")
    return parse_help(result.stdout)


def subcommand_sections(program, path, help_text):
    """One subsection per subcommand, depth first: its usage, description and options."""
    lines = []
    listed = help_text.group("Subcommands")
    for entry in listed.entries if listed else []:
        sub_path = [*path, entry.name]
        sub_help = run_help(program, sub_path)
        lines += [f'.SS "{escaped(sub_help.usage)}"']
        lines += [escaped(t) for t in sub_help.description or entry.text]
        options = [e for g in sub_help.groups if g.title != "Subcommands" for e in g.entries]
        lines += tagged_paragraphs(options, skip={"-h,--help"})
        lines += subcommand_sections(program, sub_path, sub_help)
    return lines


def summary(name, help_text):
    """The description's first line, without a leading "NAME: "."""
    if not help_text.description:
        raise HelpError("the help has no description for the NAME line")
    return help_text.description[0].removeprefix(f"{name}: ")


def see_also_lines(name, pages, doc_dir, docs):
    """The other pages (a page does not name itself), then the documentation's files."""
    references = []
    for page in pages:
        reference = re.fullmatch(r"(.+)\((\w+)\)", page)
        if reference is None:
            raise HelpError(f"--see-also {page}: not NAME(SECTION)")
        if reference[1] != name:
            references.append(reference)
    lines = [".SH SEE ALSO"]
    for index, reference in enumerate(references):
        comma = "," if index + 1 < len(references) else ""
        lines.append(f".BR {escaped(reference[1])} ({reference[2]}){comma}")
    if docs:
        lines += [".PP", f"The documentation in \\fI{escaped(doc_dir)}\\fR:"]
        lines += [f"\\fI{escaped(doc)}\\fR{',' if i + 1 < len(docs) else '.'}"
                  for i, doc in enumerate(docs)]
    return lines


def manual_page(program, arguments):
    name = pathlib.Path(program).name
    help_text = run_help(program, [])
    date = email.utils.parsedate_to_datetime(arguments.date).date().isoformat()
    title = SECTION_TITLES.get(arguments.section, "")
    # No hyphenation, left-aligned: option names and configuration keys stay whole.
    lines = [f'.TH "{name.upper()}" "{arguments.section}" "{date}" "{escaped(arguments.source)}"'
             f' "{title}"', ".nh", ".ad l",
             ".SH NAME", f"{escaped(name)} \\- {escaped(summary(name, help_text))}",
             ".SH SYNOPSIS", f".B {escaped(name)}",
             escaped(help_text.usage.removeprefix(name).strip()),
             ".SH DESCRIPTION", f"\\fB{escaped(name)}\\fR: {escaped(summary(name, help_text))}"]
    lines += [escaped(t) for t in help_text.description[1:]]
    if help_text.footer:
        lines += [".PP"] + [escaped(t) if t else ".PP" for t in help_text.footer]
    lines += option_sections(help_text)
    subcommands = subcommand_sections(program, [], help_text)
    if subcommands:
        lines += [".SH SUBCOMMANDS"] + subcommands
    exit_status = next((g for g in help_text.groups if EXIT_STATUS_TITLE.match(g.title)), None)
    if exit_status:
        lines += [".SH EXIT STATUS"] + tagged_paragraphs(exit_status.entries)
    lines += see_also_lines(name, arguments.see_also, arguments.doc_dir, arguments.doc)
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("program", help="the program to run with --help")
    parser.add_argument("--section", required=True, choices=sorted(SECTION_TITLES))
    parser.add_argument("--source", required=True,
                        help='the package and its version: "needlesteer 0.1.0"')
    parser.add_argument("--date", required=True, help="the release date, RFC 2822")
    parser.add_argument("--see-also", action="append", default=[], metavar="PAGE(N)")
    parser.add_argument("--doc-dir", default="", help="where the documentation is installed")
    parser.add_argument("--doc", action="append", default=[], metavar="FILE",
                        help="a file of the documentation, in --doc-dir")
    parser.add_argument("-o", "--output", required=True, type=pathlib.Path)
    arguments = parser.parse_args()
    try:
        page = manual_page(arguments.program, arguments)
    except (HelpError, OSError, ValueError) as error:
        sys.exit(f"help_to_man.py: {arguments.program}: {error}")
    data = page.encode()
    if arguments.output.suffix == ".gz":
        data = gzip.compress(data, compresslevel=9, mtime=0)
    arguments.output.write_bytes(data)


if __name__ == "__main__":
    main()
