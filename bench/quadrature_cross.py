#!/usr/bin/python3
"""The energy of every stored state of a `nemamorph solve -output` file under both
quadratures, recomputed from its nodal fields with the density of
tests/cli/hdf5_readback.py (model.md's formulas, independent of the program).

    /usr/bin/python3 bench/quadrature_cross.py FILE.h5 [FILE.h5 ...]

A state that the discretization resolves has nearly the same energy under both rules
(they differ at O(h^2)); a state whose energy rises much under the other rule relies on
what its own rule does not see (an odd-even pattern, a one-node spike)."""
import importlib.util
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("hdf5_readback", os.path.join(HERE, "..", "tests", "cli", "hdf5_readback.py"))
_argv, sys.argv = sys.argv, ["hdf5_readback.py", "unused"]  # the module reads its executable from argv
sys.path.insert(0, os.path.join(HERE, "..", "tests", "cli"))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))
hr = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(hr)
sys.argv = _argv
sys.path.insert(0, os.path.join(HERE, "..", "python"))
import nemamorph  # noqa: E402


def energy(P, r, phi, psi, rule):
    h = hr.grid_cells(P["grid"], r)[0]
    F = 0.0
    for xi, w in zip(*hr.RULES[rule]):
        t = hr.spec_terms(P, r, phi, psi, xi)
        f = t["bending"] + t["tension"] + t["splay"] + t["twist"] + t["bend"]
        rq, dq = hr.point_geometry(P["grid"], r, xi)
        F += 2 * math.pi * w * float(np.sum(f * rq * dq * h / np.cos((1 - xi) * phi[:-1] + xi * phi[1:])))
    D, p0 = P["core_radius"], phi[0]
    return F + 2 * math.pi * P["kB"] * (1 - math.cos(p0)) + 2 * math.pi * P["sigma"] * D ** 2 / (1 + math.cos(p0))


def main():
    print("| file | # | state | reported F | F midpoint | F gauss | gauss - midpoint | max abs phi |")
    print("|---|---|---|---|---|---|---|---|")
    for path in sys.argv[1:]:
        f = nemamorph.read_solve(path)
        P = {k: f.parameters[k] for k in ["kB", "sigma", "k1", "k2", "k3", "core_radius", "grid"]}
        for k, g in enumerate(f.minima):
            e = [energy(P, g.r, g.phi, g.psi, q) for q in ("midpoint", "gauss")]
            print("| %s | %s | %s | %.6f | %.6f | %.6f | %+.4f | %.4f |" % (os.path.basename(path), k, g.label, g.energy, e[0], e[1], e[1] - e[0], g.max_abs_phi))
    return 0


if __name__ == "__main__":
    sys.exit(main())
