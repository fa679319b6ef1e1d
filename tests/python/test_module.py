#!/usr/bin/python3
"""python_module: the Python module python/nemamorph on files the program writes here.

Usage: test_module.py NM_EXE SOURCE_DIR

- run() returns the JSON summary; read_solve() on the same run's -output: n + 1 nodal and
  n cell values per state, the answer's and every minimum's energy, apex height and label
  equal to the JSON summary's (two paths: the program's JSON writer and its HDF5 writer);
- the same file rewritten with variable-length UTF-8 strings and /state a soft link to
  /minima/0 reads the same;
- read_stability(): eigenvalues, lambda_min, verdict and blocks equal to the JSON's;
- read_sweep() and read_journal() on one sweep (and a copy with vlen string datasets): every point's energy, label and minima
  count in the HDF5 file equal to the journal's record (two writers again), the rows
  cover the points once, minima_of(p) has nminima[p] entries; a byte changed in the
  journal fails its checksum;
- read_surface() of -output_xdmf: (n + 1) x 64 nodes;
- run() raises NemamorphError carrying nemamorph's one-line error for a bad option;
- examples/fig2c.py runs (n 40), prints the JSON energy and writes a PNG.
"""
import os
import shutil
import sys

import h5py
import numpy as np

EXE, SRC = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
sys.path.insert(0, os.path.join(SRC, "tests"))
sys.path.insert(0, os.path.join(SRC, "python"))
import nemamorph  # noqa: E402
from testlib import Checker, TempDir, run  # noqa: E402

FIG2C = os.path.join(SRC, "options", "fig2c.opts")
FIG2AB = os.path.join(SRC, "options", "fig2ab.opts")
N = 40
c = Checker("python_module")


def same(a, b):
    return a == b or (a != a and b != b)  # NaN equals NaN here


def check_state(s, n, what):
    c.check(s.r.size == n + 1 and s.zeta.size == n + 1 and s.phi.size == n + 1 and s.psi.size == n + 1,
            "%s: r, zeta, phi, psi have n + 1 = %d values: %s" % (what, n + 1, [s[k].size for k in ("r", "zeta", "phi", "psi")]))
    c.check(all(s[k].size == n for k in ("r_mid", "H", "K", "energy_density")), "%s: r_mid, H, K, energy_density have n = %d values" % (what, n))
    c.check(abs(s.r[0] - 0.01) < 1e-15 and s.r[-1] == 1.0 and s.zeta[-1] == 0.0, "%s: r[0] = Delta, r[n] = 1, zeta[n] = 0: %r %r %r" % (what, s.r[0], s.r[-1], s.zeta[-1]))


def check_summary_state(s, m, what):
    for key in ("energy", "apex_height", "psi_center", "psi_edge", "phi_core", "max_abs_phi"):
        c.check(same(float(s[key]), m[key]), "%s: %s %r in HDF5 = %r in JSON" % (what, key, s[key], m[key]))
    c.check(s.label == m["state"] and s.start == m.get("start", s.start), "%s: label and start %r %r = JSON %r %r" % (what, s.label, s.start, m["state"], m.get("start")))


def solve_checks(tmp):
    h5, xmf = os.path.join(tmp, "s.h5"), os.path.join(tmp, "s.xmf")
    js = nemamorph.run("solve", {"options_file": FIG2C, "n": N, "output": h5, "output_xdmf": xmf}, exe=EXE)
    c.check(js.get("command") == "solve" and js.get("n") == N, "run() returns the solve summary (command, n): %r %r" % (js.get("command"), js.get("n")))
    f = nemamorph.read_solve(h5)
    c.check(f.n == N and f.parameters["n"] == N and f.parameters["grid"] == "log", "parameters: n %r, grid %r" % (f.parameters.get("n"), f.parameters.get("grid")))
    check_state(f.answer, N, "/state")
    check_summary_state(f.answer, js, "the answer")
    c.check(len(f.minima) == len(js["minima"]) >= 1, "%d minima in the file, %d in the JSON" % (len(f.minima), len(js["minima"])))
    for k, (s, m) in enumerate(zip(f.minima, js["minima"])):
        check_state(s, N, "/minima/%d" % k)
        check_summary_state(s, m, "minimum %d" % k)
    with h5py.File(h5, "r") as raw:  # the arrays as they are stored
        c.check(np.array_equal(f.answer.zeta, raw["state/zeta"][()]) and np.array_equal(f.minima[-1].psi, raw["minima/%d/psi" % (len(f.minima) - 1)][()]),
                "the arrays are the stored ones")
    surface = nemamorph.read_surface(xmf)
    c.check(surface.geometry.shape == ((N + 1) * 64, 3) and surface.nr == N + 1 and surface.K.size == (N + 1) * 64,
            "read_surface: (n + 1) x 64 nodes: geometry %r, nr %r" % (surface.geometry.shape, surface.attrs.get("nr")))
    c.check(surface.state == js["state"] and surface.energy == js["energy"], "read_surface: state and energy of the answer")
    return h5, f


