"""spectral_reference: the independent spectral solver (scripts/spectral_reference.py,
docs/validation.md "An independent spectral reference") against model.md's reference table.

Usage: spectral_reference.py SCRIPT

The script's 14-digit values are what the high-order convergence tests compare with; this
test checks the script itself, against facts that do not come from it:
1. `selftest`: Taylor remainders of its discrete energy (orders 2 and 3: the jets' gradient
   and Hessian are the derivatives), and its density against closed forms (an exact cone
   with uniform phase, SI eq:FSI + F_core; a spherical cap).
2. Fig. 2c (conical aster) and Fig. 2d (spiral cone with an aster core): F, zeta(0),
   psi(Delta), psi(1) at the largest N agree with shared/docs/model.md's table to the
   digits it prints (within half a unit of its last digit).
3. Spectral convergence on Fig. 2c: |F_N - F_last| falls by at least 10 per step from
   N = 8 to 16 (geometric, not algebraic; measured 94 and 36) and is below 1e-13 F at
   N = 32; twice the Gauss points at the largest N move F by less than 1e-13 F.
4. Every Newton answer is a strict local minimum (lowest Hessian eigenvalue > 0, for the
   asters also with psi free), apex up, psi within [0, pi/2].
Runs in the test's own temporary directory (the script writes nothing).
"""
import json
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, run  # noqa: E402

SCRIPT = os.path.abspath(sys.argv[1])
PY = sys.executable
# shared/docs/model.md, "Reference values (continuum limit)": (value, half a unit of the last digit)
REF = {
    "fig2c": dict(energy=(7.78099871, 5e-9), apex_height=(2.9061272, 5e-8), psi_center=(0.0, 5e-8), psi_edge=(0.0, 5e-8)),
    "fig2d": dict(energy=(8.62385586, 5e-9), apex_height=(0.4669954, 5e-8), psi_center=(0.0048699, 5e-8), psi_edge=(1.4273177, 5e-8)),
}
MODES = {"fig2c": "8,12,16,24,32,48", "fig2d": "8,16,32,48,64"}


def main():
    chk = Checker("spectral_reference")
    with TempDir("nm_spectral_") as tmp:
        rc, so, se = run([PY, SCRIPT, "selftest"], cwd=tmp, timeout=60)
        print(so, end="")
        chk.check(rc == 0 and "selftest: all passed" in so, "selftest passes (exit %d): %s" % (rc, se[-300:]))
        for scene in ("fig2c", "fig2d"):
            rc, so, se = run([PY, SCRIPT, scene, "--json", "--modes", MODES[scene]], cwd=tmp, timeout=90)
            if not chk.check(rc == 0, "%s exits 0: %s" % (scene, se[-300:])):
                continue
            res = json.loads(so)
            fin = res["final"]
            for key, (want, tol) in REF[scene].items():
                got = fin[key]
                chk.check(abs(got - want) <= tol, "%s %s %.14g agrees with model.md's %r (|diff| %.1e <= %.0e)" % (scene, key, got, want, abs(got - want), tol))
                print("%s %s: %.14g, model.md %r, |diff| %.1e" % (scene, key, got, want, abs(got - want)))
            for row in res["table"]:
                chk.check(row["lambda_min"] > 0, "%s N %d: the Hessian at the answer is positive definite (lambda_min %.3e)" % (scene, row["N"], row["lambda_min"]))
                if "lambda_min_psi_free" in row:
                    chk.check(row["lambda_min_psi_free"] > 0, "%s N %d: the aster is a local minimum with psi free (lambda_min %.3e)" % (scene, row["N"], row["lambda_min_psi_free"]))
            chk.check(fin["apex_height"] >= 0, "%s: apex up, zeta(0) = %.6f >= 0" % (scene, fin["apex_height"]))
            chk.check(-1e-14 <= fin["psi_min"] and fin["psi_max"] <= math.pi / 2, "%s: psi within [0, pi/2] at the nodes and Gauss points ([%.3e, %.6f])" % (scene, fin["psi_min"], fin["psi_max"]))
            q = res["quadrature_check"]
            dq = abs(q["energy"] - fin["energy"]) / fin["energy"]
            chk.check(dq < 1e-13, "%s: twice the Gauss points move F by %.1e relative < 1e-13" % (scene, dq))
            if scene == "fig2c":
                F = {row["N"]: row["energy"] for row in res["table"]}
                last = F[48]
                d = [abs(F[n] - last) for n in (8, 12, 16)]
                print("fig2c |F_N - F_48| at N = 8, 12, 16, 32: %.2e %.2e %.2e %.2e" % (d[0], d[1], d[2], abs(F[32] - last)))
                chk.check(d[0] > 10 * d[1] and d[1] > 10 * d[2], "fig2c: |F_N - F_48| falls by > 10 per step at N = 8, 12, 16 (%.2e %.2e %.2e)" % tuple(d))
                chk.check(abs(F[32] - last) < 1e-13 * last, "fig2c: |F_32 - F_48| = %.1e < 1e-13 F" % abs(F[32] - last))
    chk.finish()


if __name__ == "__main__":
    main()
