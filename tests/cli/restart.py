"""cli_restart: -initial_state FILE.h5[:PATH] round-trips (docs/output.md, "Reading a
state back").

Usage: restart.py NM_EXE [MPIEXEC]

Fig. 2c's scene (options/fig2c.opts) at n = 100 has two minima (the conical aster and
the flat vortex). From its -output file:
  1. solve from /state (the answer): converged in at most 2 iterations to the same
     energy (1e-12 relative), one start named file:/state; with -starts the stored
     state is one start more, the first;
  2. solve from /minima/1: the second minimum's energy;
  3. stability of /state and /minima/1: the lambda_min of the solve's saddle check, and
     every eigenvalue of `stability -stability_state solved` (1e-10 relative);
  4. n = 200 from the n = 100 file: the energy of a direct n = 200 solve (1e-10
     relative) in no more iterations than the direct solve's answer took; the state
     stability uses (its -output) is the stored one where the nodes are the same, and
     numpy's piecewise-linear interpolation in ln r (log grid) or r (uniform grid,
     fe_order 2) where they are not; the scene's boundary conditions are imposed on it;
  5. each bad input is one line "nemamorph: error: ..." naming the option, exit 1;
  6. 2 ranks give what 1 gives;
  7. a stability file's /stability and a -1 file (fixed-length strings) serve as 1 does.
The expected values come from other runs (the first solve, a direct solve, a
stability of the solved state) or from numpy, never from the run under test.
"""
import json
import math
import os
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, mpi_argv, rel_diff, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 else ""
OPTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "options", "fig2c.opts")
SCENE = ["-options_file", OPTS]


def report(chk, args, nranks=1, what=None):
    argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + args + ["-summary_format", "json"]
    rc, so, se = run(argv)
    if not chk.check(rc == 0, "%s: exit 0, got %d: %s" % (what or " ".join(args), rc, se[-800:])):
        return None
    return json.loads(so)


def solve(chk, args, nranks=1):
    return report(chk, ["solve", "-quiet"] + SCENE + args, nranks)


def stability(chk, args, nranks=1):
    return report(chk, ["stability"] + SCENE + args, nranks)


def stored_fields(path, group):
    with h5py.File(path, "r") as f:
        return {k: f[group][k][:] for k in ("r", "phi", "psi")}


def round_trips(chk, d, first):
    """1 and 2: a stored minimum is the answer of a solve from it, at once."""
    a = os.path.join(d, "a.h5")
    for k, path in enumerate(["", ":/minima/1"]):
        name = "file:" + (path[1:] if path else "/state")
        js = solve(chk, ["-n", "100", "-initial_state", a + path])
        if js is None:
            continue
        want = first["minima"][k]
        tag = "solve from %s: " % name
        chk.check(js["starts"] == 1, tag + "one start, got %d" % js["starts"])
        chk.check(js["converged"] and js["minima"][0]["start"] == name, tag + "converged, start named %s (got %s)" % (name, js["minima"][0]["start"]))
        chk.check(js["iterations"] <= 2, tag + "at most 2 iterations, got %d" % js["iterations"])
        chk.check(rel_diff(js["energy"], want["energy"]) <= 1e-12, tag + "energy %r, stored %r" % (js["energy"], want["energy"]))
    plain = solve(chk, ["-n", "100", "-starts", "cone", "-start_phases", "0"])
    more = solve(chk, ["-n", "100", "-starts", "cone", "-start_phases", "0", "-initial_state", a])
    if plain and more:
        chk.check(more["starts"] == plain["starts"] + 1, "-initial_state with -starts: one start more (%d vs %d)" % (more["starts"], plain["starts"]))
        chk.check(more["minima"][0]["start"] == "file:/state", "-initial_state with -starts: the stored state is the first start (answer's start %s)" % more["minima"][0]["start"])


def spectra(chk, d, first):
    """3: the spectrum of a stored state is the one the solve computed."""
    a = os.path.join(d, "a.h5")
    solved = stability(chk, ["-n", "100", "-stability_state", "solved"])
    for k, path in enumerate(["", ":/minima/1"]):
        js = stability(chk, ["-n", "100", "-initial_state", a + path])
        if js is None:
            continue
        tag = "stability of %s%s: " % (a, path)
        chk.check(js["stability_state"] == "file", tag + "stability_state file, got %s" % js["stability_state"])
        want = first["minima"][k]["lambda_min"]
        chk.check(rel_diff(js["lambda_min"], want) <= 1e-10, tag + "lambda_min %r, the solve's %r" % (js["lambda_min"], want))
        if k == 0 and solved:
            chk.check(len(js["eigenvalues"]) == len(solved["eigenvalues"]) >= 2, tag + "as many eigenvalues as -stability_state solved")
            for j, (x, y) in enumerate(zip(js["eigenvalues"], solved["eigenvalues"])):
                chk.check(rel_diff(x, y) <= 1e-10, tag + "eigenvalue %d %r, -stability_state solved %r" % (j, x, y))


