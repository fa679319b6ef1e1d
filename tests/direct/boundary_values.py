"""direct_boundary_values: the clamped edge slope and the fixed edge phase hold at the
edge node, and only there (docs/model.md, boundary conditions).

Usage: boundary_values.py NM_EXE

Fig. 2c's moduli, n = 60, one start, Newton, -output FILE, for two edge conditions:
  A. -bc_slope clamped -slope 0.7: zeta_r(1) = 0.7, i.e. the tangent angle at r = 1 is
     atan(0.7) = 0.6107259643892086 (not 0.7: the Monge gauge's unknown is the angle);
  B. -bc_phase fixed -phase_edge 0.4: psi(1) = 0.4.
The stored answer's phi and psi at the last node must equal these values to rounding;
the node before the edge must not be pinned (it differs from the edge value by more
than 1e-6), and the other field stays free (in A the edge phase has no jump at the
edge; in B the slope is not pinned to the flat value 0). The slope of the stored
height zeta at the edge, a one-sided difference of the last two nodes, agrees with
tan(phi) there to the grid's first-order error.
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["solve", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-kB", "0.1", "-sigma", "0.1", "-n", "60",
         "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls", "-summary_format", "json"]
SLOPE, PHASE_EDGE = 0.7, 0.4


def solved_fields(chk, tag, extra, out):
    import h5py
    import numpy as np

    rc, so, se = run([EXE] + SCENE + extra + ["-output", out])
    if not chk.check(rc == 0 and os.path.exists(out), f"{tag}: solve exits 0 and writes its file ({se.strip()[:200]})"):
        return None
    with h5py.File(out, "r") as f:
        m = f["minima/0"]
        return {k: np.asarray(m[k][()], dtype=float) for k in ("r", "phi", "psi", "zeta")}


def main():
    chk = Checker("direct_boundary_values")
    with TempDir("nm-bv-") as tmp:
        a = solved_fields(chk, "A clamped slope", ["-bc_slope", "clamped", "-slope", str(SLOPE)], os.path.join(tmp, "a.h5"))
        if a is not None:
            edge = math.atan(SLOPE)
            chk.check(abs(a["phi"][-1] - edge) <= 1e-14, f"A: phi(1) = {a['phi'][-1]!r} is atan({SLOPE}) = {edge!r}")
            chk.check(abs(a["phi"][-2] - edge) > 1e-6, f"A: the node before the edge is not pinned (phi = {a['phi'][-2]!r})")
            dz = (a["zeta"][-1] - a["zeta"][-2]) / (a["r"][-1] - a["r"][-2])
            chk.check(abs(dz - SLOPE) < 0.05, f"A: the stored height's edge slope {dz!r} is about {SLOPE}")
            chk.check(abs(a["psi"][-1] - a["psi"][-2]) < 0.1, f"A: the edge phase is free: no jump at the edge (psi = {a['psi'][-2]!r}, {a['psi'][-1]!r})")
        b = solved_fields(chk, "B fixed edge phase", ["-bc_phase", "fixed", "-phase_edge", str(PHASE_EDGE)], os.path.join(tmp, "b.h5"))
        if b is not None:
            chk.check(abs(b["psi"][-1] - PHASE_EDGE) <= 1e-15, f"B: psi(1) = {b['psi'][-1]!r} is {PHASE_EDGE}")
            chk.check(abs(b["psi"][-2] - PHASE_EDGE) > 1e-6, f"B: the node before the edge is not pinned (psi = {b['psi'][-2]!r})")
            chk.check(abs(b["phi"][-1]) > 1e-3, f"B: the free slope is not pinned to 0 (phi(1) = {b['phi'][-1]!r})")
    return chk.finish()


if __name__ == "__main__":
    sys.exit(main())
