"""offset_boundary: the facts the Eq. 5 offset study (scripts/offset_study.py,
docs/validation.md) rests on, on its Fig. 2a line (kB = sigma = 0.1, k3 = 0.4, k1
varied, k2 = 0.6 - k1), n = 100.

Usage: offset_boundary.py NM_EXE

1. The flat/deformed transition is a supercritical pitchfork, so the nonlinear boundary
   is the linear threshold of the same discrete energy. At Delta = 0.01, with k1* from
   `nemamorph threshold` (the flat aster's lowest shape eigenvalue crosses zero), an
   8-point `nemamorph sweep` line (full multi-start plus continuation) at
   k1* + (j - 3.5) s, s = 4e-4, must give:
   - flat answers below k1*, and no deformed minimum at all there (a subcritical
     transition has a deformed minimum before the threshold); flat and deformed by the
     state labels (flat: max |phi| < 1e-3 rad, docs/model.md);
   - deformed answers above k1* whose apex heights follow the pitchfork's normal form
     h^2 = a (k1 - k1*) (1 + b (k1 - k1*)): h^2 (k1* + 3.5 s) / h^2 (k1* + 0.5 s) = 7
     (1 + 3.5 b s) / (1 + 0.5 b s), within 7 +- 0.35 (5%); the O(k1 - k1*) correction b s
     measured by the study is below 1%, and a jump to a finite height would give a
     ratio near 1;
   - the zero of a linear fit of h^2 on the four deformed points within 0.05 s of k1*:
     the quadratic term is below 1% of h^2 over the points (the study's curvature share),
     which moves the zero of a linear fit by about 1% of the 3 s span, 0.03 s.
2. The linear threshold k1*(Delta) lies below the threshold of the constant mode
   phi = const (the exact cone with its cap), kB/2 + sigma (1 - Delta^2)/(2 ln(1/Delta))
   + kB/ln(1/Delta) + sigma Delta^2/(4 ln(1/Delta)): the Rayleigh quotient of any mode
   bounds the lowest eigenvalue from above, and this one is the closed form of the
   second variation at phi = const (docs/validation.md). Slack 1e-5: the midpoint
   quadrature of the tension term at n = 100 (relative error (h^2)/6 of the term
   sigma/(2 ln(1/Delta)) ~ 0.011, h = ln(1/Delta)/n) is below 1e-5.
3. The offset k1* - Eq. 5 decreases as Delta goes 1e-2 -> 1e-4 -> 1e-8 (the study's
   claim), and at Delta = 0.01 it changes by less than 5% from n = 100 to n = 200 (it is
   not a discretization error).
"""
import json
import math
import os
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, run  # noqa: E402

EXE = sys.argv[1]
KB, SIGMA, K3 = 0.1, 0.1, 0.4
LINE = ["-kB", repr(KB), "-sigma", repr(SIGMA), "-k3", repr(K3), "-bc_slope", "free", "-bc_phase", "free", "-phase_mode", "field", "-tao_type", "bnls"]
S = 4e-4


def json_of(chk, argv):
    rc, so, se = run(argv, timeout=100)
    if not chk.check(rc == 0, "%s exits 0: %s" % (" ".join(argv[1:3]), se[-500:])):
        chk.finish()
    return json.loads(so)


def threshold(chk, delta, n):
    d = json_of(chk, [EXE, "threshold"] + LINE + ["-k2", "0.5", "-threshold_param", "k1", "-threshold_range", "0,0.3", "-threshold_core_radii", repr(delta),
                                                "-threshold_tol", "1e-10", "-n", str(n), "-summary_format", "json"])
    return d["critical_value"]


def eq5(delta):
    """Eq. 5, SI-consistent (docs/analytic.md)."""
    return KB / 2 + SIGMA * (1 - delta ** 2) / (2 * math.log(1 / delta))


