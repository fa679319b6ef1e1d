#!/usr/bin/env python3
"""nemamorph stability -stability_modes (issue 13, docs/stability.md "Non-axisymmetric
modes"), from the command line:
1. m = 0 reproduces today's axisymmetric spectrum to rounding (the same unknowns and
   mass, the Hessian from the 2-D density instead of density.c) on every kind of flat
   scene: aster, vortex, spiral (field and prescribed), clamped slope and fixed phase,
   the uniform grid, the midpoint rule, a clamped slope 1;
2. the closed form of the planar director modes of the flat state with k1 = k3 = k:
   per unit t the director energy is k (b_t^2 + m^2 b^2), so with natural ends
   lambda_j = 2 k (m^2 + (j pi / T)^2) (free edge phase) and
   2 k (m^2 + ((j + 1/2) pi / T)^2) (fixed), T = ln(1/Delta); the computed ones converge
   to it at the scheme's order 2;
3. zero modes per boundary condition (free/clamped slope x free/fixed edge phase x
   field/prescribed phase, aster, vortex, spiral): the uniform rotation of the director
   is one at m = 0 exactly when k1 = k3 and every phase is free; it is removed and
   counted; nothing else (the pinned edge height rules out tilts and translations at
   every m); on solved states the same on a flat answer, and none on a cone (the
   rotation costs curvature coupling there) even with k1 = k2 = k3 and a free phase;
4. one-line errors for bad lists and unsupported combinations;
5. the projected core leaves no free harmonic height at m >= 1;
6. the intrinsic core only raises the shape eigenvalues (a positive term) and lifts the
   m = 1 tilt.
Usage: test_modes_spectrum.py NEMAMORPH_EXE
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import testlib  # noqa: E402

FIG2C = ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4"]


def stability(exe, tmp, args, modes):
    rc, out, err = testlib.run([exe, "stability", "-summary_format", "json", "-stability_modes", modes] + args, cwd=tmp)
    if rc != 0:
        print(err)
        return None
    return json.loads(out)


def blocks(js, m):
    return {b["block"]: b for b in js["modes"] if b["m"] == m}


def main():
    exe = sys.argv[1]
    chk = testlib.Checker("modes_spectrum")
    with testlib.TempDir("nm_modes_") as tmp:
        # 1. m = 0 against today's spectrum
        scenes = {
            "aster": FIG2C + ["-n", "200"],
            "vortex": FIG2C + ["-n", "200", "-phase", "1.5707963267948966"],
            "spiral field": FIG2C + ["-n", "150", "-phase", "0.6"],
            "spiral prescribed": FIG2C + ["-n", "150", "-phase_mode", "prescribed", "-phase", "0.6"],
            "clamped, fixed phase": FIG2C + ["-n", "100", "-bc_slope", "clamped", "-slope", "0", "-bc_phase", "fixed", "-phase_edge", "0"],
            "uniform grid": FIG2C + ["-n", "300", "-grid", "uniform", "-phase", "1.5707963267948966"],
            "midpoint": FIG2C + ["-n", "100", "-quadrature", "midpoint"],
            "clamped slope 1": FIG2C + ["-n", "100", "-bc_slope", "clamped", "-slope", "1"],
        }
        for name, args in scenes.items():
            js = stability(exe, tmp, args, "0")
            if not chk.check(js is not None, "%s: stability -stability_modes 0 runs" % name):
                continue
            mine = blocks(js, 0)
            for block in ("shape", "director"):
                today = sorted(p["lambda"] for p in js["eigenpairs"] if p["block"] == block)
                if not today:
                    chk.check(block not in mine, "%s: no %s block today, none in the modes" % (name, block))
                    continue
                got = mine[block]["eigenvalues"][: len(today)]
                worst = max(abs(a - b) / max(abs(b), 1e-3) for a, b in zip(got, today))
                chk.check(len(got) == len(today) and worst < 1e-9, "%s %s: m = 0 = today's spectrum (max rel. difference %.1e; %s vs %s)" % (name, block, worst, got, today))
            chk.check(js["modes_verdict"] == js["verdict"], "%s: with m = 0 alone the verdict is today's (%s, %s)" % (name, js["modes_verdict"], js["verdict"]))

        # 2. closed form of the planar director modes, k1 = k3 = k
        k, delta = 0.3, 0.01
        T = math.log(1 / delta)
        planar = ["-kB", "0.1", "-sigma", "0.1", "-k1", str(k), "-k2", "0.2", "-k3", str(k), "-phase", "0.7", "-core_radius", str(delta), "-stability_nev", "3"]
        for bc, shift, extra in (("free", 0.0, []), ("fixed", 0.5, ["-bc_phase", "fixed", "-phase_edge", "0.7"])):
            errs = {}
            for n in (50, 100, 200):
                js = stability(exe, tmp, planar + extra + ["-n", str(n)], "0,1,2,4")
                if not chk.check(js is not None, "planar %s n = %d runs" % (bc, n)):
                    return chk.finish()
                for m in (0, 1, 2, 4):
                    first = 1 if (m == 0 and bc == "free") else 0  # j = 0 at m = 0 is the zero mode
                    exact = [2 * k * (m * m + ((j + shift) * math.pi / T) ** 2) for j in range(first, first + 3)]
                    got = blocks(js, m)["director"]["eigenvalues"][:3]
                    errs.setdefault(m, []).append(max(abs(a - b) / b for a, b in zip(got, exact)))
            for m, e in errs.items():
                orders = [math.log2(e[i] / e[i + 1]) for i in range(2)]
                chk.check(all(1.9 <= o <= 2.1 for o in orders) and e[-1] < 1e-3,
                          "planar director, %s edge phase, m = %d: error %s against 2k(m^2 + ((j + %g) pi/T)^2), observed order %s (want 2)" % (bc, m, ["%.2e" % x for x in e], shift, ["%.3f" % o for o in orders]))

        # 3. zero modes per boundary condition
        cases = [
            ("k1 = k3, free phase", planar + ["-n", "100"], {0: 1}),
            ("k1 = k3, fixed edge phase", planar + ["-n", "100", "-bc_phase", "fixed", "-phase_edge", "0.7"], {}),
            ("k1 = k3, clamped slope", planar + ["-n", "100", "-bc_slope", "clamped", "-slope", "0"], {0: 1}),
            ("k1 != k3 (aster)", FIG2C + ["-n", "100"], {}),
            ("k1 = k3, prescribed phase", planar + ["-n", "100", "-phase_mode", "prescribed"], {}),
            ("k1 = k3, clamped slope, fixed edge phase", planar + ["-n", "100", "-bc_slope", "clamped", "-slope", "0", "-bc_phase", "fixed", "-phase_edge", "0.7"], {}),
            ("k1 = k3, clamped slope, prescribed phase", planar + ["-n", "100", "-bc_slope", "clamped", "-slope", "0", "-phase_mode", "prescribed"], {}),
            ("k1 = k3, aster, free phase", planar + ["-n", "100", "-phase", "0"], {0: 1}),
            ("k1 = k3, vortex, free phase", planar + ["-n", "100", "-phase", "1.5707963267948966"], {0: 1}),
        ]
        for name, args, want in cases:
            js = stability(exe, tmp, args, "0:3")
            if not chk.check(js is not None, "%s runs" % name):
                continue
            for b in js["modes"]:
                z = want.get(b["m"], 0) if b["block"] == "director" else 0
                chk.check(b["zero_modes"] == z, "%s: m = %d %s has %d zero modes (want %d)" % (name, b["m"], b["block"], b["zero_modes"], z))
                chk.check(b["converged"] and min(b["eigenvalues"]) > 1e-6 or b["verdict"] == "unstable" or b["block"] == "shape",
                          "%s: m = %d %s: no zero eigenvalue left after deflation (%s)" % (name, b["m"], b["block"], b["eigenvalues"][:2]))
            if name.endswith("prescribed phase"):
                chk.check(all(b["block"] == "shape" for b in js["modes"]), "%s: no director block" % name)

        # 3b. zero modes of solved states (-stability_state solved): the rotation of the
        # director is a rigid motion of the energy only on a flat surface. A solved flat
        # state with k1 = k3 and every phase free keeps it (1 at m = 0); on a cone the
        # director's coupling to the curvature (C(n, n), C(n, t)) costs energy for any
        # rotation, so none is removed although the phase is free and k1 = k3; a fixed
        # edge phase allows none. The mixed block of a deformed state has no separate
        # director block: its zero modes are those of the whole block.
        # k1 = k3 = 0.04 < kB/2: the flat state is the stable answer
        flat_planar = ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.04", "-k2", "0.2", "-k3", "0.04", "-phase", "0.7", "-stability_nev", "3"]
        one_constant_cone = ["-kB", "0.2", "-sigma", "0", "-k1", "0.2666666666666667", "-k2", "0.2666666666666667", "-k3", "0.2666666666666667", "-n", "100", "-stability_nev", "3"]
        solved_cases = [
            ("solved flat, k1 = k3, free phase", flat_planar + ["-n", "100"], "flat", {0: 1}),
            ("solved flat, k1 = k3, fixed edge phase", flat_planar + ["-n", "100", "-bc_phase", "fixed", "-phase_edge", "0.7"], "flat", {}),
            ("solved cone, k1 = k2 = k3, free phase", one_constant_cone, "conical", {}),
        ]
        for name, args, kind, want in solved_cases:
            js = stability(exe, tmp, args + ["-stability_state", "solved"], "0:2")
            if not chk.check(js is not None, "%s runs" % name):
                continue
            chk.check(kind in js["state"], "%s: the answer is %s (%s)" % (name, kind, js["state"]))
            for b in js["modes"]:
                z = want.get(b["m"], 0) if b["block"] != "shape" else 0
                chk.check(b["zero_modes"] == z, "%s: m = %d %s has %d zero modes (want %d)" % (name, b["m"], b["block"], b["zero_modes"], z))
            if kind == "conical":
                m0 = [b for b in js["modes"] if b["m"] == 0 and b["block"] != "shape"]
                chk.check(m0 and m0[0]["eigenvalues"][0] > 1e-4, "%s: the lowest m = 0 eigenvalue %s stays (no rotation mode to remove)" % (name, m0[0]["eigenvalues"][:2] if m0 else None))

        # 5. the projected core: with bending alone (k1 = k2 = k3 = sigma = 0) a height
        # costs nothing only if it is harmonic on the whole disc r < 1, and the pinned
        # edge leaves none but h = 0; without a cap h = (r^m - r^-m) cos(m theta) would be
        # free (lambda -> 0, docs/stability.md). So every m >= 1 is clearly positive.
        js = stability(exe, tmp, ["-kB", "0.1", "-sigma", "0", "-k1", "0", "-k2", "0", "-k3", "0", "-n", "200", "-phase_mode", "prescribed"], "1:4")
        if chk.check(js is not None, "pure bending runs"):
            for b in js["modes"]:
                chk.check(b["converged"] and b["eigenvalues"][0] > 1e-3, "pure bending, projected core: m = %d lowest shape eigenvalue %.3g > 1e-3 (no free harmonic height)" % (b["m"], b["eigenvalues"][0]))

        # 6. the intrinsic core adds the ring's energy, K c_m int h_r^2 / (2 Delta) >= 0, to
        # the shape block only: by min-max no shape eigenvalue goes down, the director
        # blocks do not move, and the m = 1 tilt is lifted
        base = FIG2C + ["-n", "100", "-stability_nev", "3"]
        proj = stability(exe, tmp, base, "0:3")
        intr = stability(exe, tmp, base + ["-core_model", "intrinsic"], "0:3")
        if chk.check(proj is not None and intr is not None, "projected and intrinsic runs"):
            for bp, bi in zip(proj["modes"], intr["modes"]):
                ep, ei = bp["eigenvalues"], bi["eigenvalues"]
                if bp["block"] == "director":
                    chk.check(max(abs(a - b) for a, b in zip(ep, ei)) < 1e-12 * max(1, abs(ep[0])), "m = %d director: the core model does not change it (%s, %s)" % (bp["m"], ep, ei))
                else:
                    chk.check(all(b >= a - 1e-10 for a, b in zip(ep, ei)), "m = %d shape: intrinsic >= projected (%s, %s)" % (bp["m"], ep, ei))
                    if bp["m"] == 1:
                        chk.check(ei[0] > ep[0] + 0.1, "m = 1 shape: the intrinsic core lifts the tilt (%.4f -> %.4f)" % (ep[0], ei[0]))

        # 4. errors: one line naming the option
        bad = [
            (["-stability_modes", "0:x"], "-stability_modes"),
            (["-stability_modes", "3:1"], "-stability_modes"),
            (["-stability_modes", "1,1"], "-stability_modes"),
            (["-stability_modes", "-1"], "-stability_modes"),
            (["-stability_modes", "1001"], "-stability_modes"),
            (["-stability_modes", "1", "-grid", "uniform"], "-grid log"),
            (["-stability_modes", "1", "-bc_slope", "clamped", "-slope", "1"], "-slope 0"),
            (["-stability_modes", "1", "-core_model", "spherical"], "-core_model"),
        ]
        for args, word in bad:
            rc, out, err = testlib.run([exe, "stability", "-n", "50"] + args, cwd=tmp)
            chk.check(rc != 0 and word in err, "bad input %s: exit %d, message names %s (%s)" % (" ".join(args), rc, word, err.strip().splitlines()[:1]))
    chk.finish()


if __name__ == "__main__":
    main()
