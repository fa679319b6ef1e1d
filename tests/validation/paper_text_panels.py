"""paper_text_panels: Fig. 4b and 4c as the paper's main text describes them (issue 16,
item 5; options/fig4b-text.opts and fig4c-text.opts, where the decision and its reasons
are written; docs/validation.md "Fig. 4b and 4c: the SI table against the main text").

Usage: paper_text_panels.py NM_EXE OPTIONS_DIR

The SI table gives Fig. 4b and 4c the rows of Fig. 3c and 3d (options/fig4b.opts,
fig4c.opts follow it); the main text puts them at the ends of Fig. 4a's k2 axis and says
what they show. The checks are the text's sentences, each against the table's scene:

Fig. 4b, "when k2 is reduced to near zero, the director will locally distort to reduce
splay and introduce twist" (k2 = 0.01, n = 200): the table's scene is a pointy aster
with psi = 0 at every node; the text's is a pointy aster-to-spiral whose phase leaves 0
at the core (psi(Delta) > 0.02), in both gauges, whose energies extrapolated in n
(-solve_richardson) agree to 1e-7 relative (the same continuum state in two
discretizations).

Fig. 4c, "when k2 is increased the cylindrical area is reduced and the spiral is pushed
into the positive Gaussian curvature ... This reduces the induced twist and the height
of the deformation reduces" (k2 = 1, arclength gauge, n = 400): against Fig. 3d (k2 =
1/3) the apex is lower, the share of the area where the meridian is steeper than 80
degrees (the cylinder) is smaller, the share of the spiral region (0.1 < psi < pi/2 -
0.1) with K > 0 is larger, and the twist int T^2 dA is smaller. The answer overhangs, is
no gauge_limited state, is a minimum with lambda_min > 1e-2, lies more than 5 % below
the Monge-gauge answer at the same n, and its largest angle, neck and apex are within
1 % of the independent reference solver's (`scripts/arclength_reference.py fig4c-text
--modes 48,64,80,96 --starts bulb`, Chebyshev in tau, no nemamorph code: 117.41 deg, neck
0.6884, apex 2.1100 at N = 96, moving by 0.03 deg, 0.004 and 0.006 from N = 80; the C
values at n = 400: 117.74, 0.6830, 2.1192; both converge only algebraically here, k3 = 0).
"""
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import h5py  # noqa: E402
import numpy as np  # noqa: E402
from testlib import Checker, run  # noqa: E402

EXE, OPTIONS = sys.argv[1], sys.argv[2]
ck = Checker("paper_text_panels")
REF_ANGLE, REF_NECK, REF_APEX = 117.4107, 0.68843, 2.11000  # arclength_reference.py fig4c-text --modes 48,64,80,96, N = 96


def solve(scene, gauge, n, tmp, extra=()):
    out = os.path.join(tmp, "%s-%s-%d.h5" % (scene, gauge, n))
    argv = [EXE, "solve", "-options_file", os.path.join(OPTIONS, scene + ".opts"), "-n", str(n), "-gauge", gauge, "-summary_format", "json", "-quiet", "-output", out] + list(extra)
    code, stdout, err = run(argv, timeout=300)
    ck.check(code == 0, "%s %s n %d: exit %d (%s)" % (scene, gauge, n, code, err.strip()[-300:]))
    if code != 0:
        ck.finish()
    return json.loads(stdout), out


def shape_facts(h5):
    """Of the answer: the area share steeper than 80 degrees, the share of the spiral
    region on K > 0, and int T^2 dA (the twist energy over k2)."""
    with h5py.File(h5, "r") as f:
        g, k2 = f["state"], float(f["parameters"].attrs["k2"])
        r, z, phi, psi, K = g["r"][:], g["zeta"][:], g["phi"][:], g["psi"][:], g["K"][:]
        area = 2 * math.pi * g["r_mid"][:] * np.hypot(np.diff(r), np.diff(z))
        twist = g["twist"][:]
    phim, psim = 0.5 * (phi[1:] + phi[:-1]), 0.5 * (psi[1:] + psi[:-1])
    steep = np.abs(phim) > math.radians(80)
    spiral = (psim > 0.1) & (psim < math.pi / 2 - 0.1)
    return dict(steep=area[steep].sum() / area.sum(), spiral_on_positive_K=area[spiral & (K > 0)].sum() / area[spiral].sum(), twist=(twist * area).sum() / k2)


