#!/usr/bin/python3
"""Hardening of the inputs (issue 14, classes 2, 3, 4, 10, 11; docs/robustness.md,
"Hardening: inputs"). Every bad input is refused with one stderr line naming the option
(or the file, or the environment variable), before any work and without a traceback:

- class 3, integers that wrap: every integer option, given on the command line, in an
  options file or in PETSC_OPTIONS, as 2^31, 2^32 + 200, -1e20 or 9999999999999999999,
  is refused with its literal text (PETSc's reading wraps 4294967496 to 200);
- class 4, lists that truncate: each list one entry longer than its capacity, and each
  range of two values given three, is refused naming the limit; a list at its capacity
  is accepted;
- class 10, inputs that hang or crash before our checks: a FIFO as options file (on the
  command line, nested, in PETSC_OPTIONS, as ./.petscrc) is refused instead of blocking
  (each run has a time limit: a hang is a failure, never a hung suite); a file that
  includes itself through PETSC_OPTIONS or ~/.petscrc, and a missing file named there,
  give one line; -skip_petscrc skips ~/.petscrc;
- class 11, messages that mislead: threshold range errors name -threshold_range; an
  out-of-range phase is printed with all its digits; -stability_eps_tol -1 names the option; a
  huge legal -n says how much memory it needs (run under a 4 GB address-space limit);
- class 2, degenerate scenes: a core radius of 1 - 1e-12 (cells 5e-15 wide in ln r) is
  refused by solve, stability and threshold, so -strict can never pass it; a core
  radius of 0.99999 (cells 5e-8 wide, above sqrt(eps)) still runs.

Usage: test_input_hardening.py EXE [PART ...] (parts: integers lists startup_files
messages degenerate; default all). Every run gets a fresh HOME and working directory inside the test's temporary
directory, and PETSC_OPTIONS only where a case sets it.
"""
import os
import re
import resource
import signal
import subprocess
import sys

sys.dont_write_bytecode = True
from testlib import Checker, TempDir

EXE = sys.argv[1]
TIMEOUT = 30
FAST_SOLVE = ["-n", "16", "-starts", "cone", "-start_phases", "0"]


def run(argv, cwd, env=None, timeout=TIMEOUT, as_limit=None):
    """(returncode, stdout, stderr); returncode None when the run was killed at the
    time limit (its whole process group)."""
    e = {k: v for k, v in os.environ.items() if k not in ("PETSC_OPTIONS", "PETSC_OPTIONS_YAML")}
    e["HOME"] = cwd
    e.update(env or {})

    def limit():
        if as_limit:
            resource.setrlimit(resource.RLIMIT_AS, (as_limit, as_limit))

    print("+ " + " ".join("%s=%s" % kv for kv in (env or {}).items()) + " " + " ".join(argv), flush=True)
    p = subprocess.Popen(argv, cwd=cwd, env=e, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True, preexec_fn=limit)
    try:
        so, se = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return None, "", ""
    return p.returncode, so.decode("utf-8", "replace"), se.decode("utf-8", "replace")


def refused(chk, label, result, must_contain):
    """One stderr line 'nemamorph: error: ...' containing every string of must_contain,
    a non-zero exit, no PETSc traceback, within the time limit."""
    rc, so, se = result
    if not chk.check(rc is not None, "%s: finished within %d s (an input that hangs)" % (label, TIMEOUT)):
        return ""
    lines = [l for l in se.splitlines() if l.strip()]
    chk.check(rc != 0, "%s: non-zero exit (got %d; stdout %r)" % (label, rc, so[:200]))
    chk.check(len(lines) == 1 and lines[0].startswith("nemamorph: error: "), "%s: one error line (got %r)" % (label, lines[:4]))
    chk.check("PETSC ERROR" not in se, "%s: no PETSc traceback" % label)
    for s in must_contain:
        chk.check(any(s in l for l in lines[:1]), "%s: the error line names %r (got %r)" % (label, s, lines[:1]))
    return lines[0] if lines else ""


def literal(chk, label, line, value):
    """The error line shows value as given: not a wrapped number that contains it
    (-2147483648 for 2147483648) nor a prefix of a longer one."""
    chk.check(re.search(r"(?<![\d.+-])%s(?![\d.eE])" % re.escape(value), line) is not None, "%s: the error line shows %s as given (got %r)" % (label, value, line))


def accepted(chk, label, result):
    rc, so, se = result
    chk.check(rc == 0, "%s: accepted, exit 0 (got %s: %r)" % (label, rc, se.strip().splitlines()[:3]))