def main():
    chk = Checker("offset_boundary")
    k1s = threshold(chk, 0.01, 100)
    chk.check(k1s is not None and 0.05 < k1s < 0.3, "a linear threshold in (0.05, 0.3): %r" % k1s)
    # 1. supercritical: the nonlinear boundary is the linear threshold
    with TempDir("nm_offset_") as d:
        out = os.path.join(d, "line.h5")
        lo, hi = k1s - 3.5 * S, k1s + 3.5 * S
        rc, so, se = run([EXE, "sweep"] + LINE + ["-k2", repr(0.6 - k1s), "-core_radius", "0.01", "-n", "100", "-sweep_space", "line", "-sweep_param", "k1",
                                                  "-sweep_range", "%r,%r" % (lo, hi), "-sweep_points", "8", "-sweep_output", out, "-sweep_quiet"], timeout=100)
        if not chk.check(rc == 0, "sweep exits 0: %s" % se[-500:]):
            chk.finish()
        with h5py.File(out, "r") as f:
            k1 = f["sweep/k1"][:]
            h = np.abs(f["sweep/apex_height"][:])
            good = (f["sweep/converged"][:] == 1) & (f["sweep/stable"][:] == 1)
            labels = [(x.decode() if isinstance(x, bytes) else x) for x in f["sweep/state"][:]]
            off = f["minima/offset"][:]
            mh = np.abs(f["minima/apex_height"][:])
            mlab = [(x.decode() if isinstance(x, bytes) else x) for x in f["minima/state"][:]]
    chk.check(bool(good.all()), "every answer is a converged stable minimum: %s" % labels)
    below, above = k1 < k1s, k1 > k1s
    chk.check(below.sum() == 4 and above.sum() == 4, "4 points on each side of k1* = %.8f: %s" % (k1s, k1))
    for i in np.where(below)[0]:
        chk.check(labels[i].startswith("flat"), "k1 = %.6f below k1*: flat answer (%s, apex %.2e)" % (k1[i], labels[i], h[i]))
        deformed = [(mlab[j], mh[j]) for j in range(off[i], off[i + 1]) if not mlab[j].startswith("flat")]
        chk.check(not deformed, "k1 = %.6f below k1*: no deformed minimum (found %s)" % (k1[i], deformed))
    up = np.where(above)[0]
    for i in up:
        chk.check(h[i] > 1e-3 and not labels[i].startswith("flat"), "k1 = %.6f above k1*: deformed answer (%s, apex %.4f)" % (k1[i], labels[i], h[i]))
    if len(up) == 4 and h[up].min() > 0:
        ratio = (h[up[-1]] / h[up[0]]) ** 2
        chk.check(abs(ratio - 7) <= 0.35, "h^2 at k1* + 3.5 s over h^2 at k1* + 0.5 s: %.4f, want 7 +- 0.35 (h^2 linear in k1 - k1*)" % ratio)
        slope, icpt = np.polyfit(k1[up], h[up] ** 2, 1)
        root = -icpt / slope
        chk.check(abs(root - k1s) <= 0.05 * S, "zero of the linear fit of h^2: %.8f, k1* %.8f (within %.0e)" % (root, k1s, 0.05 * S))
    # 2. and 3. the linear threshold against the constant mode's, and the offset against Delta
    offsets = []
    for delta in (1e-2, 1e-4, 1e-8):
        t = math.log(1 / delta)
        k = k1s if delta == 1e-2 else threshold(chk, delta, 100)
        const_mode = eq5(delta) + KB / t + SIGMA * delta ** 2 / (4 * t)
        chk.check(k <= const_mode + 1e-5, "Delta %g: k1* %.7f <= constant-mode threshold %.7f (Rayleigh bound)" % (delta, k, const_mode))
        offsets.append(k - eq5(delta))
    chk.check(offsets[0] > offsets[1] > offsets[2], "offset k1* - Eq. 5 decreases with Delta: %s" % offsets)
    k200 = threshold(chk, 0.01, 200)
    chk.check(abs(k200 - k1s) < 0.05 * offsets[0], "Delta 0.01: offset changes by %.2e from n = 100 to 200, < 5%% of the offset %.4f" % (k200 - k1s, offsets[0]))
    chk.finish()


if __name__ == "__main__":
    main()