with tempfile.TemporaryDirectory() as tmp:
    # Fig. 4b
    table, h5 = solve("fig4b", "monge", 200, tmp)
    with h5py.File(h5, "r") as f:
        psi_max = float(np.max(np.abs(f["state/psi"][:])))
    ck.check(table["state"] == "pointy aster" and psi_max < 1e-8, "fig4b (the SI row, k2 = 1/3): a pointy aster, psi = 0 at every node (got %s, max |psi| %.3g)" % (table["state"], psi_max))
    extrapolated = {}
    for gauge in ("monge", "arclength"):
        d, _ = solve("fig4b-text", gauge, 200, tmp, ["-solve_richardson"])
        ck.check(d["state"] == "pointy aster-to-spiral" and d["psi_center"] > 0.02 and not d["gauge_limited"],
                 "fig4b-text %s: a pointy aster-to-spiral twisting at the core (got %s, psi(Delta) %.4f)" % (gauge, d["state"], d["psi_center"]))
        ck.check(d["richardson"]["trusted"], "fig4b-text %s: the Richardson extrapolation is trusted (%s)" % (gauge, d["richardson"]["remark"]))
        extrapolated[gauge] = d["richardson"]["extrapolated"]
    gap = abs(extrapolated["monge"] - extrapolated["arclength"]) / extrapolated["monge"]
    ck.check(gap <= 1e-7, "fig4b-text: extrapolated energies of the two gauges %.10f, %.10f agree to 1e-7 (%.2e)" % (extrapolated["monge"], extrapolated["arclength"], gap))

    # Fig. 4c
    text, text_h5 = solve("fig4c-text", "arclength", 400, tmp)
    base, base_h5 = solve("fig3d", "arclength", 400, tmp)
    monge, _ = solve("fig4c-text", "monge", 400, tmp)
    deg = 180 / math.pi
    ck.check(text["overhang"] and not any(m["gauge_limited"] for m in text["minima"]), "fig4c-text: the answer overhangs (%.2f deg), no minimum gauge_limited" % (text["max_abs_phi"] * deg))
    ck.check(text["minima"][0]["lambda_min"] > 1e-2, "fig4c-text: the answer is a minimum, lambda_min %.3g > 1e-2" % text["minima"][0]["lambda_min"])
    ck.check(text["energy"] < 0.95 * monge["energy"], "fig4c-text: F %.6f more than 5 %% below the Monge answer's %.6f" % (text["energy"], monge["energy"]))
    for name, got, ref in (("largest angle", text["max_abs_phi"] * deg, REF_ANGLE), ("neck", text["min_radius"], REF_NECK), ("apex", text["apex_height"], REF_APEX)):
        ck.check(abs(got - ref) <= 0.01 * ref, "fig4c-text: %s %.4f within 1 %% of the reference's %.4f" % (name, got, ref))
    a, b = shape_facts(text_h5), shape_facts(base_h5)
    print("fig3d: apex %.4f, %s; fig4c-text: apex %.4f, %s" % (base["apex_height"], b, text["apex_height"], a))
    ck.check(text["apex_height"] < base["apex_height"], "the height reduces: apex %.4f at k2 = 1 against %.4f at k2 = 1/3" % (text["apex_height"], base["apex_height"]))
    ck.check(a["steep"] < b["steep"], "the cylindrical area is reduced: %.3f of the area steeper than 80 deg against %.3f" % (a["steep"], b["steep"]))
    ck.check(a["spiral_on_positive_K"] > b["spiral_on_positive_K"], "the spiral is pushed into K > 0: %.3f of its area against %.3f" % (a["spiral_on_positive_K"], b["spiral_on_positive_K"]))
    ck.check(a["twist"] < b["twist"], "the induced twist is reduced: int T^2 dA %.4f against %.4f" % (a["twist"], b["twist"]))
ck.finish()
