#!/usr/bin/python3
"""The energy along the straight path between two minima of a solve file: how high the
barrier between them rises above the higher one on that path (an upper bound of the
true barrier). Used in docs/validation.md ("Fig. 4b and 4c: the SI table against the
main text") to tell replicas of one continuum state pinned on the grid (barriers that
vanish with the cell width) from different states.

    /usr/bin/python3 scripts/chord_barrier.py EXE FILE.h5 [--points 16] [--pairs 0-1,0-2] -- SOLVE_OPTIONS...

FILE.h5 is a `solve -output` file; SOLVE_OPTIONS are the options of the solve that wrote
it (the scene, -n, -gauge, -fe_order). Every interior point X(t) = (1 - t) A + t B, t = j
/ points, of each pair (default: every pair of minima with the same label) is written
into a copy of the file as its /state and evaluated by `EXE solve SOLVE_OPTIONS
-initial_state COPY -tao_max_it 0` (no step: the reported energy is the energy of X(t),
in the bounds of the scene, which hold the chord of two states within them). Prints one
line per pair: the two energies, the highest energy on the chord, the barrier above the
higher end and where it is.
"""
import argparse
import os
import shutil
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "python"))
import nemamorph  # noqa: E402


def energy_of(exe, copy, phi, psi, options):
    with h5py.File(copy, "r+") as f:  # /state is /minima/0 (a hard link): its fields are overwritten
        f["state/phi"][...] = phi
        f["state/psi"][...] = psi
    js = nemamorph.run("solve", exe=exe, args=options + ["-initial_state", copy, "-tao_max_it", "0", "-solve_polish", "false", "-solve_stability", "false", "-quiet"])
    states = js["minima"] + js["failed_starts"]
    return min(s["energy"] for s in states)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("exe")
    ap.add_argument("file")
    ap.add_argument("--points", type=int, default=16, help="the chord's intervals (default 16)")
    ap.add_argument("--pairs", help="comma-separated pairs of minima indices, e.g. 0-1,0-2 (default: every pair with the same label)")
    argv = sys.argv[1:]
    cut = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:cut])
    options = argv[cut + 1:]  # the options of the solve that wrote FILE
    sf = nemamorph.read_solve(a.file)
    minima = sf.minima
    if a.pairs:
        pairs = [tuple(int(x) for x in p.split("-")) for p in a.pairs.split(",")]
    else:
        pairs = [(i, j) for i in range(len(minima)) for j in range(i + 1, len(minima)) if minima[i].label == minima[j].label]
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, "chord.h5")
        shutil.copyfile(a.file, copy)
        for i, j in pairs:
            A, B = minima[i], minima[j]
            chord = [(t, energy_of(a.exe, copy, (1 - t) * A.phi + t * B.phi, (1 - t) * A.psi + t * B.psi, options)) for t in np.arange(1, a.points) / a.points]
            t_max, e_max = max(chord, key=lambda c: c[1])
            barrier = e_max - max(A.energy, B.energy)
            print("minima %d (%.10f) and %d (%.10f), %s: highest on the chord %.10f at t = %.3f, barrier %.3e (gap %.3e)" % (i, A.energy, j, B.energy, A.label, e_max, t_max, barrier, abs(A.energy - B.energy)))


if __name__ == "__main__":
    main()
