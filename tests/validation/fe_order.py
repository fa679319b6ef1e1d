"""fe_order: Lagrange elements of order k = 1..4 (-fe_order) converge at their order
(docs/model.md "Element orders", docs/validation.md).

Usage: fe_order.py NM_EXE [GAUGE]

GAUGE (default monge) is passed as -gauge to every run: the test `fe_order` runs the
Monge gauge, `arclength_fe_order` the arclength gauge (issue 16: the new gauge supports
the element orders of issue 12; its meridian integral is taken with the energy's own
points, to the element's interior nodes by the integrals of their Lagrange basis), with
the same pairs, bands and references: the continuum values are the gauge's too. In the
arclength gauge it also checks, 4., that a stored state of order 3 (its nodes at the
elements' GLL points of the conformal coordinate, /parameters fe_order; order 3, not 2:
the GLL points of order 2 are the cells' ends, x = i/n as for P1) is read back onto the
same nodes: a solve from it takes 0 iterations, from a solve file and from a sweep's
/fields/K (whose /parameters carry fe_order too).

1. Energy at order 2k. Fig. 2c (conical aster, free slope and edge phase) and Fig. 3c
   (pointy aster, slope clamped to 0, edge phase fixed to 0): one start each, the
   relative error of F against the continuum values REF of the independent spectral
   solver (scripts/spectral_reference.py, via scripts/fe_order_study.py) at n and 2n; the observed
   order log2(e_n / e_2n) must lie within 0.4 of 2k. The pairs (n, 2n) per order are the
   first where the error is asymptotic and still far above the rounding floor (about
   1e-14 relative): the leading error term of an order-k element is C h^2k (1 + O(h)),
   and the measured ratios at these pairs are within 0.35 of 2k for both scenes
   (docs/validation.md). Also the finest error of k = 4 (n = 96) is below 1e-10, the
   accuracy issue 12 asks for: it is reached with 97 nodes.
2. Flat-state eigenvalue at order 2k. On the flat aster the director block is the
   constant-coefficient problem (per 2 pi dt) Q = int (k3 psi_t^2 + (k3 - k1) psi^2) dt
   + (k3 - k1) [psi^2] at the ends; psi = exp(a t) with a = (k1 - k3)/k3 satisfies the
   natural conditions at both ends exactly, so for k1 > k3 its eigenvalue in the mass
   2 pi dt is, on the finite annulus, exactly
       lambda = 2 (k3 - k1) - 2 (k1 - k3)^2 / k3   (= -0.25 for Fig. 2c's moduli).
   The lowest director eigenvalue of `nemamorph stability` must converge to it at order
   2k (within 0.3, at the pairs below; a lumped mass that is not the GLL one, or a
   quadrature of too few points, loses the order).
3. Parallel and grid sequencing: k = 3 on 2 ranks (ghost width k) gives the 1-rank
   energy to 1e-13, and -grid_sequence 2 with k = 4 (the coarse element's polynomial
   interpolated to the fine nodes) the same answer as a direct solve to 1e-12.
"""
import os
import sys
import tempfile

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
import h5py  # noqa: E402
from testlib import Checker  # noqa: E402
from fe_order_study import DIRECTOR_EXACT, OPTS, REF, order, solve_args, stability_args, summary  # noqa: E402

EXE = sys.argv[1]
GAUGE = sys.argv[2] if len(sys.argv) > 2 else "monge"
GAUGE_ARGS = ["-gauge", GAUGE]
ENERGY_PAIRS = {1: (192, 384), 2: (96, 192), 3: (96, 192), 4: (48, 96)}
# In the arclength gauge the pointy aster of Fig. 3c is asymptotic later at k = 4 (its
# nodes are uniform in the conformal coordinate, the tip's curvature spread over fewer of
# them): relative errors 1.1e-6, 1.0e-8, 6.9e-11, 2.7e-13 at n = 48, 96, 192, 384 (orders
# 6.75, 7.24, 7.99; `solve -options_file options/fig3c.opts -gauge arclength -fe_order 4
# -starts flat -start_phases 0`, docs/validation.md "The arclength gauge"), so its pair is
# (192, 384) there and its 1e-10 is reached with 193 nodes, not 97.
PAIR_OF_GAUGE = {("arclength", "fig3c", 4): (192, 384)}
EIGEN_PAIRS = {1: (48, 96), 2: (24, 48), 3: (12, 24), 4: (8, 16)}


def run_summary(chk, args, what, ranks=1):
    rc, d, se = summary(EXE, args, ranks)
    if not chk.check(rc == 0, "%s exits 0: %s" % (what, se[-400:])):
        chk.finish()
    return d