def integers(chk, d):
    """Class 3: every integer option, from every source, never wraps."""
    values = ["2147483648", "4294967496", "-1e20", "9999999999999999999"]
    # (command, option, the other options of the run: quick on today's code, where the
    # value wraps and the run goes ahead)
    cases = [
        ("solve", "-n", ["-starts", "cone", "-start_phases", "0"]),
        ("solve", "-stability_nev", FAST_SOLVE),
        ("solve", "-grid_sequence", FAST_SOLVE),
        ("solve", "-tao_max_it", FAST_SOLVE),
        ("solve", "-tao_nmanneal_seed", FAST_SOLVE),
        ("solve", "-polish_tao_max_it", FAST_SOLVE),
        ("stability", "-stability_nev", ["-n", "16"]),
        ("sweep", "-sweep_points", ["-n", "16", "-sweep_solve", "analytic", "-sweep_output", "s.h5", "-sweep_quiet"]),
        ("sweep", "-sweep_segment", ["-n", "16", "-sweep_solve", "analytic", "-sweep_points", "3", "-sweep_output", "s.h5", "-sweep_quiet"]),
    ]
    for v in values:
        for cmd, opt, rest in cases:
            label = "%s %s %s" % (cmd, opt, v)
            literal(chk, label + " (argv)", refused(chk, label + " (argv)", run([EXE, cmd] + rest + [opt, v], d), [opt, v]), v)
        # the same through an options file and through PETSC_OPTIONS
        for cmd, opt, rest in cases[:1] + cases[7:8]:
            label = "%s %s %s" % (cmd, opt, v)
            path = os.path.join(d, "int.opts")
            with open(path, "w") as f:
                f.write("%s %s\n" % (opt, v))
            literal(chk, label + " (options file)", refused(chk, label + " (options file)", run([EXE, cmd] + rest + ["-options_file", path], d), [opt, v]), v)
            literal(chk, label + " (PETSC_OPTIONS)", refused(chk, label + " (PETSC_OPTIONS)", run([EXE, cmd] + rest, d, env={"PETSC_OPTIONS": "%s %s" % (opt, v)}), [opt, v]), v)
        # the count of a threshold scan (parsed from the option's text)
        refused(chk, "threshold_scan count %s" % v, run([EXE, "threshold", "-n", "16", "-threshold_scan", "k1:0:1:" + v], d), ["-threshold_scan", v])
    # a value in range but over the limit prints the literal value, not a wrapped one
    refused(chk, "-n 4294967297", run([EXE, "solve", "-n", "4294967297"], d), ["-n", "4294967297"])


def lists(chk, d):
    """Class 4: one entry over capacity is refused naming the limit; ranges take two."""

    def many(x, k):
        return ",".join([x] * k)

    refused(chk, "-starts x17", run([EXE, "solve"] + FAST_SOLVE + ["-starts", many("cone", 17)], d), ["-starts", "16"])
    refused(chk, "-start_phases x17", run([EXE, "solve"] + FAST_SOLVE + ["-start_phases", many("0.5", 17)], d), ["-start_phases", "16"])
    refused(chk, "-threshold_core_radii x33", run([EXE, "threshold", "-n", "16", "-threshold_core_radii", many("0.01", 33)], d), ["-threshold_core_radii", "32"])
    refused(chk, "-threshold_range 3 values", run([EXE, "threshold", "-n", "16", "-threshold_range", "0,1,2"], d), ["-threshold_range", "2"])
    sweep = [EXE, "sweep", "-n", "16", "-sweep_solve", "analytic", "-sweep_points", "2", "-sweep_output", "l.h5", "-sweep_quiet"]
    refused(chk, "-sweep_range 3 values", run(sweep + ["-sweep_range", "0,0.5,1"], d), ["-sweep_range", "2"])
    refused(chk, "-sweep_range2 3 values", run(sweep + ["-sweep_space", "ratio", "-sweep_param2", "k2", "-sweep_points2", "2", "-sweep_range2", "0,0.5,1"], d), ["-sweep_range2", "2"])
    # at capacity: accepted
    accepted(chk, "-starts x16", run([EXE, "solve"] + FAST_SOLVE + ["-starts", many("cone", 16)], d))
    accepted(chk, "-start_phases x16", run([EXE, "solve"] + FAST_SOLVE + ["-start_phases", many("0.5", 16)], d))


