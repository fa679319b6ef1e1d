"""cli_hdf5_meta: every HDF5 file nemamorph writes describes itself (docs/output.md,
docs/sweep.md).

Usage: hdf5_meta.py NM_EXE [MPIEXEC]

Writes a solve file (with the XDMF surface file), a stability file (with the angular
modes of -stability_modes 0,1) and a sweep file
over k1 (k2, k3 set on the command line), on 1 rank and, with MPIEXEC, the solve and
the sweep again on 2 ranks, and checks in each:
  - every dataset (reached through every link) has non-empty string attributes
    `units` and `description`;
  - every string, attribute or dataset, is a variable-length UTF-8 string (the
    attributes CLASS and NAME of HDF5's dimension-scale convention aside);
  - the root attributes: format (the layout's name), nemamorph_version, petsc_version,
    slepc_version and hdf5_version as `nemamorph -version` prints them (PETSc 3.18),
    date (ISO 8601 UTC, between the start and the end of the run), command_line (split
    as a POSIX shell would, the arguments given here, one of them with a space and a
    quote), mpi_ranks (the -n of mpiexec, 1 without it);
  - solve file: /state is a hard link, the same object as /minima/0;
  - sweep file: /parameters lists k1 as varying (k1_min, k1_max, k1_count from the
    -sweep_range and -sweep_points given here, no scalar k1) and k2, k3 as fixed at the
    values given here; /sweep/axis0 (= /sweep/k1) is a dimension scale of /sweep/energy.
The expected values come from the command lines of this test, not from the program.
"""
import datetime
import os
import re
import shlex
import subprocess
import sys

import h5py

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from cli_common import Checker, TempDir, mpi_argv, run

EXE = sys.argv[1]
MPIEXEC = sys.argv[2] if len(sys.argv) > 2 and sys.argv[2] else None
DS_ATTRS = ("CLASS", "NAME", "REFERENCE_LIST", "DIMENSION_LIST")  # HDF5's dimension-scale convention
ROOT_ATTRS = ("format", "nemamorph_version", "petsc_version", "slepc_version", "hdf5_version", "date", "command_line", "mpi_ranks")


def versions():
    """nemamorph, PETSc, SLEPc, HDF5 versions from `nemamorph -version`."""
    out = subprocess.run([EXE, "-version"], capture_output=True, text=True, timeout=60).stdout
    m = re.match(r"nemamorph (\S+) \(PETSc (\S+), SLEPc (\S+), HDF5 (\S+)\)", out)
    return dict(zip(("nemamorph_version", "petsc_version", "slepc_version", "hdf5_version"), m.groups())) if m else {}


def is_vlen_utf8(dtype):
    info = h5py.check_string_dtype(dtype)
    return info is not None and info.length is None and info.encoding == "utf-8"


def check_objects(chk, f, tag):
    """units/description of every dataset, vlen UTF-8 of every string; returns the count of datasets."""
    seen = []

    def visit(name, obj):
        for a in obj.attrs:
            if a in DS_ATTRS:
                continue
            dt = obj.attrs.get_id(a).dtype
            if dt.kind in "SUO":
                chk.check(is_vlen_utf8(dt), "%s: attribute %s of /%s is a variable-length UTF-8 string (%s)" % (tag, a, name, dt))
        if isinstance(obj, h5py.Dataset):
            seen.append(name)
            for a in ("units", "description"):
                v = obj.attrs.get(a)
                chk.check(isinstance(v, str) and v.strip() != "", "%s: dataset /%s has a non-empty %s (%r)" % (tag, name, a, v))
            if obj.dtype.kind in "SUO":
                chk.check(is_vlen_utf8(obj.dtype), "%s: dataset /%s holds variable-length UTF-8 strings (%s)" % (tag, name, obj.dtype))

    visit("", f)
    # every link, so that a dataset reached only through /state is visited too
    def walk(g, prefix):
        for k in g:
            obj = g[k]
            visit(prefix + k, obj)
            if isinstance(obj, h5py.Group):
                walk(obj, prefix + k + "/")

    walk(f, "")
    return len(seen)


