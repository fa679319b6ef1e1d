"""cli_eps_prefix: the eigen-solver's options carry a prefix of their own (issue 15,
item 4; docs/stability.md, "The eigen-solver"): -stability_eps_* / -stability_st_* for
stability, -solve_saddle_eps_* for the saddle check of solve (and sweep),
-threshold_eps_* for threshold.

- -help lists them under their prefix;
- a bad one is one stderr line "nemamorph: error: Option -<prefix>...", exit 1, no
  traceback, nothing on stdout (for solve: before any start);
- -<prefix>eps_nev is refused, pointing at -stability_nev;
- a prefixed option reaches the solver: -*_eps_ncv 3 -*_eps_max_it 1 (one Krylov-Schur
  restart of a 3-vector basis cannot reach SLEPc's tolerance 1e-12) makes the spectrum
  unconverged, while the unprefixed spelling changes nothing and is reported unused with
  the prefixed name suggested;
- -stability_eps_tol 1e-10 is used (not reported) and leaves the verdict and lambda_min
  (to 1e-8) as the run without it has them;
- the check before the work does not count as a use: solve -solve_stability false
  -solve_saddle_eps_tol 1e-10 reports the option unused.
Usage: eps_prefix.py NM_EXE
"""
import json
import sys

sys.dont_write_bytecode = True
from cli_common import Checker, TempDir, run

EXE = sys.argv[1]
QUICK = ["-n", "16"]
SOLVE = QUICK + ["-starts", "cone", "-start_phases", "0"]
STAB = ["stability"] + QUICK + ["-stability_nev", "2"]  # ncv 3 must exceed nev
NO_PAIR = ["eps_ncv", "3", "eps_max_it", "1"]  # names without the dash and prefix


def prefixed(prefix, pairs):
    """["eps_ncv", "3"] -> ["-stability_eps_ncv", "3"]."""
    return [("-" + prefix + a) if k % 2 == 0 else a for k, a in enumerate(pairs)]


def check_help(chk):
    for command, want in [("stability", ["-stability_eps_type", "-stability_st_type", "-stability_eps_tol", "-solve_saddle_eps_type"]),
                          ("solve", ["-solve_saddle_eps_type", "-solve_saddle_st_type"]),
                          ("threshold", ["-threshold_eps_type", "-threshold_st_type"])]:
        rc, so, se = run([EXE, command, "-help"])
        text = so + se
        chk.check(rc == 0, "%s -help: exit 0 (got %d)" % (command, rc))
        for name in want:
            chk.check(("  " + name + " <") in text, "%s -help lists %s" % (command, name))


def check_refused(chk, label, argv, needles):
    rc, so, se = run([EXE] + argv)
    lines = [l for l in se.splitlines() if l.strip()]
    tag = "[%s] " % label
    chk.check(rc == 1, tag + "exit 1 (got %d)" % rc)
    chk.check(so == "", tag + "nothing on stdout (no start, no report), got %r" % so[:200])
    if chk.check(len(lines) == 1, tag + "one stderr line, got %r" % se[:600]):
        chk.check(lines[0].startswith("nemamorph: error: Option"), tag + "a nemamorph error naming an option: %r" % lines[0])
        chk.check("PETSC ERROR" not in lines[0], tag + "no traceback: %r" % lines[0])
        chk.check(lines[0].count("Option") == 1, tag + "the option named once, not twice: %r" % lines[0])
        for n in needles:
            chk.check(n in lines[0], tag + "names %s: %r" % (n, lines[0]))


def json_run(chk, label, argv):
    rc, so, se = run([EXE] + argv + ["-summary_format", "json"])
    chk.check(rc == 0, "[%s] exit 0 (got %d): %r" % (label, rc, se[-300:]))
    try:
        return json.loads(so), se
    except ValueError:
        chk.check(False, "[%s] JSON on stdout: %r" % (label, so[:200]))
        return None, se


