"""BLMVM with the exact Hessian as its initial matrix (-solve_lmvm_h0 hessian, the
default; src/solve/lmvm_h0.c, docs/benchmarks.md "A fast BLMVM").

What it must do, each checked here:
- the default solve of Fig. 2c (15 starts, blmvm) finds the answer bnls finds (energy
  to 1e-9 relative, and model.md's continuum value 7.78099871 to the 1e-5 of
  test_reference.py) with every start converged by BLMVM itself: no start needs the
  Newton polish, and the minima take few iterations (at most 100 per start; PETSc's
  scalar scaling takes thousands, which the test also checks, so that it shows the
  option acting);
- the same for Fig. 3c (a spiral: psi between the bounds, and on them in part), with
  the phase prescribed (TAO iterates on phi only: the reduced Hessian)
  and with the phase at the bound psi = 0 everywhere (the decoupling of unknowns held
  on a bound), and on 2 ranks (the band gathered to rank 0 and the solve scattered
  back): the same energy;
- -tao_converged_reason prints one line per start with its final reason and name; a
  start that the polish converged is not reported as a failure.
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testlib import Checker, mpi_argv, rel_diff, run  # noqa: E402

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 else ""
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
FIG2C = os.path.join(ROOT, "options", "fig2c.opts")
FIG3C = os.path.join(ROOT, "options", "fig3c.opts")
REF_2C = 7.78099871  # docs/model.md, the continuum limit (tests/test_reference.py)

ck = Checker("blmvm_h0")


def solve(extra, argv0=None, scene=FIG2C):
    rc, out, err = run((argv0 or [EXE]) + ["solve", "-options_file", scene, "-summary_format", "json"] + extra, timeout=100)
    ck.check(rc == 0, "solve %s exits 0 (got %d: %s)" % (" ".join(extra), rc, err.strip()[-300:]))
    try:
        return json.loads(out)
    except ValueError:
        ck.check(False, "solve %s prints JSON" % " ".join(extra))
        return None


bnls = {FIG2C: solve(["-tao_type", "bnls"]), FIG3C: solve(["-tao_type", "bnls"], scene=FIG3C)}
for label, extra, argv0, scene in [
    ("Fig. 2c, default (blmvm, H0 the Hessian)", [], None, FIG2C),
    ("Fig. 3c, default", [], None, FIG3C),
    ("Fig. 2c, prescribed phase 0 (phi only)", ["-phase_mode", "prescribed", "-phase", "0"], None, FIG2C),
    ("Fig. 2c, 2 ranks", [], mpi_argv(MPIEXEC, 2, EXE) if MPIEXEC else None, FIG2C),
]:
    if "2 ranks" in label and not MPIEXEC:
        print("skip: no mpiexec for the 2-rank case")
        continue
    d = solve(extra, argv0, scene)
    ref = bnls[scene]
    if not d or not ref:
        continue
    ck.check(d["tao_type"] == "blmvm", "%s: the TAO type is blmvm (got %s)" % (label, d["tao_type"]))
    ck.check(d["converged"], "%s: converged" % label)
    if not extra:
        ck.check(rel_diff(d["energy"], ref["energy"]) < 1e-9, "%s: energy %.12f equals bnls's %.12f" % (label, d["energy"], ref["energy"]))
        if scene == FIG2C:
            ck.check(rel_diff(d["energy"], REF_2C) < 1e-5, "%s: energy %.10f within 1e-5 of the continuum %.8f" % (label, d["energy"], REF_2C))
    else:
        ck.check(abs(d["psi_center"]) < 1e-12, "%s: the aster (psi = 0)" % label)
        ck.check(rel_diff(d["energy"], ref["energy"]) < 1e-9, "%s: energy %.12f equals the field solve's aster %.12f" % (label, d["energy"], ref["energy"]))
    ck.check(not d["failed_starts"], "%s: no failed start (got %d)" % (label, len(d["failed_starts"])))
    for m in d["minima"]:
        ck.check(not m["polished"], "%s: minimum from %s converged by BLMVM itself, without the polish" % (label, m["start"]))
        ck.check(m["iterations"] <= 100, "%s: minimum from %s in at most 100 iterations (got %d)" % (label, m["start"], m["iterations"]))

# PETSc's scalar scaling: the slow BLMVM, so that the checks above show the option acting
scalar = solve(["-solve_lmvm_h0", "scalar", "-starts", "flat", "-start_phases", "0"])
if scalar:
    its = scalar["minima"][0]["iterations"] if scalar["minima"] else 0
    ck.check(its > 300, "scalar H0: the aster from the flat start takes more than 300 iterations (got %d)" % its)

# -tao_converged_reason: one line per start, naming it; no failure for a start the polish converged
rc, out, err = run([EXE, "solve", "-options_file", FIG2C, "-solve_lmvm_h0", "scalar", "-starts", "flat", "-tao_converged_reason"], timeout=100)
lines = [line for line in out.splitlines() if "solve converged" in line or "solve did not converge" in line]
ck.check(rc == 0, "-tao_converged_reason run exits 0")
ck.check(len(lines) == 3, "-tao_converged_reason: one line per start (3 starts; got %d: %s)" % (len(lines), lines))
for line in lines:
    ck.check("did not converge" not in line, "no failure printed for a start the polish converged: %s" % line)
    ck.check("(start flat/psi=" in line, "the line names its start: %s" % line)
    ck.check("Newton polish" in line, "the line says the polish ran (scalar BLMVM stalls on Fig. 2c): %s" % line)
ck.finish()
