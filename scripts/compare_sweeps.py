#!/usr/bin/python3
"""Compare two nemamorph sweep files point by point: the lowest energy found at every
point (the answer of /sweep), to a relative tolerance (default 1e-7, the rule by which
two states are one minimum, docs/model.md "Distinct minima").

    /usr/bin/python3 scripts/compare_sweeps.py REFERENCE.h5 CANDIDATE.h5 [--rtol 1e-7]

Both files must hold the same points (the same scene values; the order may differ, e.g.
with -sweep_reverse, points are matched by their values). Prints
one line per point that differs (reference and candidate answer, energy and start), a
summary, and the solve time of each file; exits 0 when every point agrees, 1 when some
point differs or is not a converged stable minimum in either file. Used to validate a
cheaper -sweep_starts mode against the full multi-start (docs/benchmarks.md)."""
import argparse
import sys

import h5py
import numpy as np

VALUES = ("k1", "k2", "k3", "kB", "sigma", "phase", "phase_edge", "core_radius", "slope")


def load(path):
    with h5py.File(path, "r") as f:
        s = f["sweep"]
        d = {k: s[k][:] for k in VALUES + ("energy", "apex_height", "converged", "stable", "solve_time", "nminima")}
        d["state"] = [(x.decode() if isinstance(x, bytes) else x) for x in s["state"][:]]
        d["start"] = [(x.decode() if isinstance(x, bytes) else x) for x in s["start"][:]]
        d["starts"] = f.attrs.get("starts", b"?")
        d["starts"] = d["starts"].decode() if isinstance(d["starts"], bytes) else str(d["starts"])
        d["n"] = int(f["parameters"].attrs["n"])
    return d


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("reference")
    ap.add_argument("candidate")
    ap.add_argument("--rtol", type=float, default=1e-7, help="relative tolerance on the lowest energy (default 1e-7)")
    a = ap.parse_args()
    ref, cand = load(a.reference), load(a.candidate)
    npts = len(ref["energy"])
    if len(cand["energy"]) != npts or ref["n"] != cand["n"]:
        sys.exit("compare_sweeps: error: the files hold different grids (%d and %d points, n %d and %d)" % (npts, len(cand["energy"]), ref["n"], cand["n"]))
    key = lambda d, i: tuple(float(d[k][i]) for k in VALUES)
    where = {key(cand, i): i for i in range(npts)}
    order = [where.get(key(ref, i)) for i in range(npts)]
    if None in order:
        sys.exit("compare_sweeps: error: the files hold different points")
    for k in list(cand):
        if isinstance(cand[k], (list, np.ndarray)) and len(cand[k]) == npts:
            cand[k] = [cand[k][j] for j in order] if isinstance(cand[k], list) else cand[k][order]
    bad = 0
    lower = 0
    for i in range(npts):
        er, ec = ref["energy"][i], cand["energy"][i]
        okr = bool(ref["converged"][i] and ref["stable"][i])
        okc = bool(cand["converged"][i] and cand["stable"][i])
        rel = abs(er - ec) / max(abs(er), abs(ec), 1e-300)
        if rel > a.rtol or not okr or not okc:
            bad += 1
            lower += ec < er
            print("point %4d  k1 %.4f k2 %.4f k3 %.4f kB %.4f sigma %.4f: reference %.10f %s (%s)%s, candidate %.10f %s (%s)%s, rel. diff %.2e"
                  % (i, ref["k1"][i], ref["k2"][i], ref["k3"][i], ref["kB"][i], ref["sigma"][i],
                     er, ref["state"][i], ref["start"][i], "" if okr else " NOT A CONVERGED MINIMUM",
                     ec, cand["state"][i], cand["start"][i], "" if okc else " NOT A CONVERGED MINIMUM", rel))
    same_label = sum(r == c for r, c in zip(ref["state"], cand["state"]))
    print("compared %d points (n %d): %d agree on the lowest energy to %.0e relative, %d differ (%d of them lower in the candidate); "
          "labels equal at %d points" % (npts, ref["n"], npts - bad, a.rtol, bad, lower, same_label))
    print("reference (%s): sum of point solve times %.1f s; candidate (%s): %.1f s"
          % (ref["starts"], ref["solve_time"].sum(), cand["starts"], cand["solve_time"].sum()))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
