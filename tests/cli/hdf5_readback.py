"""cli_hdf5_readback: the -output file has the documented layout, and its numbers are
consistent with each other and with docs/model.md.

Usage: hdf5_readback.py NM_EXE

Four solves (n = 100, Newton from one cone start):
  A. Fig. 2c scene (k1 0.5, k2 0.1, k3 0.4), psi 0, log grid: the conical aster;
  B. Fig. 2d scene (k1 0.65, k2 0.1, k3 0.25), psi 0.8, log grid: the spiral cone,
     so that the psi-dependent terms (twist, bend, psi_r) are exercised;
  C. scene A on -grid uniform (dr/dx = 1 instead of r);
  D. scene B with -quadrature midpoint (A-C use the default, two-point Gauss).
The energy and the height are checked against the rule of the run (docs/model.md):
the sum over the rule's points of the density recomputed here; the cell fields are
the terms at the cell midpoints with either rule.
Every check below is computed here from the nodal fields with the formulas of
shared/docs/model.md (physics), docs/model.md (the P1/midpoint scheme and the state
labels) and docs/output.md (the layout), not taken from the program.
"""
import json
import math
import os
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, rel_diff, run

EXE = sys.argv[1]
N = 100
NODE = ["r", "zeta", "phi", "psi"]
CELL = ["r_mid", "H", "K", "bending", "tension", "splay", "twist", "bend", "energy_density"]
STATE_ATTRS = ["energy", "apex_height", "psi_center", "psi_edge", "state", "converged", "core_energy",
               "phi_core", "max_abs_phi", "start", "tao_reason", "gauge_limited", "iterations"]
PARAM_ATTRS = ["kB", "sigma", "k1", "k2", "k3", "core_radius", "n", "grid", "bc_slope", "slope", "bc_phase", "phase_edge",
               "phase_mode", "phase", "gauge_margin", "quadrature", "fe_order", "tao_type", "options"]

# Reference values of docs/model.md (continuum limit, spectral solver). A second-order
# scheme at n = 100 on the log grid (h = ln(100)/100 = 0.046, h^2 = 2.1e-3) is off by
# O(h^2): model.md measured a relative energy error of 2.9e-5 at n = 100, so 1e-4 is
# allowed; profile quantities (apex, edge phase) are allowed h^2 ~ 2e-3 (relative for
# the apex, radians for psi).
REFERENCE = {
    "A": {"F": 7.78099871, "apex": 2.9061272, "psi_center": 0.0, "psi_edge": 0.0},
    "B": {"F": 8.62385586, "apex": 0.4669954, "psi_center": 0.0048699, "psi_edge": 1.4273177},
}
REFERENCE["D"] = REFERENCE["B"]  # scene B with the midpoint rule
F_RTOL, APEX_RTOL, PSI_ATOL = 1e-4, 2e-3, 2e-3


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def grid_cells(grid, r):
    """Cell width h in the grid coordinate x, midpoint radius r_m and dr/dx there
    (docs/model.md: x = ln r on the log grid, x = r on the uniform one)."""
    if grid == "log":
        x = np.log(r)
        rm = np.exp(0.5 * (x[1:] + x[:-1]))
        return np.diff(x), rm, rm
    return np.diff(r), 0.5 * (r[1:] + r[:-1]), np.ones(len(r) - 1)


# The quadrature rules of docs/model.md on the reference cell [0, 1]: (points, weights).
RULES = {"midpoint": ([0.5], [1.0]), "gauss": ([0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0)], [0.5, 0.5])}


def point_geometry(grid, r, xi):
    """At the point xi of every cell: the radius and dr/dx (x = ln r or x = r)."""
    if grid == "log":
        x = np.log(r)
        rq = np.exp((1 - xi) * x[:-1] + xi * x[1:])
        return rq, rq
    return (1 - xi) * r[:-1] + xi * r[1:], np.ones(len(r) - 1)


