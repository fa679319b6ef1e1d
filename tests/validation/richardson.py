"""richardson: Richardson extrapolation in the grid (-solve_richardson, docs/output.md,
docs/validation.md) against continuum values that do not come from the run.

Usage: richardson.py NM_EXE

The bracket. For a value with the expansion Q_n = Q + C n^-p + o(n^-p), p = 2 (p = 2k for
elements of order k: both scenes are also run with -fe_order 2, p = 4, below), the
estimate of the error of Q_2n is est = (Q_n - Q_2n)/(2^p - 1). If the effective order
between n and 2n is p' (Q_n - Q = 2^p' (Q_2n - Q)), the true error is
(2^p - 1)/(2^p' - 1) est. tests/test_reference.py holds the scheme to p' in [1.8, 2.2]
on Fig. 2c, which gives a factor in [0.835, 1.21]: the true error of Q_2n must lie in
[0.8, 1.25] est. The extrapolated value keeps 1 - 3/(2^p' - 1) of Q_2n's error, at most
1/20 for p' in [1.967, 2.035]; the documented observed orders on the log grid are 1.998
(Fig. 2c, docs/validation.md) and 2.0 (Fig. 3c: relative errors 1.9e-5, 4.8e-6, 1.2e-6
at n = 100, 200, 400 in docs/benchmarks.md's work-precision table): it must be at least
20 times closer to the reference than Q_2n.

References (none computed here by the program under test at the same n):
- Fig. 2c: F = 7.78099871, shared/docs/model.md (an independent spectral solver), the
  value tests/test_reference.py uses;
- Fig. 3c: F = 9.514440622, docs/benchmarks.md ("Continuum reference"): Richardson of
  converged bnls runs at n = 1600 and 3200 on the log grid; the uniform grid's gives the
  same to 3.5e-9 relative (3e-8 absolute, 1/800 of the error of F at n = 200);
- the threshold of the flat aster, sigma = 0, k2 = k3 = 0: per unit t = ln r the shape
  block is kB/4 phi_t^2 + (kB/4 - k1/2) phi^2 with the Robin terms kB/4 phi^2 at the edge
  and at the core (its cap), docs/stability.md; its lowest mode cos(w (t - T/2)),
  T = ln(1/Delta), is neutral when w tan(w T/2) = 1 and k1 = kB/2 (1 + w^2), solved here
  by bisection.

Also: the formula (2^p - 1, not 2^p + 1), the one-start solve on 2n from the
interpolated answer (fewer iterations than the answer took on n), the flags that say
"not trusted" (a contact edge of psi, the gauge bound, another state on 2n, with
-solve_richardson_observed_order an observed order off 2 on the uniform grid at n = 100),
the text report, the HDF5 attributes, and one-line errors.
"""
import json
import math
import os
import sys

import h5py

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, run  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "scripts"))
from fe_order_study import REF as SPECTRAL_REF  # noqa: E402  (14 digits, scripts/spectral_reference.py)

EXE = sys.argv[1]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OPTS = os.path.join(ROOT, "options")
REF = {"fig2c": 7.78099871, "fig3c": 9.514440622}
BRACKET = (0.8, 1.25)
GAIN = 20.0
N = 100
chk = Checker("richardson")


def solve_json(args, cwd):
    rc, out, err = run([EXE, "solve", *args, "-summary_format", "json"], cwd=cwd)
    chk.check(rc == 0, "solve %s exits 0 (rc %d, stderr %s)" % (" ".join(args), rc, err.strip()[-300:]))
    return json.loads(out) if rc == 0 else None


def check_bracket(what, q2, est, extrap, ref):
    true = q2 - ref
    ratio = true / est if est else float("nan")
    chk.check(BRACKET[0] <= ratio <= BRACKET[1], "%s: true error of the 2n value %.4g = %.4f x the estimate %.4g, want in [%g, %g]" % (what, true, ratio, est, *BRACKET))
    chk.check(abs(extrap - ref) * GAIN <= abs(true), "%s: extrapolated %.12g is %.3g from the reference %.12g, want at least %g times closer than the 2n value (%.3g)" % (what, extrap, abs(extrap - ref), ref, GAIN, abs(true)))
    print("%s: 2n error %.4g, estimate %.4g (ratio %.4f), extrapolated error %.3g" % (what, true, est, ratio, extrap - ref))


