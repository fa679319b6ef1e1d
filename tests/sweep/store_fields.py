"""sweep_store_fields: -sweep_store_fields keeps every point's answer as /fields/K, and a
sweep continued from a stored point (-sweep_initial_state) gives the full sweep's values.

Usage: store_fields.py NM_EXE [MPIEXEC]

A k1 line of 4 points over [0.2, 0.8] (Fig. 2a-b scene, n = 60) with -sweep_starts first:
point 0 comes from the multi-start, points 1 and 2 from forward continuation, point 3
from a saddle's escape (its continuation ends on a saddle).
- /fields/K exists for every point (/sweep/has_fields all 1), with the datasets and
  attributes of a `nemamorph solve` file's /state (plus `stable`); its energy, state and
  start are /sweep's of point K; r has n + 1 entries and equals the solve file's r.
- The fields against a separate `solve` of point K's scene (an independent run and
  writer): where the sweep's answer came from one of solve's own starts (its `start`
  attribute is solve's), the same minimization: every dataset to 1e-12; elsewhere
  (continuation) the same state: phi and psi to 1e-8 (observed: 3e-11), the energy to
  1e-12 relative.
- On 2 ranks (the row is solved by rank 1, its fields sent to rank 0 as a message),
  every dataset and attribute of /fields is the same bit for bit.
- Continued: a sweep over points 2 and 3 alone (the same options), seeded by /fields/1,
  solves its first point from the stored state as the full sweep solved point 2 from
  point 1's answer: start "initial state", energies of the full sweep's points 2, 3 to
  1e-10 relative, and the fields of its first point those of /fields/2 bit for bit (a
  multi-start there instead gives the same state to about 1e-12, not bit for bit).
- Resume: a journal cut after the first of two rows (-sweep_segment 2), resumed with
  -sweep_store_fields: the resumed points have no fields (has_fields 0 0 1 1).
- A missing group and a state of another n are refused in one line naming the option.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
from sweep_common import FAST, SCENE, Checker, TempDir, mpi_argv, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] not in ("", "NOTFOUND") else None
N = 60
LINE = ["-sweep_param", "k1", "-sweep_starts", "first", "-sweep_quiet"]


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def sweep(chk, out, extra, nranks=1):
    argv = ([EXE] if nranks == 1 else mpi_argv(MPIEXEC, nranks, EXE)) + ["sweep"] + SCENE + FAST + LINE + extra + ["-sweep_output", out]
    rc, so, se = run(argv)
    return chk.check(rc == 0, "sweep %s on %d ranks exits 0 (rc %d): %s" % (" ".join(extra), nranks, rc, se[-1500:]))


def group_contents(g):
    return {k: g[k][()] for k in g.keys()}, {k: g.attrs[k] for k in g.attrs.keys()}


def check_fields(chk, d, f):
    """/fields/K against /sweep and against a solve of point K."""
    import h5py
    npts = len(f["sweep/k1"])
    chk.check(list(f["sweep/has_fields"][()]) == [1] * npts, "has_fields is 1 at every point: %s" % f["sweep/has_fields"][()])
    for k in range(npts):
        tag = "point %d: " % k
        if not chk.check("fields/%d" % k in f, tag + "/fields/%d exists" % k):
            continue
        g = f["fields/%d" % k]
        chk.check(g.attrs["energy"] == f["sweep/energy"][k], tag + "energy attribute %r is /sweep/energy %r" % (g.attrs["energy"], f["sweep/energy"][k]))
        chk.check(text(g.attrs["state"]) == text(f["sweep/state"][k]) and text(g.attrs["start"]) == text(f["sweep/start"][k]), tag + "state and start as /sweep's")
        chk.check(g["r"].shape == (N + 1,) and g["phi"].shape == (N + 1,) and g["psi"].shape == (N + 1,), tag + "r, phi, psi have n + 1 = %d entries" % (N + 1))
        sol = os.path.join(d, "solve_%d.h5" % k)
        rc, so, se = run([EXE, "solve"] + SCENE + FAST + ["-k1", repr(float(f["sweep/k1"][k])), "-output", sol, "-quiet"])
        if not chk.check(rc == 0, tag + "solve exits 0: %s" % se[-500:]):
            continue
        with h5py.File(sol, "r") as s:
            ref = s["state"]
            chk.check(sorted(g.keys()) == sorted(ref.keys()), tag + "the datasets of solve's /state: %s vs %s" % (sorted(g.keys()), sorted(ref.keys())))
            chk.check(sorted(g.attrs.keys()) == sorted(list(ref.attrs.keys()) + ["stable"]), tag + "the attributes of solve's /state and stable: %s" % sorted(g.attrs.keys()))
            chk.check(np.array_equal(g["r"][()], ref["r"][()]), tag + "r is solve's r")
            chk.check(text(g.attrs["state"]) == text(ref.attrs["state"]), tag + "the state of solve: %s vs %s" % (text(g.attrs["state"]), text(ref.attrs["state"])))
            if text(g.attrs["start"]) == text(ref.attrs["start"]):
                for name in ref.keys():
                    diff = float(np.abs(g[name][()] - ref[name][()]).max())
                    chk.check(diff <= 1e-12, tag + "from solve's start %s: %s to 1e-12 (%.3g)" % (text(ref.attrs["start"]), name, diff))
            else:
                for name in ("phi", "psi"):
                    diff = float(np.abs(g[name][()] - ref[name][()]).max())
                    chk.check(diff <= 1e-8, tag + "continued (%s): %s as solve's to 1e-8 (%.3g)" % (text(g.attrs["start"]), name, diff))
            e, er = g.attrs["energy"], ref.attrs["energy"]
            chk.check(abs(e - er) <= 1e-12 * abs(er), tag + "energy %r vs solve %r" % (e, er))
            for name in ("overhang", "self_contact", "min_radius"):  # the geometry of the fields, as solve's
                chk.check(g.attrs[name] == ref.attrs[name], tag + "%s %r is solve's %r" % (name, g.attrs[name], ref.attrs[name]))


def same_fields(chk, a, b, tag):
    ka, kb = sorted(a["fields"].keys()) if "fields" in a else [], sorted(b["fields"].keys()) if "fields" in b else []
    chk.check(ka == kb and list(a["sweep/has_fields"][()]) == list(b["sweep/has_fields"][()]), "%s: the same /fields groups (%s vs %s) and has_fields" % (tag, ka, kb))
    for k in sorted(set(ka) & set(kb)):
        da, aa = group_contents(a["fields/" + k])
        db, ab = group_contents(b["fields/" + k])
        chk.check(sorted(da) == sorted(db) and all(np.array_equal(da[n], db[n], equal_nan=True) for n in da), "%s: /fields/%s datasets identical" % (tag, k))
        chk.check(sorted(aa) == sorted(ab) and all(np.array_equal(aa[n], ab[n], equal_nan=True) if not isinstance(aa[n], (str, bytes)) else aa[n] == ab[n] for n in aa), "%s: /fields/%s attributes identical" % (tag, k))


def main():
    import h5py
    chk = Checker("sweep_store_fields")
    with TempDir("nm_sweep_fields_") as d:
        full = os.path.join(d, "full.h5")
        if not sweep(chk, full, ["-sweep_range", "0.2,0.8", "-sweep_points", "4", "-sweep_store_fields"]):
            chk.finish()
        with h5py.File(full, "r") as f:
            starts = [text(x) for x in f["sweep/start"][()]]
            chk.check(starts[1] == "forward" and starts[2] == "forward", "points 1 and 2 come from continuation: %s" % starts)
            check_fields(chk, d, f)
            k1 = [float(x) for x in f["sweep/k1"][()]]
            energy = f["sweep/energy"][()]
            if MPIEXEC:
                two = os.path.join(d, "two.h5")
                if sweep(chk, two, ["-sweep_range", "0.2,0.8", "-sweep_points", "4", "-sweep_store_fields"], nranks=2):
                    with h5py.File(two, "r") as t:
                        same_fields(chk, f, t, "1 vs 2 ranks")
            # continued from the stored point 1 over points 2 and 3
            cont = os.path.join(d, "cont.h5")
            seed = ["-sweep_initial_state", full + ":/fields/1"]
            if sweep(chk, cont, ["-sweep_range", "%r,%r" % (k1[2], k1[3]), "-sweep_points", "2", "-sweep_store_fields"] + seed):
                with h5py.File(cont, "r") as c:
                    chk.check(text(c["sweep/start"][0]) == "initial state", "the continued sweep's first answer comes from the stored state (start %r)" % text(c["sweep/start"][0]))
                    for j in (0, 1):
                        e, ef = c["sweep/energy"][j], energy[2 + j]
                        chk.check(abs(e - ef) <= 1e-10 * abs(ef), "continued point %d: energy %r is the full sweep's point %d %r" % (j, e, 2 + j, ef))
                    for name in ("phi", "psi"):
                        chk.check(np.array_equal(c["fields/0/" + name][()], f["fields/2/" + name][()]), "continued point 0: %s is the full sweep's /fields/2/%s bit for bit" % (name, name))
            if MPIEXEC:
                cont2 = os.path.join(d, "cont2.h5")
                if sweep(chk, cont2, ["-sweep_range", "%r,%r" % (k1[2], k1[3]), "-sweep_points", "2", "-sweep_store_fields"] + seed, nranks=2):
                    with h5py.File(cont, "r") as c, h5py.File(cont2, "r") as c2:
                        chk.check(np.array_equal(c["sweep/energy"][()], c2["sweep/energy"][()]), "continued on 2 ranks: the same energies")
                        same_fields(chk, c, c2, "continued, 1 vs 2 ranks")
        # resume: the journal cut after the first of two rows
        seg = os.path.join(d, "seg.h5")
        args = ["-sweep_range", "0.2,0.8", "-sweep_points", "4", "-sweep_segment", "2"]
        if sweep(chk, seg, args):
            with open(seg + ".journal") as j:
                lines = j.readlines()
            kept = [l for l in lines if '"index":2' not in l and '"index":3' not in l and '"complete"' not in l]
            chk.check(len(kept) == len(lines) - 3, "the journal holds points 2, 3 and the complete line (%d lines)" % len(lines))
            with open(seg + ".journal", "w") as j:
                j.writelines(kept)
            os.remove(seg)
            if sweep(chk, seg, args + ["-sweep_resume", "-sweep_store_fields"]):
                with h5py.File(seg, "r") as f:
                    chk.check(list(f["sweep/has_fields"][()]) == [0, 0, 1, 1], "resumed points have no fields: has_fields %s" % f["sweep/has_fields"][()])
                    chk.check(sorted(f["fields"].keys()) == ["2", "3"], "only /fields/2 and /fields/3: %s" % sorted(f["fields"].keys()))
        # refused in one line naming the option
        for what, extra in (("a missing group", ["-sweep_initial_state", full + ":/fields/9"]), ("another n", ["-n", "40", "-sweep_initial_state", full + ":/fields/1"])):
            rc, so, se = run([EXE, "sweep"] + SCENE + FAST + LINE + ["-sweep_points", "2"] + extra + ["-sweep_output", os.path.join(d, "bad.h5")])
            lines = [l for l in se.splitlines() if l.strip()]
            chk.check(rc != 0 and len(lines) == 1 and lines[0].startswith("nemamorph: error: Option -sweep_initial_state"), "%s refused in one line naming the option: rc %d, %r" % (what, rc, se[-500:]))
            chk.check(not os.path.exists(os.path.join(d, "bad.h5")), "%s: no output written" % what)
    chk.finish()


if __name__ == "__main__":
    main()
