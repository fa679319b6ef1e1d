"""direct_verdict: the stability verdict follows its documented rule (docs/stability.md,
"Verdict"): stable if lambda_min > tol, unstable if lambda_min < -tol, marginal
otherwise, tol = -stability_marginal_tol.

Usage: verdict.py NM_EXE

The flat aster of Fig. 2c's scene (n = 60), unstable (it buckles into the cone), and the
flat vortex of the same scene, stable: `stability` once with the default tolerance
gives lambda_min; then with tol = |lambda_min| / 10 the verdict must be unstable (resp.
stable) and with tol = 10 |lambda_min| marginal, lambda_min itself unchanged.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, rel_diff, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["stability", "-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-n", "60", "-summary_format", "json"]


def spectrum(chk, extra):
    rc, so, se = run([EXE] + SCENE + extra)
    if not chk.check(rc == 0, "stability %s exits 0 (%s)" % (" ".join(extra), se.strip()[:200])):
        return None
    return json.loads(so)


def main():
    chk = Checker("direct_verdict")
    for phase, sign, word in (("0", -1, "unstable"), ("1.5707963267948966", 1, "stable")):
        base = spectrum(chk, ["-phase", phase])
        if base is None:
            continue
        lam = base["lambda_min"]
        if not chk.check(lam * sign > 0, "phase %s: lambda_min %r has the expected sign" % (phase, lam)):
            continue
        for factor, want in ((0.1, word), (10.0, "marginal")):
            js = spectrum(chk, ["-phase", phase, "-stability_marginal_tol", repr(abs(lam) * factor)])
            if js is None:
                continue
            chk.check(rel_diff(js["lambda_min"], lam) < 1e-12, "phase %s, tol %g |lambda|: lambda_min unchanged (%r)" % (phase, factor, js["lambda_min"]))
            chk.check(js["verdict"] == want, "phase %s, lambda_min %.3g, tol %g |lambda|: verdict %s, want %s" % (phase, lam, factor, js["verdict"], want))
    chk.finish()


if __name__ == "__main__":
    main()
