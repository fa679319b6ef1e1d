"""cli_unused_options: an option set and never used is reported on stderr with the
closest known name; stdout's JSON stays valid; -strict makes it an error.

Usage: unused_options.py NM_EXE [MPIEXEC]

Each misspelling of issue 15 (-k_1 0.5, -tao_monitr, -tao_typo 3) must
 - exit 0 with a line "did you mean -k1?" (-tao_monitor?, -tao_type?) on stderr,
 - leave stdout one JSON object, the same answer as the run without it (the option
   was ignored, so energy and iterations are those of the clean run),
 - with -strict exit non-zero with one error line naming -strict; -k_1 is known to be
   unused before any work (not an option of solve, not PETSc's), so nothing is printed
   on stdout; the two -tao_* only PETSc's objects could have read, so the run ends
   first and its summary is printed.
An option of another command (-sweep_points for solve) is reported naming the command
it belongs to. The lines known before the work are printed at the end of a run that
succeeds: a run that fails prints only its one error line. A correct run of every command prints no such line; options PETSc reads
only when it finalizes (-options_left, -log_view) are not reported; PETSc's own
-options_left still lists the unused ones (on stdout, PETSc's behaviour). With MPI the
report is printed once.
"""
import json
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, mpi_argv, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else None
SCENE = ["-n", "40", "-starts", "flat,cone", "-start_phases", "0"]
UNUSED_MARKS = ("never used", "not used", "did you mean")
c = Checker("cli_unused_options")


def reported(err):
    return [l for l in err.splitlines() if any(m in l for m in UNUSED_MARKS)]


def parse_json(out, what):
    try:
        return json.loads(out)
    except ValueError as e:
        c.check(False, "%s: stdout is not one JSON object (%s): %r" % (what, e, out[:300]))
        return None