def check_root(chk, f, tag, fmt, argv, t0, t1, nranks, want):
    for a in ROOT_ATTRS:
        chk.check(a in f.attrs, "%s: root attribute %s" % (tag, a))
    if not all(a in f.attrs for a in ROOT_ATTRS):
        return
    chk.check(f.attrs["format"] == fmt, "%s: format %r == %r" % (tag, f.attrs["format"], fmt))
    chk.check(f.attrs["petsc_version"].startswith("3.18"), "%s: petsc_version %r is 3.18" % (tag, f.attrs["petsc_version"]))
    for a, v in want.items():
        chk.check(f.attrs[a] == v, "%s: %s %r == %r (nemamorph -version)" % (tag, a, f.attrs[a], v))
    try:
        when = datetime.datetime.strptime(f.attrs["date"], "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc)
        chk.check(t0 - datetime.timedelta(seconds=1) <= when <= t1 + datetime.timedelta(seconds=1), "%s: date %s within the run (%s .. %s)" % (tag, f.attrs["date"], t0, t1))
    except ValueError:
        chk.check(False, "%s: date %r is ISO 8601 UTC (YYYY-MM-DDThh:mm:ssZ)" % (tag, f.attrs["date"]))
    try:
        words = shlex.split(f.attrs["command_line"])
    except ValueError as e:  # an unquoted quote
        words = ["(%s)" % e]
    chk.check(words[1:] == argv[1:] and os.path.basename(words[0]) == os.path.basename(argv[0]), "%s: command_line %r splits into the arguments %r" % (tag, f.attrs["command_line"], argv))
    chk.check(int(f.attrs["mpi_ranks"]) == nranks, "%s: mpi_ranks %r == %d" % (tag, f.attrs["mpi_ranks"], nranks))


def timed_run(chk, prefix, args, cwd, tag):
    t0 = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0)
    rc, so, se = run(prefix + args, cwd=cwd)
    t1 = datetime.datetime.now(datetime.timezone.utc)
    chk.check(rc == 0, "%s: exits 0, got %d: %s" % (tag, rc, se[-1500:]))
    return rc == 0, t0, t1


