#!/usr/bin/python3
"""cli_near_gauge_bound: an answer whose tangent angle comes within 5 degrees of the Monge
gauge's bound pi/2, without being on it (gauge_limited), is said so: JSON
`near_gauge_bound` true and one warning line in the human summary.

Why these scenes: Fig. 3d's domed answer reaches 87.1 degrees at n = 100 and climbs with n
while its energy keeps falling; the independent arclength reference
(scripts/arclength_reference.py, docs/validation.md "An arclength reference") finds its
true minimum an overhanging bulb 6 % lower. Fig. 2c's cone is interior (76.7 degrees; the
arclength reference reproduces the Monge continuum energy to 4e-14): no warning. A scene
whose answer presses on the bound (kB = sigma = 0: a cone that wants a vertical wall) is
gauge_limited, and not near_gauge_bound as well.

Usage: near_gauge.py NM_EXE OPTIONS_DIR
"""
import json
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, run  # noqa: E402

EXE, OPTS = sys.argv[1], sys.argv[2]
WARNING = "within 5 deg of the Monge gauge's bound"
chk = Checker("cli_near_gauge_bound")


def solve(argv):
    rc, so, se = run([EXE, "solve"] + argv + ["-summary_format", "json", "-quiet"])
    if not chk.check(rc == 0, "solve %s exits 0 (%d: %s)" % (" ".join(argv), rc, se[-300:])):
        return {}
    js = json.loads(so)
    rc, human, se = run([EXE, "solve"] + argv + ["-quiet"])
    js["warnings"] = [l for l in human.splitlines() if WARNING in l]
    return js


def expect(name, argv, near, limited):
    js = solve(argv)
    if not js:
        return
    deg = math.degrees(js["max_abs_phi"])
    chk.check(js["near_gauge_bound"] is near and js["gauge_limited"] is limited,
              "%s: near_gauge_bound %r (want %r), gauge_limited %r (want %r), max |phi| %.2f deg" % (name, js["near_gauge_bound"], near, js["gauge_limited"], limited, deg))
    chk.check(len(js["warnings"]) == (1 if near else 0), "%s: %d warning line(s) in the human summary: %r" % (name, 1 if near else 0, js["warnings"]))
    if near:
        chk.check(85.0 <= deg < 90.0, "%s: max |phi| %.2f deg lies in [85, 90)" % (name, deg))


expect("Fig. 3d", ["-options_file", os.path.join(OPTS, "fig3d.opts"), "-n", "100"], True, False)
expect("Fig. 2c", ["-options_file", os.path.join(OPTS, "fig2c.opts"), "-n", "100"], False, False)
expect("kB = sigma = 0 cone", ["-kB", "0", "-sigma", "0", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-n", "60", "-starts", "cone", "-start_phases", "0"], False, True)
chk.finish()