def interpolated(chk, d):
    """4: another grid from the n = 100 file."""
    a = os.path.join(d, "a.h5")
    direct = solve(chk, ["-n", "200"])
    js = solve(chk, ["-n", "200", "-initial_state", a])
    if direct and js:
        tag = "n = 200 from the n = 100 file: "
        chk.check(js["converged"], tag + "converged")
        chk.check(rel_diff(js["energy"], direct["energy"]) <= 1e-10, tag + "energy %r, direct n = 200 %r" % (js["energy"], direct["energy"]))
        chk.check(js["iterations"] <= direct["iterations"], tag + "%d iterations, the direct solve's answer %d" % (js["iterations"], direct["iterations"]))
    src = stored_fields(a, "state")
    cases = [("same nodes", ["-n", "100"], None),
             ("log grid n = 200", ["-n", "200"], np.log),
             ("uniform grid n = 150", ["-n", "150", "-grid", "uniform"], lambda r: r),
             ("log grid fe_order 2 n = 60", ["-n", "60", "-fe_order", "2"], np.log)]
    for k, (what, args, coord) in enumerate(cases):
        out = os.path.join(d, "s%d.h5" % k)
        if stability(chk, args + ["-initial_state", a, "-output", out]) is None:
            continue
        got = stored_fields(out, "stability")
        for f in ("phi", "psi"):
            if coord is None:
                ok = np.array_equal(got[f], src[f])
                chk.check(ok, "%s: %s copied exactly" % (what, f))
            else:
                want = np.interp(coord(got["r"]), coord(src["r"]), src[f])
                err = float(np.max(np.abs(got[f] - want)))
                chk.check(err <= 1e-13, "%s: %s is numpy's linear interpolation (max difference %.3g)" % (what, f, err))


def other_files(chk, d, first):
    """1 from a stability file's /stability group, and from a file of the -1 layout
    (fixed-length strings): the state group is what counts, not the file's kind."""
    s0 = os.path.join(d, "s0.h5")  # interpolated(): stability -n 100 of a.h5 as stored
    old = os.path.join(d, "old.h5")
    src = stored_fields(os.path.join(d, "a.h5"), "state")
    with h5py.File(old, "w") as f:
        f.attrs.create("format", np.bytes_("nemamorph-solve-1"))  # fixed-length, as -1 files had
        g = f.create_group("minima/0")
        g["r"], g["phi"], g["psi"] = src["r"], src["phi"], src["psi"]
    for spec in [s0 + ":/stability", old + ":/minima/0"]:
        js = solve(chk, ["-n", "100", "-initial_state", spec])
        if js:
            ok = js["converged"] and js["iterations"] <= 2 and rel_diff(js["energy"], first["energy"]) <= 1e-12
            chk.check(ok, "solve from %s: converged in %d <= 2 iterations to %r (stored %r)" % (spec, js["iterations"], js["energy"], first["energy"]))


def boundary_conditions(chk, d):
    """4: the new scene's boundary conditions hold on the stored state."""
    a = os.path.join(d, "a.h5")
    src = stored_fields(a, "state")
    out = os.path.join(d, "bc.h5")
    args = ["-n", "100", "-bc_phase", "fixed", "-phase_edge", "0.5", "-bc_slope", "clamped", "-slope", "0.2"]
    if stability(chk, args + ["-initial_state", a, "-output", out]):
        got = stored_fields(out, "stability")
        chk.check(got["psi"][-1] == 0.5 and abs(got["phi"][-1] - math.atan(0.2)) <= 1e-15, "clamped slope, fixed edge phase: phi(1) = atan 0.2, psi(1) = 0.5 (got %r, %r)" % (got["phi"][-1], got["psi"][-1]))
        chk.check(np.array_equal(got["phi"][:-1], src["phi"][:-1]) and np.array_equal(got["psi"][:-1], src["psi"][:-1]), "clamped slope, fixed edge phase: the other nodes as stored")
    out = os.path.join(d, "pp.h5")
    if stability(chk, ["-n", "100", "-phase_mode", "prescribed", "-phase", "0.3", "-initial_state", a, "-output", out]):
        got = stored_fields(out, "stability")
        chk.check(np.all(got["psi"] == 0.3) and np.array_equal(got["phi"], src["phi"]), "prescribed phase: psi = 0.3 everywhere, phi as stored")


