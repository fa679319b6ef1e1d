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
  one of its tables), and every option documented there is in the table;
- the default column of docs/options.md is the default COMMAND -help shows for each
  of its options, for every command that lists it (numbers compared as numbers, 1/3 as
  a fraction, true/false in any case; "as `-tao_*`" is the default of the -tao_
  option); not compared: a default documented as "(unset)" or "(none...)" (the option
  has no value until given) and the defaults computed from other options (COMPUTED).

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
SHOWN_DEFAULT = re.compile(r"^\s+(-[A-Za-z0-9_]+):? <([^>]*)>")
# defaults that depend on other options; docs/options.md says how, -help shows no number
# or the value for the default scene
COMPUTED = {"-sweep_journal", "-sweep_sum", "-sweep_param2", "-threshold_core_radii"}


def shown_defaults(text):
    """{option: the default -help shows} ("<now X : formerly Y>" or "<X : Y>": Y)."""
    found = {}
    for line in text.splitlines():
        m = SHOWN_DEFAULT.match(line)
        if m:
            found.setdefault(m.group(1), m.group(2).split(" : ")[-1].replace("formerly ", "", 1).strip())
    return found


def as_value(text):
    """A default as a comparable value: a float, a bool, or the text."""
    text = text.strip()
    m = re.match(r"^(-?[0-9.]+)/([0-9.]+)( each)?$", text)
    if m:
        return float(m.group(1)) / float(m.group(2))
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    try:
        return float(text)
    except ValueError:
        return text


def same_default(doc, shown):
    a, b = as_value(doc), as_value(shown)
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= 1e-5 * max(abs(a), abs(b))  # -help prints 6 digits
    return a == b


def documented_defaults(path):
    """[(option, default column)] of the rows of docs/options.md with three or more columns."""
    rows = []
    for line in open(path, encoding="utf-8"):
        cols = line.split("|")
        if not line.startswith("| `-") or len(cols) < 5:
            continue
        for name in re.findall(r"`(-[A-Za-z0-9_]+)[^`]*`", cols[1]):
            rows.append((name, cols[2].strip()))
    return rows


def check_defaults(doc, helps_by_command):
    """The default column of docs/options.md against -help; returns how many it compared."""
    rows = documented_defaults(doc)
    docs = dict(rows)
    compared = 0
    for name, default in rows:
        if name in COMPUTED or default.startswith("("):
            continue
        if default == "as `-tao_*`":
            default = docs.get(name.replace("-polish_tao_", "-tao_", 1), default)
        for command, shown in sorted(helps_by_command.items()):
            if name not in shown:
                continue
            if not same_default(default, shown[name]):
                fail("docs/options.md gives %s the default %r, %s -help shows %r" % (name, default, command, shown[name]))
            compared += 1
    return compared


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
    compared, shown_by_command = 0, {}
    if len(table) < 60:
        fail("the tables hold only %d options" % len(table))
    for command in COMMANDS:
        text = run([exe, command, "-help"])
        shown_by_command[command] = shown_defaults(text)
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
    shown_by_command["solve -tao_type nmanneal"] = {n: v for n, v in shown_defaults(text).items() if n.startswith("-tao_nmanneal_")}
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
    defaults = check_defaults(doc, shown_by_command)
    if defaults < 80:
        fail("compared only %d documented defaults with -help" % defaults)
    if failures:
        print("options_doc: FAILED (%d)" % len(failures))
        return 1
    print("options_doc: passed (%d options, %d documented, %d helps and %d defaults as in -help)" % (len(table), len(docs), compared, defaults))
    return 0


if __name__ == "__main__":
    sys.exit(main())
