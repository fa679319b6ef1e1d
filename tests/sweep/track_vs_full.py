"""sweep_track: `-sweep_starts track` finds the lowest minimum of the full multi-start
at every point, and does not depend on the ranks.

Usage: track_vs_full.py NM_EXE MPIEXEC

The Fig. 2a simplex at step 0.1 (66 points, 11 rows), n = 60, four starts, rows from
their k2 = 0 end (-sweep_reverse, as options/fig2ab.opts):
- `full` (the multi-start at every point) is the reference;
- `track` must give the same lowest energy at all 66 points, to 1e-7 relative (the rule
  by which two states are one minimum);
- `first -sweep_reverse` (continuing only the answer) must miss at least the concave
  aster at k1 = k3 = 0.1, k2 = 0.8: that point's row neighbours are the flat vortex
  (k1 = 0.2, stable) and a flat aster-to-vortex of the degenerate k1 = 0 valley, neither
  of which continues into it; this shows the comparison can fail. `track` reaches it
  from the flat aster seeded where the flat state's shape stability changes sign
  between neighbours (docs/sweep.md, "Track mode");
- `track` on 2 ranks writes the same file as on 1 (every dataset, timings aside).
"""
import os
import sys

import h5py

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, compare_sweeps, mpi_argv, run

EXE, MPIEXEC = sys.argv[1], sys.argv[2]
SIMPLEX = SCENE + FAST + ["-sweep_space", "simplex", "-sweep_step", "0.1", "-sweep_quiet"]


def lowest(path):
    with h5py.File(path, "r") as f:
        s = f["sweep"]
        keys = list(zip(s["k1"][:].round(12), s["k3"][:].round(12)))
        ok = (s["converged"][:] == 1) & (s["stable"][:] == 1)
        return {k: (e, bool(g), lab.decode() if isinstance(lab, bytes) else lab) for k, e, g, lab in zip(keys, s["energy"][:], ok, s["state"][:])}


def differing(ref, cand):
    return sorted(k for k in ref if not (ref[k][1] and cand[k][1] and abs(ref[k][0] - cand[k][0]) <= 1e-7 * abs(ref[k][0])))


def main():
    chk = Checker("sweep_track")
    with TempDir("nm_sweep_track_") as d:
        files = {}
        for name, extra, nranks in (("full", ["-sweep_starts", "full"], 1), ("track", ["-sweep_starts", "track", "-sweep_reverse"], 1),
                                    ("track2", ["-sweep_starts", "track", "-sweep_reverse"], 2), ("first", ["-sweep_starts", "first", "-sweep_reverse"], 1)):
            out = os.path.join(d, name + ".h5")
            argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + ["sweep"] + SIMPLEX + extra + ["-sweep_output", out]
            rc, so, se = run(argv)
            if not chk.check(rc == 0, "%s: exit 0 (rc %d): %s" % (name, rc, se[-1000:])):
                chk.finish()
            files[name] = out
        full, track, first = lowest(files["full"]), lowest(files["track"]), lowest(files["first"])
        chk.check(len(full) == 66 and sorted(full) == sorted(track) == sorted(first), "66 points, the same in every file")
        chk.check(all(v[1] for v in full.values()), "full: every answer a converged stable minimum")
        bad = differing(full, track)
        chk.check(not bad, "track: the lowest energy of full at every point (differ at %s)" % [(k, full[k], track[k]) for k in bad])
        missed = differing(full, first)
        pocket = (0.1, 0.1)
        chk.check(pocket in missed and full[pocket][2] == "concave aster" and first[pocket][0] > full[pocket][0],
                  "first -sweep_reverse misses the concave aster at k1 = k3 = 0.1 (full %s, first %s; differ at %s)" % (full.get(pocket), first.get(pocket), missed))
        compare_sweeps(chk, files["track"], files["track2"], "track on 1 and 2 ranks")
    chk.finish()


if __name__ == "__main__":
    main()
