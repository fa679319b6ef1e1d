#!/usr/bin/env python3
"""options_doc: the tables of options (printed by test_options_table), `nemamorph
COMMAND -help` and docs/options.md name the same options.

- every option of a "nemamorph ..." section of COMMAND -help is in the table under
  COMMAND, with the same kind (flag or value), and every table option of COMMAND is
  listed there; the nmanneal options are listed with -tao_type nmanneal; the PETSc
  options the table checks exist in -help;
- every option of nemamorph (not PETSc's) has a non-empty help for each of its
  commands in the table, and COMMAND -help shows exactly that text (for the nmanneal
  options: COMMAND -help -tao_type nmanneal);
- every option of the table is documented in docs/options.md (the first column of
  one of its tables), and every option documented there is in the table.

Usage: options_doc.py NEMAMORPH TEST_OPTIONS_TABLE DOCS_OPTIONS_MD
"""
import re
import subprocess
import sys

COMMANDS = ["solve", "stability", "threshold", "analytic", "sweep"]
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def run(argv, stderr=True):
    """The output of argv (with stderr: stdout then stderr); a non-zero exit fails."""
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=120)
    if p.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(argv), p.returncode, p.stderr[-500:]))
    return p.stdout + p.stderr if stderr else p.stdout


def table_options(exe):
    """{name: (kind, source, set of commands)}, {(name, command): help}"""
    out, helps, name = {}, {}, None
    for line in run([exe], stderr=False).splitlines():
        if line.startswith("\thelp "):
            parts = line.split(" ", 2)
            if name is None or len(parts) < 2:
                fail("test_options_table printed %r" % line)
                continue
            helps[(name, parts[1])] = parts[2] if len(parts) == 3 else ""
            continue
        parts = line.split()
        if len(parts) != 4:
            fail("test_options_table printed %r" % line)
            continue
        name, kind, source, commands = parts
        if name in out:
            fail("option %s is twice in the tables" % name)
        out[name] = (kind, source, set(commands.split(",")))
    return out, helps


def check_helps(table, helps):
    """Every option of nemamorph has a non-empty help for each of its commands, PETSc's none."""
    for name, (kind, source, commands) in sorted(table.items()):
        for command in sorted(commands):
            text = helps.get((name, command), "")
            if source != "petsc" and not text.strip():
                fail("%s has no help for %s in the table of options" % (name, command))
            if source == "petsc" and (name, command) in helps:
                fail("%s is PETSc's, but the table gives it a help" % name)


# An option's line in -help: name, value(s) in <>, its help, then " (choose one of) ..."
# or " (choose from) ..." for a list of names (nemamorph drops PETSc's empty man page
# field "()" from its own lines; PETSc's lines end with theirs).
HELP_TEXT = re.compile(r"^\s+(-[A-Za-z0-9_]+):? <[^>]*>:? (.*?)(?: \(\))?$")
CHOICES = re.compile(r" \(choose (one of|from)\) .*$")


def help_texts(text):
    """{option: its help text} of the lines of -help that have nemamorph's form."""
    found = {}
    for line in text.splitlines():
        m = HELP_TEXT.match(line)
        if m:
            found.setdefault(m.group(1), CHOICES.sub("", m.group(2)))
    return found


def compare_helps(where, names, shown, helps, command):
    """The help -help shows for each of names is the table's; returns how many it compared."""
    compared = 0
    for name in sorted(names):
        want = helps.get((name, command))
        if want is None:
            continue  # check_helps reports it
        if name not in shown:
            fail("%s: cannot read %s's help in -help" % (where, name))
        elif shown[name] != want:
            fail("%s: -help says %s is %r, the table %r" % (where, name, shown[name], want))
        compared += 1
    return compared


OPTION = re.compile(r"^\s+(-[A-Za-z0-9_]+)(:?) <")


def help_sections(text):
    """{option: is_flag} of the options listed in "nemamorph ..." sections."""
    found, section, prev = {}, "", ""
    for line in text.splitlines():
        if re.match(r"^-{10,}$", prev):
            section = line
        prev = line
        m = OPTION.match(line)
        if m and section.startswith("nemamorph"):
            found[m.group(1)] = m.group(2) == ":"
    return found


def documented(path):
    """Options in the first column of the tables of docs/options.md."""
    docs = set()
    for line in open(path, encoding="utf-8"):
        if not line.startswith("|"):
            continue
        first = line.split("|")[1]
        docs.update(re.findall(r"`(-[A-Za-z0-9_]+)[^`]*`", first))
    return docs


def main():
    exe, table_exe, doc = sys.argv[1:4]
    table, helps = table_options(table_exe)
    check_helps(table, helps)
    compared = 0
    if len(table) < 60:
        fail("the tables hold only %d options" % len(table))
    for command in COMMANDS:
        text = run([exe, command, "-help"])
        listed = help_sections(text)
        want = {n for n, (k, s, c) in table.items() if command in c and s in ("scene", "command")}
        for name in sorted(set(listed) - want):
            fail("%s -help lists %s, the table of options has no such option of %s" % (command, name, command))
        for name in sorted(want - set(listed)):
            fail("the table has %s for %s, but %s -help does not list it" % (name, command, command))
        for name in sorted(set(listed) & want):
            if listed[name] != (table[name][0] == "flag"):
                fail("%s: -help shows it as a %s, the table as a %s" % (name, "flag" if listed[name] else "value option", table[name][0]))
        compared += compare_helps(command + " -help", set(listed) & want, help_texts(text), helps, command)
    text = run([exe, "solve", "-help", "-tao_type", "nmanneal"])
    anneal = {m.group(1) for m in map(OPTION.match, text.splitlines()) if m and m.group(1).startswith("-tao_nmanneal_")}
    want = {n for n, (k, s, c) in table.items() if s == "tao_type"}
    if anneal != want:
        fail("-tao_type nmanneal -help lists %s, the table %s" % (sorted(anneal), sorted(want)))
    for command in sorted(set().union(*(table[n][2] for n in want))):
        shown_here = text if command == "solve" else run([exe, command, "-help", "-tao_type", "nmanneal"])
        compared += compare_helps(command + " -help -tao_type nmanneal", want, help_texts(shown_here), helps, command)
    shown = {m.group(1) for m in map(OPTION.match, text.splitlines()) if m}
    for name in sorted(n for n, (k, s, c) in table.items() if s == "petsc"):
        if name not in shown:
            fail("the table checks %s, which solve -help does not list" % name)
    docs = documented(doc)
    for name in sorted(set(table) - docs):
        fail("%s is not documented in docs/options.md" % name)
    for name in sorted(docs - set(table)):
        fail("docs/options.md documents %s, which is not an option of the tables" % name)
    if compared != len(helps):
        fail("compared %d helps with -help, the table has %d" % (compared, len(helps)))
    if failures:
        print("options_doc: FAILED (%d)" % len(failures))
        return 1
    print("options_doc: passed (%d options, %d documented, %d helps as in -help)" % (len(table), len(docs), compared))
    return 0


if __name__ == "__main__":
    sys.exit(main())
