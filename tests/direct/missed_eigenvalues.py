"""direct_missed_eigenvalues: the spectrum never reports a converged verdict while
eigenvalues lie below the lowest one found (docs/stability.md: the Sylvester count
checks every spectrum; a miss is retried from lower targets, and what is still missed
makes the spectrum not converged, verdict unknown).

Usage: missed_eigenvalues.py NM_EXE

The flat aster of Fig. 2c's scene on 10 cells (lowest eigenvalue about -0.42, shape):
  A. -stability_eps_target 0.05, 0.5, 2 with -stability_nev 1: SLEPc's first solve near the target
     finds an eigenvalue above the lowest; the retries must still find the lowest: the
     same lambda_min as the default run (the lowest eigenvalue of the pencil does not
     depend on where the search starts), converged, verdict unstable;
  B. -stability_st_type shift -stability_eps_largest_real: SLEPc returns the top of the spectrum every time,
     so the eigenvalues below stay missed: missed_below > 0, converged false, verdict
     unknown (never "stable", which the eigenvalues found would suggest), and -strict
     exits non-zero.
  C. The angular modes m = 0..2 of the flat state of -k1 1 -k2 0.1 -k3 0.4 on 200 cells
     with -stability_nev 1: the first solve of m = 1's shape block, near -1, finds
     0.035 above the lowest -2.85; the retry (a target stepped down by Sylvester counts
     to just below the spectrum: Gershgorin's bound lies so far below that SLEPc
     converged no pair there) must find it: every block's lowest eigenvalue equals that
     of -stability_nev 6 (to 1e-7), nothing missed.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, rel_diff, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["stability", "-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-n", "10", "-phase", "0", "-summary_format", "json"]


def spectrum(chk, extra, want_rc=0):
    rc, so, se = run([EXE] + SCENE + extra)
    if not chk.check(rc == want_rc, "stability %s exits %d (%d: %s)" % (" ".join(extra), want_rc, rc, se.strip()[:200])):
        return None
    return json.loads(so) if so.strip() else None


def main():
    chk = Checker("direct_missed_eigenvalues")
    base = spectrum(chk, [])
    if base is not None and chk.check(base["spectrum_converged"] and base["lambda_min"] < 0, "default run: converged, lambda_min %r < 0" % base["lambda_min"]):
        for target in ("0.05", "0.5", "2"):
            js = spectrum(chk, ["-stability_eps_target", target, "-stability_nev", "1"])
            if js is None:
                continue
            chk.check(rel_diff(js["lambda_min"], base["lambda_min"]) < 1e-10, "A target %s: lambda_min %r is the default run's %r" % (target, js["lambda_min"], base["lambda_min"]))
            chk.check(js["spectrum_converged"] and js["missed_below"] == 0 and js["verdict"] == "unstable", "A target %s: converged, nothing missed, unstable (%s, %s, %s)" % (target, js["spectrum_converged"], js["missed_below"], js["verdict"]))
    modes = ["stability", "-kB", "0.1", "-sigma", "0.1", "-k1", "1", "-k2", "0.1", "-k3", "0.4", "-n", "200", "-stability_modes", "0:2", "-summary_format", "json"]
    lowest = {}
    for nev in ("6", "1"):
        rc, so, se = run([EXE] + modes + ["-stability_nev", nev])
        if not chk.check(rc == 0 and so.strip(), "C -stability_nev %s runs (%d: %s)" % (nev, rc, se.strip()[:200])):
            continue
        lowest[nev] = {(b["m"], b["block"]): (b["eigenvalues"][:1], b["missed_below"]) for b in json.loads(so)["modes"]}
    if len(lowest) == 2:
        for key, (values, missed) in lowest["6"].items():
            got, got_missed = lowest["1"].get(key, ([], -1))
            chk.check(missed == 0 and got_missed == 0 and got and values and rel_diff(got[0], values[0]) < 1e-7,
                      "C m = %d %s: -stability_nev 1 finds the lowest eigenvalue %r of -stability_nev 6 (got %r, missed %r)" % (key[0], key[1], values, got, got_missed))
    top = ["-stability_st_type", "shift", "-stability_eps_largest_real"]
    js = spectrum(chk, top)
    if js is not None:
        chk.check(js["missed_below"] > 0, "B: the eigenvalues below the top are counted as missed (%s)" % js["missed_below"])
        chk.check(js["spectrum_converged"] is False and js["verdict"] == "unknown", "B: not converged, verdict unknown (%s, %s)" % (js["spectrum_converged"], js["verdict"]))
    rc, so, se = run([EXE] + SCENE + top + ["-strict"])
    chk.check(rc != 0, "B with -strict exits non-zero (%d)" % rc)
    chk.finish()


if __name__ == "__main__":
    main()
