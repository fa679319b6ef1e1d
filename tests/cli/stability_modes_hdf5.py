"""cli_stability_modes_hdf5: `nemamorph stability -stability_modes LIST -output F.h5`
writes the angular modes to /angular_modes, the same as the JSON summary of the run
(docs/output.md, "nemamorph stability").

Usage: stability_modes_hdf5.py NM_EXE

One run, k1 = k3 = k (free phase: a shape and a director block per m), -stability_modes
0:2, with both -summary_format json and -output. Checks:
  - /angular_modes has the attributes core_model (projected, the default), modes_state
    (flat), verdict and converged of the JSON, nblocks = 6 (m = 0, 1, 2 times shape and
    director, from the command line);
  - one group m<M>_<block> per JSON entry with the attributes m, block, verdict,
    multiplicity, zero_modes, missed_below, converged of that entry, and its dataset
    eigenvalues equal to the JSON's (to 1e-15 relative) with non-empty units and
    description;
  - independently of the program: the lowest director eigenvalue of m = 1 and 2 is
    the closed form 2 k m^2 of docs/stability.md ("Closed form, k1 = k3 = k", j = 0,
    natural ends: the uniform rotation B = const, exact on the grid), and m = 0's
    director block removed one zero mode;
  - a run without -stability_modes writes no /angular_modes.
"""
import json
import os
import sys

import h5py

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, rel_diff, run

EXE = sys.argv[1]
K = 0.3
SCENE = ["stability", "-n", "50", "-kB", "0.5", "-sigma", "0.1", "-k1", str(K), "-k2", "0.1", "-k3", str(K)]


def check_block(chk, f, entry):
    name = "angular_modes/m%d_%s" % (entry["m"], entry["block"])
    chk.check(name in f, "group /%s for the JSON entry" % name)
    if name not in f:
        return
    g = f[name]
    for key, json_key in (("m", "m"), ("multiplicity", "multiplicity"), ("zero_modes", "zero_modes"), ("missed_below", "missed_below")):
        chk.check(int(g.attrs.get(key, -1)) == entry[json_key], "/%s: attribute %s %r == JSON %r" % (name, key, g.attrs.get(key), entry[json_key]))
    chk.check(g.attrs.get("block") == entry["block"] and g.attrs.get("verdict") == entry["verdict"], "/%s: block, verdict %r, %r == JSON %r, %r" % (name, g.attrs.get("block"), g.attrs.get("verdict"), entry["block"], entry["verdict"]))
    chk.check(bool(g.attrs.get("converged")) == entry["converged"], "/%s: converged == JSON %r" % (name, entry["converged"]))
    ev = g["eigenvalues"][:] if "eigenvalues" in g else []
    worst = max((rel_diff(a, b) for a, b in zip(ev, entry["eigenvalues"])), default=0.0)
    chk.check(len(ev) == len(entry["eigenvalues"]) and worst <= 1e-15, "/%s/eigenvalues: %d values equal to the JSON's %d (worst relative difference %.1e)" % (name, len(ev), len(entry["eigenvalues"]), worst))
    if "eigenvalues" in g:
        for a in ("units", "description"):
            v = g["eigenvalues"].attrs.get(a)
            chk.check(isinstance(v, str) and v.strip() != "", "/%s/eigenvalues has a non-empty %s" % (name, a))


def main():
    chk = Checker("cli_stability_modes_hdf5")
    with TempDir("nm_modes_h5_") as d:
        out = os.path.join(d, "modes.h5")
        rc, so, se = run([EXE] + SCENE + ["-stability_modes", "0:2", "-summary_format", "json", "-output", out])
        chk.check(rc == 0, "the run exits 0, got %d: %s" % (rc, se[-1500:]))
        if rc != 0:
            chk.finish()
        js = json.loads(so)
        with h5py.File(out, "r") as f:
            chk.check("angular_modes" in f, "/angular_modes written")
            if "angular_modes" in f:
                a = f["angular_modes"].attrs
                chk.check(a.get("core_model") == "projected" and a.get("modes_state") == "flat", "core_model, modes_state: %r, %r" % (a.get("core_model"), a.get("modes_state")))
                chk.check(a.get("verdict") == js["modes_verdict"] and bool(a.get("converged")) == js["modes_converged"], "verdict, converged as the JSON's %r, %r" % (js["modes_verdict"], js["modes_converged"]))
                chk.check(int(a.get("nblocks", -1)) == 6 and len(js["modes"]) == 6, "nblocks 6 (m = 0, 1, 2; shape and director): %r, JSON %d" % (a.get("nblocks"), len(js["modes"])))
                chk.check(sorted(f["angular_modes"].keys()) == sorted("m%d_%s" % (m, b) for m in range(3) for b in ("shape", "director")), "groups m0..m2 x shape, director: %r" % sorted(f["angular_modes"].keys()))
                for entry in js["modes"]:
                    check_block(chk, f, entry)
                for m in (1, 2):
                    name = "angular_modes/m%d_director" % m
                    if name in f and "eigenvalues" in f[name]:
                        low, want = f[name]["eigenvalues"][0], 2 * K * m * m
                        chk.check(rel_diff(low, want) < 1e-9, "m = %d director: lowest %.12g == 2 k m^2 = %.12g" % (m, low, want))
                chk.check(int(f["angular_modes/m0_director"].attrs.get("zero_modes", -1)) == 1, "m = 0 director: one zero mode removed (k1 = k3, free phase)")
        plain = os.path.join(d, "plain.h5")
        rc, so, se = run([EXE] + SCENE + ["-output", plain])
        chk.check(rc == 0, "the run without -stability_modes exits 0, got %d: %s" % (rc, se[-1500:]))
        if rc == 0:
            with h5py.File(plain, "r") as f:
                chk.check("angular_modes" not in f and "stability/eigenvalues" in f, "without -stability_modes: /stability only, no /angular_modes")
    chk.finish()


if __name__ == "__main__":
    main()