def check_applied(chk):
    base, _ = json_run(chk, "stability", STAB)
    tol, se = json_run(chk, "stability_eps_tol", STAB + ["-stability_eps_tol", "1e-10"])
    if base and tol:
        chk.check(base["spectrum_converged"] and tol["spectrum_converged"], "both spectra converged")
        chk.check(tol["verdict"] == base["verdict"], "-stability_eps_tol 1e-10: the verdict unchanged (%s, %s)" % (tol["verdict"], base["verdict"]))
        chk.check(abs(tol["lambda_min"] - base["lambda_min"]) <= 1e-8 * abs(base["lambda_min"]), "-stability_eps_tol 1e-10: lambda_min unchanged (%r, %r)" % (tol["lambda_min"], base["lambda_min"]))
    chk.check("never used" not in se and "not used" not in se, "-stability_eps_tol is used, not reported: %r" % se)

    cut, _ = json_run(chk, "stability prefixed no-pair", STAB + prefixed("stability_", NO_PAIR))
    if cut:
        chk.check(not cut["spectrum_converged"] and cut["verdict"] == "unknown", "-stability_eps_ncv 3 -stability_eps_max_it 1 reach the solver: spectrum not converged (%r, %s)" % (cut["spectrum_converged"], cut["verdict"]))
    old, se = json_run(chk, "stability unprefixed", STAB + prefixed("", NO_PAIR))
    if old and base:
        chk.check(old["spectrum_converged"] and old["lambda_min"] == base["lambda_min"], "unprefixed -eps_ncv 3 -eps_max_it 1 change nothing (%r)" % old["lambda_min"])
    for name in ["eps_ncv", "eps_max_it"]:
        want = "option -%s was set but never used; did you mean -stability_%s?" % (name, name)
        chk.check(want in se, "unprefixed -%s reported unused with -stability_%s suggested: %r" % (name, name, se))

    solved, se = json_run(chk, "solve prefixed no-pair", ["solve"] + SOLVE + prefixed("solve_saddle_", NO_PAIR))
    if solved:
        states = [m["state"] for m in solved["minima"] + solved["saddles"]]
        chk.check(states and all("stability unknown" in s for s in states), "-solve_saddle_eps_* reach the saddle check: %r" % states)
    chk.check("never used" not in se, "-solve_saddle_eps_* used, not reported: %r" % se)
    # checked before the work, but without a saddle check nothing uses it: still reported
    rc, so, se = run([EXE, "solve"] + SOLVE + ["-solve_stability", "false", "-solve_saddle_eps_tol", "1e-10"])
    chk.check(rc == 0 and "option -solve_saddle_eps_tol was set but never used" in se, "solve -solve_stability false: -solve_saddle_eps_tol reported unused: %r" % se)
    rc, so, se = run([EXE, "solve"] + SOLVE + ["-eps_tol", "1e-10"])
    chk.check(rc == 0 and "option -eps_tol was set but never used; did you mean -solve_saddle_eps_tol?" in se, "solve: unprefixed -eps_tol reported with -solve_saddle_eps_tol suggested: %r" % se)


def main():
    chk = Checker("cli_eps_prefix")
    check_help(chk)
    cases = [
        ("stability_eps_type bogus", ["stability"] + QUICK + ["-stability_eps_type", "bogus"], ["-stability_eps_type", "bogus"]),
        ("stability_eps_type lobpcg", ["stability"] + QUICK + ["-stability_eps_type", "lobpcg"], ["-stability_eps_type lobpcg"]),
        ("stability_st_type bogus", ["stability"] + QUICK + ["-stability_st_type", "bogus"], ["-stability_st_type", "bogus"]),
        ("stability_st_pc_type bogus", ["stability"] + QUICK + ["-stability_st_pc_type", "bogus"], ["-stability_st_pc_type", "bogus"]),
        ("stability_eps_tol 0", ["stability"] + QUICK + ["-stability_eps_tol", "0"], ["-stability_eps_tol"]),
        ("stability_eps_max_it 0", ["stability"] + QUICK + ["-stability_eps_max_it", "0"], ["-stability_eps_max_it"]),
        ("stability_eps_ncv -5", ["stability"] + QUICK + ["-stability_eps_ncv", "-5"], ["-stability_eps_ncv"]),
        ("stability_eps_nev 10", ["stability"] + QUICK + ["-stability_eps_nev", "10"], ["-stability_eps_nev", "-stability_nev"]),
        ("solve_saddle_eps_type bogus", ["solve"] + SOLVE + ["-solve_saddle_eps_type", "bogus"], ["-solve_saddle_eps_type", "bogus"]),
        ("solve_saddle_eps_type lobpcg", ["solve"] + SOLVE + ["-solve_saddle_eps_type", "lobpcg"], ["-solve_saddle_eps_type lobpcg"]),
        ("threshold_eps_type bogus", ["threshold"] + QUICK + ["-threshold_eps_type", "bogus"], ["-threshold_eps_type", "bogus"]),
    ]
    for label, argv, needles in cases:
        check_refused(chk, label, argv, needles)
    with TempDir("nm_eps_prefix_") as d:  # sweep's flat-state check: before any point
        check_refused(chk, "sweep threshold_eps_type bogus", ["sweep"] + QUICK + ["-sweep_points", "2", "-sweep_output", d + "/s.h5", "-threshold_eps_type", "bogus"], ["-threshold_eps_type", "bogus"])
    check_applied(chk)
    chk.finish()


if __name__ == "__main__":
    main()