def scene(name, tmp, fe_order=1, n=N, ref=REF):
    """Fig. 2c or 3c at n -> 2n with elements of order fe_order (p = 2 fe_order)."""
    p = 2 * fe_order
    d = solve_json(["-options_file", os.path.join(OPTS, name + ".opts"), "-n", str(n), "-fe_order", str(fe_order), "-solve_richardson"], tmp)
    what = name if fe_order == 1 else "%s fe_order %d" % (name, fe_order)
    if not d:
        return
    r = d.get("richardson", {})
    for key in ("energy_2n", "energy_extrapolated", "error_estimate"):
        chk.check(isinstance(d.get(key), float), "%s: JSON %s is a number beside energy (got %r)" % (what, key, d.get(key)))
    chk.check(r.get("trusted") is True and r.get("same_state") is True and r.get("on_bound") is False and r.get("remark") == "",
              "%s: trusted, the same state, not on a bound (got %r)" % (what, r))
    chk.check(r.get("order") == p and r.get("n") == n and r.get("n_2n") == 2 * n, "%s: order %d, n %d and 2n %d (got %r)" % (what, p, n, 2 * n, r))
    chk.check(r.get("state_2n") == d["state"] and r.get("converged_2n") is True, "%s: 2n converged on the same label %s (got %r)" % (what, d["state"], r.get("state_2n")))
    if not all(isinstance(d.get(k), float) for k in ("energy_2n", "energy_extrapolated", "error_estimate")):
        return
    e1, e2 = d["energy"], d["energy_2n"]
    chk.check(r.get("energy") == e1, "%s: richardson.energy is the answer's energy" % what)
    want = e2 + (e2 - e1) / (2**p - 1)
    chk.check(abs(d["energy_extrapolated"] - want) <= 1e-12 * abs(want), "%s: energy_extrapolated = E_2n + (E_2n - E_n)/(2^%d - 1) = %.15g (got %.15g)" % (what, p, want, d["energy_extrapolated"]))
    chk.check(abs(d["error_estimate"] - (e2 - d["energy_extrapolated"])) <= 1e-13 * abs(e2), "%s: error_estimate = energy_2n - energy_extrapolated" % what)
    # grid sequencing: one start from the interpolated answer, already near the minimum
    answer = d["minima"][0]
    chk.check(r.get("iterations_2n", 10**9) < answer["iterations"], "%s: the 2n solve from the interpolated answer takes fewer iterations (%r) than the answer on n (%d)" % (what, r.get("iterations_2n"), answer["iterations"]))
    chk.check(0 <= r.get("field_change", 1) <= 0.05, "%s: the fields moved by %r rad on 2n, want <= 0.05" % (what, r.get("field_change")))
    check_bracket(what, e2, d["error_estimate"], d["energy_extrapolated"], ref[name])


def flat_aster_threshold(kB, delta):
    T = math.log(1.0 / delta)
    a, b = 1e-12, math.pi / T * (1 - 1e-12)  # w tan(w T/2) - 1 goes from -1 to +inf
    for _ in range(200):
        m = 0.5 * (a + b)
        if m * math.tan(m * T / 2) > 1:
            b = m
        else:
            a = m
    w = 0.5 * (a + b)
    return kB / 2 * (1 + w * w)


