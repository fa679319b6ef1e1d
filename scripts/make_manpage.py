#!/usr/bin/env python3
"""Write the man page nemamorph(1) from `nemamorph -help` (run at build time by
cmake/NemamorphManPage.cmake; installed by `cmake --install` into share/man/man1).

Usage: make_manpage.py NEMAMORPH VERSION OUTPUT

The page holds the commands (the usage lines of -help) and nemamorph's own options,
section by section as -help lists them ("nemamorph scene: ...", "nemamorph solve: ..."),
each with its default and help; PETSc's, TAO's and SLEPc's options are left to
`nemamorph -help`. When the program cannot be run (a cross build, a missing library),
a short page saying so is written instead and the script exits 0: the man page never
breaks the build.
"""
import datetime
import os
import re
import subprocess
import sys

OPTION = re.compile(r"^\s+(-[A-Za-z0-9_]+)(:?) <([^>]*)>:? ?(.*)$")
SECTION_RULE = re.compile(r"^-{10,}$")


def roff(text):
    """text safe in a roff line: backslashes, leading dots and quotes, dashes."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    if text[:1] in (".", "'"):
        text = "\\&" + text
    return text


def parse(help_text):
    """(intro lines, [(section title, [(name, is_flag, default, text)])])."""
    lines = help_text.splitlines()
    intro = []
    for line in lines:
        if SECTION_RULE.match(line):
            break
        intro.append(line)
    sections, current, prev, seen = [], None, "", set()
    for line in lines:
        if SECTION_RULE.match(prev):
            current = None
            if line.startswith("nemamorph ") and line not in seen:
                seen.add(line)
                current = (line.rstrip(":"), [])
                sections.append(current)
        prev = line
        m = OPTION.match(line)
        if current is not None and m:
            default = m.group(3)
            now = re.match(r"now (.*) : formerly .*", default) or re.match(r"(.*) : .*", default)
            current[1].append((m.group(1), bool(m.group(2)), now.group(1) if now else default, m.group(4).strip()))
    return intro, sections


def page(version, intro, sections, note=None):
    date = datetime.date.fromtimestamp(int(os.environ.get("SOURCE_DATE_EPOCH", "0")) or datetime.datetime.now().timestamp()).isoformat()
    out = ['.TH NEMAMORPH 1 "%s" "nemamorph %s" "User Commands"' % (date, version), ".SH NAME", "nemamorph \\- equilibrium shapes of a nematic fluid membrane with a +1 defect", ".SH SYNOPSIS",
           ".B nemamorph", "[\\fIcommand\\fR] [\\fIoptions\\fR]", ".br", ".B nemamorph \\-version", ".br", ".B nemamorph", "[\\fIcommand\\fR] \\fB\\-help\\fR", ".SH DESCRIPTION"]
    if note:
        out += [roff(note)]
    body = [l.strip() for l in intro if l.strip() and not l.startswith("Usage:")]
    commands = [l for l in body if re.match(r"^(solve|stability|threshold|analytic|sweep)\s", l)]
    for l in body:
        if l not in commands:
            out += [roff(l), ".PP"]
    if commands:
        out += [".SH COMMANDS"]
        for l in commands:
            name, text = l.split(None, 1)
            out += [".TP", ".B %s" % name, roff(text)]
    for title, options in sections:
        out += [".SH %s" % roff(title.upper().replace("NEMAMORPH ", "OPTIONS: ", 1))]
        for name, is_flag, default, text in options:
            out += [".TP", "\\fB%s\\fR%s" % (roff(name), "" if is_flag else " \\fIvalue\\fR") + (" (default: %s)" % roff(default) if default.strip() else ""), roff(text)]
    out += [".SH PETSC OPTIONS", "Every option of PETSc, TAO (\\fB\\-tao_*\\fR, \\fB\\-polish_tao_*\\fR) and SLEPc applies;", "\\fBnemamorph \\-help\\fR lists them with their values.",
            "An option that is set and never used is reported on stderr with the closest known name;", "\\fB\\-strict\\fR makes it an error.", ".SH FILES",
            "Options files (\\fB\\-options_file\\fR, \\fB\\-options_file_yaml\\fR): the options/ and examples/ directories of the source.", ".SH SEE ALSO",
            "docs/options.md, docs/output.md and README.md of the nemamorph sources."]
    return "\n".join(out) + "\n"


def main():
    exe, version, output = sys.argv[1:4]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    note, intro, sections = None, [], []
    try:
        p = subprocess.run([exe, "-help"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, timeout=120, stdin=subprocess.DEVNULL)
        if p.returncode != 0:
            raise RuntimeError("exit %d" % p.returncode)
        intro, sections = parse(p.stdout.decode("utf-8", "replace"))
        if not sections:
            raise RuntimeError("no option sections in -help")
    except (OSError, RuntimeError, subprocess.SubprocessError) as e:
        note = "This page could not be generated from nemamorph \\-help at build time (%s): run nemamorph \\-help for the options." % e
        print("make_manpage.py: warning: %s; writing a short page" % e, file=sys.stderr)
    tmp = output + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(page(version, intro, sections, note))
    os.replace(tmp, output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
