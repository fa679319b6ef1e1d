"""arclength_self_contact: a state whose meridian meets itself is reported and never
taken as a minimum or the answer (issue 16, acceptance item "Self-contact").

Usage: arclength_self_contact.py NM_EXE OPTIONS_DIR

No scene we tried has a self-contacting minimum (docs/validation.md, "The arclength
gauge": with |phi| < pi a crossing needs the meridian to turn back and then wind down
across itself), so the test prescribes one: phi(x) = A sin(3 pi x)(1 - x), psi = 0 on
n = 200 nodes of x = tau/T, Delta = 0.05. Integrated as the program does (the running
integral of cos(phi), two-point Gauss; reimplemented below with numpy), A = 3.1 gives a
meridian whose polyline crosses itself (segments 9 and 102), A = 3.0 one that overhangs
without crossing. The state enters as `-initial_state` (a file with /parameters gauge =
arclength) beside a flat start, with `-tao_gatol 1e3` so that TAO declares both converged
at iteration 0: then the self-contact rule alone decides. Checked: the crossing state is
listed with the failed starts, `self_contact` true, its label ends in "(self-contact)",
converged false; the answer is the flat start's, `self_contact` false; the human summary
counts it; the A = 3.0 state is a minimum with `overhang` true and `self_contact` false.
"""
import json
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testlib import Checker, TempDir, run  # noqa: E402

EXE, OPTIONS = sys.argv[1], sys.argv[2]
N, DELTA = 200, 0.05
ck = Checker("arclength_self_contact")


def meridian(phi):
    """r, z of the program's discretization (docs/model.md, "The C implementation")"""
    h, xi = 1.0 / N, (0.5 - 0.5 / math.sqrt(3), 0.5 + 0.5 / math.sqrt(3))
    at = lambda f, e, q: (1 - xi[q]) * f[e] + xi[q] * f[e + 1]  # noqa: E731
    B = np.concatenate([[0.0], np.cumsum([h * 0.5 * sum(math.cos(at(phi, e, q)) for q in (0, 1)) for e in range(N)])])
    L0 = -math.log(DELTA)
    T = L0 / B[-1]
    rho = -L0 + T * B
    rho[-1] = 0.0
    z = np.zeros(N + 1)
    for e in range(N - 1, -1, -1):
        z[e] = z[e + 1] - sum(h * 0.5 * T * math.exp(at(rho, e, q)) * math.sin(at(phi, e, q)) for q in (0, 1))
    return np.exp(rho), z


def crossing(r, z):
    def side(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    P = list(zip(r, z))
    for i in range(N):
        for j in range(i + 2, N):
            if side(P[j], P[j + 1], P[i]) * side(P[j], P[j + 1], P[i + 1]) < 0 and side(P[i], P[i + 1], P[j]) * side(P[i], P[i + 1], P[j + 1]) < 0:
                return (i, j)
    return None


def state_file(path, amplitude):
    x = np.arange(N + 1) / N
    phi = amplitude * np.sin(3 * np.pi * x) * (1 - x)
    phi[-1] = 0.0
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "nemamorph-solve-2"
        f.create_group("parameters").attrs["gauge"] = "arclength"
        g = f.create_group("state")
        g["r"] = DELTA ** (1 - x)
        g["phi"] = phi
        g["psi"] = np.zeros(N + 1)
    return phi


with TempDir("nm_selfcontact_") as tmp:
    for amplitude, crosses in ((3.1, True), (3.0, False)):
        path = os.path.join(tmp, "loop%.1f.h5" % amplitude)
        phi = state_file(path, amplitude)
        ck.check((crossing(*meridian(phi)) is not None) == crosses, "A = %.1f: the prescribed meridian %s itself (numpy)" % (amplitude, "crosses" if crosses else "does not cross"))
        argv = [EXE, "solve", "-options_file", os.path.join(OPTIONS, "fig3d.opts"), "-core_radius", str(DELTA), "-n", str(N), "-gauge", "arclength", "-initial_state", path, "-starts", "flat", "-start_phases", "0", "-tao_gatol", "1e3", "-solve_polish", "false", "-solve_stability", "false", "-quiet"]
        code, out, err = run(argv + ["-summary_format", "json"], cwd=tmp)
        ck.check(code == 0, "A = %.1f: solve exits 0 (%d: %s)" % (amplitude, code, err.strip()[-300:]))
        if code:
            continue
        d = json.loads(out)
        listed = [m for m in d["minima"] + d["failed_starts"] if m["start"].startswith("file:")]
        ck.check(len(listed) == 1, "A = %.1f: the stored start is listed once (%s)" % (amplitude, [m["start"] for m in listed]))
        if not listed:
            continue
        m = listed[0]
        ck.check(m["overhang"] and m["max_abs_phi"] > math.pi / 2, "A = %.1f: the stored state overhangs (%.1f deg)" % (amplitude, m["max_abs_phi"] * 180 / math.pi))
        if crosses:
            ck.check(m["self_contact"] and not m["converged"] and m["state"].endswith("(self-contact)"), "A = 3.1: reported with self_contact true, not converged, labelled (got %s, %s, %r)" % (m["self_contact"], m["converged"], m["state"]))
            ck.check(m in d["failed_starts"] and all(not x["self_contact"] for x in d["minima"]), "A = 3.1: listed with the failed starts, no minimum has self-contact")
            ck.check(not d["self_contact"] and d["converged"] and d["minima"] and d["minima"][0]["start"].startswith("flat"), "A = 3.1: the answer is the flat start's, without self-contact")
            code, out, _ = run(argv, cwd=tmp)
            ck.check("1 converged state(s) whose meridian meets itself" in out, "A = 3.1: the human summary counts the self-contact state")
        else:
            ck.check(not m["self_contact"] and m["converged"] and m in d["minima"], "A = 3.0: an overhang without self-contact is a minimum (self_contact %s, converged %s)" % (m["self_contact"], m["converged"]))
ck.finish()
