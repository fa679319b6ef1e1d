"""sweep_modes: -stability_modes in solve (every distinct minimum) and in sweep (every
point's answer), against `stability -stability_state solved -stability_modes` on the
same scenes (docs/stability.md, "Angular modes in solve and sweep").

Usage: modes.py NM_EXE [MPIEXEC]

- solve, Fig. 2c (options/fig2c.opts, n = 60, -stability_modes 0:2): the answer's
  modes_lambda_min is the lowest eigenvalue over the blocks of `stability -stability_state
  solved -stability_modes 0:2` (a separate run, its own report) to 1e-10, modes_m_min its
  m; it is negative at m = 1 (docs/stability.md phase 2: Fig. 2c's conical aster is
  unstable at m = 1 with the projected core), so stable is false and modes_verdict
  unstable, and -output's /minima/K carry the same; with -core_model intrinsic (stable
  at m = 1..4 in the same table) stable true.
- solve, Fig. 3c, -stability_modes 2: the pointy aster, the lowest axisymmetric minimum, is
  unstable at m = 2 (the table again), so the answer is the next minimum that is stable
  there, and the pointy aster stays listed after it with stable false.
- sweep: a k1 line of 3 points of the Fig. 2c scene with -stability_modes 0:2, on 1 and 2
  ranks: /sweep/modes_lambda_min and modes_m_min per point those of `stability` at the
  point's scene (1e-10), /sweep/stable 0 where modes_lambda_min < 0, the root attribute
  stability_modes "0,1,2", the summary's modes_unstable the count of such points; the two
  files identical.
- a gauge-limited minimum (kB = sigma = 0, a cone start) is no stationary point: in solve
  modes_verdict unknown, modes_lambda_min and modes_m_min null, modes_remark saying so;
  in a sweep NaN and -1, stable left 1.
- resume: a journal of three one-point rows (-sweep_segment 1) cut after the first,
  resumed: the file is that of the uncut run, bit for bit (the modes come back from the
  journal for point 0 and are computed again for points 1, 2); a resume with another
  -stability_modes is refused (the fingerprint).
- bad input: -stability_modes bogus in solve and in sweep, -stability_modes 1 with -grid
  uniform: one line "nemamorph: error: Option -stability_modes ...".
"""
import json
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
from sweep_common import Checker, TempDir, compare_sweeps, mpi_argv, read_sweep, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] not in ("", "NOTFOUND") else None
SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIG2C = ["-options_file", os.path.join(SRC, "options", "fig2c.opts"), "-n", "60"]
FIG3C = ["-options_file", os.path.join(SRC, "options", "fig3c.opts"), "-n", "60"]
MODES = ["-stability_modes", "0:2"]
# kB = sigma = 0: a cone pressing on the gauge bound (tests/validation/richardson.py)
GAUGE = ["-kB", "0", "-sigma", "0", "-starts", "cone", "-start_phases", "0", "-n", "40"]
K1 = [0.3, 0.4, 0.5]
LINE = ["-sweep_param", "k1", "-sweep_range", "0.3,0.5", "-sweep_points", "3", "-sweep_quiet"]
TOL = 1e-10


def json_run(chk, argv, what):
    rc, so, se = run(argv + ["-summary_format", "json"])
    if not chk.check(rc == 0, "%s exits 0 (rc %d): %s" % (what, rc, se[-1000:])):
        return None
    return json.loads(so)


def stability_lowest(chk, extra):
    """The lowest eigenvalue over every block of stability's solved-state modes, and its m."""
    d = json_run(chk, [EXE, "stability"] + extra + ["-stability_state", "solved"], "stability %s" % " ".join(extra))
    if d is None:
        return None, None
    low = min((b["eigenvalues"][0], b["m"]) for b in d["modes"] if b["eigenvalues"])
    return low


