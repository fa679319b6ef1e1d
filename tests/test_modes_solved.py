#!/usr/bin/env python3
"""nemamorph stability -stability_state solved -stability_modes (issue 13, phase 2,
docs/stability.md "phase 2: solved states"), from the command line:
1. m = 0 on three solved states (Fig. 2c's conical aster, Fig. 3c's pointy aster,
   Fig. 2d's spiral from a cone start, where shape and director couple) is today's
   axisymmetric spectrum of the same state to rounding: the same unknowns and mass, the
   Hessian from the 2-D density at the state's fields instead of density.c;
2. the lowest eigenvalue of m = 1 and 2 of Fig. 2c's solved state converges at the
   scheme's order 2 (n = 50, 100, 200: the observed order in 1.8 - 2.2);
3. the shape-director coupling is measured (positive at m >= 1 on the cone: one mixed
   block) and the report says the state is solved;
4. an unconverged solve is refused with one line naming the option;
5. on a solved state that is flat (Fig. 2d's flat vortex) the solved path gives the
   flat path's spectrum of m = 1, 2.
Usage: test_modes_solved.py NEMAMORPH_EXE
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import testlib  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def opts(name):
    return ["-options_file", os.path.join(ROOT, "options", name + ".opts")]


def stability(exe, tmp, args, modes):
    rc, out, err = testlib.run([exe, "stability", "-stability_state", "solved", "-summary_format", "json", "-stability_modes", modes] + args, cwd=tmp)
    if rc != 0:
        print(err)
        return None
    return json.loads(out)


def lowest(js, m):
    return min(b["eigenvalues"][0] for b in js["modes"] if b["m"] == m)


def main():
    exe = sys.argv[1]
    chk = testlib.Checker("modes_solved")
    with testlib.TempDir("nm_modes_solved_") as tmp:
        # 1. m = 0 against today's spectrum of the solved state
        states = {
            "Fig. 2c": opts("fig2c") + ["-n", "60"],
            "Fig. 3c": opts("fig3c") + ["-n", "60"],
            "Fig. 2d spiral": opts("fig2d") + ["-n", "60", "-starts", "cone", "-start_phases", "0.8"],
        }
        for name, args in states.items():
            js = stability(exe, tmp, args, "0:1")
            if not chk.check(js is not None, "%s: stability -stability_state solved -stability_modes 0:1 runs" % name):
                continue
            chk.check(js["modes_state"] == "solved" and js["stability_state"] == "solved", "%s: the modes are those of the solved state (%s)" % (name, js["modes_state"]))
            today = sorted(p["lambda"] for p in js["eigenpairs"])
            mine = sorted(v for b in js["modes"] if b["m"] == 0 for v in b["eigenvalues"])[: len(today)]
            worst = max(abs(a - b) / max(abs(b), 1e-3) for a, b in zip(mine, today))
            chk.check(len(mine) == len(today) and worst < 1e-9, "%s (%s): m = 0 = today's spectrum (max rel. difference %.1e; %s vs %s)" % (name, js["state"], worst, mine, today))
            kinds = sorted(b["block"] for b in js["modes"] if b["m"] == 0)
            want = ["mixed"] if not js["decoupled"] else sorted(b for b in ("shape", "director") if any(p["block"] == b for p in js["eigenpairs"]))
            chk.check(kinds == want or js["decoupled"], "%s: m = 0 blocks %s (today decoupled: %s)" % (name, kinds, js["decoupled"]))
            m1 = [b for b in js["modes"] if b["m"] == 1]
            chk.check(len(m1) == 1 and m1[0]["block"] == "mixed" and m1[0]["shape_director_coupling"] > 1e-6,
                      "%s: m = 1 is one mixed block with a measured coupling (%s)" % (name, [(b["block"], b["shape_director_coupling"]) for b in m1]))

        # 2. convergence of m = 1, 2 on the solved Fig. 2c state
        runs = [stability(exe, tmp, opts("fig2c") + ["-n", str(n), "-stability_nev", "2"], "1,2") for n in (50, 100, 200)]
        if chk.check(all(runs), "Fig. 2c at n = 50, 100, 200 runs"):
            for m in (1, 2):
                lam = [lowest(js, m) for js in runs]
                order = math.log2(abs(lam[0] - lam[1]) / abs(lam[1] - lam[2]))
                chk.check(1.8 <= order <= 2.2, "Fig. 2c m = %d: lowest eigenvalue %s, observed order %.2f (want 2)" % (m, lam, order))

        # 5. a solved state that is flat (Fig. 2d's answer at n = 80, the flat vortex):
        # the solved path (the mode Hessian at each Gauss point from the state's fields)
        # gives the flat path's spectrum (r-independent fields, K0 + sigma r^2 Ks)
        sv = stability(exe, tmp, opts("fig2d") + ["-n", "80", "-stability_nev", "3"], "1,2")
        rc, out, err = testlib.run([exe, "stability", "-summary_format", "json", "-stability_modes", "1,2", "-stability_nev", "3", "-n", "80", "-phase", "1.5707963267948966"] + opts("fig2d"), cwd=tmp)
        if chk.check(sv is not None and rc == 0 and sv["state"] == "flat vortex", "Fig. 2d n = 80: solved (%s) and flat runs" % (sv or {}).get("state")):
            fl = json.loads(out)
            for a, b in zip(sv["modes"], fl["modes"]):
                diff = max(abs(x - y) / max(1.0, abs(y)) for x, y in zip(a["eigenvalues"], b["eigenvalues"]))
                chk.check((a["m"], a["block"]) == (b["m"], b["block"]) and diff < 1e-8, "flat vortex, m = %d %s: solved path = flat path (rel. difference %.1e)" % (a["m"], a["block"], diff))

        # 4. a state that did not converge is refused
        rc, out, err = testlib.run([exe, "stability", "-stability_state", "solved", "-stability_modes", "1", "-n", "40", "-tao_max_it", "1", "-solve_polish", "false"] + opts("fig2c"), cwd=tmp)
        chk.check(rc != 0 and "-stability_modes" in err and "not converged" in err and len(err.strip().splitlines()) == 1, "unconverged state refused in one line (%s)" % err.strip().splitlines()[:2])
    chk.finish()


if __name__ == "__main__":
    main()
