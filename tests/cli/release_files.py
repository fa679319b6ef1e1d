"""cli_release_files: the man page, CITATION.cff and CHANGELOG.md (issue 15 item 7).

Usage: release_files.py NM_EXE SOURCE_DIR BUILD_DIR

- the man page the build generated (BUILD_DIR/nemamorph.1) is a page of section 1 for
  this version, lists every option of nemamorph's own sections of `nemamorph -help`,
  and groff reads it without a warning (when groff is installed);
- `cmake --install BUILD_DIR --prefix TMP` installs it as share/man/man1/nemamorph.1;
- scripts/make_manpage.py, given a program that cannot run, still writes a page (saying
  so) and exits 0: a missing piece never breaks the build;
- CITATION.cff is YAML of CFF 1.2.0 with the version of CMakeLists.txt, and cites the
  paper -help names (its title) with four authors;
- CHANGELOG.md has dated sections, newest first;
- `nemamorph -version` prints the version of CMakeLists.txt.
"""
import os
import re
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, run

EXE, SRC, BUILD = sys.argv[1:4]
c = Checker("cli_release_files")


def cmake_version():
    m = re.search(r"project\(nemamorph VERSION ([0-9.]+)", open(os.path.join(SRC, "CMakeLists.txt")).read())
    return m.group(1) if m else None


def help_options(text):
    """nemamorph's options: those of the sections headed "nemamorph ..." of -help."""
    names, ours, prev = set(), False, ""
    for line in text.splitlines():
        if re.match(r"^-{10,}$", prev):
            ours = line.startswith("nemamorph ")
        prev = line
        m = re.match(r"^\s+(-[A-Za-z0-9_]+):? <", line)
        if ours and m:
            names.add(m.group(1))
    return names


version = cmake_version()
rc, help_out, err = run([EXE, "-help"])
c.check(rc == 0, "-help exits 0 (got %d)" % rc)
names = help_options(help_out)
c.check(len(names) > 50, "-help lists nemamorph's options (%d)" % len(names))

rc, out, err = run([EXE, "-version"])
c.check(rc == 0 and out.startswith("nemamorph %s (PETSc " % version), "-version prints nemamorph %s and PETSc's version: %r" % (version, out[:120]))

page_path = os.path.join(BUILD, "nemamorph.1")
page = open(page_path, encoding="utf-8").read() if os.path.exists(page_path) else ""
c.check(page.startswith(".TH NEMAMORPH 1 ") and ('"nemamorph %s"' % version) in page.splitlines()[0], "the man page is nemamorph(1) of version %s: %r" % (version, page[:80]))
missing = sorted(n for n in names if ("\\fB%s\\fR" % n.replace("-", "\\-")) not in page)
c.check(not missing, "the man page lists every option of -help's nemamorph sections (missing %s)" % missing[:8])
if shutil.which("groff"):
    p = subprocess.run(["groff", "-man", "-Tutf8", "-ww", "-z", page_path], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    c.check(p.returncode == 0 and not p.stderr, "groff reads the page without warnings: %r" % p.stderr[:300])

with TempDir("nm_release_") as tmp:
    prefix = os.path.join(tmp, "prefix")
    rc, out, err = run(["cmake", "--install", BUILD, "--prefix", prefix])
    c.check(rc == 0, "cmake --install exits 0 (got %d): %s" % (rc, err[-300:]))
    installed = os.path.join(prefix, "share", "man", "man1", "nemamorph.1")
    c.check(os.path.exists(installed) and open(installed, encoding="utf-8").read() == page, "cmake --install installs the page as share/man/man1/nemamorph.1")

    short = os.path.join(tmp, "short.1")
    rc, out, err = run([sys.executable, os.path.join(SRC, "scripts", "make_manpage.py"), os.path.join(tmp, "no-such-program"), version or "0", short])
    text = open(short, encoding="utf-8").read() if os.path.exists(short) else ""
    c.check(rc == 0 and text.startswith(".TH NEMAMORPH 1 ") and "could not be generated" in text, "make_manpage.py without a program that runs: exit 0 and a short page (rc %d): %r" % (rc, text[:200]))

try:
    import yaml
    cff = yaml.safe_load(open(os.path.join(SRC, "CITATION.cff"), encoding="utf-8"))
except Exception as e:  # a parse error is a failure of the file
    cff = {}
    c.check(False, "CITATION.cff parses as YAML: %s" % e)
c.check(cff.get("cff-version") == "1.2.0" and cff.get("type") == "software", "CITATION.cff: CFF 1.2.0, type software")
c.check(cff.get("version") == version, "CITATION.cff version %r is CMakeLists.txt's %r" % (cff.get("version"), version))
c.check(bool(cff.get("authors")) and bool(cff.get("title")), "CITATION.cff names the software's title and authors")
paper = cff.get("preferred-citation") or {}
title = paper.get("title", "")
c.check(paper.get("type") == "article" and title and title in help_out, "CITATION.cff cites the paper -help names (%r)" % title)
c.check(len(paper.get("authors") or []) == 4 and all(a.get("family-names") and a.get("family-names") in help_out for a in paper.get("authors") or []), "the paper's four authors, as -help names them")

log = open(os.path.join(SRC, "CHANGELOG.md"), encoding="utf-8").read()
dates = re.findall(r"^## (\d{4}-\d{2}-\d{2})\s*$", log, re.M)
c.check(len(dates) >= 3 and dates == sorted(dates, reverse=True), "CHANGELOG.md: dated sections, newest first (%s)" % dates)
for part in re.split(r"^## ", log, flags=re.M)[1:]:
    c.check(re.search(r"^- ", part, re.M) is not None, "CHANGELOG.md: section %r lists something" % part.splitlines()[0])
c.finish()
