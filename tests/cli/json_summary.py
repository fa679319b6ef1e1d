"""cli_json: -summary_format json prints exactly one JSON object on stdout.

Usage: json_summary.py NM_EXE

Scene: Fig. 2d of docs/model.md (k1 0.65, k2 0.1, k3 0.25), n = 100, starts flat and
cone with psi 0, 0.8, 1.5: it has several minima (model.md: the flat vortex and the
spiral cone), so the sort order is tested on more than one entry.

A second run where no start converges must still print one object, with
"converged": false, no minima and the failed start as the answer.

Besides the layout, two numbers are checked against model.md:
 - the flat vortex, when found: psi = pi/2 and phi = 0 everywhere are exact nodal
   values, so its discrete energy is known in closed form for the documented scheme
   (the default two-point Gauss rule in t = ln r, points t_i + (1/2 -+ 1/(2 sqrt 3)) h
   with weights h/2, per unit t the density f r^2 / cos(phi) = k3 + sigma r_q^2, plus
   F_core(0) = pi sigma Delta^2), to rounding: 1e-9 relative;
   and it is L k3 + pi sigma = 7.5479437 (model.md) to O(h^2): 1e-4 relative.
 - the lowest minimum is the flat vortex, and the spiral cone (F = 8.62385586 in the
   continuum, 1e-4 relative at n = 100) is found too (model.md).
"""
import json
import math
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, rel_diff, run

EXE = sys.argv[1]
N = 100
K1, K2, K3, KB, SIGMA, DELTA = 0.65, 0.1, 0.25, 0.1, 0.1, 0.01
ARGS = ["-k1", str(K1), "-k2", str(K2), "-k3", str(K3), "-n", str(N), "-starts", "flat,cone", "-start_phases", "0,0.8,1.5", "-summary_format", "json"]
TOP = ["converged", "energy", "apex_height", "psi_center", "psi_edge", "phi_core", "max_abs_phi", "gauge_limited", "state", "n", "grid", "quadrature", "core_radius", "tao_type", "iterations", "minima"]
PER_MIN = ["energy", "apex_height", "psi_center", "psi_edge", "state", "converged"]


def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def director(p):
    return "aster" if p <= 0.05 else ("vortex" if p >= math.pi / 2 - 0.05 else "spiral")


def flat_vortex_discrete():
    h = math.log(1 / DELTA) / N
    points = (0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0))
    s = sum(0.5 * (K3 + SIGMA * math.exp(2 * (math.log(DELTA) + (i + xi) * h))) for i in range(N) for xi in points)
    return 2 * math.pi * h * s + math.pi * SIGMA * DELTA ** 2