def threshold(tmp):
    radii = (1e-2, 1e-4)
    rc, out, err = run([EXE, "threshold", "-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0", "-n", str(N), "-threshold_tol", "1e-13", "-threshold_core_radii", ",".join(map(repr, radii)), "-solve_richardson", "-summary_format", "json"], cwd=tmp)
    chk.check(rc == 0, "threshold -solve_richardson exits 0 (stderr %s)" % err.strip()[-300:])
    if rc:
        return
    d = json.loads(out)
    chk.check(d.get("richardson_order") == 2 and d.get("status_2n") == "converged", "threshold: order 2, converged on 2n (got %r, %r)" % (d.get("richardson_order"), d.get("status_2n")))
    rows = d.get("by_core_radius", [])
    chk.check(len(rows) == len(radii), "threshold: one row per core radius")
    for row, delta in zip(rows, radii):
        what = "flat aster threshold k1, Delta %g" % delta
        c1, c2, ex, est = row.get("critical_value"), row.get("critical_2n"), row.get("critical_extrapolated"), row.get("critical_error_estimate")
        if not chk.check(all(isinstance(v, float) for v in (c1, c2, ex, est)), "%s: critical_value, critical_2n, critical_extrapolated, critical_error_estimate are numbers (got %r)" % (what, row)):
            continue
        chk.check(abs(ex - (c2 + (c2 - c1) / 3)) <= 1e-14, "%s: critical_extrapolated = c_2n + (c_2n - c_n)/3" % what)
        check_bracket(what, c2, est, ex, flat_aster_threshold(0.1, delta))
    if rows:
        chk.check(d.get("critical_2n") == rows[0].get("critical_2n") and d.get("critical_extrapolated") == rows[0].get("critical_extrapolated"), "threshold: the top-level critical_2n and critical_extrapolated are the first radius's")
    rc, out, err = run([EXE, "threshold", "-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0", "-n", str(N), "-solve_richardson"], cwd=tmp)
    chk.check(rc == 0 and "Richardson in the grid (order 2)" in out, "threshold: the text report has the Richardson table (rc %d)" % rc)


def untrusted(tmp):
    cases = [
        ("fig3e: psi on pi/2 over part of the membrane", ["-options_file", os.path.join(OPTS, "fig3e.opts")], "psi lies on its bound", "on_bound"),
        ("kB = sigma = 0: a gauge-limited cone", ["-kB", "0", "-sigma", "0", "-starts", "cone", "-start_phases", "0"], "gauge bound", "on_bound"),
        ("fig3d: another state on 2n", ["-options_file", os.path.join(OPTS, "fig3d.opts")], "found another state", "same_state"),
    ]
    for what, args, phrase, flag in cases:
        d = solve_json(args + ["-n", str(N), "-solve_richardson"], tmp)
        if not d:
            continue
        r = d.get("richardson", {})
        chk.check(r.get("trusted") is False and phrase in r.get("remark", ""), "%s: not trusted, remark with \"%s\" (got %r)" % (what, phrase, r.get("remark")))
        chk.check(r.get(flag) is (flag == "on_bound"), "%s: %s is %s" % (what, flag, flag == "on_bound"))
        chk.check(d.get("energy_extrapolated") is None and d.get("error_estimate") is None, "%s: energy_extrapolated and error_estimate are null (got %r, %r)" % (what, d.get("energy_extrapolated"), d.get("error_estimate")))
        chk.check(isinstance(r.get("extrapolated"), float), "%s: the formula's value is kept in richardson.extrapolated" % what)
        rc, out, err = run([EXE, "solve", *args, "-n", str(N), "-solve_richardson"], cwd=tmp)
        chk.check(rc == 0 and "NOT EXTRAPOLATED: " in out and phrase in out and "energy extrapolated" not in out, "%s: the text report says NOT EXTRAPOLATED and prints no extrapolated energy" % what)


