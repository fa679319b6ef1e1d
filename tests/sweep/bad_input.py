"""sweep_bad_input: every bad sweep option is refused before any solve, in one line
"nemamorph: error: ..." naming the option, with a non-zero exit status.

Usage: bad_input.py NM_EXE
"""
import os
import sys

sys.dont_write_bytecode = True
from sweep_common import Checker, TempDir, run

EXE = sys.argv[1]

CASES = [
    (["-sweep_space", "cube"], "-sweep_space"),
    (["-sweep_space", "simplex", "-sweep_step", "0.03"], "-sweep_step"),
    (["-sweep_space", "simplex", "-sweep_step", "0"], "-sweep_step"),
    (["-sweep_step", "0.1"], "-sweep_step"),                      # not a simplex or triangle
    (["-sweep_range", "1,0"], "-sweep_range"),
    (["-sweep_range", "a,1"], "-sweep_range"),
    (["-sweep_range", "0"], "-sweep_range"),
    (["-sweep_points", "0"], "-sweep_points"),
    (["-sweep_points", "two"], "-sweep_points"),
    (["-sweep_param", "psi"], "-sweep_param"),
    (["-sweep_param", "phase"], "-sweep_param"),                  # needs -phase_mode prescribed
    (["-sweep_param", "sigma", "-sweep_range", "-1,1"], "-sweep_range"),
    (["-sweep_param", "core_radius", "-sweep_range", "0,0.5"], "-sweep_range"),
    (["-sweep_space", "ratio", "-sweep_param2", "k3", "-phase_mode", "prescribed"], "-sweep_param2"),
    (["-sweep_space", "ratio", "-sweep_param2", "phase_edge"], "-sweep_param2"),  # needs -bc_phase fixed
    (["-sweep_space", "ratio", "-phase_mode", "prescribed", "-sweep_range", "0,1.5"], "-sweep_range"),
    (["-sweep_space", "ratio", "-phase_mode", "prescribed", "-sweep_range2", "0,3"], "-sweep_range2"),
    (["-sweep_space", "ratio", "-phase_mode", "prescribed", "-k1", "0", "-k3", "0"], "-sweep_sum"),
    (["-sweep_space", "simplex", "-sweep_sum", "-1"], "-sweep_sum"),
    (["-sweep_sum", "1"], "-sweep_sum"),                          # not with a line
    (["-sweep_param2", "phase"], "-sweep_param2"),                # not with a line
    (["-sweep_segment", "-1"], "-sweep_segment"),
    (["-sweep_starts", "some"], "-sweep_starts"),
    (["-sweep_branches", "2"], "-sweep_branches"),                # only with -sweep_starts track
    (["-sweep_starts", "track", "-sweep_branches", "-1"], "-sweep_branches"),
    (["-sweep_resume", "-sweep_overwrite"], "-sweep_overwrite"),
    (["-sweep_output", "/nonexistent-dir/x.h5"], "-sweep_output"),
    (["-sweep_journal", "/nonexistent-dir/x.journal"], "-sweep_journal"),
    # -sweep_solve: an unknown mode; an analytic sweep keeps no journal, so the journal
    # options are refused (the options of the solves are ignored: docs/sweep.md)
    (["-sweep_solve", "exact"], "-sweep_solve"),
    (["-sweep_solve", "analytic", "-sweep_resume"], "-sweep_resume"),
    (["-sweep_solve", "analytic_delta0", "-sweep_journal", "x.journal"], "-sweep_journal"),
    (["-sweep_solve", "analytic", "-sweep_overwrite"], "-sweep_overwrite"),
    # the grid and the output are checked as for a numeric sweep
    (["-sweep_solve", "analytic", "-sweep_space", "simplex", "-sweep_step", "0.03"], "-sweep_step"),
    (["-sweep_solve", "analytic", "-sweep_param", "core_radius", "-sweep_range", "0,0.5"], "-sweep_range"),
    (["-sweep_solve", "analytic", "-sweep_output", "/nonexistent-dir/x.h5"], "-sweep_output"),
]


def main():
    chk = Checker("sweep_bad_input")
    with TempDir("nm_sweep_bad_") as d:
        out = os.path.join(d, "out.h5")
        for args, option in CASES:
            argv = [EXE, "sweep", "-n", "20", "-sweep_quiet"] + (["-sweep_output", out] if "-sweep_output" not in args else []) + args
            rc, so, se = run(argv)
            lines = [l for l in se.splitlines() if l.strip()]
            chk.check(rc != 0, "%s: non-zero exit (got %d)" % (" ".join(args), rc))
            chk.check(len(lines) == 1 and lines[0].startswith("nemamorph: error: ") and option in lines[0], "%s: one line naming %s: %r" % (" ".join(args), option, se.strip()[-400:]))
            chk.check(not os.path.exists(out), "%s: no output written" % " ".join(args))
    chk.finish()


if __name__ == "__main__":
    main()
