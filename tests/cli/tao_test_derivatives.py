"""cli_tao_test_derivatives: PETSc's own finite-difference checks of the hand-coded
gradient and Hessian (-tao_test_gradient, -tao_test_hessian) pass, for every boundary
condition, both grids and every element order (-fe_order 1..4).

Usage: tao_test_derivatives.py NM_EXE

PETSc 3.18 prints, for every gradient evaluation under -tao_test_gradient,
    2-norm ||G - Gfd||/||G|| = 2.39216e-07, ||G - Gfd|| = 3.63105e-07
    max-norm ||G - Gfd||/||G|| = 3.1055e-07, ||G - Gfd|| = 1.11047e-07
and, for every Hessian evaluation under -tao_test_hessian,
    ||H - Hfd||_F/||H||_F = 3.0812e-08, ||H - Hfd||_F = 1.27474e-05
(other PETSc versions write ||Gfd - G|| or ||J - Jfd||; all spellings are accepted).
Every relative difference found must be below 1e-5.

Why 1e-5: PETSc's differences use a step h ~ sqrt(machine eps) ~ 1.5e-8, so a correct
derivative differs from them by O(h |f''|) + O(eps |f| / h), about 1e-8 .. 1e-7
relative here (the PETSc banner itself says O(1e-8) means "probably correct"). A wrong
or missing term is off by O(1) in the entries it touches; 1e-5 leaves two decades of
margin for rounding on the stiff log-grid core cells and still catches any error that
is not itself of finite-difference size.
"""
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, run

EXE = sys.argv[1]
TOL = 1e-5
BASE = ["-n", "40", "-starts", "cone", "-start_phases", "0.4", "-tao_type", "bnls", "-tao_max_it", "1", "-tao_test_gradient", "-tao_test_hessian"]
SCENES = [
    ("default", []),
    ("clamped slope, fixed edge phase", ["-bc_slope", "clamped", "-slope", "0.5", "-bc_phase", "fixed", "-phase_edge", "0.7"]),
    ("uniform grid", ["-grid", "uniform"]),
    ("prescribed phase, clamped negative slope", ["-phase_mode", "prescribed", "-phase", "0.6", "-bc_slope", "clamped", "-slope", "-0.3"]),
    # Elements of order k >= 2: the bounds hold the nodal phi, not phi between the nodes. In
    # two of these scenes the first Newton trial step from the cone of amplitude 1 reaches
    # |phi| = pi/2 at a Gauss point, where the energy is +infinity (the line search backs off)
    # and there is no derivative to check (PETSc then reports 1 or nan): those start from a
    # flatter cone, the largest amplitude (of 0.8, 0.6) whose trial points all stay inside.
    ("fe_order 2", ["-fe_order", "2"]),
    ("fe_order 3, clamped slope, fixed edge phase", ["-fe_order", "3", "-n", "42", "-bc_slope", "clamped", "-slope", "0.5", "-bc_phase", "fixed", "-phase_edge", "0.7", "-start_amplitude", "0.6"]),
    ("fe_order 4, uniform grid", ["-fe_order", "4", "-grid", "uniform", "-start_amplitude", "0.8"]),
    ("fe_order 4, prescribed phase", ["-fe_order", "4", "-phase_mode", "prescribed", "-phase", "0.6"]),
]
# the relative difference, "= <number>" up to the next comma or blank; an unparsable
# number (nan, inf, garbage) counts as a failure
GRAD = re.compile(r"\|\|(?:G - Gfd|Gfd - G)\|\|/\|\|G\|\|\s*=\s*([^,\s]*)")
HESS = re.compile(r"\|\|(?:H - Hfd|Hfd - H|J - Jfd|Jfd - J)\|\|_F/\|\|(?:H|J)\|\|_F\s*=\s*([^,\s]*)")


def value(s):
    try:
        return float(s)
    except ValueError:
        return float("nan")


def main():
    chk = Checker("cli_tao_test_derivatives")
    for label, extra in SCENES:
        rc, so, se = run([EXE] + BASE + extra)
        tag = "[%s] " % label
        chk.check(rc == 0, tag + "exit 0, got %d: %s" % (rc, se[-2000:]))
        chk.check("PETSC ERROR" not in so + se, tag + "no PETSc error")
        grads, hessians = [], []
        # the banners ("... ||G - Gfd||/||G|| is O(1.e-8) ...") have no "=" and are skipped
        for line in (so + "\n" + se).splitlines():
            for rx, found in ((GRAD, grads), (HESS, hessians)):
                for m in rx.finditer(line):
                    found.append(value(m.group(1)))
        chk.check(len(grads) >= 1, tag + "at least one gradient test line")
        chk.check(len(hessians) >= 1, tag + "at least one Hessian test line")
        bad_g = [v for v in grads if not v < TOL]
        bad_h = [v for v in hessians if not v < TOL]
        chk.check(not bad_g, tag + "gradient relative differences >= %g (or nan): %s" % (TOL, bad_g[:10]))
        chk.check(not bad_h, tag + "Hessian relative differences >= %g (or nan): %s" % (TOL, bad_h[:10]))
        print("%s%d gradient tests (max %.3g), %d Hessian tests (max %.3g)" % (tag, len(grads), max(grads + [0.0]), len(hessians), max(hessians + [0.0])))
    chk.finish()


if __name__ == "__main__":
    main()
