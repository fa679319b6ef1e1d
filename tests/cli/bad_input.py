"""cli_bad_input: every invalid input is a user error.

Each case must: exit non-zero (not by a signal), print nothing on stdout, print
exactly one line on stderr that names the offending option (no PETSc traceback),
and leave no file behind: neither the -output file nor a "*.tmp-*" file, nor anything
else, in a fresh output directory.

Garbage of every kind (the issue's item 3): 1e308 and -1e308 where illegal, 10 kB
option values and names (on the command line and in options files), options files with
binary bytes, an unterminated quote, a line without a leading dash, a byte-order mark
and a missing value at the end, a missing value for every nemamorph option that takes
one and an unknown value for every nemamorph enum option (both found in `-help`), TAO
tolerances PETSc would take silently (nan, inf, negative), unknown PETSc types.
Repeated options: PETSc keeps the last one, options files expanded in place; a bad
last value is an error, a bad value overridden by a good later one is not (those runs
must succeed and use the last value).

Usage: bad_input.py NM_EXE [MPIEXEC]
With MPIEXEC, a few cases are repeated on 2 ranks; there mpiexec adds its own
banner, so only the lines of the program (nemamorph/PETSc) are counted.
"""
import json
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


def help_options(command):
    """nemamorph's own options in `nemamorph COMMAND -help` (those of its sections, each
    headed "nemamorph ..." after a line of dashes): (value options, enum options).
    A flag prints as "-name: <FALSE ...>", a value option as "-name <...>"."""
    rc, so, se = run([EXE, command, "-help"])
    values, enums = set(), set()
    ours, prev = False, ""
    for line in (so + se).splitlines():
        if re.match(r"^-{10,}$", prev):
            ours = line.startswith("nemamorph ")
        prev = line
        m = re.match(r"\s+(-[A-Za-z_0-9]+)(:?) <", line)
        if not ours or not m or "tao_" in m.group(1) or m.group(1) == "-malloc_view":
            continue
        if not m.group(2):
            values.add(m.group(1))
        if "(choose one of)" in line:
            enums.add(m.group(1))
    return sorted(values), sorted(enums)


