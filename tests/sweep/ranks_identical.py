"""sweep_ranks: the same sweep on 1, 2 and 3 ranks writes identical files.

Usage: ranks_identical.py NM_EXE MPIEXEC

Every point is solved on PETSC_COMM_SELF and continuation never crosses a row, so the
numbers cannot depend on the ranks: every dataset of /sweep and /minima (values, state
labels, starts, minima lists), timings aside, must agree bit for bit. Two sweeps: a
3 x 3 ratio sweep over the prescribed phase (Fig. 1c-like, 3 rows of 3) and a simplex
at step 0.25 (15 points in 5 rows of 5, 4, 3, 2, 1 points: uneven rows, more rows than
ranks, handed out as ranks finish).
"""
import json
import os
import sys

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, compare_sweeps, mpi_argv, read_sweep, run

EXE, MPIEXEC = sys.argv[1], sys.argv[2]

SWEEPS = {
    "ratio": ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0", "-k3", "0.5", "-phase_mode", "prescribed",
              "-sweep_space", "ratio", "-sweep_points", "3", "-sweep_param2", "phase", "-sweep_range2", "0,1.2", "-sweep_points2", "3"],
    "simplex": SCENE + ["-sweep_space", "simplex", "-sweep_step", "0.25"],
}


def main():
    chk = Checker("sweep_ranks")
    with TempDir("nm_sweep_ranks_") as d:
        for name, args in SWEEPS.items():
            files = {}
            for nranks in (1, 2, 3):
                out = os.path.join(d, "%s_np%d.h5" % (name, nranks))
                argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + ["sweep"] + args + FAST + ["-sweep_output", out, "-sweep_quiet", "-summary_format", "json"]
                rc, so, se = run(argv)
                if not chk.check(rc == 0, "%s on %d ranks: exit 0 (rc %d): %s" % (name, nranks, rc, se[-2000:])):
                    continue
                try:
                    js = json.loads(so)
                except ValueError as e:
                    chk.check(False, "%s on %d ranks: stdout is one JSON object (%s): %r" % (name, nranks, e, so[:300]))
                    continue
                chk.check(js["ranks"] == nranks, "%s: the summary says %d ranks (got %r)" % (name, nranks, js["ranks"]))
                chk.check(js["solved_points"] == js["points"] and js["resumed_points"] == 0, "%s on %d ranks: every point solved" % (name, nranks))
                files[nranks] = out
            if 1 not in files:
                continue
            s, attrs = read_sweep(files[1])
            npts = {"ratio": 9, "simplex": 15}[name]
            chk.check(len(s["sweep/energy"]) == npts, "%s: %d points (got %d)" % (name, npts, len(s["sweep/energy"])))
            chk.check(int((s["sweep/converged"] == 1).sum()) >= npts - 1, "%s: the answers converged" % name)
            for nranks in (2, 3):
                if nranks in files:
                    compare_sweeps(chk, files[1], files[nranks], "%s, 1 vs %d ranks" % (name, nranks))
    chk.finish()


if __name__ == "__main__":
    main()
