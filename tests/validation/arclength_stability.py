"""arclength_stability: stability in the arclength gauge (issue 16, acceptance item 5):
the flat state's spectrum and the threshold of both gauges.

Usage: arclength_stability.py NM_EXE OPTIONS_DIR

The arclength gauge's unknowns are (phi_i, psi_i) with T and ln r eliminated, so its
Hessian is the reduced one: no gauge mode and no constraint to project out. On the flat
state (phi = 0) both gauges discretize the same quadratic form with P1 elements on the
same nodes (the arclength grid x = tau/T is the Monge log grid): the director block is
the same matrix (the same density terms at phi = 0, per unit t; agreement to rounding),
and the shape eigenvalues differ by the two discretizations' O(h^2) errors, so their
difference falls by 4 per doubling of n (checked: ratio in [3, 5] from n = 100 to 200 and
200 to 400). The critical values of `threshold` (the flat state's lowest shape eigenvalue
crossing zero), extrapolated with -solve_richardson, agree to 1e-9 relative. And bnls
(TAO's Newton type on the shell) converges from every start of Fig. 2c.
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testlib import Checker, run  # noqa: E402

EXE, OPTIONS = sys.argv[1], sys.argv[2]
ck = Checker("arclength_stability")


def json_run(argv):
    code, out, err = run([EXE] + argv + ["-summary_format", "json"], timeout=300)
    ck.check(code == 0, "%s: exit %d (%s)" % (" ".join(argv), code, err.strip()[-300:]))
    return json.loads(out) if code == 0 else None


for scene in ("fig2c", "fig3c"):
    diffs = {}
    for n in (100, 200, 400):
        spectra = {}
        for gauge in ("monge", "arclength"):
            d = json_run(["stability", "-options_file", os.path.join(OPTIONS, scene + ".opts"), "-n", str(n), "-gauge", gauge, "-stability_nev", "3"])
            if d:
                spectra[gauge] = [(p["block"], p["lambda"]) for p in d["eigenpairs"]]
                ck.check(d["gauge"] == gauge and d["spectrum_converged"], "%s n %d %s: the flat spectrum converged" % (scene, n, gauge))
        if len(spectra) < 2:
            continue
        for block in ("shape", "director"):
            lm = sorted(v for b, v in spectra["monge"] if b == block)
            la = sorted(v for b, v in spectra["arclength"] if b == block)
            ck.check(len(lm) == len(la) and len(lm) > 0, "%s n %d: %s eigenvalues in both gauges (%s, %s)" % (scene, n, block, lm, la))
            for k, (a, b) in enumerate(zip(lm, la)):
                if block == "director":
                    ck.check(abs(a - b) <= 1e-10 * max(1.0, abs(a)), "%s n %d: director eigenvalue %d the same in both gauges (%.12g, %.12g)" % (scene, n, k, a, b))
                else:
                    diffs.setdefault(k, []).append(abs(a - b))
                    ck.check(abs(a - b) <= 1e-4 * max(1.0, abs(a)), "%s n %d: shape eigenvalue %d agrees to the discretization error (%.10g, %.10g)" % (scene, n, k, a, b))
    for k, d in sorted(diffs.items()):
        print("%s shape eigenvalue %d: |monge - arclength| at n = 100, 200, 400: %s" % (scene, k, ["%.3e" % x for x in d]))
        if len(d) == 3 and min(d) > 1e-12:
            for j in range(2):
                ck.check(3.0 <= d[j] / d[j + 1] <= 5.0, "%s shape eigenvalue %d: the gap between the gauges falls like n^-2 (ratio %.2f)" % (scene, k, d[j] / d[j + 1]))

for scene, param, rng in (("fig2c", "k1", "0,3"), ("fig3c", "kB", "0,3")):
    crit = {}
    for gauge in ("monge", "arclength"):
        d = json_run(["threshold", "-options_file", os.path.join(OPTIONS, scene + ".opts"), "-n", "200", "-gauge", gauge, "-threshold_param", param, "-threshold_range", rng, "-threshold_tol", "1e-12", "-solve_richardson"])
        if d:
            crit[gauge] = d["critical_extrapolated"]
    if len(crit) == 2:
        rel = abs(crit["monge"] - crit["arclength"]) / abs(crit["monge"])
        print("%s critical %s extrapolated: monge %.12g arclength %.12g (rel %.1e)" % (scene, param, crit["monge"], crit["arclength"], rel))
        ck.check(rel <= 1e-9, "%s: the extrapolated critical %s agrees in both gauges to 1e-9 (got %.2e)" % (scene, param, rel))
# TAO's Newton type on the exact MATSHELL Hessian (docs/model.md, "The C implementation"):
# its LU preconditioner needs the positive-definite shift (STCG stops at once on an
# indefinite one: the flat start of Fig. 2c, a saddle, then stalled 2900 iterations) and
# the trust radius 1 (the dome start's first step to radius 100 left the domain): with both,
# every start of Fig. 2c converges, in at most 30 iterations
d = json_run(["solve", "-options_file", os.path.join(OPTIONS, "fig2c.opts"), "-n", "200", "-gauge", "arclength", "-tao_type", "bnls", "-solve_polish", "false", "-quiet"])
if d:
    its = [m["iterations"] for m in d["minima"] + d["saddles"]]
    ck.check(not d["failed_starts"] and d["converged"] and max(its) <= 30, "Fig. 2c with bnls: every start converges without the polish, in at most 30 iterations (failed %d, iterations %s)" % (len(d["failed_starts"]), its))
ck.finish()
