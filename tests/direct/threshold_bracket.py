"""direct_threshold_bracket: the threshold's critical value is as accurate as
-threshold_tol says (docs/stability.md, "Threshold").

Usage: threshold_bracket.py NM_EXE

The flat aster with kB = 0.1, sigma = k2 = k3 = 0, Delta = 1e-2 (the first row of the
threshold test): `threshold -threshold_tol 1e-7` gives the k1 at which the flat state's
lowest shape eigenvalue crosses zero. Independently of the search, `stability` at
k1 = critical -/+ 3 tol must give shape eigenvalues of opposite signs (positive below,
negative above: the shape mode softens as the splay modulus grows), each within
10 tol |d lambda / d k1| of zero, the slope measured from the same two runs.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0", "-core_radius", "1e-2"]
TOL = 1e-7


def shape_eigenvalue(chk, k1):
    rc, so, se = run([EXE, "stability"] + SCENE + ["-k1", repr(k1), "-phase", "0", "-summary_format", "json"])
    if not chk.check(rc == 0, f"stability at k1 = {k1!r} exits 0 ({se.strip()[:200]})"):
        return None
    return json.loads(so)["lambda_min_shape"]


def main():
    chk = Checker("direct_threshold_bracket")
    rc, so, se = run([EXE, "threshold"] + SCENE + ["-threshold_tol", repr(TOL), "-summary_format", "json"])
    if chk.check(rc == 0, f"threshold exits 0 ({se.strip()[:200]})"):
        js = json.loads(so)
        chk.check(js["converged"] and js["status"] == "converged", f"threshold converged ({js['status']})")
        kc = js["critical_value"]
        below, above = shape_eigenvalue(chk, kc - 3 * TOL), shape_eigenvalue(chk, kc + 3 * TOL)
        if below is not None and above is not None:
            chk.check(below > 0 > above, f"the shape eigenvalue changes sign across k1 = {kc!r} -/+ 3 tol: {below!r}, {above!r}")
            slope = abs(above - below) / (6 * TOL)
            chk.check(abs(below) < 10 * TOL * slope and abs(above) < 10 * TOL * slope, f"both within 10 tol |slope| = {10 * TOL * slope:.3g} of zero")
    chk.finish()


if __name__ == "__main__":
    main()