def vlen_copy(h5, tmp):
    """The solve file with every string attribute as vlen UTF-8 and /state a link to /minima/0."""
    out = os.path.join(tmp, "vlen.h5")
    shutil.copy(h5, out)
    with h5py.File(out, "r+") as f:
        def convert(name, obj):
            for k, v in list(obj.attrs.items()):
                if isinstance(v, (bytes, np.bytes_)):
                    obj.attrs[k] = v.decode()  # h5py writes a str as vlen UTF-8
                    obj.attrs["%s_units" % k] = "none"  # an attribute no reader knows
        convert("/", f)
        f.visititems(convert)
        del f["state"]
        f["state"] = h5py.SoftLink("/minima/0")
    with h5py.File(out, "r") as f:
        c.check(h5py.check_string_dtype(f.attrs.get_id("format").dtype).length is None, "the copy's strings are variable-length")
    return out


def vlen_checks(h5, f, tmp):
    g = nemamorph.read_solve(vlen_copy(h5, tmp))
    c.check(g.answer.label == f.answer.label and g.answer.energy == f.answer.energy and g.parameters["grid"] == f.parameters["grid"],
            "vlen strings and /state as a link: the same answer (%r, %r)" % (g.answer.label, g.answer.energy))
    c.check(np.array_equal(g.answer.zeta, f.minima[0].zeta) and [m.label for m in g.minima] == [m.label for m in f.minima],
            "vlen strings and /state as a link: the same arrays and minima")


def stability_checks(tmp):
    h5 = os.path.join(tmp, "st.h5")
    js = nemamorph.run("stability", {"options_file": FIG2C, "n": 30, "output": h5}, exe=EXE)
    st = nemamorph.read_stability(h5)
    c.check(st.n == 30 and st.phi.size == 31 and st.psi.size == 31, "stability: n + 1 nodes (%d)" % st.r.size)
    c.check(np.array_equal(st.eigenvalues, np.array(js["eigenvalues"], dtype=float)), "stability: eigenvalues %s = JSON %s" % (st.eigenvalues, js["eigenvalues"]))
    c.check(st.lambda_min == js["lambda_min"] and st.verdict == js["verdict"], "stability: lambda_min %r, verdict %r = JSON %r %r" % (st.lambda_min, st.verdict, js["lambda_min"], js["verdict"]))
    names = {0: "shape", 1: "director", 2: "mixed"}
    c.check([names[b] for b in st.blocks] == [p["block"] for p in js["eigenpairs"]], "stability: blocks %s = JSON %s" % (st.blocks, [p["block"] for p in js["eigenpairs"]]))
    c.check(all(m.phi.size == 31 and m.block in names.values() for m in st.modes), "stability: every mode has n + 1 nodal values and a block")
    # -stability_modes: the angular modes' groups against the JSON's modes
    h5m = os.path.join(tmp, "st_modes.h5")
    jm = nemamorph.run("stability", {"options_file": FIG2C, "n": 30, "stability_modes": "0:2", "output": h5m}, exe=EXE)
    sm = nemamorph.read_stability(h5m)
    got = [(int(b.m), b.block, b.eigenvalues.tolist()) for b in sm.angular_modes]
    want = sorted((b["m"], b["block"], b["eigenvalues"]) for b in jm["modes"])
    c.check(got == want and len(got) >= 3, "stability -stability_modes: angular_modes %s = JSON %s" % (got[:2], want[:2]))
    c.check(st.angular_modes == [], "stability without -stability_modes: no angular modes")


