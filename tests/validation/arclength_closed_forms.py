"""arclength_closed_forms: closed-form energies of prescribed overhanging meridians
(scripts/arclength_closed_forms.py; issue 16, docs/model.md "The arclength gauge").

Usage: arclength_closed_forms.py SCRIPT REFERENCE
  SCRIPT     scripts/arclength_closed_forms.py
  REFERENCE  scripts/arclength_reference.py (an independent evaluator of the same energy)

1. `SCRIPT --selftest` exits 0 and says "all passed" (closed forms against quadrature).
2. `SCRIPT --n 8`: every case has 9 phi nodes, equal to the zone's parametrization written
   again here (theta = 2 atan(tan(theta0/2) e^(T x)), R sin theta0 = Delta), ends r = Delta,
   r = 1, z = 0, an overhang (max |phi| > 90 deg), energy = annulus + core, the core energy
   equal to model.md's F_core at phi_nodes[0], moduli nonzero and distinct.
3. The energy of each case agrees to 1e-12 with REFERENCE's discrete energy (Chebyshev
   degree 64, its own g and F_core) of that meridian: a second implementation of g.
"""
import importlib.util
import json
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, run  # noqa: E402

SCRIPT, REFERENCE = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
N = 8


def load_reference():
    sys.path.insert(0, os.path.dirname(REFERENCE))
    spec = importlib.util.spec_from_file_location("arclength_reference", REFERENCE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def theta_of_x(R, Delta, T, x):
    th0 = math.asin(Delta / R)
    return 2 * np.arctan(math.tan(th0 / 2) * np.exp(T * np.asarray(x)))


def check_case(chk, ref, c):
    name, R, Delta, T, psi, m = c["name"], c["R"], c["core_radius"], c["T"], c["psi"], c["moduli"]
    phi = np.array(c["phi_nodes"])
    chk.check(len(phi) == N + 1 and len(c["r_nodes"]) == N + 1, "%s: %d phi nodes" % (name, len(phi)))
    want = -theta_of_x(R, Delta, T, np.arange(N + 1) / N)
    chk.check(np.abs(phi - want).max() <= 1e-14, "%s: phi nodes = -2 atan(tan(theta0/2) e^(T x))" % name)
    chk.check(abs(c["r_nodes"][0] - Delta) <= 1e-14 and abs(c["r_nodes"][-1] - 1) <= 1e-14 and abs(c["z_nodes"][-1]) <= 1e-14,
              "%s: r(0) = Delta, r(1) = 1, z(1) = 0" % name)
    chk.check(c["max_abs_phi_deg"] > 90 and abs(math.degrees(abs(phi[-1])) - c["max_abs_phi_deg"]) <= 1e-10,
              "%s: overhang, max |phi| %.6f deg at the edge" % (name, c["max_abs_phi_deg"]))
    chk.check(abs(c["energy"] - c["annulus_energy"] - c["core_energy"]) <= 1e-14 * c["energy"], "%s: energy = annulus + core" % name)
    p0 = phi[0]
    core = 2 * math.pi * m["kB"] * (1 - math.cos(p0)) + 2 * math.pi * m["sigma"] * Delta ** 2 / (1 + math.cos(p0))
    chk.check(abs(core - c["core_energy"]) <= 1e-13 * core, "%s: core energy = F_core(phi_nodes[0])" % name)
    vals = [m[k] for k in ("kB", "sigma", "k1", "k2", "k3")]
    chk.check(all(v != 0 for v in vals) and len(set(vals)) == 5, "%s: moduli nonzero and distinct" % name)
    disc = ref.Disc(64)
    prob = ref.Problem(disc, dict(m, Delta=Delta), "prescribed", None, None, phase=psi)
    E = prob.evaluate(prob.pack(-theta_of_x(R, Delta, T, disc.xn), np.full(disc.N + 1, psi)), order=0)[0]
    d = abs(E - c["energy"]) / c["energy"]
    print("%s: energy %.15f, arclength_reference %.15f, relative diff %.1e" % (name, c["energy"], E, d))
    chk.check(d <= 1e-12, "%s: energy agrees with arclength_reference (relative %.1e)" % (name, d))


def main():
    chk = Checker("arclength_closed_forms")
    ref = load_reference()
    with TempDir("nm_closed_forms_") as tmp:
        rc, so, se = run([sys.executable, SCRIPT, "--selftest"], cwd=tmp, timeout=60)
        chk.check(rc == 0 and "selftest: all passed" in so, "selftest exits 0, all passed (exit %d): %s" % (rc, (so + se)[-400:]))
        rc, so, se = run([sys.executable, SCRIPT, "--n", str(N)], cwd=tmp, timeout=60)
        if chk.check(rc == 0 and so.lstrip().startswith("{"), "--n %d prints JSON (exit %d): %s" % (N, rc, se[-300:])):
            cases = json.loads(so)["cases"]
            chk.check(len(cases) >= 6 and {c["psi"] for c in cases} >= {0.0, math.pi / 4, math.pi / 2},
                      "%d cases, psi in {0, pi/4, pi/2}" % len(cases))
            for c in cases:
                check_case(chk, ref, c)
    chk.finish()


if __name__ == "__main__":
    main()
