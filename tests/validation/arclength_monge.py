"""arclength_monge: on every scene whose Monge-gauge minima are interior (Fig. 1d, 1e,
2c, 2d - its spiral cone and its flat vortex -, 3c, 4d; model.md's reference rows are
Fig. 2c, 2d, 3c), `-gauge arclength` finds every Monge minimum again - the same state
label - with the same continuum energy (extrapolated, 1e-8 relative) and apex height
(1e-6 absolute), and the same answer. Issue 16, acceptance item 1.

Usage: arclength_monge.py NM_EXE OPTIONS_DIR

Why these tolerances hold, independently of the program: both gauges discretize the same
continuum energy (docs/model.md, "Reduction to the Monge form": an interior Monge state is
a state of the arclength problem with the same energy), with P1 elements whose error
expands in even powers of h (observed order 2.00 in both gauges on Fig. 2c,
docs/validation.md). Two Richardson steps over n = 200, 400, 800 (h^2 then h^4) leave
o(h^4); the gap between the gauges is then the sum of two such remainders. model.md's
14-digit values of Fig. 2c, 2d and 3c (an independent spectral solver) are checked too, so
that agreement of the gauges cannot hide a shared error.

Also: a state the Monge gauge holds only on its bound (gauge_limited or near it) is not
compared (that is what the arclength gauge is for: tests/validation/arclength_overhang.py).
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testlib import Checker, run  # noqa: E402

EXE, OPTIONS = sys.argv[1], sys.argv[2]
SCENES = ["fig1d", "fig1e", "fig2c", "fig2d", "fig3c", "fig4d"]
NS = (200, 400, 800)
# docs/model.md, "Continuum reference values to 14 digits"
REFERENCE = {("fig2c", "conical aster"): (7.7809987103021, 2.9061272265872), ("fig3c", "pointy aster"): (9.5144406224565, 1.5592254332693), ("fig2d", "pointy spiral-to-aster"): (8.6238558580710, 0.46699543426940)}
ck = Checker("arclength_monge")


def solve(scene, gauge, n):
    argv = [EXE, "solve", "-options_file", os.path.join(OPTIONS, scene + ".opts"), "-n", str(n), "-gauge", gauge, "-summary_format", "json", "-quiet"]
    code, out, err = run(argv, timeout=300)
    ck.check(code == 0, "%s %s n %d: exit %d (%s)" % (scene, gauge, n, code, err.strip()[-300:]))
    return json.loads(out) if code == 0 else None


def romberg(values):
    """two Richardson steps, h^2 then h^4, over values at n, 2n, 4n"""
    r1 = [values[k + 1] + (values[k + 1] - values[k]) / 3 for k in range(2)]
    return r1[1] + (r1[1] - r1[0]) / 15


def extrapolated_states(scene, gauge):
    """state label -> (energy, apex, interior) extrapolated over NS, for the states every n finds"""
    runs = [solve(scene, gauge, n) for n in NS]
    if None in runs:
        return {}, None
    states = {}
    for m in runs[-1]["minima"]:
        chain = []
        for r in runs:
            same = [x for x in r["minima"] if x["state"] == m["state"]]
            if not same:
                break
            chain.append(min(same, key=lambda x: abs(x["energy"] - m["energy"])))
        if len(chain) < len(NS):
            continue
        interior = not any(x["gauge_limited"] or x["near_gauge_bound"] or x["overhang"] for x in chain)
        states[m["state"]] = (romberg([x["energy"] for x in chain]), romberg([x["apex_height"] for x in chain]), interior)
    return states, runs[-1]["state"]


for scene in SCENES:
    monge, monge_answer = extrapolated_states(scene, "monge")
    arc, arc_answer = extrapolated_states(scene, "arclength")
    ck.check(monge_answer is not None and monge_answer == arc_answer, "%s: the answers are the same state (monge %s, arclength %s)" % (scene, monge_answer, arc_answer))
    compared = 0
    for state, (energy, apex, interior) in sorted(monge.items()):
        if not interior:
            continue
        ck.check(state in arc, "%s: the Monge minimum '%s' is found in the arclength gauge (found: %s)" % (scene, state, sorted(arc)))
        if state not in arc:
            continue
        compared += 1
        ea, aa, _ = arc[state]
        rel = abs(ea - energy) / abs(energy)
        print("%s %-28s F monge %.12f arclength %.12f (rel %.1e), apex %.9f %.9f (%.1e)" % (scene, state, energy, ea, rel, apex, aa, abs(aa - apex)))
        ck.check(rel <= 1e-8, "%s '%s': extrapolated energies agree to 1e-8 relative (got %.2e)" % (scene, state, rel))
        ck.check(abs(aa - apex) <= 1e-6, "%s '%s': extrapolated apex heights agree to 1e-6 (got %.2e)" % (scene, state, abs(aa - apex)))
        if (scene, state) in REFERENCE:
            fr, zr = REFERENCE[(scene, state)]
            for gauge, (e, a) in (("monge", (energy, apex)), ("arclength", (ea, aa))):
                ck.check(abs(e - fr) <= 1e-8 * fr and abs(a - zr) <= 1e-6, "%s '%s' %s: model.md's continuum F %.13f, zeta(0) %.13f (got %.12f, %.9f)" % (scene, state, gauge, fr, zr, e, a))
    ck.check(compared > 0, "%s: at least one interior Monge minimum compared" % scene)
ck.finish()
