"""direct_output_readback: every dataset of every output file is read back and checked
against the quantity it claims to hold, recomputed here where it can be, else against
the JSON summary of the same run (docs/output.md). tests/cli/hdf5_readback.py checks the
solve file's fields and terms; this test covers what it leaves out:

  solve -output   /nminima, /nsaddles and every /minima/k and /saddles/k group against
                  the JSON minima and saddles (energy, apex, phases, state, start,
                  converged, lambda_min), /state against the JSON answer;
  -output_xdmf    (of a deformed answer) the .surface.h5: geometry = (r cos th, r sin th, zeta) of the solve
                  file's nodes, director = (cos psi cos th cos phi - sin psi sin th,
                  cos psi sin th cos phi + sin psi cos th, cos psi sin phi) of unit
                  length, phi/psi/zeta the nodal fields, K/H the cell values averaged to
                  the nodes, the connectivity of the periodic quadrilateral mesh;
  stability       eigenvalues, blocks, residuals, nconv, verdict, lambda_min against the
  -output         JSON; every mode nonzero and in its block (a shape mode has psi = 0, a
                  director mode phi = 0, the flat state being decoupled); two modes
                  against closed forms: with kB = sigma = 0 the constant tilt, phi =
                  const with lambda = -k1, and on the flat aster of Fig. 2c the director
                  edge mode psi ~ r^((k1 - k3)/k3) with lambda = -2 k1 (k1 - k3)/k3;
                  residuals small for every eigenvalue away from zero; the state's fields;
  sweep file      per point: the parameters of the line, the answer = the lowest stable
                  minimum recorded at the point, nminima = the minima listed for it,
                  lambda_min_shape = `nemamorph stability` of the flat state there, the
                  answer's energy against a single `nemamorph solve` of the point.

Usage: output_readback.py NM_EXE
"""
import json
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import h5py  # noqa: E402
import numpy as np  # noqa: E402
from testlib import Checker, TempDir, rel_diff, run  # noqa: E402

EXE = sys.argv[1]
FIG2C = ["-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-kB", "0.1", "-sigma", "0.1"]
FIG2D = ["-k1", "0.65", "-k2", "0.1", "-k3", "0.25", "-kB", "0.1", "-sigma", "0.1"]


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def same(a, b):
    """Equal, NaN equal to NaN or None (JSON null)."""
    if b is None:
        return a is None or (isinstance(a, float) and math.isnan(a))
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


def check_group_vs_json(chk, f, gname, m, lam=True):
    g = f[gname]
    A = g.attrs
    for key in ["energy", "apex_height", "psi_center", "psi_edge", "phi_core", "max_abs_phi"]:
        chk.check(float(A[key]) == m[key], "solve %s: %s %r == JSON %r" % (gname, key, float(A[key]), m[key]))
    for key in ["state", "start", "tao_reason"]:
        chk.check(text(A[key]) == m[key], "solve %s: %s %r == JSON %r" % (gname, key, text(A[key]), m[key]))
    chk.check(bool(int(A["converged"])) == m["converged"], "solve %s: converged == JSON" % gname)
    chk.check(int(A["iterations"]) == m["iterations"], "solve %s: iterations == JSON" % gname)
    if lam:
        chk.check(same(float(A["lambda_min"]), m["lambda_min"]), "solve %s: lambda_min %r == JSON %r" % (gname, float(A["lambda_min"]), m["lambda_min"]))
    # the nodal fields are the state's: the energy attribute's state (phi_core, phases)
    chk.check(g["phi"][0] == m["phi_core"] and g["psi"][0] == m["psi_center"] and g["psi"][-1] == m["psi_edge"],
              "solve %s: phi[0], psi[0], psi[-1] are the JSON phi_core, psi_center, psi_edge" % gname)