def bad_file(d, name, r, phi, psi, fmt="nemamorph-solve-2"):
    path = os.path.join(d, name)
    with h5py.File(path, "w") as f:
        f.attrs["format"] = fmt
        g = f.create_group("state")
        g["r"], g["phi"], g["psi"] = r, phi, psi
    return path


def errors(chk, d, nranks=1):
    """5: one line each, exit 1."""
    a = os.path.join(d, "a.h5")
    r = np.linspace(0.01, 1.0, 11)
    nan = np.zeros(11)
    nan[4] = float("nan")
    sweep = os.path.join(d, "sweep.h5")
    rc, _, se = run([EXE, "sweep", "-sweep_solve", "analytic", "-sweep_space", "simplex", "-sweep_step", "0.5", "-sweep_output", sweep, "-sweep_quiet"])
    chk.check(rc == 0, "a sweep file without fields: written (%s)" % se[-300:])
    cases = [("solve", ["-initial_state", os.path.join(d, "missing.h5")], "cannot read"),
             ("solve", ["-initial_state", a + ":/minima/9"], "no group /minima/9"),
             ("solve", ["-initial_state", sweep], "no group /state"),
             ("solve", ["-initial_state", os.path.join(d, "a.json")], "not an HDF5 file"),
             ("solve", ["-initial_state", bad_file(d, "journal.h5", r, r, r, "nemamorph-journal-1")], "the format nemamorph-journal-1, which holds no state"),
             ("solve", ["-initial_state", bad_file(d, "len.h5", r, np.zeros(10), np.zeros(11))], "lengths 11, 10, 11"),
             ("solve", ["-initial_state", bad_file(d, "nan.h5", r, nan, np.zeros(11))], "holds NaN at index 4"),
             ("solve", ["-initial_state", a, "-core_radius", "0.02"], "core radius"),
             ("stability", ["-initial_state", a + ":/parameters"], "no dataset r"),
             ("stability", ["-stability_state", "file"], "-stability_state file needs -initial_state")]
    for cmd, args, text in cases if nranks == 1 else cases[:2]:
        argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + [cmd] + SCENE + ["-n", "100"] + args
        rc, so, se = run(argv)
        lines = [l for l in se.splitlines() if l.startswith("nemamorph: error: ")]
        tag = "%s %s on %d rank(s): " % (cmd, " ".join(args), nranks)
        chk.check(rc != 0 if nranks > 1 else rc == 1, tag + "exit 1, got %d" % rc)
        chk.check(len(lines) == 1 and text in lines[0] and "-initial_state" in lines[0], tag + "one error line naming -initial_state and saying %r: %r" % (text, se[-500:]))
        if nranks == 1:
            chk.check(len(se.strip().splitlines()) == 1 and so == "", tag + "nothing else on stderr and stdout")


def ranks(chk, d):
    """6: 2 ranks as 1."""
    a = os.path.join(d, "a.h5")
    for what, fn, args in [("solve", solve, ["-n", "200", "-initial_state", a]), ("stability", stability, ["-n", "100", "-initial_state", a + ":/minima/1"])]:
        one, two = fn(chk, args, 1), fn(chk, args, 2)
        if not (one and two):
            continue
        tag = "%s -initial_state, 2 ranks vs 1: " % what
        if what == "solve":
            chk.check(rel_diff(one["energy"], two["energy"]) <= 1e-12 and one["iterations"] == two["iterations"], tag + "energy %r vs %r, iterations %d vs %d" % (one["energy"], two["energy"], one["iterations"], two["iterations"]))
        else:
            chk.check(len(one["eigenvalues"]) == len(two["eigenvalues"]), tag + "as many eigenvalues")
            for j, (x, y) in enumerate(zip(one["eigenvalues"], two["eigenvalues"])):
                chk.check(rel_diff(x, y) <= 1e-10, tag + "eigenvalue %d %r vs %r" % (j, x, y))
    errors(chk, d, 2)


def main():
    chk = Checker("cli_restart")
    with TempDir("nm_restart_") as d:
        a = os.path.join(d, "a.h5")
        first = solve(chk, ["-n", "100", "-output", a])
        if first is None or not chk.check(first["converged"] and len(first["minima"]) == 2, "fig2c n = 100: two converged minima (%s)" % (first and len(first["minima"]))):
            chk.finish()
        with open(os.path.join(d, "a.json"), "w") as f:
            json.dump(first, f)
        round_trips(chk, d, first)
        spectra(chk, d, first)
        interpolated(chk, d)
        other_files(chk, d, first)
        boundary_conditions(chk, d)
        errors(chk, d)
        if MPIEXEC:
            ranks(chk, d)
    chk.finish()


main()
