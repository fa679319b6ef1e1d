"""cli_help_defaults: `nemamorph -help` shows nemamorph's options without PETSc's empty
manual-page field "()" and with their real defaults, also for list-valued and computed
ones (PETSc alone prints `-starts <flat>`, `-sweep_sum <nan.>`).

Usage: help_defaults.py NM_EXE

- no line of one of nemamorph's options (those in its "nemamorph ..." sections) ends
  with "()"; PETSc's own lines keep their field (-tao_type names TaoSetType);
- -starts, -start_phases, -threshold_range, -sweep_range, -sweep_range2 show the whole
  default list documented in docs/options.md; -sweep_sum and -threshold_core_radii
  show no number (their default is computed from the scene);
- each shown list is the default the code takes: a solve (n = 40) with the shown
  -starts and -start_phases gives the same JSON as one without them, a line sweep with
  the shown -sweep_range the same points as one without, a threshold search with the
  shown -threshold_range the same critical value;
- a value given on the command line is shown as PETSc shows it (its first entry), not
  replaced by the default.
"""
import json
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, run

EXE = sys.argv[1]
c = Checker("cli_help_defaults")
EXPECTED = {"-starts": "flat,cone,dome,pointy,inverted", "-start_phases": "0,0.8,1.5", "-threshold_range": "0,1", "-sweep_range": "0,1", "-sweep_range2": "0,pi/2"}
COMPUTED = ("-sweep_sum", "-threshold_core_radii")


def sections(text):
    """[(section title, line)] of every line of -help."""
    out, title, prev = [], "", ""
    for line in text.splitlines():
        if re.match(r"^-{10,}$", prev):
            title = line
        prev = line
        out.append((title, line))
    return out


def untimed(j):
    """j without its wall-clock times (keys ending in _time or time)."""
    if isinstance(j, dict):
        return {k: untimed(v) for k, v in j.items() if not k.endswith("time")}
    if isinstance(j, list):
        return [untimed(v) for v in j]
    return j


def shown_default(text, name):
    m = re.search(r"^\s+%s:? <([^>]*)>" % re.escape(name), text, re.M)
    return m.group(1) if m else None


with TempDir("nm_helpdef_") as tmp:
    rc, out, err = run([EXE, "-help"], cwd=tmp)
    c.check(rc == 0, "-help exits 0 (got %d)" % rc)
    ours = [l for t, l in sections(out) if t.startswith("nemamorph ") and re.match(r"^\s+-[A-Za-z]", l)]
    c.check(len(ours) > 50, "-help lists nemamorph's options (%d lines)" % len(ours))
    empty = [l for l in ours if l.rstrip().endswith("()")]
    c.check(not empty, "no line of nemamorph's options ends with an empty (): %r" % empty[:3])
    c.check(re.search(r"^\s+-tao_type <.*\(TaoSetType\)$", out, re.M) is not None, "PETSc's own lines keep their manual page (-tao_type ... (TaoSetType))")
    for name, want in EXPECTED.items():
        got = shown_default(out, name)
        c.check(got == want, "%s shows <%s> (got <%s>)" % (name, want, got))
    for name in COMPUTED:
        got = shown_default(out, name) or ""
        c.check(got and not re.search(r"\d|nan", got), "%s shows no number for its computed default (got <%s>)" % (name, got))

    # a given value is PETSc's to show
    rc, out, err = run([EXE, "solve", "-help", "-starts", "cone,dome"], cwd=tmp)
    got = shown_default(out, "-starts")
    c.check(got is not None and got != EXPECTED["-starts"] and got.startswith("cone"), "-starts cone,dome given: -help shows the given value (got <%s>)" % got)

    # the shown defaults are the code's
    base = [EXE, "solve", "-n", "40", "-summary_format", "json"]
    rc1, o1, e1 = run(base, cwd=tmp)
    rc2, o2, e2 = run(base + ["-starts", EXPECTED["-starts"], "-start_phases", EXPECTED["-start_phases"]], cwd=tmp)
    if c.check(rc1 == 0 and rc2 == 0, "both solves exit 0 (%d, %d): %s %s" % (rc1, rc2, e1[-300:], e2[-300:])):
        j1, j2 = untimed(json.loads(o1)), untimed(json.loads(o2))
        c.check(j1 == j2, "solve with the shown -starts and -start_phases gives the same summary (energy %r vs %r, %d vs %d minima)" % (j1.get("energy"), j2.get("energy"), len(j1.get("minima", [])), len(j2.get("minima", []))))
    sw = [EXE, "sweep", "-n", "40", "-sweep_param", "k1", "-sweep_points", "2", "-sweep_quiet", "-summary_format", "json", "-sweep_solve", "analytic"]
    rc1, o1, e1 = run(sw + ["-sweep_output", "a.h5"], cwd=tmp)
    rc2, o2, e2 = run(sw + ["-sweep_output", "b.h5", "-sweep_range", EXPECTED["-sweep_range"]], cwd=tmp)
    if c.check(rc1 == 0 and rc2 == 0, "both sweeps exit 0 (%d, %d): %s %s" % (rc1, rc2, e1[-300:], e2[-300:])):
        j1, j2 = json.loads(o1), json.loads(o2)
        j1, j2 = untimed(j1), untimed(j2)
        for j in (j1, j2):
            j.pop("output", None)
        c.check(j1 == j2 and j1.get("description"), "sweep with the shown -sweep_range: the same grid and values (%r vs %r)" % (j1.get("description"), j2.get("description")))
    th = [EXE, "threshold", "-n", "40", "-threshold_param", "k1", "-summary_format", "json"]
    rc1, o1, e1 = run(th, cwd=tmp)
    rc2, o2, e2 = run(th + ["-threshold_range", EXPECTED["-threshold_range"]], cwd=tmp)
    if c.check(rc1 == 0 and rc2 == 0, "both threshold searches exit 0 (%d, %d): %s %s" % (rc1, rc2, e1[-300:], e2[-300:])):
        c.check(untimed(json.loads(o1)) == untimed(json.loads(o2)), "threshold with the shown -threshold_range: the same report")
c.finish()