def check_solve(chk, d, name, scene, saddles):
    out, xmf = os.path.join(d, name + ".h5"), os.path.join(d, name + ".xmf")
    rc, so, se = run([EXE, "solve"] + scene + ["-n", "100", "-starts", "flat,cone,dome", "-start_phases", "0,0.8", "-output", out,
                                               "-output_xdmf", xmf, "-summary_format", "json"])
    if not chk.check(rc == 0, "solve exits 0 (%d): %s" % (rc, se[-300:])):
        return
    js = json.loads(so)
    with h5py.File(out, "r") as f:
        chk.check(int(f.attrs["nminima"]) == len(js["minima"]) and int(f.attrs["nsaddles"]) == len(js["saddles"]),
                  "solve: /nminima %d, /nsaddles %d == JSON %d, %d" % (int(f.attrs["nminima"]), int(f.attrs["nsaddles"]), len(js["minima"]), len(js["saddles"])))
        chk.check(len(js["minima"]) >= 2 and (len(js["saddles"]) >= 1) == saddles, "solve %s: several minima, %s saddle (%d, %d)" % (name, "a" if saddles else "no", len(js["minima"]), len(js["saddles"])))
        chk.check(sorted(f["minima"].keys(), key=int) == [str(k) for k in range(len(js["minima"]))], "solve: /minima/0..%d" % (len(js["minima"]) - 1))
        for k, m in enumerate(js["minima"]):
            check_group_vs_json(chk, f, "/minima/%d" % k, m)
        for k, m in enumerate(js["saddles"]):
            check_group_vs_json(chk, f, "/saddles/%d" % k, m)
        answer = {k: js[k] for k in ["energy", "apex_height", "psi_center", "psi_edge", "phi_core", "max_abs_phi", "state"]}
        for key, v in answer.items():
            got = text(f["state"].attrs[key]) if key == "state" else float(f["state"].attrs[key])
            chk.check(got == v, "solve /state: %s %r == JSON answer %r" % (key, got, v))
        st = {k: np.asarray(f["state"][k][:], dtype=float) for k in ["r", "zeta", "phi", "psi", "K", "H"]}
    if not saddles:
        check_xdmf(chk, xmf, st, js)


def cells_to_nodes(c):
    n = len(c)
    node = np.empty(n + 1)
    node[0], node[n] = c[0], c[-1]
    node[1:n] = 0.5 * (c[:-1] + c[1:])
    return node


def check_xdmf(chk, xmf, st, js):
    h5 = os.path.splitext(xmf)[0] + ".surface.h5"
    if not chk.check(os.path.exists(h5), "xdmf: %s written" % os.path.basename(h5)):
        return
    with h5py.File(h5, "r") as f:
        nr, nt = int(f.attrs["nr"]), int(f.attrs["ntheta"])
        chk.check(nr == len(st["r"]), "xdmf: nr %d == nodes of the solve file %d" % (nr, len(st["r"])))
        chk.check(text(f.attrs["state"]) == js["state"] and float(f.attrs["energy"]) == js["energy"], "xdmf: state and energy attributes are the answer's")
        xyz = f["geometry"][:].reshape(nr, nt, 3)
        dirn = f["director"][:].reshape(nr, nt, 3)
        node = {k: f[k][:].reshape(nr, nt) for k in ["K", "H", "zeta", "phi", "psi"]}
        quads = f["connectivity"][:].reshape(-1, 4)
    th = 2 * math.pi * np.arange(nt) / nt
    r, zeta, phi, psi = st["r"][:, None], st["zeta"][:, None], st["phi"][:, None], st["psi"][:, None]
    want_xyz = np.stack([r * np.cos(th) + 0 * phi, r * np.sin(th) + 0 * phi, zeta + 0 * th], axis=-1)
    chk.check(np.max(np.abs(xyz - want_xyz)) < 1e-14, "xdmf: geometry = (r cos th, r sin th, zeta) (max diff %.3g)" % np.max(np.abs(xyz - want_xyz)))
    cq, sq, cp, sp, ct, s_t = np.cos(psi), np.sin(psi), np.cos(phi), np.sin(phi), np.cos(th), np.sin(th)
    want_dir = np.stack([cq * ct * cp - sq * s_t, cq * s_t * cp + sq * ct, cq * sp + 0 * th], axis=-1)
    chk.check(np.max(np.abs(dirn - want_dir)) < 1e-14, "xdmf: director = cos psi e_s + sin psi e_theta (max diff %.3g)" % np.max(np.abs(dirn - want_dir)))
    chk.check(np.max(np.abs(np.linalg.norm(dirn, axis=-1) - 1)) < 1e-14, "xdmf: the director has unit length")
    chk.check(np.max(np.abs(dirn[..., 2])) > 1e-3, "xdmf: the director leaves the plane (a deformed state)")
    for k, v in [("zeta", st["zeta"]), ("phi", st["phi"]), ("psi", st["psi"]), ("K", cells_to_nodes(st["K"])), ("H", cells_to_nodes(st["H"]))]:
        err = np.max(np.abs(node[k] - v[:, None]))
        chk.check(err <= 1e-14 * max(1.0, np.max(np.abs(v))), "xdmf: %s is the solve file's %s on every ring (max diff %.3g)" % (k, "nodal field" if k in ("zeta", "phi", "psi") else "cell value averaged to the nodes", err))
    i, j = np.meshgrid(np.arange(nr - 1), np.arange(nt), indexing="ij")
    jn = (j + 1) % nt
    want_q = np.stack([i * nt + j, (i + 1) * nt + j, (i + 1) * nt + jn, i * nt + jn], axis=-1).reshape(-1, 4)
    chk.check(quads.shape == want_q.shape and np.array_equal(quads, want_q), "xdmf: connectivity is the periodic quadrilateral mesh")


