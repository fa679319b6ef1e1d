"""arclength_reference: the independent arclength-gauge reference solver
(scripts/arclength_reference.py; docs/model.md "The arclength gauge (issue 16)",
docs/validation.md "An arclength reference (issue 16)").

Usage: arclength_reference.py SCRIPT

Checks the script against facts that do not come from it:
1. `selftest --json`: Taylor remainders of its discrete energy at overhanging fields
   (orders 2 and 3), and closed forms derived by hand: the flat disc, an exact cone with
   uniform phase (SI eq:FSI + F_core), spheres cut beyond their equator (edge tangent
   angle 110 and 135 degrees: F to 1e-10 relative, apex R0 (1 - cos theta1), the largest
   angle, the conformal length T, r(edge) = 1), the core cap beyond a hemisphere.
2. Fig. 2c (an interior Monge state) at N = 16, 24, 32: F and zeta(0) agree with
   docs/model.md's 14-digit values, which came from the Monge-gauge spectral solver
   (scripts/spectral_reference.py): two gauges, two discretizations, one continuum
   value. The state is a strict minimum (also with psi free), no overhang, r(edge) = 1.
3. Fig. 3d at N = 16 from the `dome` start (no overhang): the minimum found overhangs with
   a neck and is a strict minimum (issue 16's finding; the Monge gauge cannot reach it).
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
# docs/model.md, "Continuum reference values to 14 digits", Fig. 2c
F_2C, ZETA_2C = 7.7809987103021, 2.9061272265872
TOL = 1e-11  # relative; the values are printed to 14 digits, the script agrees to ~5e-15


def main():
    chk = Checker("arclength_reference")
    with TempDir("nm_arclength_") as tmp:
        rc, so, se = run([PY, SCRIPT, "selftest", "--json"], cwd=tmp, timeout=60)
        chk.check(rc == 0, "selftest exits 0 (exit %d): %s" % (rc, se[-300:]))
        if chk.check(so.lstrip().startswith("{"), "selftest prints its JSON"):
            res = json.loads(so)
            for c in res["checks"]:
                print("%s: %s" % ("ok" if c["ok"] else "FAIL", c["what"]))
                chk.check(c["ok"], c["what"])
            chk.check(res["ok"] and len(res["checks"]) >= 13, "selftest: all %d checks pass" % len(res["checks"]))
        rc, so, se = run([PY, SCRIPT, "fig2c", "--json", "--modes", "16,24,32"], cwd=tmp, timeout=90)
        if chk.check(rc == 0, "fig2c exits 0: %s" % se[-300:]):
            fin = json.loads(so)["final"]
            for key, want in (("energy", F_2C), ("apex_height", ZETA_2C)):
                d = abs(fin[key] - want) / want
                print("fig2c %s: %.14f, docs/model.md %.13f, relative diff %.1e" % (key, fin[key], want, d))
                chk.check(d <= TOL, "fig2c %s %.14f agrees with docs/model.md's %.13f (relative %.1e <= %.0e)" % (key, fin[key], want, d, TOL))
            chk.check(fin["lambda_min"] > 0 and fin["lambda_min_psi_free"] > 0,
                      "fig2c: a strict minimum (lambda_min %.3e, with psi free %.3e)" % (fin["lambda_min"], fin["lambda_min_psi_free"]))
            chk.check(not fin["overhang"] and fin["max_angle_deg"] < 90, "fig2c: no overhang (max angle %.3f deg)" % fin["max_angle_deg"])
            chk.check(abs(fin["edge_radius"] - 1) < 1e-13, "fig2c: r(edge) = 1 (%.16f)" % fin["edge_radius"])
            chk.check(abs(fin["psi_center"]) < 1e-15 and math.isfinite(fin["T"]), "fig2c: the aster (psi = 0 fixed)")
        # 3. Fig. 3d at N = 16 from a start without an overhang: the gauge does not bound phi, and
        # the minimum found overhangs (issue 16): a tangent angle beyond 90 degrees, a neck
        # narrower than the edge, a strict minimum of the reduced problem, an embedded meridian
        rc, so, se = run([PY, SCRIPT, "fig3d", "--json", "--modes", "16", "--starts", "dome"], cwd=tmp, timeout=60)
        fin = json.loads(so)["final"] if rc == 0 else None
        if chk.check(fin is not None, "fig3d exits 0 with an answer (Newton converged): %s" % (so[-300:] + se[-300:])):
            print("fig3d N 16: F %.6f, max angle %.2f deg, neck %s, lambda_min %.3e" % (fin["energy"], fin["max_angle_deg"], fin["neck_radius"], fin["lambda_min"]))
            chk.check(fin["overhang"] and fin["max_angle_deg"] > 100, "fig3d: the minimum overhangs (max angle %.2f deg > 100)" % fin["max_angle_deg"])
            chk.check(fin["neck_radius"] is not None and fin["neck_radius"] < 0.9, "fig3d: a neck below the bulb (r %s < 0.9)" % fin["neck_radius"])
            chk.check(fin["lambda_min"] > 0, "fig3d: a strict minimum of the reduced problem (lambda_min %.3e)" % fin["lambda_min"])
            chk.check(not fin["self_intersecting"] and abs(fin["edge_radius"] - 1) < 1e-13, "fig3d: an embedded meridian ending at r = 1")
    chk.finish()


if __name__ == "__main__":
    main()
