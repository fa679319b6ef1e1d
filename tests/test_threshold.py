#!/usr/bin/python3
"""Threshold searches and saddle detection through the CLI (issue: linear stability).

- aster, sigma = 0, kB = 0.1, k2 = k3 = 0: the critical k1 decreases monotonically toward
  kB/2 = 0.05 (SI eq:43) as Delta goes 1e-2 -> 1e-16, and its extrapolation in
  1/log(1/Delta)^2 is within 2e-3 of 0.05;
- spiral psi = pi/8 (prescribed), k2 = 0, k3 = 0.2, kB = 0.1, sigma = 0: the same approach
  to SI eq:43, 0.0343146 (the formula is evaluated independently here);
- vortex: no crossing for k1 up to 100 kB;
- sigma = 0.1: the crossing moves up at every Delta;
- a saddle (Fig. 2d scene, flat start with psi = 0 ends on a conical aster with psi = 0) is
  listed as a saddle, not a minimum.
"""
import json
import math
import subprocess
import sys

EXE = sys.argv[1]
RADII = "1e-2,1e-4,1e-8,1e-16"
passed = failed = 0


def check(ok, what, got, want):
    global passed, failed
    passed += bool(ok)
    failed += not ok
    print(f"{'PASS' if ok else 'FAIL'} {what}: got {got!r}, want {want}")


def run(*args):
    out = subprocess.run([EXE, *args, "-summary_format", "json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def si_eq43_k1(kB, k2, k3, psi):
    """k1 where k1 cos^2 + k3 (sin^2 - 2 sin^4) = 2 k2 sin^2 cos^2 + kB/2 (SI eq:43)."""
    c2, s2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    return (kB / 2 + 2 * k2 * s2 * c2 - k3 * (s2 - 2 * s2 * s2)) / c2


def approach(name, args, limit):
    d = run("threshold", *args, "-threshold_core_radii", RADII)
    crit = [e["critical_value"] for e in d["by_core_radius"]]
    check(all(c is not None for c in crit), f"{name}: a crossing at every core radius", crit, "all found")
    if any(c is None for c in crit):
        return None
    check(all(a > b for a, b in zip(crit, crit[1:])), f"{name}: critical k1 decreases as Delta -> 0", crit, "decreasing")
    check(all(c > limit for c in crit), f"{name}: critical k1 above the Delta -> 0 limit", crit, f"> {limit}")
    check(abs(d["extrapolated_value"] - limit) <= 2e-3, f"{name}: extrapolation in 1/log(1/Delta)^2", d["extrapolated_value"], f"{limit} +- 2e-3")
    check(abs(d["analytic_value"] - limit) <= 1e-9, f"{name}: analytic_value is SI eq:43", d["analytic_value"], limit)
    return crit


aster = approach("aster sigma=0", ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0"], si_eq43_k1(0.1, 0, 0, 0))
spiral_psi = math.pi / 8
spiral_limit = si_eq43_k1(0.1, 0, 0.2, spiral_psi)
check(abs(spiral_limit - 0.0343146) < 1e-7, "SI eq:43 spiral value", spiral_limit, 0.0343146)
approach("spiral psi=pi/8", ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0.2", "-phase_mode", "prescribed", "-phase", repr(spiral_psi)], spiral_limit)

d = run("threshold", "-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0.2", "-phase", repr(math.pi / 2), "-threshold_range", "0,10")
check(d["critical_value"] is None, "vortex: never unstable for k1 in [0, 100 kB]", d["critical_value"], None)
check(d["analytic_value"] is None, "vortex: SI eq:43 has no crossing either", d["analytic_value"], None)

tension = run("threshold", "-kB", "0.1", "-sigma", "0.1", "-k2", "0", "-k3", "0", "-threshold_core_radii", RADII)
crit_tension = [e["critical_value"] for e in tension["by_core_radius"]]
if aster:
    check(all(t > a for t, a in zip(crit_tension, aster)), "sigma = 0.1 moves the crossing up at every Delta", crit_tension, f"> {aster}")

s = run("solve", "-kB", "0.1", "-sigma", "0.1", "-k1", "0.65", "-k2", "0.1", "-k3", "0.25", "-n", "100",
        "-starts", "flat", "-start_phases", "0", "-tao_type", "bnls")
saddles = s["saddles"]
check(len(saddles) == 1 and saddles[0]["state"].startswith("conical aster") and "(saddle)" in saddles[0]["state"],
      "Fig. 2d conical aster from a psi = 0 start is a saddle", [m["state"] for m in saddles], "one conical aster (saddle)")
check(all(m["lambda_min"] < 0 for m in saddles), "saddle has a negative lambda_min", [m["lambda_min"] for m in saddles], "< 0")
check(all("saddle" not in m["state"] and m["stable"] for m in s["minima"]), "no saddle among the minima", [m["state"] for m in s["minima"]], "stable states")

print(f"{passed} passed, {failed} failed")
sys.exit(failed != 0)