def stability(chk, d, name, args):
    out = os.path.join(d, name + ".h5")
    rc, so, se = run([EXE, "stability"] + args + ["-output", out, "-summary_format", "json"])
    if not chk.check(rc == 0, "stability %s exits 0 (%d): %s" % (name, rc, se[-300:])):
        return None, None
    js = json.loads(so)
    f = h5py.File(out, "r")
    g = f["stability"]
    ev, blocks, res = g["eigenvalues"][:], g["blocks"][:], g["residuals"][:]
    nconv = int(g.attrs["nconv"])
    tag = "stability %s" % name
    chk.check(nconv == len(js["eigenpairs"]) == len(ev) == len(blocks) == len(res), "%s: nconv %d == JSON pairs %d" % (tag, nconv, len(js["eigenpairs"])))
    chk.check(list(ev) == js["eigenvalues"], "%s: eigenvalues == JSON" % tag)
    names = ["shape", "director", "mixed"]
    chk.check([names[int(b)] for b in blocks] == [p["block"] for p in js["eigenpairs"]], "%s: blocks == JSON blocks" % tag)
    chk.check(list(res) == [p["residual"] for p in js["eigenpairs"]], "%s: residuals == JSON" % tag)
    chk.check(all(res >= 0) and all(res[np.abs(ev) > 1e-6] < 1e-8), "%s: residuals >= 0 and < 1e-8 for |lambda| > 1e-6: %s" % (tag, list(res)))
    chk.check(list(ev) == sorted(ev), "%s: eigenvalues ascending" % tag)
    chk.check(float(g.attrs["lambda_min"]) == js["lambda_min"] == ev[0], "%s: lambda_min == JSON == eigenvalues[0]" % tag)
    chk.check(text(g.attrs["verdict"]) == js["verdict"] and bool(int(g.attrs["converged"])) == js["spectrum_converged"], "%s: verdict and converged == JSON" % tag)
    chk.check(np.all(g["phi"][:] == 0.0), "%s: the state is flat (phi = 0)" % tag)
    chk.check(len(g["r"]) == len(g["phi"]) == len(g["psi"]), "%s: r, phi, psi on the nodes" % tag)
    for k in range(nconv):
        mg = g["modes/%d" % k]
        mphi, mpsi = mg["phi"][:], mg["psi"][:]
        chk.check(float(mg.attrs["lambda"]) == ev[k] and text(mg.attrs["block"]) == names[int(blocks[k])], "%s: mode %d lambda and block attributes" % (tag, k))
        chk.check(np.max(np.abs(mphi)) + np.max(np.abs(mpsi)) > 0, "%s: mode %d is not zero" % (tag, k))
        if names[int(blocks[k])] == "shape":
            chk.check(np.all(mpsi == 0) and np.max(np.abs(mphi)) > 0, "%s: shape mode %d: psi = 0, phi nonzero" % (tag, k))
        elif names[int(blocks[k])] == "director":
            chk.check(np.all(mphi == 0) and np.max(np.abs(mpsi)) > 0, "%s: director mode %d: phi = 0, psi nonzero" % (tag, k))
    return js, f


