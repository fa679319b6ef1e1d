"""core_mode: the core-localized shape mode of a flat spiral (docs/validation.md, Fig. 1c).

Usage: core_mode.py NM_EXE

With a prescribed uniform phase psi and k2 = 0, the flat state's shape block per unit
t = ln r has bulk coefficients c phi_t^2 + a phi^2, c = kB/4 + k3 cos^4 psi,
a = kB/4 - (k1 cos^2 psi + k3 sin^2 psi)/2 + k3 sin^4 psi (+ sigma e^{2t}/2, negligible at
the core of Delta = 1e-8), and at the core the Robin term -beta phi(Delta)^2 with
beta = k3 cos^2 psi sin^2 psi - kB/4 (the bend's cross term minus the cap and bending
terms). For beta^2 > a c the half-line problem has the bound state
exp(-beta (t - ln Delta)/c) with eigenvalue 2 (a - beta^2/c) in the dt mass of
docs/stability.md, whatever Delta: an instability SI eq:43 (the bulk condition a = 0)
does not see. `nemamorph threshold -threshold_scan` must give that eigenvalue for
k3 = 1, kB = sigma = 0.1, k1 = 0 and 0.1, at psi = pi/4 and 1.1, with both quadratures:
the relative error must fall at second order from n = 200 to 400 (ratio in [3.5, 4.5])
and be below BOUND at n = 400. The bounds come from convergence studies (n = 200 to
1600, docs/validation.md): error n^2 tends to 1555 (Gauss) and 358 (midpoint) at
psi = 1.1, i.e. 9.7e-3 and 2.2e-3 at n = 400; each bound is that times 1.35. The
Gauss rule's larger constant is the P1 stiffness error (beta^2/c)(kappa h)^2/12 of the
bound state (kappa = beta/c) relative to |lambda|/2, about 8e-3 at n = 400, which the
midpoint rule's error in the potential terms partly cancels.
"""
import json
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, run  # noqa: E402

EXE = sys.argv[1]
KB, K3 = 0.1, 1.0
BOUND = {"gauss": 1.3e-2, "midpoint": 3e-3}


def bound_state(k1, psi):
    c2, s2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    a = KB / 4 - (k1 * c2 + K3 * s2) / 2 + K3 * s2 * s2
    c = KB / 4 + K3 * c2 * c2
    beta = K3 * c2 * s2 - KB / 4
    return 2 * (a - beta * beta / c) if beta * beta > a * c else None


def main():
    chk = Checker("core_mode")
    for quad in ("gauss", "midpoint"):
        for psi in (math.pi / 4, 1.1):
            errs = {}
            for n in (200, 400):
                rc, so, se = run([EXE, "threshold", "-kB", repr(KB), "-sigma", "0.1", "-k2", "0", "-k3", repr(K3), "-phase_mode", "prescribed", "-phase", repr(psi),
                                  "-core_radius", "1e-8", "-threshold_scan", "k1:0:0.1:2", "-n", str(n), "-quadrature", quad, "-summary_format", "json"], timeout=60)
                if not chk.check(rc == 0, "threshold scan %s psi %.4f n %d exits 0: %s" % (quad, psi, n, se[-300:])):
                    chk.finish()
                d = json.loads(so)
                for k1, lam in zip(d["values"], d["lambda_min_shape"]):
                    want = bound_state(k1, psi)
                    chk.check(want is not None and want < 0, "psi %.4f k1 %.1f: a bound state exists (beta^2 > a c): %r" % (psi, k1, want))
                    errs[(k1, n)] = abs(lam - want) / abs(want)
                    print("%s psi %.4f k1 %.1f n %d: lambda_min_shape %.7f, bound state %.7f, rel. error %.2e" % (quad, psi, k1, n, lam, want, errs[(k1, n)]))
            for k1 in (0.0, 0.1):
                ratio = errs[(k1, 200)] / errs[(k1, 400)]
                chk.check(3.5 <= ratio <= 4.5, "%s psi %.4f k1 %.1f: error ratio n 200 -> 400 %.2f in [3.5, 4.5]" % (quad, psi, k1, ratio))
                chk.check(errs[(k1, 400)] < BOUND[quad], "%s psi %.4f k1 %.1f: rel. error %.2e < %g at n = 400" % (quad, psi, k1, errs[(k1, 400)], BOUND[quad]))
    chk.finish()


if __name__ == "__main__":
    main()
