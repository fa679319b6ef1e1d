#!/usr/bin/python3
"""The stress matrix of docs/robustness.md: `solve` and `stability` over extreme but
legal inputs, one axis varied at a time from the Fig. 2c scene (options/fig2c.opts),
plus a few combinations.

Usage:
  stress.py NM_EXE [--fast] [--markdown FILE] [--only ID,ID,...] [--list]

Every row is run with `-summary_format json` under a time limit and classified:
  converged      the answer is a converged minimum (spectrum: converged)
  gauge-limited  converged, but pressing on the gauge bound |phi| <= pi/2 - margin
  saddle         no minimum converged, but a stationary state with a negative
                 Hessian eigenvalue did
  failed         nothing converged: TAO's reason and the projected gradient are
                 given (spectrum: no eigenpair, or eigenvalues missed)
and always flagged as fatal (the run exits non-zero):
  CRASH          killed by a signal, a non-zero exit, a PETSc traceback, or stdout
                 that is not one JSON object: these inputs are all legal
  HANG           the time limit was hit
  NAN            a non-finite number where the report must have a finite one

Each row states the outcomes it may have and why (`why`); a row whose outcome is not
among them is flagged UNEXPECTED and also makes the run exit non-zero, so that the
table and its explanations in docs/robustness.md cannot drift apart. Some rows also
check a number against an independent fact (a closed form, an exact scaling law),
stated next to the check.

--fast runs the rows marked fast: the `stress` test of the default ctest suite. The
full matrix is scripts/stress.sh.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BASE_OPTS = os.path.join(SOURCE, "options", "fig2c.opts")
BASE = {"kB": 0.1, "sigma": 0.1, "k1": 0.5, "k2": 0.1, "k3": 0.4}  # options/fig2c.opts
PI_2 = "1.5707963267948966"
# One Newton start: the fast variant of the base scene (the base itself runs 15
# BLMVM starts); at n >= 1e4 BLMVM's iteration count grows with n, so the n axis uses it.
ONE_NEWTON = ["-tao_type", "bnls", "-starts", "cone", "-start_phases", "0"]
FATAL = ("CRASH", "HANG", "NAN")


class Row:
    def __init__(self, rid, command, args, expect, why, fast=False, check=None, timeout=900):
        self.rid, self.command, self.args = rid, command, args
        self.expect = set(expect.split("|"))
        self.why, self.fast, self.check, self.timeout = why, fast, check, timeout


def fmt(x):
    return "%g" % x


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


# ---- independent facts used by the checks ------------------------------------------

def robin_director_eigenvalue(k1, k3):
    """Lowest director eigenvalue of the flat aster (phi = 0, psi = 0), free edge phase.
    Per unit t = ln r the second variation of the director energy is
    k3 q^2 + (k3 - k1) psi^2 + 2 (k3 - k1) psi q (q = psi_t; twist and bending do not
    enter at phi = 0). The last term is the total derivative (k3 - k1) d(psi^2)/dt, so
    the natural condition is k3 psi_t + (k3 - k1) psi = 0 at both ends, and for k1 > k3
    psi = exp(kappa t), kappa = (k1 - k3)/k3, satisfies it at both ends on any interval:
    an exact mode with eigenvalue (mass 2 pi dt, Hessian twice the quadratic form)
    2 (-k3 kappa^2 + k3 - k1) = -2 k1 (k1 - k3) / k3."""
    return -2.0 * k1 * (k1 - k3) / k3


def check_robin(js, results, tol):
    want = robin_director_eigenvalue(BASE["k1"], BASE["k3"])
    got = js.get("lambda_min_director")
    ok = got is not None and rel(got, want) <= tol
    return ok, "lambda_min_director %s vs -2 k1 (k1 - k3)/k3 = %.6g (rel. tol %g)" % (got, want, tol)


def check_tilt_mode(js, results):
    """kB = sigma = 0, flat aster: per unit t the shape energy is k1 cos(phi) + k3 cos(phi) p^2
    (p = phi_t), second variation k3 p^2 - k1 phi^2 / 2: the constant tilt phi = c (a cone)
    is an exact mode, also of the discrete Hessian (zero difference quotients), with
    eigenvalue -k1."""
    got = js.get("lambda_min_shape")
    ok = got is not None and rel(got, -BASE["k1"]) <= 1e-10
    return ok, "lambda_min_shape %s vs -k1 = %g (1e-10)" % (got, -BASE["k1"])


def check_flat_disc(js, results):
    """k1 = k2 = k3 = 0: the energy is the integral of kB H^2 + sigma over the surface;
    H^2 >= 0 and the area is at least pi (its projection), so the flat disc, pi sigma,
    is the minimum. Discretely the flat energy is the exact cap pi sigma Delta^2 plus
    the default two-point Gauss rule (docs/model.md) for 2 pi sigma int e^(2t) dt over the
    annulus (t = ln r, cells of width h = ln(1/Delta)/n): on one cell the rule gives
    (h/2) (e^(2 t_mid - h/sqrt 3) + e^(2 t_mid + h/sqrt 3)) = h e^(2 t_mid) cosh(h/sqrt 3)
    and the integral e^(2 t_mid) sinh(h), so the rule is exactly
    h cosh(h/sqrt 3)/sinh(h) times the integral (the midpoint rule: h/sinh(h))."""
    want = flat_tension_energy()
    got = js.get("energy")
    ok = got is not None and abs(got - want) <= 1e-12 * want and js.get("state", "").startswith("flat")
    return ok, "energy %s vs pi sigma (Delta^2 + (1 - Delta^2) h cosh(h/sqrt 3)/sinh h) = %.15g (1e-12); state %r" % (got, want, js.get("state"))


def flat_tension_energy(delta=0.01, n=200):
    h = math.log(1.0 / delta) / n
    return math.pi * BASE["sigma"] * (delta ** 2 + (1 - delta ** 2) * h * math.cosh(h / math.sqrt(3.0)) / math.sinh(h))


def check_flat_vortex(js, results):
    """The flat vortex (phi = 0, psi = pi/2): S = T = B2 = H = 0 and r B1 = 1, so per unit
    t the density is k3 + sigma r^2 and the energy 2 pi k3 ln(1/Delta) (the quadrature
    is exact for a constant) plus the tension part of check_flat_disc."""
    want = 2 * math.pi * BASE["k3"] * math.log(100.0) + flat_tension_energy()
    got = js.get("energy")
    ok = got is not None and abs(got - want) <= 1e-12 * want and js.get("state") == "flat vortex"
    return ok, "energy %s vs 2 pi k3 ln(1/Delta) + pi sigma (Delta^2 + (1 - Delta^2) h cosh(h/sqrt 3)/sinh h) = %.15g (1e-12); state %r" % (got, want, js.get("state"))


def check_scaled(base_id, factor, keys, same=()):
    """The energy is linear in (kB, sigma, k1, k2, k3): scaling all five by c scales the
    energy, gradient and Hessian by c and leaves the minimizer and the Newton iterates
    unchanged (with -tao_gatol scaled too). So every number in `keys` is c times the
    same number of row base_id, and every number in `same` (geometry) equal to it, to
    rounding (1e-9)."""
    def check(js, results):
        ref = results.get(base_id)
        if ref is None or ref.js is None:
            return False, "row %s (the unscaled reference) did not run" % base_id
        msgs, ok = [], True
        for k, c in [(k, factor) for k in keys] + [(k, 1.0) for k in same]:
            a, b = js.get(k), ref.js.get(k)
            good = a is not None and b is not None and rel(a, c * b) <= 1e-9
            ok &= good
            msgs.append("%s %s vs %g x %s" % (k, a, c, b))
        return ok, "; ".join(msgs) + " (1e-9)"
    return check


def check_same_energy(other_id):
    """Fixing the edge phase to the value the free solve's answer already has (psi = 0:
    the base answer is an aster) cannot lower the minimum and leaves that answer
    admissible, so the answer and its energy are the same."""
    def check(js, results):
        ref = results.get(other_id)
        if ref is None or ref.js is None:
            return False, "row %s did not run" % other_id
        ok = js.get("energy") is not None and rel(js["energy"], ref.js["energy"]) <= 1e-9
        return ok, "energy %s vs %s of row %s (1e-9)" % (js.get("energy"), ref.js.get("energy"), other_id)
    return check


def check_floor(js, results):
    """Not converged, honestly: the projected gradient it stopped at is reported and is
    above the 10 gatol = 1e-8 that 'converged' requires."""
    fs = js.get("failed_starts") or [{}]
    g = fs[0].get("gradient_norm")
    ok = g is not None and g > 1e-8 and js.get("converged") is False
    return ok, "stopped with projected gradient %s > 1e-8 and converged false" % g


def check_at_floor(js, results):
    """Converged at the rounding floor: the gradient is above gatol = 1e-9 (else the row
    would not test the floor) and within 10 x the floor reported with it."""
    m = (js.get("minima") or [{}])[0]
    g, f = m.get("gradient_norm"), m.get("gradient_floor")
    ok = js.get("converged") is True and g is not None and f is not None and g <= 10 * f
    return ok, "converged with projected gradient %s, rounding floor %s (gradient <= 10 x floor)" % (g, f)


def scaled(factor, extra=()):
    args = []
    for k, v in BASE.items():
        args += ["-" + k, fmt(factor * v)]
    return args + list(extra)


# ---- the matrix ------------------------------------------------------------------------

def matrix():
    rows = []
    S = lambda *a, **k: rows.append(Row(*a, **k))  # noqa: E731

    # base scene
    S("s-base", "solve", [], "converged", "Fig. 2c, the reference scene (conical aster, docs/model.md reference row).")
    S("s-base-newton", "solve", ONE_NEWTON, "converged", "the base scene from one start with Newton: the reference for the scaled rows", fast=True)

    # each modulus from 1e-8 to 1e8 times its base value, the others fixed
    why_ratio = "one modulus 1e-8 to 1e8 times its base value: the ratios decide the answer (flat vortex when bending, tension or splay dominate)"
    why_floor = ("the rounding of the state (eps per unknown) moves the gradient by the Hessian's scale, about eps k3 n/ln(1/Delta) "
                 "per unknown, eps k3 n^1.5/ln(1/Delta) in norm: above TAO's absolute gatol 1e-9, so the run stops at this "
                 "rounding floor (NMProblemGradientFloor, reported as gradient_floor) and counts as converged there "
                 "(docs/model.md, 'Stopping'); with gatol scaled to k3 it converges the ordinary way (c-k3-4e7-gatol)")
    why_special = {
        ("k1", 1e8): "k1 = 5e7: the flat vortex (k1 does not enter it) is found from 10 starts; its projected gradient "
                     "floors at 3.8e-8 > 10 gatol (rounding of k1 cos^2 psi terms at psi = pi/2), which is within the rounding "
                     "floor of a Hessian of scale k1, so it stops there and counts as converged (docs/model.md, 'Stopping'); "
                     "the psi = 0 starts converge to aster saddles (lambda_min -8.7e6), whose escapes BLMVM cannot finish "
                     "(stiffness ratio 1e9). With gatol scaled to k1 the vortex converges the ordinary way (c-k1-5e7-gatol)",
        ("k3", 1e4): why_floor + " (estimate 5e-10; just above gatol, like the large-n rows)",
        ("k3", 1e8): why_floor + " (estimate 5e-6)",
    }
    for name in ["kB", "sigma", "k1", "k2", "k3"]:
        for f in [1e-8, 1e-4, 1e4, 1e8]:
            special = why_special.get((name, f))
            S("s-%s-%g" % (name, f), "solve", ["-" + name, fmt(f * BASE[name])], "converged", special or why_ratio)
    # zeros
    S("s-kB0", "solve", ["-kB", "0"], "converged", "no bending: the Frank terms still bound the cone; the core cap has no bending cost")
    S("s-sigma0", "solve", ["-sigma", "0"], "converged", "no tension (SI Section 1.3 case): the cone of eq:32")
    S("s-kB0-sigma0", "solve", ["-kB", "0", "-sigma", "0"], "gauge-limited",
      "kB = sigma = 0 with a free slope: eq:FSI for the aster is L k1/sqrt(1 + m^2), decreasing in m: "
      "the aster wants a vertical wall, which the Monge gauge cannot represent")
    S("s-kB0-sigma0-newton", "solve", ["-kB", "0", "-sigma", "0"] + ONE_NEWTON, "gauge-limited",
      "as s-kB0-sigma0, from one start: the aster cone's energy falls monotonically towards the wall", fast=True)
    S("s-frank0", "solve", ["-k1", "0", "-k2", "0", "-k3", "0"], "converged", "no Frank energy: the flat disc, pi sigma (every phase is a minimum)")
    S("s-frank0-newton", "solve", ["-k1", "0", "-k2", "0", "-k3", "0"] + ONE_NEWTON, "converged",
      "no Frank energy: the flat disc, energy pi sigma (Delta^2 + (1 - Delta^2) h cosh(h/sqrt 3)/sinh h)", fast=True, check=check_flat_disc)
    # core radius
    for d in ["1e-14", "1e-8", "0.1", "0.5"]:
        S("s-core-" + d, "solve", ["-core_radius", d], "converged", "the log grid gives every decade of r the same cells: any core radius is resolved")
    # clamped slopes
    for m in ["1", "-1", "10", "100"]:
        S("s-slope" + m, "solve", ["-bc_slope", "clamped", "-slope", m], "converged", "a clamped edge slope is an equal bound at the last node")
    S("s-slope1e3", "solve", ["-bc_slope", "clamped", "-slope", "1e3", "-gauge_margin", "5e-4"], "converged|gauge-limited",
      "slope 1e3 (atan = pi/2 - 1.0e-3) is legal once the gauge margin is below 1e-3")
    S("s-slope-1e3", "solve", ["-bc_slope", "clamped", "-slope", "-1e3", "-gauge_margin", "5e-4"], "converged|gauge-limited",
      "as s-slope1e3, downward: no reflection symmetry, so both signs of every start are tried")
    # edge phase
    S("s-psiR0", "solve", ["-bc_phase", "fixed", "-phase_edge", "0"] + ONE_NEWTON, "converged",
      "the base answer is an aster (psi = 0 at the edge): fixing psi_R = 0 keeps it", fast=True, check=check_same_energy("s-base-newton"))
    S("s-psiR0.7", "solve", ["-bc_phase", "fixed", "-phase_edge", "0.7"], "converged", "an edge phase inside (0, pi/2)")
    S("s-psiR-pi2", "solve", ["-bc_phase", "fixed", "-phase_edge", PI_2], "converged", "a vortex edge")
    # n
    S("s-n4", "solve", ["-n", "4"], "converged", "the smallest legal grid: 5 nodes")
    S("s-n4-newton", "solve", ["-n", "4"] + ONE_NEWTON, "converged", "the smallest legal grid, Newton", fast=True)
    S("s-n10", "solve", ["-n", "10"], "converged", "a coarse grid")
    why_large_n = ("at n >= 2e4 gatol = 1e-9 is below the gradient's rounding floor (the rounding of the state moves the "
                   "gradient by about eps k n^1.5/ln(1/Delta) in norm: 1.7e-8 at n = 1e5, 5e-7 at 1e6 by the bound "
                   "NMProblemGradientFloor reports); the Newton state stops at that floor and counts as converged there "
                   "(docs/model.md, 'Stopping')")
    S("s-n1e4", "solve", ["-n", "10000"] + ONE_NEWTON, "converged", "Newton with the direct solve is O(n) per step")
    S("s-n1e5", "solve", ["-n", "100000"] + ONE_NEWTON, "converged", why_large_n, check=check_at_floor)
    S("s-n1e6", "solve", ["-n", "1000000"] + ONE_NEWTON, "converged", why_large_n, timeout=2400, check=check_at_floor)
    # grids
    S("s-uniform", "solve", ["-grid", "uniform"], "converged", "the uniform grid (in r): coarse near the core, still second order")
    S("s-uniform-n1e4", "solve", ["-grid", "uniform", "-n", "10000"] + ONE_NEWTON, "converged|failed", why_large_n)
    # TAO types
    for t in ["bqnls", "bnls", "bntr"]:
        S("s-tao-" + t, "solve", ["-tao_type", t], "converged", "a bound-constrained TAO type on the same callbacks; a stalled start is finished by the Newton polish")
    S("s-tao-nmanneal", "solve", ["-tao_type", "nmanneal", "-starts", "cone", "-start_phases", "0"], "converged",
      "the annealing ends on its temperature rule, far from a stationary point; the Newton polish finishes it")
    S("s-tao-nmanneal-nopolish", "solve", ["-n", "50", "-tao_type", "nmanneal", "-starts", "cone", "-start_phases", "0", "-solve_polish", "false"], "failed",
      "annealing without the polish: a random search stops on its evaluation budget (DIVERGED_MAXFCN) with a projected "
      "gradient far above 1e-8, and 'converged' requires that gradient", fast=True, check=check_floor)
    # combinations
    S("c-scaled1e8-newton", "solve", scaled(1e8, ["-tao_gatol", "1e-1"]) + ONE_NEWTON, "converged",
      "every modulus x 1e8 with gatol x 1e8: the same minimizer, energy x 1e8", fast=True, check=check_scaled("s-base-newton", 1e8, ["energy"], ["apex_height"]))
    S("c-scaled1e-8-newton", "solve", scaled(1e-8, ["-tao_gatol", "1e-17"]) + ONE_NEWTON, "converged",
      "every modulus x 1e-8 with gatol x 1e-8: energy x 1e-8", check=check_scaled("s-base-newton", 1e-8, ["energy"], ["apex_height"]))
    S("c-k3-4e7-newton", "solve", ["-k3", "4e7"] + ONE_NEWTON, "converged",
      "k3 = 1e8 x its base: the gradient's rounding floor (about eps k3 n^1.5/ln(1/Delta) = 5e-6) is far above gatol; "
      "Newton stops at the floor and counts as converged there (docs/model.md, 'Stopping')", fast=True, check=check_at_floor)
    S("c-k3-4e7-gatol", "solve", ["-k3", "4e7", "-tao_gatol", "1e-3", "-polish_tao_gatol", "1e-3"] + ONE_NEWTON, "converged", "the same with gatol scaled to k3 (1e-3): converged")
    S("c-k1-5e7-gatol", "solve", ["-k1", "5e7", "-tao_gatol", "1e-1", "-polish_tao_gatol", "1e-1"], "converged",
      "k1 = 5e7 with both TAO tolerances scaled to k1: the flat vortex converges; the escapes from the aster saddles "
      "stay failed starts (BLMVM does not cross a stiffness ratio of 1e9 in 10000 iterations)", check=check_flat_vortex)
    S("c-kB0-sigma0-slope1", "solve", ["-kB", "0", "-sigma", "0", "-bc_slope", "clamped", "-slope", "1"], "converged|gauge-limited",
      "no bending, no tension, clamped edge slope 1: the wall is still cheaper inside")
    S("c-frank0-uniform", "solve", ["-k1", "0", "-k2", "0", "-k3", "0", "-grid", "uniform"], "converged", "the flat disc on the uniform grid")
    S("c-core1e-14-uniform", "solve", ["-core_radius", "1e-14", "-grid", "uniform"] + ONE_NEWTON, "converged",
      "a core of 1e-14 on the uniform grid: the first cell spans 14 decades of r, coarse but legal")
    S("c-core1e-14-n1e5", "solve", ["-core_radius", "1e-14", "-n", "100000"] + ONE_NEWTON, "converged", why_large_n, check=check_at_floor)

    # stability of the flat state (psi = -phase, default the aster)
    S("t-base", "stability", [], "converged", "the flat aster of Fig. 2c: unstable (its director edge mode)", fast=True,
      check=lambda js, r: check_robin(js, r, 1e-4))
    for name in ["kB", "sigma", "k1", "k2", "k3"]:
        for f in [1e-8, 1e8]:
            fast = (name, f) == ("k1", 1e8)
            S("t-%s-%g" % (name, f), "stability", ["-" + name, fmt(f * BASE[name])], "converged",
              "the Sylvester count confirms the lowest eigenvalue" + (
                  "; regression: at k1 = 5e7 the director edge mode (-8.7e9 on this grid) lay 241 eigenvalues below the "
                  "first target's reach until the Gershgorin target" if fast else ""), fast=fast)
    S("t-kB0", "stability", ["-kB", "0"], "converged", "no bending")
    S("t-kB0-sigma0", "stability", ["-kB", "0", "-sigma", "0"], "converged", "the constant tilt mode has eigenvalue -k1 exactly", fast=True, check=check_tilt_mode)
    S("t-frank0", "stability", ["-k1", "0", "-k2", "0", "-k3", "0"], "converged",
      "no Frank energy: the director block is zero (marginal), the shape block positive", fast=True,
      check=lambda js, r: (js.get("verdict") == "marginal" and abs(js.get("lambda_min_director") or 1) <= 1e-12 and (js.get("lambda_min_shape") or -1) > 0,
                           "verdict %s, lambda_director %s (|.| <= 1e-12), lambda_shape %s (> 0)" % (js.get("verdict"), js.get("lambda_min_director"), js.get("lambda_min_shape"))))
    S("t-k1k2-0", "stability", ["-k1", "0", "-k2", "0"], "converged", "regression: PETSc's LU met a zero pivot here; MUMPS fallback", fast=True)
    S("t-core1e-14", "stability", ["-core_radius", "1e-14"], "converged", "the director edge mode does not depend on Delta", fast=True,
      check=lambda js, r: check_robin(js, r, 1e-3))
    S("t-core0.5", "stability", ["-core_radius", "0.5"], "converged", "a wide core")
    S("t-slope1e3", "stability", ["-bc_slope", "clamped", "-slope", "1e3", "-gauge_margin", "5e-4"], "converged", "the flat state with the edge node clamped to atan(1e3)")
    S("t-vortex", "stability", ["-phase", PI_2], "converged", "the flat vortex (stable for k1 > k3)")
    S("t-spiral", "stability", ["-phase", "0.7"], "converged", "a flat spiral (not stationary in psi; the Hessian is still defined)")
    S("t-psiR-pi2", "stability", ["-bc_phase", "fixed", "-phase_edge", PI_2], "converged", "aster inside, vortex edge node fixed")
    S("t-n4", "stability", ["-n", "4"], "converged", "the smallest grid", fast=True)
    S("t-n1e4", "stability", ["-n", "10000"], "converged", "a fine grid")
    S("t-n1e6", "stability", ["-n", "1000000"], "converged", "the finest grid of the matrix: LU of the band, Sylvester count O(n)", timeout=1800)
    S("t-uniform", "stability", ["-grid", "uniform"], "converged", "the uniform grid")
    S("t-scaled1e8", "stability", scaled(1e8), "converged", "every modulus x 1e8: every eigenvalue x 1e8", fast=True,
      check=check_scaled("t-base", 1e8, ["lambda_min_shape", "lambda_min_director"]))
    S("t-solved", "stability", ["-stability_state", "solved"], "converged", "the spectrum of the solved conical aster")
    return rows


# ---- running and classifying -------------------------------------------------------------

class Result:
    def __init__(self, row):
        self.row, self.js, self.outcome, self.detail = row, None, None, ""
        self.iterations, self.time, self.value = None, None, None
        self.check_ok, self.check_msg = None, ""


def nan_free(obj):
    """True when no number in obj is NaN or infinite (the JSON writer emits null for
    those; a literal NaN/Infinity token would also come out here)."""
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(nan_free(v) for v in obj.values())
    if isinstance(obj, list):
        return all(nan_free(v) for v in obj)
    return True


def classify_solve(res, js):
    states = js["minima"] + js["saddles"] + js["failed_starts"]
    if js["state"] != "none" and js["energy"] is None or any(m["energy"] is None or m["apex_height"] is None for m in states):
        return "NAN", "an energy or apex height is null"
    res.iterations, res.value = js["iterations"], js["energy"]
    if js["converged"]:
        return ("gauge-limited" if js["gauge_limited"] else "converged"), "%s, %d minima" % (js["state"], len(js["minima"]))
    if js["saddles"]:
        s = js["saddles"][0]
        res.value, res.iterations = s["energy"], s["iterations"]
        return "saddle", "%s, lambda_min %.3g; %d failed starts" % (s["state"], s["lambda_min"], len(js["failed_starts"]))
    f = js["failed_starts"][0]
    return "failed", "%s, projected gradient %.1e" % (f["tao_reason"] if not f["polished"] else "%s after %s + polish" % (f["tao_reason"], f["primary_reason"]), f["gradient_norm"])


def classify_stability(res, js):
    if js["eigenvalues"] and any(v is None for v in js["eigenvalues"]):
        return "NAN", "an eigenvalue is null"
    res.value = js["lambda_min"]
    if js["converged"]:
        return "converged", "%s, shape %s, director %s" % (js["verdict"], short(js["lambda_min_shape"]), short(js["lambda_min_director"]))
    return "failed", "%s: %d blocks without eigenpairs, %d eigenvalues missed" % (js["verdict"], js["failed_blocks"], js["missed_below"])


def short(x):
    return "-" if x is None else "%.4g" % x


def run_row(exe, row):
    res = Result(row)
    argv = [exe, row.command, "-options_file", BASE_OPTS, "-summary_format", "json"] + row.args
    t0 = time.time()
    try:
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=row.timeout)
    except subprocess.TimeoutExpired:
        res.time, res.outcome, res.detail = time.time() - t0, "HANG", "no answer within %d s" % row.timeout
        return res
    res.time = time.time() - t0
    out, err = p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")
    if p.returncode != 0 or "PETSC ERROR" in err:
        res.outcome = "CRASH"
        res.detail = ("signal %d" % -p.returncode if p.returncode < 0 else "exit %d" % p.returncode) + ": " + " | ".join(err.strip().splitlines()[-3:])[:300]
        return res
    try:
        js = json.loads(out)
    except ValueError as e:
        res.outcome, res.detail = "CRASH", "stdout is not one JSON object (%s): %r" % (e, out[:200])
        return res
    res.js = js
    if re.search(r"\b(nan|inf|infinity)\b", out, re.I) or not nan_free(js):
        res.outcome, res.detail = "NAN", "a non-finite number in the JSON report"
        return res
    res.outcome, res.detail = (classify_solve if row.command == "solve" else classify_stability)(res, js)
    return res


def verdict(res):
    """'' when the row is as expected, else what is wrong."""
    if res.outcome in FATAL:
        return res.outcome
    if res.outcome not in res.row.expect:
        return "UNEXPECTED (expected %s)" % "|".join(sorted(res.row.expect))
    if res.check_ok is False:
        return "CHECK FAILED"
    return ""


def command_text(row):
    return " ".join(["nemamorph", row.command, "-options_file", "options/fig2c.opts"] + row.args)


def markdown(results, header):
    lines = header + ["", "| id | command | outcome | its | time (s) | energy / lambda_min | detail | why |", "|---|---|---|---|---|---|---|---|"]
    for r in results:
        value = "-" if r.value is None else "%.10g" % r.value
        if r.outcome in ("failed", "saddle") and r.row.command == "solve" and r.value is not None:
            value += " (not converged)" if r.outcome == "failed" else " (saddle)"
        bad = verdict(r)
        check = (" check: %s%s." % ("" if r.check_ok else "FAILED ", r.check_msg)) if r.check_ok is not None else ""
        lines.append("| %s | `%s` | %s%s | %s | %.1f | %s | %s | %s%s |" % (
            r.row.rid, " ".join(r.row.args) or "(base)", r.outcome, (" **%s**" % bad) if bad else "",
            "-" if r.iterations is None else r.iterations, r.time, value, r.detail.replace("|", "/"), r.row.why, check))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("exe")
    ap.add_argument("--fast", action="store_true", help="only the rows marked fast (the ctest subset)")
    ap.add_argument("--markdown", help="write the table to this file")
    ap.add_argument("--only", help="comma-separated row ids")
    ap.add_argument("--list", action="store_true", help="list the rows and exit")
    a = ap.parse_args()
    rows = matrix()
    if a.fast:
        rows = [r for r in rows if r.fast]
    if a.only:
        want = a.only.split(",")
        rows = [r for r in rows if r.rid in want]
    if a.list:
        for r in rows:
            print("%-26s %s%s" % (r.rid, command_text(r), "  [fast]" if r.fast else ""))
        return 0
    load0 = os.getloadavg()
    start = time.time()
    results, by_id = [], {}
    for row in rows:
        res = run_row(a.exe, row)
        if row.check and res.js is not None and res.outcome not in FATAL:
            res.check_ok, res.check_msg = row.check(res.js, by_id)
        results.append(res)
        by_id[row.rid] = res
        bad = verdict(res)
        print("%-4s %-26s %-14s %7.1f s  %s%s" % ("BAD" if bad else "ok", row.rid, res.outcome, res.time, res.detail[:110], ("  <- " + bad) if bad else ""), flush=True)
        if res.check_ok is not None:
            print("       check %s: %s" % ("ok" if res.check_ok else "FAILED", res.check_msg), flush=True)
    elapsed = time.time() - start
    load1 = os.getloadavg()
    nbad = sum(1 for r in results if verdict(r))
    nfatal = sum(1 for r in results if r.outcome in FATAL)
    summary = "%d rows in %.0f s, %d crashes/hangs/NaN, %d other problems (load average %.2f at the start, %.2f at the end)" % (
        len(results), elapsed, nfatal, nbad - nfatal, load0[0], load1[0])
    print(summary)
    if a.markdown:
        header = ["Produced by `%s` (%s)." % ("scripts/stress.sh" if not a.fast else "tests/stress/stress.py --fast", summary),
                  "Base: `nemamorph solve|stability -options_file options/fig2c.opts -summary_format json` plus the options of each row."]
        with open(a.markdown, "w") as fp:
            fp.write(markdown(results, header))
    return 1 if nbad else 0


if __name__ == "__main__":
    sys.exit(main())
