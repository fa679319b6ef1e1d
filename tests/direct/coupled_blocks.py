"""direct_coupled_blocks: in a coupled spectrum every eigenpair's block is the one that
holds more than 90 % of its M-norm, "mixed" otherwise (docs/stability.md).

Usage: coupled_blocks.py NM_EXE

Fig. 2d's scene, n = 60, Newton, the start flat with psi = 0, `stability -stability_state
solved -stability_nev 8 -output FILE`: the state is the pointy spiral-to-aster, whose
Hessian couples shape and director (decoupled false). From the stored modes alone the
test computes each mode's shape fraction f = sum w phi^2 / sum w (phi^2 + psi^2) with
the lumped mass of dt (t = ln r: trapezoid weights on the stored radii, the same for
both fields) and requires block shape for f > 0.9, director for f < 0.1, mixed between
(modes within 0.005 of a threshold are not judged); the spectrum must hold at least one
shape mode and one mixed mode so that both rules are exercised.
"""
import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, run  # noqa: E402

EXE = sys.argv[1]
SCENE = ["stability", "-kB", "0.1", "-sigma", "0.1", "-k1", "0.65", "-k2", "0.1", "-k3", "0.25", "-n", "60", "-tao_type", "bnls",
         "-stability_state", "solved", "-starts", "flat", "-start_phases", "0", "-stability_nev", "8", "-summary_format", "json"]
BLOCKS = ["shape", "director", "mixed"]  # the order of /stability/blocks (docs/output.md)


def expected_block(f, margin=0.005):
    if f > 0.9 + margin:
        return "shape"
    if f < 0.1 - margin:
        return "director"
    if 0.1 + margin < f < 0.9 - margin:
        return "mixed"
    return None


def main():
    import h5py
    import numpy as np

    chk = Checker("direct_coupled_blocks")
    with TempDir("nm-blocks-") as d:
        out = os.path.join(d, "s.h5")
        rc, so, se = run([EXE] + SCENE + ["-output", out])
        if not chk.check(rc == 0, "stability exits 0 (%d): %s" % (rc, se[-300:])):
            chk.finish()
        js = json.loads(so)
        chk.check(js["decoupled"] is False and js["state"].startswith("pointy spiral"), "the solved state is the coupled pointy spiral (decoupled %s, %s)" % (js["decoupled"], js["state"]))
        with h5py.File(out, "r") as f:
            g = f["stability"]
            r = g["r"][:]
            blocks = [BLOCKS[int(b)] for b in g["blocks"][:]]
            modes = [(g["modes"][k]["phi"][:], g["modes"][k]["psi"][:]) for k in sorted(g["modes"].keys(), key=int)]
        t = np.log(r)
        w = np.zeros(len(r))
        w[:-1] += np.diff(t) / 2
        w[1:] += np.diff(t) / 2
        seen = set()
        chk.check(blocks == [p["block"] for p in js["eigenpairs"]], "the file's blocks are the JSON's")
        for k, (phi, psi) in enumerate(modes):
            frac = float((w * phi**2).sum() / ((w * phi**2).sum() + (w * psi**2).sum()))
            want = expected_block(frac)
            if want is None:
                continue
            seen.add(want)
            chk.check(blocks[k] == want, "mode %d: shape fraction %.4f makes it %s, the file says %s" % (k, frac, want, blocks[k]))
        chk.check({"shape", "mixed"} <= seen, "both the shape rule and the mixed rule were exercised (%s)" % sorted(seen))
    chk.finish()


if __name__ == "__main__":
    main()
