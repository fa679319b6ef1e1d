"""cli_bad_input: every invalid input is a user error.

Each case must: exit non-zero (not by a signal), print nothing on stdout, print
exactly one line on stderr that names the offending option (no PETSc traceback),
and leave no file behind: neither the -output file nor a "*.tmp-*" file, nor anything
else, in a fresh output directory.

Usage: bad_input.py NM_EXE [MPIEXEC]
With MPIEXEC, a few cases are repeated on 2 ranks; there mpiexec adds its own
banner, so only the lines of the program (nemamorph/PETSc) are counted.
"""
import os
import re
import sys
from concurrent.futures import ThreadPoolExecutor

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, mpi_argv, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else None

# A quick scene: should a bad input slip through, the run still ends fast.
BASE = ["-n", "100", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"]


def names(line, token):
    """True when `token` (an option like -k, or a word) appears as a whole word:
    -k must not match inside -k1 or -kB, -phase not inside -phase_edge."""
    return re.search(r"(?<![\w-])" + re.escape(token) + r"(?![\w])", line) is not None


def files_in(d):
    out = []
    for root, dirs, files in os.walk(d):
        out += [os.path.relpath(os.path.join(root, f), d) for f in files]
        out += [os.path.relpath(os.path.join(root, x), d) + "/" for x in dirs]
    return sorted(out)


def run_case(chk, label, before, after, needles, output=None, prepare=None, launcher=None):
    """before: arguments before BASE (a command name); after: the bad options, last so
    that they override BASE; needles: tokens the one stderr line must name."""
    with TempDir("nm_bad_") as d:
        out = output(d) if output else os.path.join(d, "out.h5")
        keep = prepare(d) if prepare else {}
        argv = (launcher or [EXE]) + before + BASE + ["-output", out] + after
        rc, so, se = run(argv)
        tag = "[%s] " % label
        chk.check(rc > 0, tag + "exit status must be a non-zero code (not a signal), got %d" % rc)
        chk.check(so == "", tag + "stdout must be empty, got %r" % so[:300])
        lines = se.splitlines()
        if launcher:
            # mpiexec's own banner ("----", "Primary job terminated ...") is not ours
            lines = [l for l in lines if l.startswith("nemamorph") or "PETSC ERROR" in l]
        ok = chk.check(len(lines) == 1, tag + "stderr must be exactly one line, got %d: %r" % (len(lines), se[:600]))
        if ok:
            for tok in needles:
                chk.check(names(lines[0], tok), tag + "the error line must name %s: %r" % (tok, lines[0]))
            chk.check("PETSC ERROR" not in lines[0], tag + "a user error is not a PETSc traceback: %r" % lines[0])
        # nothing may be left in the output directory except what the case put there
        left = [f for f in files_in(d) if f not in keep]
        chk.check(not left, tag + "files left in the output directory: %s" % left)
        for f, content in keep.items():
            p = os.path.join(d, f)
            if content is None:
                continue
            same = os.path.isfile(p) and open(p, "rb").read() == content
            chk.check(same, tag + "pre-existing %s must be left untouched" % f)
        if not os.path.dirname(out).startswith(d):
            chk.check(not os.path.exists(out), tag + "%s must not exist" % out)
            chk.check(not os.path.exists(os.path.dirname(out)), tag + "%s must not have been created" % os.path.dirname(out))


def main():
    chk = Checker("cli_bad_input")
    jobs = []

    def one_case(*args, **kwargs):
        jobs.append((args, kwargs))

    with TempDir("nm_opts_") as od:
        bad_opts = os.path.join(od, "bad.opts")
        with open(bad_opts, "w") as fp:
            fp.write("-kB -1\n")

        # (label, before, after, needles)
        cases = [
            ("kB negative", [], ["-kB", "-1"], ["-kB"]),
            ("k1 nan", [], ["-k1", "nan"], ["-k1"]),
            ("sigma inf", [], ["-sigma", "inf"], ["-sigma"]),
            ("k3 overflow", [], ["-k3", "1e400"], ["-k3"]),
            ("k negative", [], ["-k", "-1"], ["-k"]),
            ("core_radius 0", [], ["-core_radius", "0"], ["-core_radius"]),
            ("core_radius 1.5", [], ["-core_radius", "1.5"], ["-core_radius"]),
            ("core_radius 1", [], ["-core_radius", "1"], ["-core_radius"]),
            ("n 2", [], ["-n", "2"], ["-n"]),
            ("n not an integer", [], ["-n", "abc"], ["-n"]),
            ("kB not a number", [], ["-kB", "1x"], ["-kB"]),
            ("bc_slope bogus", [], ["-bc_slope", "bogus"], ["-bc_slope"]),
            ("grid bogus", [], ["-grid", "bogus"], ["-grid"]),
            ("phase_mode bogus", [], ["-phase_mode", "bogus"], ["-phase_mode"]),
            ("summary_format xml", [], ["-summary_format", "xml"], ["-summary_format"]),
            ("slope without clamped", [], ["-slope", "1"], ["-slope"]),
            ("slope too steep", [], ["-bc_slope", "clamped", "-slope", "1e6"], ["-slope"]),
            ("slope nan", [], ["-bc_slope", "clamped", "-slope", "nan"], ["-slope"]),
            ("phase out of range", [], ["-phase_mode", "prescribed", "-phase", "3"], ["-phase"]),
            ("phase without prescribed", [], ["-phase", "0.5"], ["-phase"]),
            ("k with k1", [], ["-k", "1", "-k1", "0.2"], ["-k", "-k1"]),
            ("phase_edge without fixed", [], ["-phase_edge", "0.3"], ["-phase_edge"]),
            ("phase_edge out of range", [], ["-bc_phase", "fixed", "-phase_edge", "2"], ["-phase_edge"]),
            ("bc_phase fixed with prescribed", [], ["-phase_mode", "prescribed", "-phase", "0.3", "-bc_phase", "fixed"], ["-bc_phase"]),
            ("gauge_margin 0", [], ["-gauge_margin", "0"], ["-gauge_margin"]),
            ("gauge_margin 1", [], ["-gauge_margin", "1"], ["-gauge_margin"]),
            ("starts bogus", [], ["-starts", "bogus"], ["-starts"]),
            ("start_phases out of range", [], ["-start_phases", "2"], ["-start_phases"]),
            ("start_amplitude 0", [], ["-start_amplitude", "0"], ["-start_amplitude"]),
            ("da_grid_x overrides -n", [], ["-da_grid_x", "50"], ["-da_grid_x"]),
            ("da_refine overrides -n", [], ["-da_refine", "1"], ["-da_refine"]),
            ("options_file missing", [], ["-options_file", "/nonexistent/x.opts"], ["-options_file"]),
            ("options_file is a directory", [], ["-options_file", od], ["-options_file"]),
            ("options_file with a bad value", [], ["-options_file", bad_opts], ["-kB"]),
            ("json summary, bad value", [], ["-summary_format", "json", "-kB", "-1"], ["-kB"]),
            ("unknown command", ["bogus_cmd"], [], ["bogus_cmd"]),
        ]
        for label, before, after, needles in cases:
            one_case(chk, label, before, after, needles)

        # -output that cannot be written: a missing directory (as given, and inside the
        # scratch directory so that nothing created there goes unnoticed), and a path
        # that is an existing directory
        one_case(chk, "output in /nonexistent_dir", [], [], ["-output"], output=lambda d: "/nonexistent_dir/out.h5")
        one_case(chk, "output in a missing directory", [], [], ["-output"], output=lambda d: os.path.join(d, "missing", "out.h5"))

        def mkdir_sub(d):
            os.mkdir(os.path.join(d, "sub"))
            return {"sub/": None}

        one_case(chk, "output is a directory", [], [], ["-output"], output=lambda d: os.path.join(d, "sub"), prepare=mkdir_sub)

        # a failing run must not touch an existing output file
        sentinel = b"not an HDF5 file: must survive a failed run\n"

        def existing(d):
            with open(os.path.join(d, "out.h5"), "wb") as fp:
                fp.write(sentinel)
            return {"out.h5": sentinel}

        one_case(chk, "existing output kept", [], ["-kB", "-1"], ["-kB"], prepare=existing)

        if MPIEXEC:
            launcher = mpi_argv(MPIEXEC, 2, EXE)
            one_case(chk, "2 ranks: kB negative", [], ["-kB", "-1"], ["-kB"], launcher=launcher)
            one_case(chk, "2 ranks: core_radius 0", [], ["-summary_format", "json", "-core_radius", "0"], ["-core_radius"], launcher=launcher)
            one_case(chk, "2 ranks: output in a missing directory", [], [], ["-output"], output=lambda d: os.path.join(d, "missing", "out.h5"), launcher=launcher)

        # each case has its own directory: run three at a time (most of a run is
        # MPI and PETSc start-up latency, not CPU)
        with ThreadPoolExecutor(max_workers=3) as pool:
            for fut in [pool.submit(run_case, *a, **k) for a, k in jobs]:
                fut.result()
    chk.finish()


if __name__ == "__main__":
    main()