def check_solve(chk, tmp):
    import h5py
    out = os.path.join(tmp, "solve.h5")
    d = json_run(chk, [EXE, "solve", "-quiet"] + FIG2C + MODES + ["-output", out], "solve Fig. 2c -stability_modes 0:2")
    if d:
        with h5py.File(out, "r") as f:
            for k, m in enumerate(d["minima"]):
                a = f["minima/%d" % k].attrs
                v = a["modes_verdict"]
                chk.check((v.decode() if isinstance(v, bytes) else v) == m["modes_verdict"] and a["modes_lambda_min"] == m["modes_lambda_min"] and a["modes_m_min"] == m["modes_m_min"],
                          "solve -output: /minima/%d carries the JSON's modes_verdict, modes_lambda_min, modes_m_min" % k)
    lam, m = stability_lowest(chk, FIG2C + MODES)
    if d and lam is not None:
        a = d["minima"][0]
        chk.check(abs(a["modes_lambda_min"] - lam) <= TOL * max(1.0, abs(lam)), "solve: the answer's modes_lambda_min %r is stability's lowest mode eigenvalue %r" % (a["modes_lambda_min"], lam))
        chk.check(a["modes_m_min"] == m == 1, "solve: modes_m_min %r is stability's m %r, 1" % (a["modes_m_min"], m))
        chk.check(lam < 0 and a["modes_verdict"] == "unstable" and a["stable"] is False, "solve: negative (%r): modes_verdict %r, stable %r" % (lam, a["modes_verdict"], a["stable"]))
        chk.check(a["state"] == "conical aster", "solve: the answer is the conical aster: %r" % a["state"])
        chk.check(all("modes_verdict" not in s for s in d["saddles"] + d["failed_starts"]), "solve: no modes keys on saddles and failed starts")
    d = json_run(chk, [EXE, "solve", "-quiet"] + FIG2C + MODES + ["-core_model", "intrinsic"], "solve Fig. 2c intrinsic")
    if d:
        a = d["minima"][0]
        chk.check(a["modes_verdict"] == "stable" and a["stable"] is True and a["modes_lambda_min"] > 0, "solve, intrinsic core: stable (%r, %r)" % (a["modes_verdict"], a["modes_lambda_min"]))
    d = json_run(chk, [EXE, "solve", "-quiet"] + GAUGE + MODES, "solve gauge-limited cone")
    if d:
        a = d["minima"][0]
        chk.check(a["gauge_limited"] and a["modes_verdict"] == "unknown" and a["modes_lambda_min"] is None and a["modes_m_min"] is None and "gauge-limited" in a["modes_remark"],
                  "solve, a gauge-limited minimum: modes unknown, not computed, the remark says why: %r" % {k: v for k, v in a.items() if k.startswith("modes") or k == "gauge_limited"})
    d = json_run(chk, [EXE, "solve", "-quiet"] + FIG3C + ["-stability_modes", "2"], "solve Fig. 3c -stability_modes 2")
    if d:
        mins = d["minima"]
        energies = [x["energy"] for x in mins]
        low = int(np.argmin(energies))
        chk.check(len(mins) >= 2 and mins[low]["state"] == "pointy aster" and mins[low]["modes_verdict"] == "unstable" and not mins[low]["stable"],
                  "Fig. 3c: the lowest minimum is the pointy aster, unstable at m = 2: %s" % [(x["state"], x["modes_verdict"]) for x in mins])
        chk.check(mins[0]["modes_verdict"] == "stable" and mins[0]["stable"] and d["state"] == mins[0]["state"] and low != 0,
                  "Fig. 3c: the answer is the lowest modes-stable minimum %r (answer %r), the pointy aster listed after it" % (mins[0]["state"], d["state"]))


def sweep(chk, out, extra, nranks=1, expect=0):
    argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + ["sweep"] + FIG2C + LINE + extra + ["-sweep_output", out]
    rc, so, se = run(argv + ["-summary_format", "json"])
    ok = chk.check(rc == expect, "sweep %s on %d ranks exits %d (rc %d): %s" % (" ".join(extra), nranks, expect, rc, se[-1000:]))
    return (json.loads(so) if ok and rc == 0 else None), se


def check_sweep(chk, d):
    ref = [stability_lowest(chk, FIG2C + MODES + ["-k1", repr(k)]) for k in K1]
    one = os.path.join(d, "one.h5")
    s, _ = sweep(chk, one, MODES)
    if s is None:
        return one
    data, attrs = read_sweep(one)
    if not chk.check("sweep/modes_lambda_min" in data and "sweep/modes_m_min" in data, "sweep: /sweep/modes_lambda_min and modes_m_min written"):
        return one
    lam, mm, stable = data["sweep/modes_lambda_min"], data["sweep/modes_m_min"], data["sweep/stable"]
    for k, (l, m) in enumerate(ref):
        if l is None:
            continue
        chk.check(abs(lam[k] - l) <= TOL * max(1.0, abs(l)), "sweep point %d: modes_lambda_min %r is stability's %r" % (k, lam[k], l))
        chk.check(mm[k] == m, "sweep point %d: modes_m_min %r is stability's m %r" % (k, mm[k], m))
        chk.check(stable[k] == (0 if l < 0 else 1), "sweep point %d: stable %r with lowest eigenvalue %r" % (k, stable[k], l))
    attr = attrs.get("stability_modes")
    chk.check((attr.decode() if isinstance(attr, bytes) else attr) == "0,1,2", "root attribute stability_modes: %r" % attr)
    chk.check(s["modes_unstable"] == int(np.sum(lam < 0)) and s["stability_modes"] == [0, 1, 2], "summary: modes_unstable %r, stability_modes %r" % (s["modes_unstable"], s["stability_modes"]))
    if MPIEXEC:
        two = os.path.join(d, "two.h5")
        if sweep(chk, two, MODES, nranks=2)[0] is not None:
            compare_sweeps(chk, one, two, "1 vs 2 ranks")
    return one