def text_hdf5_order(tmp):
    args = ["-options_file", os.path.join(OPTS, "fig2c.opts"), "-n", str(N), "-solve_richardson"]
    d = solve_json(args, tmp)
    rc, out, err = run([EXE, "solve", *args, "-output", "r.h5"], cwd=tmp)
    chk.check(rc == 0, "solve -solve_richardson -output exits 0")
    if d and rc == 0 and chk.check(isinstance(d.get("energy_extrapolated"), float), "fig2c: energy_extrapolated is a number (got %r)" % d.get("energy_extrapolated")):
        chk.check("energy extrapolated %.10f" % d["energy_extrapolated"] in out, "text report prints the extrapolated energy")
        with h5py.File(os.path.join(tmp, "r.h5"), "r") as f:
            a = f["state"].attrs
            for key in ("energy_2n", "energy_extrapolated", "error_estimate"):
                chk.check(key in a and abs(float(a[key]) - d[key]) <= 1e-12 * abs(d[key]), "HDF5 /state attribute %s = JSON's" % key)
            chk.check(int(a.get("richardson_trusted", -1)) == 1 and int(a.get("richardson_order", -1)) == 2 and int(a.get("richardson_n_2n", -1)) == 2 * N, "HDF5 richardson_trusted 1, richardson_order 2, richardson_n_2n")
    d = solve_json(args + ["-solve_richardson_observed_order"], tmp)
    if d:
        r = d["richardson"]
        p, e1, e2, e4 = r.get("observed_order"), r["energy"], r["energy_2n"], r.get("energy_4n")
        if chk.check(all(isinstance(v, float) for v in (p, e1, e2, e4)), "fig2c: observed_order, energy, energy_2n, energy_4n are numbers (got %r)" % r):
            chk.check(1.8 <= p <= 2.2 and r.get("trusted") is True, "fig2c: observed order %r from n, 2n, 4n in [1.8, 2.2], trusted" % p)
            chk.check((e1 - e2) / (e2 - e4) > 0 and abs(p - math.log2((e1 - e2) / (e2 - e4))) <= 1e-9, "fig2c: observed_order = log2((E_n - E_2n)/(E_2n - E_4n))")
            chk.check(abs(e4 - REF["fig2c"]) < abs(e2 - REF["fig2c"]) / 3, "fig2c: E_4n is closer to the reference than E_2n")
    # the uniform grid is not yet in its asymptotic range at n = 100 (docs/validation.md
    # measures its order from n = 400): the observed order must say so
    d = solve_json(["-options_file", os.path.join(OPTS, "fig2c.opts"), "-grid", "uniform", "-n", str(N), "-solve_richardson", "-solve_richardson_observed_order"], tmp)
    if d:
        r = d["richardson"]
        chk.check(r.get("same_state") is True and r.get("on_bound") is False, "fig2c uniform n=%d: the same state on 2n and 4n, no bound" % N)
        chk.check(r.get("trusted") is False and "observed order" in r.get("remark", "") and d.get("energy_extrapolated") is None,
                  "fig2c uniform n=%d: observed order %r outside [1.8, 2.2]: not trusted, energy_extrapolated null (remark %r)" % (N, r.get("observed_order"), r.get("remark")))


def bad_inputs(tmp):
    cases = [
        (["solve", "-n", "60000000", "-solve_richardson", "-output", "no.h5"], "Option -solve_richardson solves on 2n = 120000000 cells"),
        (["solve", "-n", "30000000", "-solve_richardson", "-solve_richardson_observed_order"], "Option -solve_richardson_observed_order solves on 4n = 120000000 cells"),
        (["solve", "-solve_richardson_observed_order"], "Option -solve_richardson_observed_order needs -solve_richardson"),
        (["threshold", "-n", "60000000", "-solve_richardson"], "Option -solve_richardson solves on 2n = 120000000 cells"),
        (["threshold", "-threshold_scan", "k1:0:1:3", "-solve_richardson"], "Option -solve_richardson extrapolates critical values; it does not apply to -threshold_scan"),
        (["sweep", "-solve_richardson", "-sweep_output", "no.h5"], "Option -solve_richardson is not supported by sweep"),
    ]
    for args, phrase in cases:
        rc, out, err = run([EXE, *args], cwd=tmp)
        lines = [line for line in err.splitlines() if line.strip()]
        chk.check(rc != 0 and len(lines) == 1 and phrase in lines[0], "%s: one-line error with \"%s\" (rc %d, stderr %r)" % (" ".join(args), phrase, rc, err[-400:]))
    chk.check(not [f for f in os.listdir(tmp) if f.startswith("no.h5")], "no output file left by the refused runs")
    for cmd in ("solve", "threshold"):
        rc, out, err = run([EXE, cmd, "-help"], cwd=tmp)
        chk.check(rc == 0 and "-solve_richardson" in out, "%s -help lists -solve_richardson" % cmd)


with TempDir("nm_richardson_") as tmp:
    for name in ("fig2c", "fig3c"):
        scene(name, tmp)
        # order 2 elements (p = 4) at n = 96 -> 192: the same bracket holds for an effective
        # order within 0.2 of 4 ((2^4 - 1)/(2^p' - 1) in [0.86, 1.16]; docs/validation.md
        # "Element orders" measures 3.99 and 4.00 for n = 96 -> 192); the errors (1e-8) need
        # the spectral reference's digits
        scene(name, tmp, fe_order=2, n=96, ref=SPECTRAL_REF)
    threshold(tmp)
    untrusted(tmp)
    text_hdf5_order(tmp)
    bad_inputs(tmp)
chk.finish()
