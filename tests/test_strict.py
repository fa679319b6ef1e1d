#!/usr/bin/python3
"""-strict for solve, stability and threshold: an answer that is not converged exits
non-zero with one stderr line naming -strict, after the report (which says so) and the
output file are written; a converged answer with -strict exits 0; without -strict the
unconverged run exits 0.

How each unconverged case is made, and why it cannot converge:
- solve: one start, one BLMVM iteration, no Newton polish: one quasi-Newton step from
  a cone does not reach a gradient of 1e-8.
- stability, eigen-solve: -stability_eps_ncv 3 -stability_eps_max_it 1: one Krylov-Schur restart of a
  3-vector basis does not bring a pair to SLEPc's tolerance 1e-12 (the report must say
  so: failed_blocks > 0, verdict unknown).
- stability, state: -stability_state solved with the unconverged solve above.
- threshold: the flat vortex never buckles (SI Section 1.4), so k1 in [0, 1] has no
  crossing; and a scan whose eigen-solves cannot converge (as above).
"""
import json
import os
import sys

sys.dont_write_bytecode = True
from testlib import Checker, TempDir, run

EXE = sys.argv[1]
UNCONVERGED_SOLVE = ["-n", "50", "-starts", "cone", "-start_phases", "0", "-tao_max_it", "1", "-solve_polish", "false"]
CONVERGED_SOLVE = ["-n", "50", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"]
NO_EIGENPAIR = ["-stability_eps_ncv", "3", "-stability_eps_max_it", "1", "-stability_nev", "2"]
APEX = ["-kB", "0.1", "-sigma", "0", "-k2", "0", "-k3", "0", "-n", "100"]  # SI eq:43 scene: a crossing at k1 ~ 0.06
VORTEX = APEX + ["-phase", "1.5707963267948966"]


def strict_case(chk, d, label, argv, output=True, json_check=None):
    """argv is a run whose answer is not converged: with -strict it must exit non-zero
    (one stderr line naming -strict) after writing its report (and -output); without
    -strict it must exit 0."""
    out = os.path.join(d, label.replace(" ", "_") + ".h5")
    extra = ["-output", out] if output else []
    rc, so, se = run([EXE] + argv + ["-summary_format", "json", "-strict"] + extra)
    err = [l for l in se.splitlines() if l.strip()]
    chk.check(rc != 0, "%s, -strict: non-zero exit (got %d)" % (label, rc))
    chk.check(len(err) == 1 and "-strict" in err[0], "%s, -strict: one stderr line naming -strict (%s)" % (label, err))
    try:
        js = json.loads(so)
    except ValueError:
        chk.check(False, "%s, -strict: the report (one JSON object) is printed before the exit: %r" % (label, so[:300]))
        js = None
    if js is not None:
        chk.check(js.get("converged") is False, "%s, -strict: the report says converged false" % label)
        if json_check:
            json_check(js)
    if output:
        chk.check(os.path.exists(out), "%s, -strict: the output file is still written" % label)
    rc, so, se = run([EXE] + argv)
    chk.check(rc == 0, "%s, without -strict: exit 0 (got %d: %s)" % (label, rc, se[-300:]))
    chk.check("NOT CONVERGED" in so or "no crossing" in so, "%s, without -strict: the human report says so" % label)


def converged_case(chk, label, argv):
    rc, so, se = run([EXE] + argv + ["-strict", "-summary_format", "json"])
    chk.check(rc == 0, "%s, -strict: exit 0 (got %d: %s)" % (label, rc, se[-300:]))
    if rc == 0:
        chk.check(json.loads(so).get("converged") is True, "%s: the report says converged true" % label)


def main():
    chk = Checker("strict")
    with TempDir("nm_strict_") as d:
        strict_case(chk, d, "solve", ["solve"] + UNCONVERGED_SOLVE)
        converged_case(chk, "solve", ["solve"] + CONVERGED_SOLVE)

        def no_pair(js):
            chk.check(js["failed_blocks"] > 0 and js["verdict"] == "unknown", "stability, no eigenpair: failed_blocks %r, verdict %r" % (js["failed_blocks"], js["verdict"]))
            chk.check(js["lambda_min"] is None, "stability, no eigenpair: lambda_min is null, not a number")

        strict_case(chk, d, "stability eigen-solve", ["stability", "-n", "100"] + NO_EIGENPAIR, json_check=no_pair)
        strict_case(chk, d, "stability solved state", ["stability", "-stability_state", "solved"] + UNCONVERGED_SOLVE,
                    json_check=lambda js: chk.check(js["state_converged"] is False, "stability solved state: state_converged false"))
        converged_case(chk, "stability", ["stability", "-n", "100"])
        converged_case(chk, "stability solved", ["stability", "-stability_state", "solved"] + CONVERGED_SOLVE)

        strict_case(chk, d, "threshold no crossing", ["threshold"] + VORTEX, output=False,
                    json_check=lambda js: chk.check(js["status"] == "no_crossing" and js["critical_value"] is None, "threshold no crossing: status %r, critical %r" % (js["status"], js["critical_value"])))
        strict_case(chk, d, "threshold eigen-solve", ["threshold"] + APEX + ["-threshold_eps_ncv", "3", "-threshold_eps_max_it", "1"], output=False,
                    json_check=lambda js: chk.check(js["status"] == "eigen_not_converged", "threshold eigen-solve: status %r" % js["status"]))
        strict_case(chk, d, "threshold scan", ["threshold"] + APEX + ["-threshold_scan", "k1:0:1:3", "-threshold_eps_ncv", "3", "-threshold_eps_max_it", "1"], output=False,
                    json_check=lambda js: chk.check(js["lambda_min_shape"] == [None] * 3, "threshold scan: every lambda null (%r)" % js["lambda_min_shape"]))
        converged_case(chk, "threshold", ["threshold"] + APEX)
        converged_case(chk, "threshold scan", ["threshold"] + APEX + ["-threshold_scan", "k1:0:1:3"])
    chk.finish()


if __name__ == "__main__":
    main()
