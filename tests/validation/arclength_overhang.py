"""arclength_overhang: the domed states the Monge gauge cannot hold (issue 16, acceptance
items 3 and the deformed-minimum part of 5), solved with `-gauge arclength`.

Usage: arclength_overhang.py NM_EXE OPTIONS_DIR

Fig. 3d and 4c (the same scene: the options files follow the SI table): at n = 200, 400,
800 the number of distinct minima is the same (in the Monge gauge it grows: 7/8/13 with
bnls, the same wall on different nodes, issue 16), none is gauge_limited, and the answer
overhangs (largest tangent angle above 90 deg) with a neck, below the Monge-gauge answer
at the same n by more than 5 %. Its energy falls with n toward the independent reference
scripts/arclength_reference.py (Chebyshev in tau, no nemamorph code; docs/validation.md:
F = 5.1631391 at N = 96, extrapolated about 5.1620, largest angle 111.04 deg, neck 0.6816,
apex 2.2117): k3 = 0 puts psi on its bound psi = 0 over an outer band with a kink, which
limits both solvers to algebraic convergence, so the check is a band: 0 < F_800 - 5.1620
< 3e-3, angle, neck and apex within 1 % of the reference's. The answer is a minimum: its
lowest Hessian eigenvalue on the free unknowns (the reduced space: no gauge mode) is
positive and not near zero.

Fig. 4e (slope 1): the paper's inverted domed state is a stable minimum only with an
overhang (the reference: 114 deg, F = 6.1285706 at N = 96); in the Monge gauge it is not
a minimum (docs/validation.md).
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testlib import Checker, run  # noqa: E402

EXE, OPTIONS = sys.argv[1], sys.argv[2]
ck = Checker("arclength_overhang")


def solve(scene, gauge, n, extra=()):
    argv = [EXE, "solve", "-options_file", os.path.join(OPTIONS, scene + ".opts"), "-n", str(n), "-gauge", gauge, "-summary_format", "json", "-quiet"] + list(extra)
    code, out, err = run(argv, timeout=300)
    ck.check(code == 0, "%s %s n %d: exit %d (%s)" % (scene, gauge, n, code, err.strip()[-300:]))
    return json.loads(out) if code == 0 else None


deg = 180 / math.pi
for scene in ("fig3d", "fig4c"):
    counts, energies = [], []
    for n in (200, 400, 800):
        d = solve(scene, "arclength", n)
        if d is None:
            continue
        counts.append(len(d["minima"]))
        energies.append(d["energy"])
        ck.check(not any(m["gauge_limited"] for m in d["minima"]), "%s n %d: no minimum is gauge_limited" % (scene, n))
        ck.check(d["gauge"] == "arclength" and d["overhang"] and d["max_abs_phi"] > math.pi / 2, "%s n %d: the answer overhangs (largest angle %.2f deg)" % (scene, n, d["max_abs_phi"] * deg))
        ck.check(abs(d["max_abs_phi"] * deg - 111.04) <= 1.1, "%s n %d: largest angle %.2f deg within 1 %% of the reference's 111.04" % (scene, n, d["max_abs_phi"] * deg))
        ck.check(abs(d["min_radius"] - 0.6816) <= 0.007, "%s n %d: neck %.4f within 1 %% of the reference's 0.6816" % (scene, n, d["min_radius"]))
        ck.check(abs(d["apex_height"] - 2.2117) <= 0.022, "%s n %d: apex %.4f within 1 %% of the reference's 2.2117" % (scene, n, d["apex_height"]))
        ck.check(d["minima"][0]["lambda_min"] > 1e-2, "%s n %d: the answer's lowest Hessian eigenvalue %.3g is positive, not near zero" % (scene, n, d["minima"][0]["lambda_min"]))
        if n == 200:
            m = solve(scene, "monge", n)
            if m is not None:
                ck.check(d["energy"] < 0.95 * m["energy"], "%s n %d: the overhang's F %.7f is more than 5 %% below the Monge answer's %.7f" % (scene, n, d["energy"], m["energy"]))
    print("%s: minima counts %s, energies %s" % (scene, counts, energies))
    ck.check(len(set(counts)) == 1 and len(counts) == 3, "%s: the same number of distinct minima at n = 200, 400, 800 (got %s)" % (scene, counts))
    ck.check(len(energies) == 3 and energies[0] > energies[1] > energies[2], "%s: the answer's energy falls with n (%s)" % (scene, energies))
    if energies:
        ck.check(0.0 < energies[-1] - 5.1620 < 3e-3, "%s: F_800 %.7f within the reference's convergence band (5.1620, 5.1650)" % (scene, energies[-1]))

d = solve("fig4e", "arclength", 400)
if d is not None:
    inverted = [m for m in d["minima"] if m["state"].startswith("inverted") and m["overhang"]]
    ck.check(len(inverted) >= 1, "fig4e: an overhanging inverted state is among the minima (%s)" % [(m["state"], m["energy"]) for m in d["minima"]])
    for m in inverted[:1]:
        ck.check(m["stable"] and m["lambda_min"] > 1e-2, "fig4e: the inverted dome is a stable minimum (lambda_min %.3g)" % m["lambda_min"])
        ck.check(abs(m["max_abs_phi"] * deg - 114.0) <= 1.2, "fig4e: its largest angle %.2f deg within 1 %% of the reference's 114" % (m["max_abs_phi"] * deg))
        ck.check(0.0 < m["energy"] - 6.1285706 < 3e-3, "fig4e: its F %.7f within the reference's band (6.12857, 6.13157)" % m["energy"])
ck.finish()
