#!/usr/bin/python3
"""nemamorph analytic: the JSON values against the paper's formulas evaluated here.

Fig. 2c moduli (kB = sigma = 0.1, k1 = 0.5, k2 = 0.1, k3 = 0.4), Delta = 0.01, psi = 0:
eq:m2SI, eq:FSI + F_core at that slope, the SI-consistent B and Eq. 5, SI eq:43.
"""
import json
import math
import subprocess
import sys

EXE = sys.argv[1]
kB, sigma, k1, k2, k3, D = 0.1, 0.1, 0.5, 0.1, 0.4, 0.01
d = json.loads(subprocess.run([EXE, "analytic", "-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4",
                               "-summary_format", "json"], check=True, capture_output=True, text=True).stdout)
L, M = 2 * math.pi * math.log(1 / D), math.pi * (1 - D * D)
m2 = (L * (k1 - kB / 2) - M * sigma) / (L * kB / 4 + M * sigma)          # eq:m2SI at psi = 0
u = math.sqrt(1 + m2)
fsi = L * k1 / u + L * (kB / 4) * m2 / u + M * sigma * u                   # eq:FSI at psi = 0
phi0 = math.atan(math.sqrt(m2))
core = 2 * math.pi * kB * (1 - math.cos(phi0)) + 2 * math.pi * sigma * D * D / (1 + math.cos(phi0))
want = {"L": L, "M": M, "cone_slope2": m2, "cone_energy": fsi, "cone_total_energy": fsi + core,
        "B": 4 * M * sigma / (L * kB), "eq5_k1": kB / 2 + sigma * (1 - D * D) / (2 * math.log(1 / D)),
        "stability_threshold_k1": kB / 2, "flat_energy": L * k1 + math.pi * sigma}
passed = failed = 0
for key, value in want.items():
    ok = abs(d[key] - value) <= 1e-12 * abs(value)
    passed += ok
    failed += not ok
    print(f"{'PASS' if ok else 'FAIL'} {key}: got {d[key]!r}, want {value!r}")
print(f"{passed} passed, {failed} failed")
sys.exit(failed != 0)