def spec_terms(P, r, phi, psi, xi=0.5):
    """The cell terms of model.md at the point xi of each cell (default the midpoint):
    the P1 interpolation of the two nodes there, derivatives the difference over the
    cell width in x (d/dr = (dx/dr) d/dx)."""
    h = grid_cells(P["grid"], r)[0]
    rm, drdx = point_geometry(P["grid"], r, xi)
    pm = (1 - xi) * phi[:-1] + xi * phi[1:]
    qm = (1 - xi) * psi[:-1] + xi * psi[1:]
    phi_r = np.diff(phi) / h / drdx
    psi_r = np.diff(psi) / h / drdx
    c1 = np.cos(pm) * phi_r
    c2 = np.sin(pm) / rm
    H = 0.5 * (c1 + c2)
    K = c1 * c2
    S = np.cos(pm) * (np.cos(qm) / rm - np.sin(qm) * psi_r)
    T = np.sin(qm) * np.cos(qm) * (c1 - c2)
    B2 = np.cos(pm) ** 2 * (np.cos(qm) * psi_r + np.sin(qm) / rm) ** 2 + (c1 * np.cos(qm) ** 2 + c2 * np.sin(qm) ** 2) ** 2
    return {
        "r_mid": rm, "H": H, "K": K, "bending": P["kB"] * H ** 2, "tension": np.full_like(rm, P["sigma"]),
        "splay": P["k1"] * S ** 2, "twist": P["k2"] * T ** 2, "bend": P["k3"] * B2,
    }


def spec_label(phi, psi, r):
    """The state label of docs/model.md "State labels", from the nodal fields."""
    a = np.abs(phi)
    M = float(np.max(a))
    if M < 1e-3:
        shape = "flat"
    elif np.max(phi) > 0.05 * M and np.min(phi) < -0.05 * M:
        shape = "inverted"
    elif np.min(a) >= 2.0 / 3.0 * M:
        shape = "conical"
    elif r[int(np.argmax(a))] > 0.5 and a[0] < M / 2:
        shape = "domed"
    elif a[-1] < 0.2 * M:
        shape = "pointy"
    elif a[0] > a[-1]:
        shape = "concave"
    else:
        shape = "deformed"

    def director(p):
        return "aster" if p <= 0.05 else ("vortex" if p >= math.pi / 2 - 0.05 else "spiral")

    edge, centre = director(psi[-1]), director(psi[0])
    return "%s %s" % (shape, edge if edge == centre else edge + "-to-" + centre)


def close_arrays(a, b, rtol):
    scale = max(1.0, float(np.max(np.abs(b))))
    return float(np.max(np.abs(a - b))) <= rtol * scale, float(np.max(np.abs(a - b)))


