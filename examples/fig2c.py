#!/usr/bin/python3
"""Fig. 2c from Python: solve the conical aster with nemamorph.run(), print its energy and
apex height beside the continuum reference of docs/model.md, read the -output file with
nemamorph.read_solve() and draw the profile.

    /usr/bin/python3 examples/fig2c.py [PROFILE.png] [--exe build/nemamorph] [--n N] [--h5 FILE.h5]

PROFILE.png defaults to fig2c_profile.png; the program is found as nemamorph.run() finds
it (--exe, $NEMAMORPH, ./build/nemamorph, ...). The HDF5 file goes to a temporary
directory unless --h5 names one.
"""
import argparse
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
import nemamorph  # noqa: E402

OPTIONS = os.path.join(HERE, "..", "options", "fig2c.opts")
# docs/model.md, "Reference values": the continuum limit (spectral solver)
REFERENCE = {"energy": 7.7809987103021, "apex_height": 2.9061272265872}


def draw_profile(state, png):
    """zeta(r) mirrored about the axis (the membrane's cross-section), the core cap closed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r, zeta = state.r, state.zeta
    cap = state.apex_height  # zeta(0) with the core cap, docs/output.md
    x = [-v for v in r[::-1]] + [0.0] + list(r)
    y = list(zeta[::-1]) + [cap] + list(zeta)
    fig, ax = plt.subplots(figsize=(4.2, 4.8), dpi=120)
    ax.plot(x, y, color="tab:red", lw=2)
    ax.set_aspect("equal")
    ax.set_xlabel("r / R")
    ax.set_ylabel(r"$\zeta$ / R")
    ax.set_title("Fig. 2c: %s, F = %.6f, $\\zeta(0)$ = %.4f R" % (state.label, state.energy, cap), fontsize=10)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("png", nargs="?", default="fig2c_profile.png")
    ap.add_argument("--exe", help="the nemamorph program")
    ap.add_argument("--n", type=int, help="grid cells (default: the program's)")
    ap.add_argument("--h5", help="keep the -output file here")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="nm_fig2c_") as tmp:
        h5 = a.h5 or os.path.join(tmp, "fig2c.h5")
        options = {"options_file": OPTIONS, "output": h5}
        if a.n:
            options["n"] = a.n
        try:
            js = nemamorph.run("solve", options, exe=a.exe)
        except nemamorph.NemamorphError as e:
            print("fig2c.py: %s" % e, file=sys.stderr)
            return 1
        f = nemamorph.read_solve(h5)
        answer = f.answer
        print("Fig. 2c, n = %d (%s grid): %s" % (js["n"], js["grid"], js["state"]))
        for key in ("energy", "apex_height"):
            print("  %-11s %.10f (JSON), %.10f (HDF5), continuum %.13f, relative difference %.1e"
                  % (key, js[key], answer[key], REFERENCE[key], (js[key] - REFERENCE[key]) / REFERENCE[key]))
        print("  %d minima in the file; nodes r[0] = %g (Delta) .. r[n] = %g" % (len(f.minima), answer.r[0], answer.r[-1]))
        draw_profile(answer, a.png)
        print("wrote %s" % a.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