def solve_case(chk, d, prefix, nranks, want):
    tag = "solve, %d rank%s" % (nranks, "s" * (nranks > 1))
    out = os.path.join(d, "out %d'.h5" % nranks)  # a space and a quote: the command line is quoted
    args = ["solve", "-n", "40", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-output", out, "-output_xdmf", os.path.join(d, "s%d.xmf" % nranks)]
    ok, t0, t1 = timed_run(chk, prefix, args, d, tag)
    if not ok:
        return
    exe_argv = [EXE] + args
    with h5py.File(out, "r") as f:
        check_root(chk, f, tag, "nemamorph-solve-2", exe_argv, t0, t1, nranks, want)
        n = check_objects(chk, f, tag)
        chk.check(n >= 13 * 2, "%s: the datasets of /minima/0 and /state visited (%d)" % (tag, n))
        chk.check("state" in f and "minima/0" in f and f["state"].id == f["minima/0"].id, "%s: /state is the same object as /minima/0" % tag)
        chk.check(isinstance(f.get("state", getlink=True), h5py.HardLink), "%s: /state is a hard link" % tag)
    with h5py.File(os.path.join(d, "s%d.surface.h5" % nranks), "r") as f:
        check_root(chk, f, tag + ", surface", "nemamorph-surface-2", exe_argv, t0, t1, nranks, want)
        chk.check(check_objects(chk, f, tag + ", surface") == 8, "%s, surface: 8 datasets" % tag)


def stability_case(chk, d, want):
    tag = "stability"
    out = os.path.join(d, "st.h5")
    args = ["stability", "-n", "40", "-stability_modes", "0,1", "-output", out]
    ok, t0, t1 = timed_run(chk, [EXE], args, d, tag)
    if not ok:
        return
    with h5py.File(out, "r") as f:
        check_root(chk, f, tag, "nemamorph-stability-2", [EXE] + args, t0, t1, 1, want)
        n = check_objects(chk, f, tag)
        chk.check("stability/modes/0/phi" in f and n >= 8, "%s: spectrum and modes written (%d datasets)" % (tag, n))
        chk.check("angular_modes/m1_shape/eigenvalues" in f, "%s: the angular modes of -stability_modes written (/angular_modes)" % tag)


def sweep_case(chk, d, prefix, nranks, want):
    tag = "sweep, %d rank%s" % (nranks, "s" * (nranks > 1))
    out = os.path.join(d, "sw%d.h5" % nranks)
    args = ["sweep", "-n", "30", "-k2", "0.25", "-k3", "0.4", "-sweep_param", "k1", "-sweep_range", "0.2,0.5", "-sweep_points", "3", "-sweep_quiet", "-sweep_output", out]
    ok, t0, t1 = timed_run(chk, prefix, args, d, tag)
    if not ok:
        return
    with h5py.File(out, "r") as f:
        check_root(chk, f, tag, "nemamorph-sweep-2", [EXE] + args, t0, t1, nranks, want)
        check_objects(chk, f, tag)
        p = f["parameters"].attrs
        varying = list(p.get("varying", []))
        fixed = list(p.get("fixed", []))
        chk.check(varying == ["k1"], "%s: /parameters varying == ['k1'], got %r" % (tag, varying))
        chk.check("k2" in fixed and "k3" in fixed and "k1" not in fixed, "%s: /parameters fixed lists k2 and k3, not k1: %r" % (tag, fixed))
        chk.check("k1" not in p, "%s: /parameters has no scalar k1 (it varies)" % tag)
        chk.check(p.get("k2") == 0.25 and p.get("k3") == 0.4, "%s: /parameters k2 == 0.25, k3 == 0.4 (got %r, %r)" % (tag, p.get("k2"), p.get("k3")))
        chk.check((p.get("k1_min"), p.get("k1_max"), p.get("k1_count")) == (0.2, 0.5, 3), "%s: k1_min, k1_max, k1_count == 0.2, 0.5, 3 (got %r, %r, %r)" % (tag, p.get("k1_min"), p.get("k1_max"), p.get("k1_count")))
        s = f["sweep"]
        chk.check(s["k1"].shape == (3,) and max(abs(a - b) for a, b in zip(s["k1"][:], [0.2, 0.35, 0.5])) < 1e-12, "%s: /sweep/k1 holds 0.2, 0.35, 0.5: %r" % (tag, list(s["k1"][:])))
        dims = s["energy"].dims[0]
        chk.check(len(dims) == 2 and dims[0] == s["axis0"] and dims[1] == s["axis1"], "%s: axis0 and axis1 are the dimension scales of /sweep/energy" % tag)
        chk.check(dims.keys()[:1] == ["k1"], "%s: the scale axis0 is named k1: %r" % (tag, dims.keys()))


def main():
    chk = Checker("cli_hdf5_meta")
    want = versions()
    chk.check(len(want) == 4, "nemamorph -version names the versions: %r" % want)
    with TempDir("nm_hdf5_meta_") as d:
        solve_case(chk, d, [EXE], 1, want)
        stability_case(chk, d, want)
        sweep_case(chk, d, [EXE], 1, want)
        if MPIEXEC:
            solve_case(chk, d, mpi_argv(MPIEXEC, 2, EXE), 2, want)
            sweep_case(chk, d, mpi_argv(MPIEXEC, 2, EXE), 2, want)
    chk.finish()


if __name__ == "__main__":
    main()