def check_gauge_sweep(chk, d):
    """A sweep whose answers are gauge-limited: modes not computed (NaN, -1), stable kept."""
    out = os.path.join(d, "gauge.h5")
    rc, so, se = run([EXE, "sweep"] + GAUGE + MODES + ["-sweep_param", "k1", "-sweep_range", "0.4,0.5", "-sweep_points", "2", "-sweep_quiet", "-sweep_output", out])
    if not chk.check(rc == 0, "gauge-limited sweep exits 0: %s" % se[-500:]):
        return
    data, _ = read_sweep(out)
    chk.check(np.all(np.isnan(data["sweep/modes_lambda_min"])) and list(data["sweep/modes_m_min"]) == [-1, -1] and list(data["sweep/stable"]) == [1, 1],
              "gauge-limited answers: modes_lambda_min NaN, modes_m_min -1, stable 1: %s %s %s" % (data["sweep/modes_lambda_min"], data["sweep/modes_m_min"], data["sweep/stable"]))


def check_resume(chk, d):
    seg = os.path.join(d, "seg.h5")
    full = os.path.join(d, "seg_full.h5")
    args = MODES + ["-sweep_segment", "1"]
    if sweep(chk, full, args)[0] is None or sweep(chk, seg, args)[0] is None:
        return
    with open(seg + ".journal") as j:
        lines = j.readlines()
    kept = [l for l in lines if '"index":1' not in l and '"index":2' not in l and '"complete"' not in l]
    chk.check(len(kept) == len(lines) - 3 and any('"modes_lambda_min"' in l for l in kept), "the journal holds points 1, 2 and the complete line, and the modes (%d lines)" % len(lines))
    with open(seg + ".journal", "w") as j:
        j.writelines(kept)
    os.remove(seg)
    s, _ = sweep(chk, seg, args + ["-sweep_resume"])
    if s is not None:
        chk.check(s["resumed_points"] == 1 and s["solved_points"] == 2, "resume: 1 point from the journal, 2 solved: %r, %r" % (s["resumed_points"], s["solved_points"]))
        compare_sweeps(chk, full, seg, "resumed vs uncut")
    _, se = sweep(chk, seg, ["-stability_modes", "0:1", "-sweep_segment", "1", "-sweep_resume"], expect=1)
    chk.check("fingerprint" in se or "options" in se, "a resume with other -stability_modes is refused: %r" % se[-300:])


def check_bad(chk, d):
    out = os.path.join(d, "bad.h5")
    cases = (("solve bogus", [EXE, "solve"] + FIG2C + ["-stability_modes", "bogus"]),
             ("sweep bogus", [EXE, "sweep"] + FIG2C + LINE + ["-stability_modes", "bogus", "-sweep_output", out]),
             ("solve uniform grid", [EXE, "solve"] + FIG2C + ["-stability_modes", "1", "-grid", "uniform"]),
             ("sweep uniform grid", [EXE, "sweep"] + FIG2C + LINE + ["-stability_modes", "0,1", "-grid", "uniform", "-sweep_output", out]))
    for what, argv in cases:
        rc, so, se = run(argv)
        lines = [l for l in se.splitlines() if l.strip()]
        chk.check(rc != 0 and len(lines) == 1 and lines[0].startswith("nemamorph: error: Option -stability_modes"), "%s refused in one line naming the option: rc %d, %r" % (what, rc, se[-400:]))
    chk.check(not os.path.exists(out), "no sweep output written")


def main():
    chk = Checker("sweep_modes")
    with TempDir("nm_sweep_modes_") as d:
        check_solve(chk, d)
        check_sweep(chk, d)
        check_gauge_sweep(chk, d)
        check_resume(chk, d)
        check_bad(chk, d)
    chk.finish()


if __name__ == "__main__":
    main()
