#!/usr/bin/env python3
"""options_doc: the tables of options (printed by test_options_table), `nemamorph
COMMAND -help` and docs/options.md name the same options.

- every option of a "nemamorph ..." section of COMMAND -help is in the table under
  COMMAND, with the same kind (flag or value), and every table option of COMMAND is
  listed there; the nmanneal options are listed with -tao_type nmanneal; the PETSc
  options the table checks exist in -help;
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
    """{name: (kind, source, set of commands)}"""
    out = {}
    for line in run([exe], stderr=False).splitlines():
        parts = line.split()
        if len(parts) != 4:
            fail("test_options_table printed %r" % line)
            continue
        name, kind, source, commands = parts
        if name in out:
            fail("option %s is twice in the tables" % name)
        out[name] = (kind, source, set(commands.split(",")))
    return out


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
    table = table_options(table_exe)
    if len(table) < 60:
        fail("the tables hold only %d options" % len(table))
    for command in COMMANDS:
        listed = help_sections(run([exe, command, "-help"]))
        want = {n for n, (k, s, c) in table.items() if command in c and s in ("scene", "command")}
        for name in sorted(set(listed) - want):
            fail("%s -help lists %s, the table of options has no such option of %s" % (command, name, command))
        for name in sorted(want - set(listed)):
            fail("the table has %s for %s, but %s -help does not list it" % (name, command, command))
        for name in sorted(set(listed) & want):
            if listed[name] != (table[name][0] == "flag"):
                fail("%s: -help shows it as a %s, the table as a %s" % (name, "flag" if listed[name] else "value option", table[name][0]))
    text = run([exe, "solve", "-help", "-tao_type", "nmanneal"])
    anneal = {m.group(1) for m in map(OPTION.match, text.splitlines()) if m and m.group(1).startswith("-tao_nmanneal_")}
    want = {n for n, (k, s, c) in table.items() if s == "tao_type"}
    if anneal != want:
        fail("-tao_type nmanneal -help lists %s, the table %s" % (sorted(anneal), sorted(want)))
    shown = {m.group(1) for m in map(OPTION.match, text.splitlines()) if m}
    for name in sorted(n for n, (k, s, c) in table.items() if s == "petsc"):
        if name not in shown:
            fail("the table checks %s, which solve -help does not list" % name)
    docs = documented(doc)
    for name in sorted(set(table) - docs):
        fail("%s is not documented in docs/options.md" % name)
    for name in sorted(docs - set(table)):
        fail("docs/options.md documents %s, which is not an option of the tables" % name)
    if failures:
        print("options_doc: FAILED (%d)" % len(failures))
        return 1
    print("options_doc: passed (%d options, %d documented)" % (len(table), len(docs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