def main():
    chk = Checker("cli_json")
    rc, so, se = run([EXE] + ARGS)
    if not chk.check(rc == 0, "exit 0, got %d: %s" % (rc, se[-2000:])):
        chk.finish()
    try:
        js = json.loads(so)  # the whole of stdout: one object, nothing else
    except ValueError as e:
        chk.check(False, "stdout must be exactly one JSON object (%s): %r" % (e, so[:800]))
        chk.finish()
    if not chk.check(isinstance(js, dict), "stdout is a JSON object, got %s" % type(js).__name__):
        chk.finish()
    for k in TOP:
        chk.check(k in js, "key %s present" % k)
    if chk.failures:
        chk.finish()

    chk.check(isinstance(js["converged"], bool) and isinstance(js["gauge_limited"], bool), "converged, gauge_limited are booleans")
    for k in ["energy", "apex_height", "psi_center", "psi_edge", "phi_core", "max_abs_phi", "core_radius"]:
        chk.check(is_num(js[k]) and math.isfinite(js[k]), "%s is a finite number: %r" % (k, js[k]))
    chk.check(isinstance(js["n"], int) and js["n"] == N, "n == %d: %r" % (N, js["n"]))
    chk.check(isinstance(js["iterations"], int) and js["iterations"] >= 0, "iterations is a count: %r" % js["iterations"])
    chk.check(js["grid"] == "log", "grid == log (the default): %r" % js["grid"])
    chk.check(js.get("quadrature") == "gauss", "quadrature == gauss (the default): %r" % js.get("quadrature"))
    chk.check(js["core_radius"] == DELTA, "core_radius == 0.01 (the default): %r" % js["core_radius"])
    chk.check(js["tao_type"] == "blmvm", "tao_type == blmvm (the default): %r" % js["tao_type"])
    chk.check(isinstance(js["state"], str) and js["state"], "state is a non-empty string")
    chk.check(js["converged"] is True, "converged")
    chk.check(0 <= js["max_abs_phi"] <= math.pi / 2 and abs(js["phi_core"]) <= js["max_abs_phi"], "0 <= |phi_core| <= max_abs_phi <= pi/2")

    minima = js["minima"]
    if not chk.check(isinstance(minima, list) and len(minima) >= 2, "minima is a list of at least 2 (flat vortex and spiral cone): %r" % minima):
        chk.finish()
    for i, m in enumerate(minima):
        for k in PER_MIN:
            chk.check(k in m, "minima[%d] has %s" % (i, k))
        if all(k in m for k in PER_MIN):
            chk.check(is_num(m["energy"]) and math.isfinite(m["energy"]), "minima[%d].energy finite" % i)
            chk.check(m["converged"] is True, "minima[%d] converged (only converged states are minima)" % i)
            chk.check(isinstance(m["state"], str) and m["state"], "minima[%d].state non-empty" % i)
    if chk.failures:
        chk.finish()
    # the label rules of docs/model.md that the summary's numbers determine: "flat"
    # when max |phi| < 1e-3, and the director word from psi(1) (edge), psi(Delta) (centre)
    for i, m in enumerate(minima):
        words = m["state"].split(" ")
        flat = m["max_abs_phi"] < 1e-3
        chk.check((words[0] == "flat") == flat, "minima[%d] %r: shape word flat iff max |phi| < 1e-3 (%r)" % (i, m["state"], m["max_abs_phi"]))
        edge, centre = director(m["psi_edge"]), director(m["psi_center"])
        want = edge if edge == centre else edge + "-to-" + centre
        chk.check(len(words) == 2 and words[1] == want, "minima[%d] %r: director word %r (psi_edge %r, psi_center %r)" % (i, m["state"], want, m["psi_edge"], m["psi_center"]))
    energies = [m["energy"] for m in minima]
    chk.check(all(a <= b for a, b in zip(energies, energies[1:])), "minima sorted by energy: %s" % energies)
    # the top-level answer is the lowest minimum
    for k in ["energy", "apex_height", "psi_center", "psi_edge", "state", "converged"]:
        chk.check(js[k] == minima[0][k], "top-level %s == minima[0].%s (%r vs %r)" % (k, k, js[k], minima[0][k]))

    # model.md: the flat vortex is the lowest state of this scene
    fv = [m for m in minima if abs(m["apex_height"]) < 1e-8 and abs(m["psi_center"] - math.pi / 2) < 1e-6 and abs(m["psi_edge"] - math.pi / 2) < 1e-6]
    if chk.check(len(fv) == 1, "exactly one flat vortex (apex 0, psi = pi/2) among the minima: %s" % [(m["state"], m["apex_height"], m["psi_center"]) for m in minima]):
        Fd, Fc = flat_vortex_discrete(), 2 * math.pi * math.log(1 / DELTA) * K3 + math.pi * SIGMA
        chk.check(rel_diff(fv[0]["energy"], Fd) < 1e-9, "flat vortex energy %r == Gauss-rule value %r" % (fv[0]["energy"], Fd))
        chk.check(rel_diff(fv[0]["energy"], Fc) < 1e-4, "flat vortex energy %r == L k3 + pi sigma = %r to O(h^2)" % (fv[0]["energy"], Fc))
        chk.check(fv[0] is minima[0], "the flat vortex is the lowest minimum (model.md)")
    # model.md reference: the spiral cone of Fig. 2d, F = 8.62385586 (1e-4 relative at n = 100)
    spiral = [m for m in minima if rel_diff(m["energy"], 8.62385586) < 1e-4 and 0 < m["psi_edge"] < math.pi / 2 - 1e-3]
    chk.check(len(spiral) == 1, "the spiral cone (F = 8.62385586, 0 < psi_edge < pi/2) is among the minima: %s" % [(m["state"], m["energy"], m["psi_edge"]) for m in minima])

    # no start converges (one iteration, no polish): still one object, saying so
    # (docs/output.md: the answer is then the lowest failed start, "converged": false)
    rc, so, se = run([EXE, "-n", str(N), "-starts", "cone", "-start_phases", "0", "-tao_max_it", "1", "-solve_polish", "false", "-summary_format", "json"])
    try:
        js = json.loads(so)
    except ValueError as e:
        chk.check(False, "unconverged run: stdout must be exactly one JSON object (%s): %r" % (e, so[:800]))
        chk.finish()
    for k in TOP + ["failed_starts"]:
        chk.check(k in js, "unconverged run: key %s present" % k)
    if chk.failures:
        chk.finish()
    chk.check(js["converged"] is False, "unconverged run: converged is false")
    chk.check(js["minima"] == [], "unconverged run: no minima: %r" % js["minima"])
    fs = js["failed_starts"]
    if chk.check(len(fs) == 1, "unconverged run: one failed start"):
        chk.check(fs[0]["converged"] is False, "unconverged run: the failed start is not converged")
        chk.check(js["energy"] == fs[0]["energy"] and js["state"] == fs[0]["state"], "unconverged run: the answer is the failed start")
    chk.finish()


if __name__ == "__main__":
    main()
