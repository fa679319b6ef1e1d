"""cli_mpi_consistency: the same scene on 1, 2 and 3 ranks gives the same answer, for
solve, stability and threshold (sweep: tests/sweep/ranks_identical.py; analytic is
serial: closed forms evaluated on rank 0).

Usage: mpi_consistency.py NM_EXE MPIEXEC

Newton (bnls) from the same starts, n = 200. The ranks only change the order of
floating-point sums, so the converged energies agree to 1e-10 relative, the apex
heights to 1e-8, the state labels exactly; the HDF5 fields written by rank 0 after
gathering agree node by node to 1e-8 (the apex is a sum of n such nodal terms).
3 ranks make an uneven partition of the 201 nodes.

stability and threshold on 1 and 2 ranks (2 ranks: MUMPS instead of PETSc's LU, a
gathered Sylvester count): the eigenvalues of the flat state and of a solved state
agree to 1e-10 relative, with the same blocks and verdict; the critical k1 of a
threshold search, run to -threshold_tol 1e-13 so that Brent's tolerance is not what
limits the agreement, to 1e-10 relative at each of two core radii.
"""
import json
import os
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, mpi_argv, rel_diff, run

EXE, MPIEXEC = sys.argv[1], sys.argv[2]
ARGS = ["-tao_type", "bnls", "-summary_format", "json", "-n", "200", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-starts", "cone,flat", "-start_phases", "0"]
E_RTOL, APEX_TOL, FIELD_ATOL = 1e-10, 1e-8, 1e-8


def solve(chk, d, nranks):
    out = os.path.join(d, "np%d.h5" % nranks)
    argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + ARGS + ["-output", out]
    rc, so, se = run(argv)
    if not chk.check(rc == 0, "%d ranks: exit 0, got %d: %s" % (nranks, rc, se[-2000:])):
        return None
    try:
        js = json.loads(so)  # one object on stdout: only rank 0 prints
    except ValueError as e:
        chk.check(False, "%d ranks: stdout is exactly one JSON object (%s): %r" % (nranks, e, so[:500]))
        return None
    with h5py.File(out, "r") as f:
        fields = {k: f["state"][k][:] for k in ["r", "phi", "psi", "zeta"]}
    return js, fields


STABILITY = [["stability", "-options_file", None, "-summary_format", "json"],
             ["stability", "-options_file", None, "-summary_format", "json", "-stability_state", "solved", "-tao_type", "bnls", "-starts", "cone", "-start_phases", "0"]]
THRESHOLD = ["threshold", "-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0", "-threshold_tol", "1e-13", "-threshold_core_radii", "1e-2,1e-4", "-summary_format", "json"]
OPTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "options", "fig2c.opts")


def report(chk, args, nranks):
    argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + [OPTS if a is None else a for a in args]
    rc, so, se = run(argv)
    if not chk.check(rc == 0, "%s on %d ranks: exit 0, got %d: %s" % (args[0], nranks, rc, se[-1000:])):
        return None
    return json.loads(so)


def stability_and_threshold(chk):
    for args in STABILITY:
        one, two = report(chk, args, 1), report(chk, args, 2)
        if one is None or two is None:
            continue
        tag = "stability (%s) 2 ranks vs 1: " % one["stability_state"]
        chk.check(one["converged"] and two["converged"], tag + "both converged")
        chk.check(len(one["eigenvalues"]) == len(two["eigenvalues"]) >= 1, tag + "as many eigenvalues")
        for k, (a, b) in enumerate(zip(one["eigenpairs"], two["eigenpairs"])):
            chk.check(rel_diff(a["lambda"], b["lambda"]) <= 1e-10, tag + "eigenvalue %d: %r vs %r" % (k, a["lambda"], b["lambda"]))
            chk.check(a["block"] == b["block"], tag + "eigenvalue %d: block %s vs %s" % (k, a["block"], b["block"]))
        chk.check(one["verdict"] == two["verdict"], tag + "verdict %s vs %s" % (one["verdict"], two["verdict"]))
    one, two = report(chk, THRESHOLD, 1), report(chk, THRESHOLD, 2)
    if one is not None and two is not None:
        for a, b in zip(one["by_core_radius"], two["by_core_radius"]):
            ok = a["critical_value"] is not None and b["critical_value"] is not None
            chk.check(ok and rel_diff(a["critical_value"], b["critical_value"]) <= 1e-10,
                      "threshold 2 ranks vs 1, core radius %g: critical k1 %r vs %r" % (a["core_radius"], a["critical_value"], b["critical_value"]))


def main():
    chk = Checker("cli_mpi_consistency")
    stability_and_threshold(chk)
    with TempDir("nm_mpi_") as d:
        ref = solve(chk, d, 1)
        if ref is None:
            chk.finish()
        js1, f1 = ref
        chk.check(js1["converged"] is True and len(js1["minima"]) >= 1, "1 rank: converged with at least one minimum")
        for nranks in (2, 3):
            res = solve(chk, d, nranks)
            if res is None:
                continue
            js, f = res
            tag = "%d ranks vs 1: " % nranks
            chk.check(rel_diff(js["energy"], js1["energy"]) <= E_RTOL, tag + "energy %r vs %r" % (js["energy"], js1["energy"]))
            chk.check(abs(js["apex_height"] - js1["apex_height"]) <= APEX_TOL, tag + "apex %r vs %r" % (js["apex_height"], js1["apex_height"]))
            chk.check(js["state"] == js1["state"], tag + "state %r vs %r" % (js["state"], js1["state"]))
            chk.check(js["converged"] == js1["converged"], tag + "converged flag")
            ok = chk.check(len(js["minima"]) == len(js1["minima"]), tag + "number of minima %d vs %d" % (len(js["minima"]), len(js1["minima"])))
            chk.check(len(js["failed_starts"]) == len(js1["failed_starts"]), tag + "number of failed starts")
            if ok:
                for k, (a, b) in enumerate(zip(js["minima"], js1["minima"])):
                    chk.check(rel_diff(a["energy"], b["energy"]) <= E_RTOL, tag + "minimum %d energy %r vs %r" % (k, a["energy"], b["energy"]))
                    chk.check(abs(a["apex_height"] - b["apex_height"]) <= APEX_TOL, tag + "minimum %d apex %r vs %r" % (k, a["apex_height"], b["apex_height"]))
                    chk.check(a["state"] == b["state"], tag + "minimum %d state %r vs %r" % (k, a["state"], b["state"]))
            for k in f1:
                same_shape = chk.check(f[k].shape == f1[k].shape, tag + "/state/%s shape" % k)
                if same_shape:
                    err = float(np.max(np.abs(f[k] - f1[k])))
                    chk.check(err <= FIELD_ATOL, tag + "/state/%s agrees node by node (max diff %.3g)" % (k, err))
    chk.finish()


if __name__ == "__main__":
    main()