def check_group(chk, f, gname, P, tag):
    g = f.get(gname)
    nfail = len(chk.failures)
    if not chk.check(isinstance(g, h5py.Group), tag + "group %s exists" % gname):
        return None
    for k in NODE:
        chk.check(k in g and g[k].shape == (N + 1,), tag + "%s/%s has shape (%d,), got %s" % (gname, k, N + 1, g[k].shape if k in g else "missing"))
    for k in CELL:
        chk.check(k in g and g[k].shape == (N,), tag + "%s/%s has shape (%d,), got %s" % (gname, k, N, g[k].shape if k in g else "missing"))
    for a in STATE_ATTRS:
        chk.check(a in g.attrs, tag + "%s has attribute %s" % (gname, a))
    if len(chk.failures) > nfail:
        return None
    A = g.attrs
    D = {k: np.asarray(g[k][:], dtype=float) for k in NODE + CELL}
    r, phi, psi, zeta = D["r"], D["phi"], D["psi"], D["zeta"]
    Delta = P["core_radius"]
    h, rm_spec, drdx = grid_cells(P["grid"], r)

    chk.check(r[0] == Delta, tag + "%s: r[0] == core_radius (%r vs %r)" % (gname, r[0], Delta))
    chk.check(r[-1] == 1.0, tag + "%s: r[-1] == 1 (%r)" % (gname, r[-1]))
    chk.check(np.all(np.diff(r) > 0), tag + "%s: r increasing" % gname)
    # the log grid is uniform in t = ln r (width ln(1/Delta)/n), the uniform one in r
    width = math.log(1 / Delta) / N if P["grid"] == "log" else (1 - Delta) / N
    chk.check(np.max(np.abs(h - width)) < 1e-12, tag + "%s: r uniform in the grid coordinate of -grid %s" % (gname, P["grid"]))
    chk.check(zeta[-1] == 0.0, tag + "%s: zeta[-1] == 0 (%r)" % (gname, zeta[-1]))
    bound = math.pi / 2 - P["gauge_margin"]
    chk.check(np.all(np.abs(phi) <= bound + 1e-14), tag + "%s: |phi| <= pi/2 - gauge_margin" % gname)
    chk.check(np.all((psi >= -1e-14) & (psi <= math.pi / 2 + 1e-14)), tag + "%s: psi in [0, pi/2]" % gname)
    chk.check(np.all(D["tension"] == P["sigma"]), tag + "%s: tension == sigma everywhere" % gname)

    # the terms recomputed from the nodes with the formulas of model.md
    mine = spec_terms(P, r, phi, psi)
    for k, v in mine.items():
        ok, err = close_arrays(D[k], v, 1e-10)
        chk.check(ok, tag + "%s/%s equals the model.md formula at the cell midpoints (max diff %.3g)" % (gname, k, err))
    five = D["bending"] + D["tension"] + D["splay"] + D["twist"] + D["bend"]
    ok, err = close_arrays(D["energy_density"], five, 1e-13)
    chk.check(ok, tag + "%s: energy_density == bending + tension + splay + twist + bend (max diff %.3g)" % (gname, err))

    # the height: zeta(r) = -integral_r^1 tan(phi) dr. Any second-order quadrature is
    # allowed: compare with the trapezoid rule in r, which differs from any other
    # second-order rule by O(h^2) relative, h^2 = 2.1e-3 here.
    seg = 0.5 * (np.tan(phi[1:]) + np.tan(phi[:-1])) * np.diff(r)
    ztrap = -np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])
    zscale = max(1e-3, float(np.max(np.abs(zeta))))
    chk.check(np.max(np.abs(zeta - ztrap)) <= 2e-3 * zscale,
              tag + "%s: zeta is a quadrature of -int tan(phi) dr (max diff %.3g, scale %.3g)" % (gname, np.max(np.abs(zeta - ztrap)), zscale))
    # and it is the documented one (docs/model.md): zeta_i = zeta_i+1 - h_i sum_q w_q (dr/dx)_q tan(phi_q)
    points, weights = RULES[P["quadrature"]]
    dz = sum(w * h * point_geometry(P["grid"], r, xi)[1] * np.tan((1 - xi) * phi[:-1] + xi * phi[1:]) for xi, w in zip(points, weights))
    zrule = -np.concatenate([np.cumsum(dz[::-1])[::-1], [0.0]])
    chk.check(np.max(np.abs(zeta - zrule)) <= 1e-12 * zscale, tag + "%s: zeta by the %s rule of docs/model.md (max diff %.3g)" % (gname, P["quadrature"], np.max(np.abs(zeta - zrule))))

    # the apex includes the core cap: zeta(0) = zeta(Delta) - Delta tan(phi0/2)
    apex = zeta[0] - Delta * math.tan(phi[0] / 2)
    chk.check(abs(A["apex_height"] - apex) <= 1e-12 * max(1.0, abs(apex)), tag + "%s: apex_height (%r) == zeta[0] - Delta tan(phi0/2) (%r)" % (gname, A["apex_height"], apex))
    chk.check(A["psi_center"] == psi[0] and A["psi_edge"] == psi[-1], tag + "%s: psi_center/psi_edge are psi[0]/psi[-1]" % gname)
    chk.check(A["phi_core"] == phi[0], tag + "%s: phi_core is phi[0]" % gname)
    chk.check(A["max_abs_phi"] == np.max(np.abs(phi)), tag + "%s: max_abs_phi is max |phi| (%r vs %r)" % (gname, A["max_abs_phi"], np.max(np.abs(phi))))
    chk.check(int(A["gauge_limited"]) == int(np.max(np.abs(phi)) >= bound - 1e-8), tag + "%s: gauge_limited flag matches max |phi| vs the bound" % gname)
    chk.check(int(A["iterations"]) >= 1, tag + "%s: iterations >= 1" % gname)
    chk.check(text(A["start"]).startswith("cone"), tag + "%s: start names the cone start: %r" % (gname, A["start"]))
    chk.check(text(A["tao_reason"]).startswith("CONVERGED"), tag + "%s: tao_reason is a convergence reason: %r" % (gname, A["tao_reason"]))
    # with the reflection symmetry (free slope) the branch with zeta(0) >= 0 is reported
    chk.check(A["apex_height"] >= 0, tag + "%s: apex-up branch reported (zeta(0) = %r)" % (gname, A["apex_height"]))
    want_label = spec_label(phi, psi, r)
    chk.check(text(A["state"]) == want_label, tag + "%s: state %r is the docs/model.md label of the fields, %r" % (gname, text(A["state"]), want_label))

    # the core cap of model.md, and the energy by the run's rule: per unit x the density
    # is f r (dr/dx) / cos(phi) at each point of the rule (log grid: dr/dx = r)
    phi0 = phi[0]
    core = 2 * math.pi * P["kB"] * (1 - math.cos(phi0)) + 2 * math.pi * P["sigma"] * Delta ** 2 / (1 + math.cos(phi0))
    chk.check(rel_diff(A["core_energy"], core) < 1e-12, tag + "%s: core_energy (%r) == F_core(phi0) of model.md (%r)" % (gname, A["core_energy"], core))
    F = A["core_energy"]
    for xi, w in zip(points, weights):
        t = spec_terms(P, r, phi, psi, xi)
        f_q = t["bending"] + t["tension"] + t["splay"] + t["twist"] + t["bend"]
        rq, drdx_q = point_geometry(P["grid"], r, xi)
        F += 2 * math.pi * w * float(np.sum(f_q * rq * drdx_q * h / np.cos((1 - xi) * phi[:-1] + xi * phi[1:])))
    chk.check(rel_diff(A["energy"], F) < 1e-10, tag + "%s: energy (%r) == 2 pi sum_q w_q sum(f r dr / cos phi) + F_core (%r), %s rule" % (gname, A["energy"], F, P["quadrature"]))
    if P["quadrature"] == "midpoint":  # the same sum from the stored cell fields
        pm = 0.5 * (phi[1:] + phi[:-1])
        Fc = 2 * math.pi * float(np.sum(D["energy_density"] * D["r_mid"] * (drdx * h) / np.cos(pm))) + A["core_energy"]
        chk.check(rel_diff(A["energy"], Fc) < 1e-10, tag + "%s: energy (%r) == 2 pi sum(f r dr / cos phi) + F_core from the cell fields (%r)" % (gname, A["energy"], Fc))
    chk.check(int(A["converged"]) == 1, tag + "%s: converged" % gname)
    chk.check(len(text(A["state"])) > 0, tag + "%s: state label is a non-empty string" % gname)
    return A, D