def solve(chk, scene, k, n, extra=(), ranks=1):
    d = run_summary(chk, solve_args(scene, k, n, list(extra) + GAUGE_ARGS), "%s %s k %d n %d" % (GAUGE, scene, k, n), ranks)
    chk.check(d["converged"] and d["fe_order"] == k and d["gauge"] == GAUGE, "%s k %d n %d: converged, fe_order %d and gauge %s in the summary" % (scene, k, n, k, GAUGE))
    return d["energy"]


def energy_orders(chk):
    for scene in ("fig2c", "fig3c"):
        for k, pair in ENERGY_PAIRS.items():
            pair = PAIR_OF_GAUGE.get((GAUGE, scene, k), pair)
            err = [abs(solve(chk, scene, k, n) - REF[scene]) / REF[scene] for n in pair]
            p = order(err[0], err[1])
            print("%s k %d: relative error %.3e (n %d), %.3e (n %d), observed order %.2f" % (scene, k, err[0], pair[0], err[1], pair[1], p))
            chk.check(abs(p - 2 * k) <= 0.4, "%s k %d: observed order %.2f within 0.4 of %d" % (scene, k, p, 2 * k))
            if k == 4:
                chk.check(err[1] < 1e-10, "%s k 4 n %d: relative error %.2e < 1e-10" % (scene, pair[1], err[1]))


def eigen_orders(chk):
    for k, pair in EIGEN_PAIRS.items():
        err = []
        for n in pair:
            d = run_summary(chk, stability_args(k, n) + GAUGE_ARGS, "%s stability k %d n %d" % (GAUGE, k, n))
            err.append(abs(d["lambda_min_director"] - DIRECTOR_EXACT))
        p = order(err[0], err[1])
        print("flat aster director eigenvalue k %d: error %.3e (n %d), %.3e (n %d), order %.2f (exact %.6f)" % (k, err[0], pair[0], err[1], pair[1], p, DIRECTOR_EXACT))
        chk.check(abs(p - 2 * k) <= 0.3, "eigenvalue k %d: observed order %.2f within 0.3 of %d" % (k, p, 2 * k))


def parallel_and_sequencing(chk):
    one = solve(chk, "fig2c", 3, 96)
    two = solve(chk, "fig2c", 3, 96, ranks=2)
    chk.check(abs(one - two) <= 1e-13 * one, "k 3 on 2 ranks: %.15g vs %.15g" % (two, one))
    direct = solve(chk, "fig3c", 4, 96)
    seq = solve(chk, "fig3c", 4, 96, extra=["-grid_sequence", "2"])
    chk.check(abs(direct - seq) <= 1e-12 * direct, "k 4 with -grid_sequence 2: %.15g vs %.15g" % (seq, direct))


def restart(chk, tmp):
    """An arclength state of order 3 read back from a solve file and a sweep's fields."""
    solve_file, sweep_file = os.path.join(tmp, "k3.h5"), os.path.join(tmp, "sweep.h5")
    args = ["-options_file", os.path.join(OPTS, "fig3d.opts"), "-fe_order", "3", "-n", "96"] + GAUGE_ARGS
    first = run_summary(chk, ["solve"] + args + ["-output", solve_file], "fig3d k 3: the stored solve")
    again = run_summary(chk, ["solve"] + args + ["-initial_state", solve_file], "fig3d k 3 from its own file")
    chk.check(again["minima"][0]["iterations"] == 0 and abs(again["energy"] - first["energy"]) <= 1e-12 * first["energy"],
              "k 3 from its file: 0 iterations (got %d), the same energy (%.15g, %.15g)" % (again["minima"][0]["iterations"], again["energy"], first["energy"]))
    run_summary(chk, ["sweep"] + args + ["-sweep_space", "line", "-sweep_param", "k2", "-sweep_range", "0.3,0.4", "-sweep_points", "2", "-sweep_store_fields", "-sweep_output", sweep_file], "a sweep of k 3 storing its fields")
    with h5py.File(sweep_file, "r") as f:
        stored = (f["parameters"].attrs.get("fe_order"), f["parameters"].attrs.get("gauge"))
    chk.check(int(stored[0]) == 3 and str(stored[1]) == GAUGE, "the sweep's /parameters say fe_order 3, gauge %s (got %r)" % (GAUGE, stored))
    point = run_summary(chk, ["solve"] + args + ["-k2", "0.3", "-initial_state", sweep_file + ":/fields/0"], "k 3 from the sweep's /fields/0")
    chk.check(point["minima"][0]["iterations"] == 0, "k 3 from the sweep's /fields/0: 0 iterations (got %d)" % point["minima"][0]["iterations"])


def main():
    chk = Checker("fe_order" if GAUGE == "monge" else GAUGE + "_fe_order")
    energy_orders(chk)
    eigen_orders(chk)
    parallel_and_sequencing(chk)
    if GAUGE == "arclength":
        with tempfile.TemporaryDirectory() as tmp:
            restart(chk, tmp)
    chk.finish()


if __name__ == "__main__":
    main()
