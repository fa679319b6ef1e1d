"""plots_xdmf: `nemamorph solve -output_xdmf FILE.xmf` writes an XDMF file that parses as
XML, and every dataset it names exists in the HDF5 file it names (FILE.surface.h5,
beside it) with the stated dimensions and number type; the mesh is n + 1 radial nodes
by 64 angles of quadrilaterals, the point data agree with the -output file, and the
-output file is left as docs/output.md describes it.

Usage: plot_xdmf.py NM_EXE
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.dont_write_bytecode = True
from plots_common import SMALL_SOLVE, Checker, TempDir, run

EXE = sys.argv[1]
N, NTHETA = 60, 64
c = Checker("plots_xdmf")


def check_xdmf(xmf):
    """Every DataItem of xmf against its HDF5 dataset; returns {name: array} of the grid."""
    try:
        root = ET.parse(xmf).getroot()
    except ET.ParseError as e:
        c.check(False, "%s parses as XML: %s" % (xmf, e))
        return None
    c.check(root.tag == "Xdmf" and root.get("Version", "").startswith(("2", "3")), "root element Xdmf with a Version")
    grids = root.findall("./Domain/Grid")
    if not c.check(len(grids) == 1, "one Domain/Grid (got %d)" % len(grids)):
        return None
    grid = grids[0]
    data = {}
    items = grid.iter("DataItem")
    nitems = 0
    for item in items:
        nitems += 1
        text = (item.text or "").strip()
        c.check(item.get("Format") == "HDF", "DataItem %s has Format HDF" % text)
        fname, sep, dset = text.partition(":")
        if not c.check(sep == ":" and dset.startswith("/"), "DataItem names FILE:/DATASET (%r)" % text):
            continue
        h5 = fname if os.path.isabs(fname) else os.path.join(os.path.dirname(xmf), fname)
        if not c.check(os.path.isfile(h5), "the HDF5 file %s exists" % h5):
            continue
        dims = tuple(int(d) for d in item.get("Dimensions", "").split())
        with h5py.File(h5, "r") as f:
            if not c.check(dset in f and isinstance(f[dset], h5py.Dataset), "%s: dataset %s exists" % (fname, dset)):
                continue
            ds = f[dset]
            c.check(ds.shape == dims, "%s: shape %s, the XDMF says %s" % (dset, ds.shape, dims))
            kind = item.get("NumberType", "Float")
            c.check((kind == "Int") == (ds.dtype.kind in "iu") and (kind == "Float") == (ds.dtype.kind == "f"),
                    "%s: NumberType %s, dtype %s" % (dset, kind, ds.dtype))
            c.check(int(item.get("Precision", "4")) == ds.dtype.itemsize,
                    "%s: Precision %s, itemsize %d" % (dset, item.get("Precision"), ds.dtype.itemsize))
            data[dset] = ds[...]
    c.check(nitems >= 7, "the grid names its data (%d DataItems)" % nitems)

    topo, geom = grid.find("Topology"), grid.find("Geometry")
    out = {}
    if c.check(topo is not None and topo.get("TopologyType") == "Quadrilateral", "Quadrilateral topology"):
        q = data.get((topo.find("DataItem").text or "").strip().partition(":")[2])
        nel = int(topo.get("NumberOfElements", "-1"))
        if c.check(q is not None and q.shape == (nel, 4), "connectivity is NumberOfElements x 4"):
            out["quads"] = q
    if c.check(geom is not None and geom.get("GeometryType") == "XYZ", "XYZ geometry"):
        g = data.get((geom.find("DataItem").text or "").strip().partition(":")[2])
        if c.check(g is not None and g.ndim == 2 and g.shape[1] == 3, "geometry is nodes x 3"):
            out["xyz"] = g
    for a in grid.findall("Attribute"):
        name = a.get("Name")
        arr = data.get((a.find("DataItem").text or "").strip().partition(":")[2])
        if arr is None:
            continue
        c.check(a.get("Center") == "Node", "%s is point data" % name)
        if "xyz" in out:
            c.check(arr.shape[0] == out["xyz"].shape[0], "%s has one value per node" % name)
        want = (2, 3) if a.get("AttributeType") == "Vector" else (1, None)
        c.check(arr.ndim == want[0] and (want[1] is None or arr.shape[1] == 3), "%s: %s shape %s" % (name, a.get("AttributeType"), arr.shape))
        out[name] = arr
    for name in ("K", "H", "zeta", "psi", "director"):
        c.check(name in out, "point data %s is there" % name)
    return out


with TempDir("nm-xdmf-") as tmp:
    xmf = os.path.join(tmp, "small.xmf")
    h5 = os.path.join(tmp, "small.h5")
    rc, out, err = run([EXE, "solve"] + SMALL_SOLVE + ["-output", h5, "-output_xdmf", xmf])
    if not c.check(rc == 0, "solve -output_xdmf exits 0 (rc %d): %s" % (rc, err[-800:])):
        c.finish()
    c.check(os.path.isfile(xmf), "the XDMF file is written")
    surf = os.path.join(tmp, "small.surface.h5")
    c.check(os.path.isfile(surf), "the data go to small.surface.h5 beside it")
    left = [f for f in os.listdir(tmp) if ".tmp-" in f]
    c.check(not left, "no temporary file is left (%s)" % left)
    with h5py.File(h5, "r") as f:
        c.check(sorted(f.keys()) == ["minima", "parameters", "state"], "the -output file keeps its layout: %s" % sorted(f.keys()))
        st = {k: f["state"][k][...] for k in ("r", "zeta", "phi", "psi", "K", "H")}
    d = check_xdmf(xmf) if os.path.isfile(xmf) else None
    if d and all(k in d for k in ("xyz", "quads", "K", "H", "zeta", "psi", "director")):
        nn = (N + 1) * NTHETA
        c.check(d["xyz"].shape == (nn, 3), "(n + 1) x 64 = %d nodes (got %s)" % (nn, d["xyz"].shape))
        c.check(d["quads"].shape == (N * NTHETA, 4), "n x 64 quadrilaterals (got %s)" % (d["quads"].shape,))
        c.check(d["quads"].min() >= 0 and d["quads"].max() < nn, "connectivity indexes the nodes")
        if d["xyz"].shape == (nn, 3):
            xyz = d["xyz"].reshape(N + 1, NTHETA, 3)
            rad = np.hypot(xyz[..., 0], xyz[..., 1])
            c.check(np.allclose(rad, st["r"][:, None], atol=1e-12), "node radii are /state/r")
            c.check(np.allclose(xyz[..., 2], st["zeta"][:, None], atol=1e-12), "node heights are /state/zeta")
            th = np.arctan2(xyz[..., 1], xyz[..., 0])
            c.check(np.allclose(np.mod(th[0] - th[0, 0], 2 * math.pi), np.arange(NTHETA) * 2 * math.pi / NTHETA, atol=1e-9),
                    "64 evenly spaced angles")
            Kn = np.concatenate([[st["K"][0]], 0.5 * (st["K"][1:] + st["K"][:-1]), [st["K"][-1]]])
            c.check(np.allclose(d["K"].reshape(N + 1, NTHETA), Kn[:, None], rtol=1e-12, atol=1e-12),
                    "K at the nodes: the average of the neighbouring cells, ends copied")
            Hn = np.concatenate([[st["H"][0]], 0.5 * (st["H"][1:] + st["H"][:-1]), [st["H"][-1]]])
            c.check(np.allclose(d["H"].reshape(N + 1, NTHETA), Hn[:, None], rtol=1e-12, atol=1e-12), "H likewise")
            c.check(np.allclose(d["psi"].reshape(N + 1, NTHETA), st["psi"][:, None]), "psi is /state/psi")
            nvec = d["director"].reshape(N + 1, NTHETA, 3)
            P, T = st["phi"][:, None], th
            es = np.stack([np.cos(T) * np.cos(P), np.sin(T) * np.cos(P), np.sin(P) + 0 * T], axis=-1)
            nrm = np.stack([-np.sin(P) * np.cos(T), -np.sin(P) * np.sin(T), np.cos(P) + 0 * T], axis=-1)
            c.check(np.allclose(np.linalg.norm(nvec, axis=-1), 1.0), "the director is a unit vector")
            c.check(np.abs((nvec * nrm).sum(-1)).max() < 1e-12, "the director is tangent to the surface")
            c.check(np.allclose((nvec * es).sum(-1), np.cos(st["psi"])[:, None]), "n . e_s = cos(psi)")

    # a relative name without .xmf, from another working directory
    os.mkdir(os.path.join(tmp, "sub"))
    rc, out, err = run([EXE, "solve"] + SMALL_SOLVE + ["-output_xdmf", "sub/plain"], cwd=tmp)
    c.check(rc == 0, "solve -output_xdmf sub/plain exits 0 (rc %d): %s" % (rc, err[-500:]))
    c.check(os.path.isfile(os.path.join(tmp, "sub", "plain")) and os.path.isfile(os.path.join(tmp, "sub", "plain.surface.h5")),
            "-output_xdmf sub/plain writes sub/plain and sub/plain.surface.h5")
    if os.path.isfile(os.path.join(tmp, "sub", "plain")):
        check_xdmf(os.path.join(tmp, "sub", "plain"))

c.finish()