def startup_files(chk, d):
    """Class 10: what PETSc reads before our checks can run."""
    fifo = os.path.join(d, "fifo.opts")
    os.mkfifo(fifo)
    nest = os.path.join(d, "nest.opts")
    with open(nest, "w") as f:
        f.write("-options_file %s\n" % fifo)
    selfinc = os.path.join(d, "self.opts")
    with open(selfinc, "w") as f:
        f.write("-options_file %s\n" % selfinc)
    missing = os.path.join(d, "missing.opts")
    solve = [EXE, "solve"] + FAST_SOLVE
    refused(chk, "-options_file FIFO", run(solve + ["-options_file", fifo], d), ["-options_file", "FIFO"])
    refused(chk, "-options_file nesting a FIFO", run(solve + ["-options_file", nest], d), ["-options_file", "FIFO"])
    refused(chk, "PETSC_OPTIONS -options_file FIFO", run(solve, d, env={"PETSC_OPTIONS": "-options_file " + fifo}), ["PETSC_OPTIONS", "FIFO"])
    refused(chk, "PETSC_OPTIONS self-including file", run(solve, d, env={"PETSC_OPTIONS": "-options_file " + selfinc}), ["PETSC_OPTIONS", "nested deeper"])
    refused(chk, "PETSC_OPTIONS missing file", run(solve, d, env={"PETSC_OPTIONS": "-options_file " + missing}), ["PETSC_OPTIONS", missing])
    # ~/.petscrc (HOME is a directory of its own) and ./.petscrc
    home = os.path.join(d, "home")
    os.mkdir(home)
    rc = os.path.join(home, ".petscrc")
    with open(rc, "w") as f:
        f.write("-options_file %s\n" % missing)
    refused(chk, "~/.petscrc naming a missing file", run(solve, d, env={"HOME": home}), [".petscrc", missing])
    accepted(chk, "~/.petscrc skipped with -skip_petscrc", run(solve + ["-skip_petscrc"], d, env={"HOME": home}))
    with open(rc, "w") as f:
        f.write("-options_file %s\n" % rc)
    refused(chk, "~/.petscrc including itself", run(solve, d, env={"HOME": home}), [".petscrc", "nested deeper"])
    os.remove(rc)
    cwd = os.path.join(d, "cwd")
    os.mkdir(cwd)
    os.mkfifo(os.path.join(cwd, ".petscrc"))
    refused(chk, "./.petscrc a FIFO", run(solve, cwd, env={"HOME": home}), [".petscrc", "FIFO"])


def messages(chk, d):
    """Class 11: each message names what was given and shows why it is wrong."""
    refused(chk, "threshold k1 range -1,1", run([EXE, "threshold", "-n", "16", "-threshold_param", "k1", "-threshold_range", "-1,1"], d), ["-threshold_range"])
    refused(chk, "threshold core_radius range 0.5,1", run([EXE, "threshold", "-n", "16", "-threshold_param", "core_radius", "-threshold_range", "0.5,1"], d), ["-threshold_range"])
    refused(chk, "threshold kB range -1,1", run([EXE, "threshold", "-n", "16", "-threshold_param", "kB", "-threshold_range", "-1,1"], d), ["-threshold_range"])
    above = "1.5707963267948968"  # the double after pi/2 = 1.5707963267948966
    refused(chk, "-phase just above pi/2", run([EXE, "solve", "-n", "16", "-phase_mode", "prescribed", "-phase", above], d), ["-phase", above])
    refused(chk, "-start_phases just above pi/2", run([EXE, "solve"] + FAST_SOLVE[:2] + ["-start_phases", above], d), ["-start_phases", above])
    refused(chk, "-phase_edge just above pi/2", run([EXE, "solve", "-n", "16", "-bc_phase", "fixed", "-phase_edge", above], d), ["-phase_edge", above])
    refused(chk, "-stability_eps_tol -1", run([EXE, "stability", "-n", "16", "-stability_eps_tol", "-1"], d), ["-stability_eps_tol"])
    refused(chk, "-stability_eps_tol 0", run([EXE, "stability", "-n", "16", "-stability_eps_tol", "0"], d), ["-stability_eps_tol"])
    # the largest legal -n under a 4 GB address-space limit: at least 90 GB
    result = run([EXE, "solve", "-n", "100000000"], d, as_limit=4 << 30, timeout=60)
    if "Sanitizer" in result[2]:
        print("skip: -n 100000000 under RLIMIT_AS (a sanitizer build cannot run with it)")
    else:
        refused(chk, "-n 100000000 (4 GB limit)", result, ["-n 100000000", "GB"])


def degenerate(chk, d):
    """Class 2: a core radius of 1 - 1e-12 is refused (and so never passes -strict)."""
    for cmd in ("solve", "stability", "threshold"):
        for strict in ([], ["-strict"]):
            label = "%s -core_radius 1-1e-12 %s" % (cmd, " ".join(strict))
            refused(chk, label, run([EXE, cmd, "-core_radius", "0.999999999999", "-summary_format", "json"] + strict, d, timeout=60), ["-core_radius", "-n"])
    refused(chk, "solve -core_radius 1-1e-7 (cells 5e-10 wide)", run([EXE, "solve", "-core_radius", "0.9999999"] + FAST_SOLVE[2:], d), ["-core_radius"])
    accepted(chk, "solve -core_radius 0.99999 (cells 5e-8 wide)", run([EXE, "solve", "-core_radius", "0.99999", "-n", "200", "-starts", "cone", "-start_phases", "0"], d, timeout=60))


def main():
    chk = Checker("input_hardening")
    with TempDir("nm_inputs_") as d:
        parts = (integers, lists, startup_files, messages, degenerate)
        chosen = sys.argv[2:] or [p.__name__ for p in parts]
        for part in (p for p in parts if p.__name__ in chosen):
            sub = os.path.join(d, part.__name__)
            os.mkdir(sub)
            part(chk, sub)
    chk.finish()


if __name__ == "__main__":
    main()