def sweep_checks(tmp):
    h5 = os.path.join(tmp, "sw.h5")
    js = nemamorph.run("sweep", {"options_file": FIG2AB, "n": 20, "sweep_step": 0.5, "sweep_output": h5, "sweep_quiet": None}, exe=EXE)
    sw = nemamorph.read_sweep(h5)
    j = nemamorph.read_journal(h5 + ".journal")
    npts = js["points"]
    c.check(sw.npoints == npts == len(sw["energy"]) == len(sw["state"]) and sw.space == "simplex" and sw.kind == "numeric",
            "sweep: %d points (JSON %d), space %r" % (sw.npoints, npts, sw.space))
    c.check(j.complete and not j.cut and j.header["points"] == npts and len(j.records) == npts and len(j.writers) == 1,
            "journal: complete, %d records, header points %r" % (len(j.records), j.header.get("points")))
    c.check(sorted(np.concatenate(sw.rows()).tolist()) == list(range(npts)), "sweep: the rows cover every point once")
    by_index = {r["index"]: r for r in j.records}
    for p in range(npts):
        r = by_index.get(p, {})
        ok = same(float(sw["energy"][p]), r.get("energy")) and sw["state"][p] == r.get("state") and int(sw["nminima"][p]) == len(r.get("minima", [])) == len(sw.minima_of(p)["energy"])
        c.check(ok, "point %d: energy %r, state %r, nminima %r in HDF5 = journal %r %r %r" % (p, sw["energy"][p], sw["state"][p], sw["nminima"][p], r.get("energy"), r.get("state"), len(r.get("minima", []))))
        c.check(all(sw.points[k][p] == r["values"][k] for k in r.get("values", {})), "point %d: scene values equal the journal's" % p)
    c.check(sw.fields == {}, "sweep without -sweep_store_fields: no fields")
    # -sweep_store_fields: each point's answer, a State like a solve file's
    h5f = os.path.join(tmp, "sw_fields.h5")
    nemamorph.run("sweep", {"options_file": FIG2AB, "n": 20, "sweep_step": 0.5, "sweep_output": h5f, "sweep_quiet": None, "sweep_store_fields": None}, exe=EXE)
    sf = nemamorph.read_sweep(h5f)
    c.check(sorted(sf.fields) == list(range(sf.npoints)), "sweep -sweep_store_fields: fields of every point (%s)" % sorted(sf.fields))
    c.check(all(sf.fields[k].n == 20 and same(float(sf.fields[k].energy), float(sf["energy"][k])) and sf.fields[k].label == sf["state"][k] for k in sf.fields),
            "sweep -sweep_store_fields: each point's field has n + 1 nodes and the point's energy and label")
    # the string datasets as variable-length UTF-8 read the same
    vlen = os.path.join(tmp, "sw_vlen.h5")
    shutil.copy(h5, vlen)
    with h5py.File(vlen, "r+") as f:
        for g in ("sweep", "minima"):
            for k in ("state", "start"):
                labels = [x.decode() for x in f[g][k][()]]
                del f[g][k]
                f[g].create_dataset(k, data=labels, dtype=h5py.string_dtype("utf-8"))
    sv = nemamorph.read_sweep(vlen)
    c.check(sv["state"].tolist() == sw["state"].tolist() and sv.minima["start"].tolist() == sw.minima["start"].tolist() and sw["state"][0] != "",
            "sweep: vlen string datasets read as the fixed-length ones: %s" % sv["state"][:3])
    bad = os.path.join(tmp, "bad.journal")
    data = bytearray(open(h5 + ".journal", "rb").read())
    at = data.index(b'"energy":') + len(b'"energy":')
    data[at] = ord("9") if data[at] != ord("9") else ord("8")
    open(bad, "wb").write(bytes(data))
    try:
        nemamorph.read_journal(bad)
        c.check(False, "a changed journal line fails its checksum")
    except nemamorph.FormatError as e:
        c.check("checksum" in str(e), "a changed journal line fails its checksum: %s" % e)


def error_checks():
    argv = [EXE, "solve", "-n", "-3", "-summary_format", "json"]
    rc, out, err = run(argv)
    line = [l for l in err.splitlines() if l.startswith("nemamorph: error:")]
    try:
        nemamorph.run("solve", {"n": -3}, exe=EXE)
        c.check(False, "run() raises on -n -3")
    except nemamorph.NemamorphError as e:
        c.check(rc != 0 and line and str(e) == line[0] and e.returncode == rc, "run() raises with nemamorph's line %r: %r (rc %r)" % (line, str(e), e.returncode))
    # on two ranks mpiexec writes its own lines after nemamorph's: the error is still nemamorph's
    try:
        nemamorph.run("solve", {"n": -3}, exe=EXE, mpiexec=["mpiexec", "--oversubscribe"], ranks=2)
        c.check(False, "run() raises on -n -3 on two ranks")
    except nemamorph.NemamorphError as e:
        c.check(line and str(e) == line[0], "run() on two ranks raises with nemamorph's line %r: %r" % (line, str(e)))
    c.check(nemamorph.option_args({"k1": 0.1, "starts": ["flat", "cone"], "strict": True, "-x": None}) == ["-k1", "0.1", "-starts", "flat,cone", "-strict", "true", "-x"],
            "option_args: the dict as argv")


def example_checks(tmp):
    png = os.path.join(tmp, "fig2c.png")
    js = nemamorph.run("solve", {"options_file": FIG2C, "n": N}, exe=EXE)
    rc, out, err = run([sys.executable, os.path.join(SRC, "examples", "fig2c.py"), png, "--exe", EXE, "--n", str(N)], env={"MPLBACKEND": "Agg"})
    c.check(rc == 0 and ("%.10f (JSON)" % js["energy"]) in out, "examples/fig2c.py exits 0 and prints the energy %.10f: rc %d %s %s" % (js["energy"], rc, out, err[-500:]))
    c.check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "examples/fig2c.py writes a PNG")


with TempDir("nm_pymod_") as tmp:
    h5, f = solve_checks(tmp)
    vlen_checks(h5, f, tmp)
    stability_checks(tmp)
    sweep_checks(tmp)
    error_checks()
    example_checks(tmp)
c.finish()