def check_stability(chk, d):
    # constant tilt: kB = sigma = 0, lowest eigenvalue -k1 exactly, mode phi = const
    js, f = stability(chk, d, "tilt", FIG2C + ["-kB", "0", "-sigma", "0", "-n", "100"])
    if f:
        g = f["stability"]
        k = int(np.argmin(g["eigenvalues"][:]))
        chk.check(abs(g["eigenvalues"][k] + 0.5) < 1e-10, "tilt: lowest eigenvalue %r == -k1 = -0.5" % g["eigenvalues"][k])
        mphi, mpsi = g["modes/%d/phi" % k][:], g["modes/%d/psi" % k][:]
        chk.check(np.ptp(mphi) <= 1e-8 * np.max(np.abs(mphi)) and np.all(mpsi == 0), "tilt: the mode is phi = const, psi = 0 (spread %.3g)" % (np.ptp(mphi) / np.max(np.abs(mphi))))
        f.close()
    # the director edge mode of the flat aster of Fig. 2c
    js, f = stability(chk, d, "aster", FIG2C + ["-n", "200"])
    if f:
        g = f["stability"]
        ev, blocks = g["eigenvalues"][:], g["blocks"][:]
        dir_k = [k for k in range(len(ev)) if int(blocks[k]) == 1]
        if chk.check(dir_k, "aster: a director eigenvalue"):
            k = dir_k[0]
            chk.check(abs(ev[k] + 0.25) < 1e-4, "aster: lowest director eigenvalue %r == -2 k1 (k1 - k3)/k3 = -0.25" % ev[k])
            r, mpsi = g["r"][:], g["modes/%d/psi" % k][:]
            shape = r ** 0.25
            a = mpsi / mpsi[-1]
            chk.check(np.max(np.abs(a - shape)) < 1e-2, "aster: director mode psi ~ r^((k1 - k3)/k3) = r^0.25 (max diff %.3g)" % np.max(np.abs(a - shape)))
        chk.check(np.all(g["psi"][:] == 0.0), "aster: the state's psi is the phase 0")
        f.close()


def check_sweep(chk, d):
    out = os.path.join(d, "w.h5")
    line = FIG2C[:2] + FIG2C[4:]  # k1 swept
    base = line + ["-n", "60", "-starts", "flat,cone", "-start_phases", "0"]
    rc, so, se = run([EXE, "sweep"] + base + ["-sweep_param", "k1", "-sweep_range", "0.3,0.5", "-sweep_points", "3", "-sweep_output", out, "-sweep_quiet"])
    if not chk.check(rc == 0, "sweep exits 0 (%d): %s" % (rc, se[-300:])):
        return
    with h5py.File(out, "r") as f:
        s = {k: f["sweep/" + k][:] for k in f["sweep"].keys()}
        mins = {k: f["minima/" + k][:] for k in f["minima"].keys()}
    k1 = np.linspace(0.3, 0.5, 3)
    chk.check(np.max(np.abs(s["k1"] - k1)) < 1e-15 and np.all(s["k3"] == 0.4) and np.all(s["kB"] == 0.1), "sweep: k1 = linspace(0.3, 0.5, 3), k3 and kB the scene's")
    off = mins["offset"]
    chk.check(list(np.diff(off)) == list(s["nminima"]) and off[0] == 0, "sweep: minima/offset is the running sum of nminima")
    for p in range(3):
        sel = slice(off[p], off[p + 1])
        chk.check(np.all(mins["point"][sel] == p), "sweep point %d: its minima name it" % p)
        e = mins["energy"][sel][mins["stable"][sel] == 1]
        if chk.check(len(e) > 0, "sweep point %d: a stable minimum" % p):
            chk.check(s["energy"][p] == e.min(), "sweep point %d: the answer's energy %r is the lowest stable minimum's %r" % (p, s["energy"][p], e.min()))
        point = line[:0] + ["-k1", repr(float(s["k1"][p]))] + line[2:]
        rc, so, se = run([EXE, "stability"] + point + ["-n", "60", "-summary_format", "json"])
        if chk.check(rc == 0, "stability at point %d exits 0" % p):
            lam = json.loads(so)["lambda_min_shape"]
            chk.check(rel_diff(s["lambda_min_shape"][p], lam) < 1e-10, "sweep point %d: lambda_min_shape %r == stability's %r" % (p, s["lambda_min_shape"][p], lam))
        rc, so, se = run([EXE, "solve"] + point + ["-n", "60", "-starts", "flat,cone", "-start_phases", "0", "-summary_format", "json"])
        if chk.check(rc == 0, "solve at point %d exits 0" % p):
            js = json.loads(so)
            chk.check(s["energy"][p] <= js["energy"] * (1 + 1e-9), "sweep point %d: energy %r not above the single solve's %r" % (p, s["energy"][p], js["energy"]))
            chk.check(rel_diff(s["energy"][p], js["energy"]) < 1e-8, "sweep point %d: energy == the single solve's (%r, %r)" % (p, s["energy"][p], js["energy"]))
            chk.check(text(s["state"][p]) == js["state"], "sweep point %d: state %r == solve's %r" % (p, text(s["state"][p]), js["state"]))


def main():
    chk = Checker("direct_output_readback")
    with TempDir("nm-readback-") as d:
        check_solve(chk, d, "fig2d", FIG2D, True)  # minima and saddles (the answer is flat)
        check_solve(chk, d, "fig2c", FIG2C, False)  # a deformed answer for the surface
        check_stability(chk, d)
        check_sweep(chk, d)
    chk.finish()


if __name__ == "__main__":
    main()