def solve_and_check(chk, d, key, args, start_phase, grid="log", quadrature="gauss"):
    out = os.path.join(d, "F_%s.h5" % key)
    argv = [EXE] + args + ["-n", str(N)] + (["-grid", grid] if grid != "log" else []) + (["-quadrature", quadrature] if quadrature != "gauss" else []) + ["-starts", "cone", "-start_phases", start_phase, "-tao_type", "bnls", "-output", out, "-summary_format", "json"]
    rc, so, se = run(argv)
    tag = "[%s] " % key
    if not chk.check(rc == 0, tag + "solve exits 0, got %d: %s" % (rc, se[-2000:])):
        return
    try:
        js = json.loads(so)
    except ValueError as e:
        chk.check(False, tag + "stdout is JSON: %s" % e)
        return
    if not chk.check(os.path.isfile(out), tag + "output file %s written" % out):
        return
    chk.check(not [x for x in os.listdir(d) if ".tmp-" in x], tag + "no temporary file left")
    with h5py.File(out, "r") as f:
        for a in ["nminima", "format"]:
            chk.check(a in f.attrs, tag + "root attribute %s" % a)
        if "format" in f.attrs:
            chk.check(text(f.attrs["format"]) == "nemamorph-solve-2", tag + "format attribute is nemamorph-solve-2 (docs/output.md): %r" % f.attrs["format"])
        pg = f.get("parameters")
        if not chk.check(isinstance(pg, h5py.Group), tag + "group /parameters exists"):
            return
        nfail = len(chk.failures)
        for a in PARAM_ATTRS:
            chk.check(a in pg.attrs, tag + "/parameters has attribute %s" % a)
        if len(chk.failures) > nfail:
            return
        P = {k: (text(pg.attrs[k]) if isinstance(pg.attrs[k], (bytes, str)) else pg.attrs[k]) for k in PARAM_ATTRS}
        chk.check(P["quadrature"] == quadrature, tag + "/parameters quadrature is the run's rule %s (got %r)" % (quadrature, P["quadrature"]))
        P["quadrature"] = quadrature
        # the scene as asked (explicit options) and the documented defaults (model.md)
        want = {"kB": 0.1, "sigma": 0.1, "core_radius": 0.01, "n": N, "slope": 0.0, "phase_edge": 0.0, "phase": 0.0}
        for i in range(0, len(args), 2):
            want[args[i][1:]] = float(args[i + 1])
        for k, v in want.items():
            chk.check(float(P[k]) == v, tag + "/parameters %s == %r, got %r" % (k, v, P[k]))
        for k, v in {"grid": grid, "bc_slope": "free", "bc_phase": "free", "phase_mode": "field", "tao_type": "bnls"}.items():
            chk.check(P[k] == v, tag + "/parameters %s == %r, got %r" % (k, v, P[k]))
        chk.check(P["gauge_margin"] > 0, tag + "/parameters gauge_margin > 0")
        chk.check("-k1 %s" % args[args.index("-k1") + 1] in P["options"] and "-output" in P["options"], tag + "/parameters options records the command line: %r" % P["options"])

        nmin = int(f.attrs["nminima"])
        chk.check(nmin >= 1, tag + "nminima >= 1")
        chk.check("minima" in f and sorted(f["minima"].keys()) == sorted(str(k) for k in range(nmin)),
                  tag + "/minima holds groups 0..nminima-1: %s" % (list(f["minima"].keys()) if "minima" in f else None))
        chk.check(nmin == len(js["minima"]), tag + "nminima == len(json minima)")
        res = check_group(chk, f, "/state", P, tag)
        for k in range(nmin):
            check_group(chk, f, "/minima/%d" % k, P, tag)
        if res is None:
            return
        A, D = res
        # /state is the answer: the lowest minimum, /minima/0, as in the JSON summary
        m0 = f["minima/0"]
        chk.check(A["energy"] == m0.attrs["energy"] and np.array_equal(D["phi"], m0["phi"][:]) and np.array_equal(D["psi"], m0["psi"][:]),
                  tag + "/state is /minima/0")
        chk.check(rel_diff(A["energy"], js["energy"]) <= 1e-12, tag + "/state energy (%r) == JSON energy (%r)" % (A["energy"], js["energy"]))
        chk.check(rel_diff(A["apex_height"], js["apex_height"]) <= 1e-12, tag + "/state apex_height == JSON apex_height")
        chk.check(text(A["state"]) == js["state"], tag + "/state state == JSON state")
        # the reference values of model.md (log grid only: at n = 100 the uniform grid
        # resolves the core cells far less well, its error constant is larger)
        if key not in REFERENCE:
            return
        ref = REFERENCE[key]
        chk.check(rel_diff(A["energy"], ref["F"]) < F_RTOL, tag + "energy %r within %g of the reference %r" % (A["energy"], F_RTOL, ref["F"]))
        chk.check(rel_diff(A["apex_height"], ref["apex"]) < APEX_RTOL, tag + "apex %r within %g of the reference %r" % (A["apex_height"], APEX_RTOL, ref["apex"]))
        chk.check(abs(A["psi_center"] - ref["psi_center"]) < PSI_ATOL, tag + "psi_center %r vs reference %r" % (A["psi_center"], ref["psi_center"]))
        chk.check(abs(A["psi_edge"] - ref["psi_edge"]) < PSI_ATOL, tag + "psi_edge %r vs reference %r" % (A["psi_edge"], ref["psi_edge"]))


def main():
    chk = Checker("cli_hdf5_readback")
    with TempDir("nm_h5_") as d:
        solve_and_check(chk, d, "A", ["-k1", "0.5", "-k2", "0.1", "-k3", "0.4"], "0")
        solve_and_check(chk, d, "B", ["-k1", "0.65", "-k2", "0.1", "-k3", "0.25"], "0.8")
        solve_and_check(chk, d, "C", ["-k1", "0.5", "-k2", "0.1", "-k3", "0.4"], "0", grid="uniform")
        solve_and_check(chk, d, "D", ["-k1", "0.65", "-k2", "0.1", "-k3", "0.25"], "0.8", quadrature="midpoint")
    chk.finish()


if __name__ == "__main__":
    main()