def run_good(chk, label, after, key, want):
    """A repeated option whose last value is good: exit 0 and the last value is used."""
    rc, so, se = run([EXE] + BASE + ["-summary_format", "json"] + after)
    tag = "[%s] " % label
    if not chk.check(rc == 0, tag + "exit 0 (the last value wins), got %d: %r" % (rc, se[-300:])):
        return
    got = json.loads(so)["parameters"].get(key) if key in json.loads(so)["parameters"] else json.loads(so).get(key)
    chk.check(got == want, tag + "%s is the last value given, %r (got %r)" % (key, want, got))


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
            ("fe_order 0", [], ["-fe_order", "0"], ["-fe_order"]),
            ("fe_order 5", [], ["-fe_order", "5"], ["-fe_order"]),
            ("fe_order not an integer", [], ["-fe_order", "2.5"], ["-fe_order"]),
            ("n not a multiple of fe_order", [], ["-fe_order", "3", "-n", "100"], ["-fe_order", "-n"]),
            ("midpoint rule with fe_order 2", [], ["-fe_order", "2", "-quadrature", "midpoint"], ["-quadrature", "-fe_order"]),
            ("grid_sequence too deep for fe_order", [], ["-fe_order", "4", "-n", "40", "-grid_sequence", "2"], ["-grid_sequence"]),
            ("arclength gauge, n not a multiple of fe_order", [], ["-gauge", "arclength", "-fe_order", "3", "-n", "100"], ["-fe_order", "-n"]),
            ("arclength gauge with grid uniform", [], ["-gauge", "arclength", "-grid", "uniform"], ["-grid"]),
            ("arclength gauge with stability_modes", [], ["-gauge", "arclength", "-stability_modes", "1"], ["-stability_modes"]),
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

        # 1e308 and -1e308 where they are illegal (finite, so only the range check stops them)
        huge = [
            ("kB -1e308", [], ["-kB", "-1e308"], ["-kB"]),
            ("sigma -1e308", [], ["-sigma", "-1e308"], ["-sigma"]),
            ("k2 -1e308", [], ["-k2", "-1e308"], ["-k2"]),
            ("k -1e308", [], ["-k", "-1e308"], ["-k"]),
            # moduli above 1e100 overflow the energy (only their ratios matter)
            ("kB 1e308", [], ["-kB", "1e308"], ["-kB"]),
            ("k1 1e101", [], ["-k1", "1e101"], ["-k1"]),
            ("stability k3 1e308", ["stability"], ["-k3", "1e308"], ["-k3"]),
            ("core_radius 1e308", [], ["-core_radius", "1e308"], ["-core_radius"]),
            ("core_radius -1e308", [], ["-core_radius", "-1e308"], ["-core_radius"]),
            ("n 1e308", [], ["-n", "1e308"], ["-n"]),
            ("gauge_margin 1e308", [], ["-gauge_margin", "1e308"], ["-gauge_margin"]),
            ("slope 1e308", [], ["-bc_slope", "clamped", "-slope", "1e308"], ["-slope"]),
            ("slope -1e308", [], ["-bc_slope", "clamped", "-slope", "-1e308"], ["-slope"]),
            ("phase 1e308", [], ["-phase_mode", "prescribed", "-phase", "1e308"], ["-phase"]),
            ("phase_edge -1e308", [], ["-bc_phase", "fixed", "-phase_edge", "-1e308"], ["-phase_edge"]),
            ("start_amplitude 1e308", [], ["-start_amplitude", "1e308"], ["-start_amplitude"]),
            ("start_phases -1e308", [], ["-start_phases", "-1e308"], ["-start_phases"]),
            ("tao_gatol -1e308", [], ["-tao_gatol", "-1e308"], ["-tao_gatol"]),
            ("tao_max_it 1e308", [], ["-tao_max_it", "1e308"], ["-tao_max_it"]),
            ("stability_marginal_tol -1e308", ["stability"], ["-stability_marginal_tol", "-1e308"], ["-stability_marginal_tol"]),
            ("stability_nev 1e308", ["stability"], ["-stability_nev", "1e308"], ["-stability_nev"]),
            ("threshold_tol -1e308", ["threshold"], ["-threshold_tol", "-1e308"], ["-threshold_tol"]),
            ("threshold_core_radii 1e308", ["threshold"], ["-threshold_core_radii", "1e308"], ["-threshold_core_radii"]),
            ("threshold_range -1e308,-1e307", ["threshold"], ["-threshold_param", "kB", "-threshold_range", "-1e308,-1e307"], ["-threshold_range"]),  # the range option, not the parameter (issue 14, class 11)
        ]
        # TAO takes these silently: a negative tolerance is ignored, inf makes every
        # start converge at once, nan none; a negative limit means no iteration
        tao = [
            ("tao_gatol nan", [], ["-tao_gatol", "nan"], ["-tao_gatol"]),
            ("tao_gatol inf", [], ["-tao_gatol", "inf"], ["-tao_gatol"]),
            ("tao_grtol -1", [], ["-tao_grtol", "-1"], ["-tao_grtol"]),
            ("polish_tao_gatol inf", [], ["-polish_tao_gatol", "inf"], ["-polish_tao_gatol"]),
            ("tao_max_it -5", [], ["-tao_max_it", "-5"], ["-tao_max_it"]),
            ("tao_max_it abc", [], ["-tao_max_it", "abc"], ["-tao_max_it"]),
            ("tao_type bogus", [], ["-tao_type", "bogus"], ["-tao_type", "bogus"]),
            # the polish TAO is only built when a start stalls: it must still be checked first
            ("polish_tao_type bogus", [], ["-polish_tao_type", "bogus"], ["-polish_tao_type", "bogus"]),
            ("tao_ls_type bogus", [], ["-tao_ls_type", "bogus"], ["-tao_ls_type", "bogus"]),
            ("stability_eps_type bogus", ["stability"], ["-stability_eps_type", "bogus"], ["-stability_eps_type", "bogus"]),
            ("stability_st_type bogus", ["stability"], ["-stability_st_type", "bogus"], ["-stability_st_type", "bogus"]),
            ("stability_eps_ncv abc", ["stability"], ["-stability_eps_ncv", "abc"], ["-stability_eps_ncv", "abc"]),
            ("polish_tao_type bogus, stability solved", ["stability"], ["-stability_state", "solved", "-polish_tao_type", "bogus"], ["-polish_tao_type"]),
        ]
        # very long strings: PETSc's buffers hold 4095 characters and would cut a path
        # short silently; no option name is longer than 255
        long_value, long_name = "x" * 10000, "-" + "a" * 10000
        longs = [
            ("10 kB -output value", [], [], ["4095"], lambda d: os.path.join(d, long_value)),
            ("10 kB number", [], ["-kB", "0." + "1" * 10000], ["10002", "4095"], None),
            ("10 kB option name", [], [long_name, "1"], ["10001", "255"], None),
            ("300-digit number with a letter", [], ["-kB", "0." + "1" * 300 + "x"], ["-kB"], None),
        ]
        # repeated options, bad last: the last value is the one used, and it is bad
        repeated = [
            ("kB good then bad", [], ["-kB", "0.2", "-kB", "-1"], ["-kB"]),
            ("grid good then bad", [], ["-grid", "log", "-grid", "bogus"], ["-grid"]),
            ("tao_type good then bad", [], ["-tao_type", "bnls", "-tao_type", "bogus"], ["-tao_type"]),
        ]
        for label, before, after, needles in huge + tao + repeated:
            one_case(chk, label, before, after, needles)
        for label, before, after, needles, output in longs:
            one_case(chk, label, before, after, needles, output=output)

        # options files with garbage lines; each file starts with a good line
        def opts_file(name, content):
            path = os.path.join(od, name)
            with open(path, "wb") as fp:
                fp.write(content)
            return path

        files = [
            ("binary bytes", b"-kB 0.2\n\x00\xff\xfe\x01binary\n", ["line 2", "0x00"]),
            ("bytes that are not UTF-8", b"-kB 0.2\n-sigma \xff\xfe\n", ["line 2"]),
            ("unterminated quote", b"-kB 0.2\n-output \"unterminated.h5\n", ["line 2", "quote"]),
            ("line without a leading dash", b"-kB 0.2\nkB 0.3\n", ["line 2", "kB"]),
            ("byte-order mark", b"\xef\xbb\xbf-kB 0.2\n", ["line 1"]),
            ("missing number at end of file", b"-kB 0.2\n-sigma", ["-sigma"]),
            ("missing enum value at end of file", b"-kB 0.2\n-grid", ["-grid"]),
            ("missing file name at end of file", b"-kB 0.2\n-output", ["-output"]),
            ("10 kB value in a file", b"-kB 0.2\n-output " + long_value.encode() + b"\n", ["line 2", "10000"]),
            ("10 kB name in a file", b"-kB 0.2\n" + long_name.encode() + b" 1\n", ["line 2", "10001"]),
        ]
        for k, (label, content, needles) in enumerate(files):
            path = opts_file("garbage%d.opts" % k, content)
            one_case(chk, "options file: " + label, [], ["-options_file", path], needles)
        one_case(chk, "options file: nested garbage", [], ["-options_file", opts_file("outer.opts", b"-options_file " + os.path.join(od, "garbage0.opts").encode() + b"\n")], ["garbage0.opts", "line 2"])
        # a bad value in a file, then a good one on the command line after it: the good wins (below);
        # a good one on the command line, then the file: the file's bad value wins
        one_case(chk, "good kB, then a file with a bad kB", [], ["-kB", "0.2", "-options_file", bad_opts], ["-kB"])

        # a missing value for every value option, an unknown value for every enum: each
        # option once, under the first command whose -help lists it
        seen = set()
        for command in ["solve", "stability", "threshold", "sweep", "analytic"]:
            values, enums = help_options(command)
            chk.check(len(values) >= 15 and "-grid" in enums, "%s -help lists nemamorph's options (%d value options, %d enums)" % (command, len(values), len(enums)))
            before = [] if command == "solve" else [command]
            if command == "sweep":  # should a case slip through, its file goes where it is seen
                before += ["-sweep_output", os.path.join(od, "sweep_never_written.h5")]
            for opt in values:
                if opt not in seen:
                    one_case(chk, "%s: %s without a value" % (command, opt), before, [opt], [opt])
            for opt in enums:
                if opt not in seen:
                    one_case(chk, "%s: %s unknown value" % (command, opt), before, [opt, "no_such_value"], [opt])
            seen.update(values)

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

        # repeated options whose last value is good: PETSc uses the last one
        run_good(chk, "kB bad then good", ["-kB", "-1", "-kB", "0.2"], "kB", 0.2)
        run_good(chk, "grid bad then good", ["-grid", "bogus", "-grid", "uniform"], "grid", "uniform")
        run_good(chk, "a file with a bad kB, then a good kB", ["-options_file", bad_opts, "-kB", "0.2"], "kB", 0.2)
        run_good(chk, "comments, blank lines and CRLF in an options file", ["-options_file", opts_file("comments.opts", b"# a comment\n\n-kB 0.3 # trailing comment\r\n")], "kB", 0.3)
    chk.finish()


if __name__ == "__main__":
    main()
