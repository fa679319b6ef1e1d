"""direct_early_stop: a start that TAO stopped before the gradient test is met is never
reported converged, in the JSON summary and with -strict (docs/model.md "Solvers": a
state is converged when TAO stops with a positive reason and its projected gradient is
within 10 x max(gatol, rounding floor)).

Usage: early_stop.py NM_EXE

Fig. 2c scene (k1 0.5, k2 0.1, k3 0.4, kB = sigma = 0.1), n = 100, one cone start,
BLMVM, no Newton polish:
  A. -tao_max_it 3: TAO stops with DIVERGED_MAXITS, projected gradient O(1);
  B. -tao_grtol 1e-7: TAO's own relative test stops it with CONVERGED_GRTOL (a positive
     reason) at a projected gradient ~6e-7: above 10 gatol = 1e-8 but below 1e4 gatol,
     so an acceptance loosened 1000x would call it converged;
  C. -tao_gttol 1e-6: the same with CONVERGED_GTTOL;
  D. with the polish on but limited to 2 Newton steps (-polish_tao_max_it 2) after A.
For each: the answer and the start have converged false, the start is listed among the
failed starts with its gradient_norm above 10 gatol (and the one JSON field agrees with
the rule applied to the reported numbers), `-strict` exits non-zero with one stderr
line naming -strict, and without -strict the exit status is 0. A control run (no
limits) converges, and its gradient_norm is within the rule; its TAO (-tao_view) has
the iteration and evaluation limits that docs/options.md documents as the defaults
(-tao_max_it, -tao_max_funcs), so a start is not cut short by a smaller limit.
"""
import json
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, run  # noqa: E402

EXE = sys.argv[1]
GATOL = 1e-9
SCENE = ["solve", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-kB", "0.1", "-sigma", "0.1", "-n", "100",
         "-starts", "cone", "-start_phases", "0", "-summary_format", "json"]
CASES = {
    "A max_it 3": ["-solve_polish", "false", "-tao_max_it", "3"],
    "B grtol 1e-7": ["-solve_polish", "false", "-tao_grtol", "1e-7"],
    "C gttol 1e-6": ["-solve_polish", "false", "-tao_gttol", "1e-6"],
    "D polish 2 steps": ["-tao_max_it", "3", "-polish_tao_max_it", "2"],
}


def rule(m):
    """The documented acceptance applied to the reported numbers."""
    return m["tao_reason"].startswith("CONVERGED") and m["gradient_norm"] <= 10 * max(GATOL, m["gradient_floor"])


def documented_default(option):
    """The default column of docs/options.md's row for option."""
    doc = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "docs", "options.md")
    with open(doc) as f:
        for line in f:
            cells = [c.strip() for c in line.split("|")]
            if len(cells) > 3 and cells[1] == "`%s`" % option:
                return int(cells[2])
    return None


def check_default_limits(chk):
    rc, so, se = run([EXE] + SCENE + ["-summary_format", "human", "-tao_view"])
    its = re.search(r"total number of iterations=\d+,\s+\(max: (\d+)\)", so)
    funcs = re.search(r"total number of function/gradient evaluations=\d+,\s+\(max: (\d+)\)", so)
    for option, m in (("-tao_max_it", its), ("-tao_max_funcs", funcs)):
        want = documented_default(option)
        chk.check(want is not None and m is not None and int(m.group(1)) == want,
                  "control: TAO's %s is the documented default %s (-tao_view: %s)" % (option, want, m.group(1) if m else None))


def main():
    chk = Checker("direct_early_stop")
    rc, so, se = run([EXE] + SCENE)
    if chk.check(rc == 0, "control run exits 0"):
        js = json.loads(so)
        chk.check(js["converged"] and len(js["minima"]) == 1, "control: converged, one minimum")
        for m in js["minima"]:
            chk.check(m["converged"] and rule(m), "control: the minimum satisfies the rule (gradient %.3g, floor %.3g)" % (m["gradient_norm"], m["gradient_floor"]))
    check_default_limits(chk)
    for name, extra in CASES.items():
        rc, so, se = run([EXE] + SCENE + extra)
        if not chk.check(rc == 0, "%s: exits 0 without -strict (%d): %s" % (name, rc, se[-300:])):
            continue
        js = json.loads(so)
        chk.check(js["converged"] is False, "%s: the answer is not converged (%s)" % (name, js["converged"]))
        chk.check(not js["minima"] and not js["saddles"], "%s: no minimum and no saddle listed (%d, %d)" % (name, len(js["minima"]), len(js["saddles"])))
        failed = js["failed_starts"]
        chk.check(len(failed) == 1, "%s: the start is a failed start (%d)" % (name, len(failed)))
        for m in failed:
            chk.check(m["converged"] is False, "%s: failed start converged false" % name)
            chk.check(m["gradient_norm"] > 10 * GATOL, "%s: its projected gradient %.3g is above 10 gatol" % (name, m["gradient_norm"]))
            chk.check(not rule(m), "%s: the rule on its numbers says not converged (reason %s, gradient %.3g)" % (name, m["tao_reason"], m["gradient_norm"]))
        if name.startswith("B") and failed:
            chk.check(failed[0]["tao_reason"] == "CONVERGED_GRTOL" and failed[0]["gradient_norm"] < 1e4 * GATOL,
                      "B: TAO's own test stopped it (reason %s) below 1e4 gatol (%.3g): the case a loosened acceptance would pass" % (failed[0]["tao_reason"], failed[0]["gradient_norm"]))
        rc, so2, se2 = run([EXE] + SCENE + extra + ["-strict"])
        lines = [l for l in se2.splitlines() if l.strip()]
        chk.check(rc != 0, "%s: -strict exits non-zero (%d)" % (name, rc))
        chk.check(len(lines) == 1 and "-strict" in lines[0], "%s: -strict writes one stderr line naming -strict: %r" % (name, lines))
        chk.check(so2 and json.loads(so2)["converged"] is False, "%s: -strict still prints the report, converged false" % name)
    chk.finish()


if __name__ == "__main__":
    main()