with TempDir("nm_unused_") as tmp:
    rc, out, err = run([EXE, "solve"] + SCENE + ["-summary_format", "json"], cwd=tmp)
    c.check(rc == 0, "clean solve exits 0 (got %d): %s" % (rc, err[-500:]))
    c.check(not reported(err), "clean solve reports nothing: %r" % reported(err))
    clean = parse_json(out, "clean solve") or {}

    for opt, value, near, before in (("-k_1", "0.5", "-k1", True), ("-tao_monitr", None, "-tao_monitor", False), ("-tao_typo", "3", "-tao_type", False)):
        extra = [opt] + ([value] if value else [])
        what = "solve " + " ".join(extra)
        rc, out, err = run([EXE, "solve"] + SCENE + ["-summary_format", "json"] + extra, cwd=tmp)
        c.check(rc == 0, "%s exits 0 (got %d): %s" % (what, rc, err[-500:]))
        lines = reported(err)
        c.check(len(lines) == 1 and opt in lines[0], "%s: one line on stderr naming %s: %r" % (what, opt, lines))
        c.check(any(("did you mean %s?" % near) in l for l in lines), "%s: suggests %s: %r" % (what, near, lines))
        js = parse_json(out, what)
        if js is not None and clean:
            c.check(js.get("energy") == clean.get("energy") and js.get("iterations") == clean.get("iterations"),
                    "%s: the same answer as the clean run (energy %r vs %r)" % (what, js.get("energy"), clean.get("energy")))
        rc, out, err = run([EXE, "solve"] + SCENE + ["-summary_format", "json", "-strict"] + extra, cwd=tmp)
        c.check(rc != 0, "%s -strict fails (got %d)" % (what, rc))
        errors = [l for l in err.splitlines() if l.startswith("nemamorph: error:")]
        c.check(len(errors) == 1 and "-strict" in errors[0] and opt in errors[0], "%s -strict: one error line naming -strict and %s: %r" % (what, opt, errors))
        c.check("PETSC ERROR" not in err, "%s -strict: no traceback" % what)
        if before:
            c.check(out == "", "%s -strict: fails before any work (stdout empty): %r" % (what, out[:200]))
        else:
            c.check(parse_json(out, what + " -strict") is not None, "%s -strict: the summary printed before the error" % what)

    # an option of an object that the type the user chose creates (bnls's KSP, prefix
    # tao_bnk_): the suggestion needs the used -tao_type's value (PetscOptionsUsed takes the
    # name without its dash)
    rc, out, err = run([EXE, "solve"] + SCENE + ["-summary_format", "json", "-tao_type", "bnls", "-tao_bnk_ksp_rtoll", "1e-5"], cwd=tmp)
    lines = reported(err)
    c.check(rc == 0 and len(lines) == 1 and "did you mean -tao_bnk_ksp_rtol?" in lines[0], "solve -tao_type bnls -tao_bnk_ksp_rtoll: suggests -tao_bnk_ksp_rtol: %r" % lines)

    # an option of another command: named, and with -strict an error before any work
    rc, out, err = run([EXE, "solve"] + SCENE + ["-summary_format", "json", "-sweep_points", "3"], cwd=tmp)
    lines = reported(err)
    c.check(rc == 0 and len(lines) == 1 and "-sweep_points" in lines[0] and "sweep" in lines[0].split("-sweep_points", 1)[1], "solve -sweep_points: one line naming the sweep command: %r" % lines)
    rc, out, err = run([EXE, "solve"] + SCENE + ["-strict", "-sweep_points", "3"], cwd=tmp)
    c.check(rc != 0 and out == "", "solve -strict -sweep_points fails before any work (rc %d, stdout %r)" % (rc, out[:200]))

    # a run that fails prints its one error line, not the unused options
    rc, out, err = run([EXE, "solve"] + SCENE + ["-k_1", "0.5", "-sweep_points", "3", "-kB", "-5"], cwd=tmp)
    c.check(rc != 0 and len(err.strip().splitlines()) == 1 and err.startswith("nemamorph: error:") and "-kB" in err, "a bad -kB with unused options: exactly its one error line (rc %d): %r" % (rc, err))

    # correct runs of the other commands, and PETSc's finalize-time options: nothing reported
    for argv in (["stability", "-n", "40"], ["analytic", "-analytic_table"], ["threshold", "-n", "40", "-threshold_param", "k1", "-threshold_range", "0,1"],
                 ["sweep", "-n", "40", "-sweep_param", "k1", "-sweep_points", "2", "-sweep_output", "s.h5", "-sweep_quiet"],
                 ["solve"] + SCENE + ["-log_view", "-options_view", "-malloc_dump"], ["solve"] + SCENE + ["-tao_type", "bnls", "-tao_max_it", "50"], ["solve"] + SCENE + ["-kb", "0.2", "-K1", "0.4"]):
        rc, out, err = run([EXE] + argv, cwd=tmp)
        c.check(rc == 0, "%s exits 0 (got %d): %s" % (" ".join(argv), rc, err[-500:]))
        c.check(not reported(err), "%s reports nothing: %r" % (" ".join(argv), reported(err)))

    # a valid PETSc option that this command's objects do not read: reported, no suggestion of another name
    rc, out, err = run([EXE, "analytic", "-tao_monitor"], cwd=tmp)
    lines = reported(err)
    c.check(rc == 0 and len(lines) == 1 and "-tao_monitor" in lines[0] and "did you mean" not in lines[0], "analytic -tao_monitor: reported as not read, no other name: %r" % lines)

    # PETSc's -options_left still lists them (on stdout, as PETSc does)
    rc, out, err = run([EXE, "solve"] + SCENE + ["-options_left", "-k_1", "0.5", "-tao_typo", "3"], cwd=tmp)
    c.check(rc == 0, "-options_left run exits 0 (got %d)" % rc)
    for name in ("-k_1", "-tao_typo"):
        c.check(("Option left: name:%s " % name) in out, "-options_left still lists %s: %r" % (name, out[-400:]))
    c.check(len(reported(err)) == 2, "-options_left: our two lines on stderr: %r" % reported(err))

    # -help with a misspelling: help only, no report
    rc, out, err = run([EXE, "solve", "-help", "-tao_typo", "3"], cwd=tmp)
    c.check(rc == 0 and not reported(err), "-help reports nothing (rc %d): %r" % (rc, reported(err)))

    if MPIEXEC:
        rc, out, err = run(mpi_argv(MPIEXEC, 2, EXE) + ["solve"] + SCENE + ["-summary_format", "json", "-tao_typo", "3", "-k_1", "1"], cwd=tmp)
        c.check(rc == 0, "2 ranks: exits 0 (got %d): %s" % (rc, err[-500:]))
        lines = reported(err)
        c.check(len(lines) == 2, "2 ranks: each option reported once: %r" % lines)
        c.check(parse_json(out, "2 ranks") is not None, "2 ranks: stdout one JSON object")
c.finish()
