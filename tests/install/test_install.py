#!/usr/bin/python3
"""install: the installed package works for a new user (issue 11).

Usage: test_install.py BUILD_DIR SOURCE_DIR NM_EXE

`cmake --install BUILD_DIR --prefix` a temporary prefix, then check:
1. no header of include/nemamorph/private/ is under the prefix, every public header is;
2. `readelf -d` of the installed library shows SONAME libnemamorph.so.MAJOR, the file is
   libnemamorph.so.MAJOR.MINOR.PATCH, with the VERSION of CMakeLists.txt's project();
3. the installed `nemamorph -version` prints that version and exits 0;
4. every program of examples/ builds out of tree against the prefix with
   find_package(nemamorph) (CMAKE_PREFIX_PATH) and with pkg-config (PKG_CONFIG_PATH,
   examples/Makefile), links the installed library, runs, and gives the right numbers:
   ex1's lowest energy at Fig. 2c, n = 200, is tests/test_reference.py's continuum
   reference (docs/model.md) within that test's relative tolerance 1e-5; ex2's lowest
   eigenvalue of the flat state is `nemamorph stability`'s; ex3's HDF5 file reads back with
   the scanned values and, at k1 = 0.4, `nemamorph solve`'s energy;
5. the Python module is installed under lib/pythonX.Y/dist-packages, X.Y the version of
   the python3 running this test, a directory on that python's path for the prefix
   /usr/local; imported from there (PYTHONPATH, in a directory without build/), its run()
   finds the installed program and read_solve() reads the file it wrote, with the JSON
   summary's energy.
"""
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from testlib import Checker, TempDir, rel_diff, run  # noqa: E402

BUILD, SRC, EXE = (os.path.abspath(a) for a in sys.argv[1:4])
FIG2C = os.path.join(SRC, "options", "fig2c.opts")
EXAMPLES = ("ex1", "ex2", "ex3")
c = Checker("install")


def read(path):
    with open(path) as f:
        return f.read()


def project_version():
    m = re.search(r"project\(nemamorph VERSION (\d+)\.(\d+)\.(\d+)", read(os.path.join(SRC, "CMakeLists.txt")))
    return m.groups()


def reference_energy():
    """Fig. 2c's continuum energy, as tests/test_reference.py holds it (docs/model.md)."""
    return float(re.search(r"REF_2C = dict\(energy=([0-9.eE+-]+)", read(os.path.join(SRC, "tests", "test_reference.py"))).group(1))


def must(argv, **kw):
    rc, out, err = run(argv, timeout=300, **kw)
    c.check(rc == 0, "%s exits 0 (got %d): %s" % (" ".join(argv), rc, (err or out)[-2000:]))
    return out if rc == 0 else None


def check_headers(prefix):
    installed = set()
    for d, _, files in os.walk(prefix):
        installed |= {os.path.relpath(os.path.join(d, f), prefix) for f in files if f.endswith(".h")}
    private = [h for h in installed if "private" in h.split(os.sep)]
    c.check(not private, "no private header under the prefix, found %s" % private)
    inc = os.path.join(SRC, "include")
    for d, _, files in os.walk(inc):
        for f in files:
            rel = os.path.relpath(os.path.join(d, f), inc)
            if f.endswith(".h") and "private" not in rel.split(os.sep):
                c.check(os.path.join("include", rel) in installed, "public header %s installed" % rel)
    c.check(os.path.join("include", "nemamorph", "version.h") in installed, "nemamorph/version.h installed")


def check_library(prefix, major, minor, patch):
    lib = os.path.join(prefix, "lib", "libnemamorph.so.%s.%s.%s" % (major, minor, patch))
    c.check(os.path.isfile(lib) and not os.path.islink(lib), "%s is the installed library" % lib)
    out = must(["readelf", "-d", lib]) if os.path.exists(lib) else None
    soname = re.search(r"\(SONAME\)\s+Library soname: \[([^\]]+)\]", out or "")
    want = "libnemamorph.so.%s" % major
    c.check(soname is not None and soname.group(1) == want, "SONAME is %s, got %s" % (want, soname and soname.group(1)))
    c.check(os.path.exists(os.path.join(prefix, "lib", want)), "%s (the SONAME link) installed" % want)


def check_version(prefix, version):
    out = must([os.path.join(prefix, "bin", "nemamorph"), "-version"]) or ""
    m = re.fullmatch(r"nemamorph (\S+) \(PETSc \d+\.\d+\.\d+, SLEPc \d+\.\d+\.\d+, HDF5 \d+\.\d+\.\d+\)\n", out)
    c.check(m is not None and m.group(1) == version, "nemamorph -version prints version %s: %r" % (version, out))


def build_examples(prefix, tmp):
    """The examples built twice, out of tree: {"cmake": dir, "pkg-config": dir}."""
    dirs = {"cmake": os.path.join(tmp, "cmake"), "pkg-config": os.path.join(tmp, "pkgconfig")}
    env = {"PKG_CONFIG_PATH": os.path.join(prefix, "lib", "pkgconfig")}
    if must(["cmake", "-S", os.path.join(SRC, "examples"), "-B", dirs["cmake"], "-DCMAKE_PREFIX_PATH=" + prefix]) is not None:
        must(["cmake", "--build", dirs["cmake"]])
    os.makedirs(dirs["pkg-config"])
    must(["make", "-C", dirs["pkg-config"], "-f", os.path.join(SRC, "examples", "Makefile")], env=env)
    for how, d in dirs.items():
        for ex in EXAMPLES:
            exe = os.path.join(d, ex)
            if not c.check(os.path.exists(exe), "%s built with %s" % (ex, how)):
                continue
            ldd = must(["ldd", exe]) or ""
            line = [l for l in ldd.splitlines() if "libnemamorph" in l]
            c.check(line and os.path.realpath(line[0].split("=>")[1].split()[0]).startswith(os.path.realpath(prefix)), "%s (%s) links the installed libnemamorph: %s" % (ex, how, line))
    return dirs


def number(pattern, out):
    m = re.search(pattern, out or "")
    return float(m.group(1)) if m else float("nan")


def cli_json(*args):
    out = must([EXE, *args, "-summary_format", "json"])
    return json.loads(out) if out else {}


def check_examples(dirs, tmp):
    import h5py

    ref = reference_energy()
    lam = cli_json("stability", "-options_file", FIG2C, "-n", "200").get("lambda_min", float("nan"))
    scan_energy = cli_json("solve", "-options_file", FIG2C, "-n", "50", "-k1", "0.4").get("energy", float("nan"))
    for how, d in dirs.items():
        if not all(os.path.exists(os.path.join(d, ex)) for ex in EXAMPLES):
            continue
        e = number(r"minimum 0: energy (\S+)", must([os.path.join(d, "ex1"), "-options_file", FIG2C, "-n", "200"]))
        c.check(abs(e - ref) <= 1e-5 * ref, "ex1 (%s): Fig. 2c n=200 lowest energy %r within 1e-5 of the reference %r" % (how, e, ref))
        l2 = number(r"lambda_min (\S+)", must([os.path.join(d, "ex2"), "-options_file", FIG2C, "-n", "200"]))
        c.check(rel_diff(l2, lam) <= 1e-8, "ex2 (%s): flat state's lambda_min %r = nemamorph stability's %r" % (how, l2, lam))
        h5 = os.path.join(tmp, "scan-%s.h5" % how)
        must([os.path.join(d, "ex3"), "-options_file", FIG2C, "-n", "50", "-scan_param", "k1", "-scan_range", "0.3,0.6", "-scan_points", "4", "-scan_output", h5])
        if not c.check(os.path.exists(h5), "ex3 (%s) wrote %s" % (how, h5)):
            continue
        with h5py.File(h5, "r") as f:
            value, energy, apex = (list(f[k][()]) if k in f else [] for k in ("value", "energy", "apex_height"))
        c.check(len(value) == 4 and all(abs(v - w) <= 1e-12 for v, w in zip(value, (0.3, 0.4, 0.5, 0.6))), "ex3 (%s): /value is 0.3,0.4,0.5,0.6: %r" % (how, value))
        c.check(len(energy) == 4 and len(apex) == 4, "ex3 (%s): /energy and /apex_height have 4 entries" % how)
        c.check(len(energy) == 4 and rel_diff(energy[1], scan_energy) <= 1e-10, "ex3 (%s): energy at k1 = 0.4 %r = nemamorph solve's %r" % (how, energy[1] if energy else None, scan_energy))


PY_CHECK = r"""
import os, sys, nemamorph
prefix = os.path.realpath(sys.argv[1])
assert os.path.realpath(nemamorph.__file__).startswith(prefix + os.sep), nemamorph.__file__
assert os.path.realpath(nemamorph.find_exe()) == os.path.join(prefix, "bin", "nemamorph"), nemamorph.find_exe()
js = nemamorph.run("solve", {"options_file": sys.argv[2], "n": 30, "output": "m.h5"})
f = nemamorph.read_solve("m.h5")
print("energy", js["energy"], f.answer.energy, f.answer.r.size)
"""


def check_python(prefix, tmp):
    rel = os.path.join("lib", "python%d.%d" % sys.version_info[:2], "dist-packages")
    site = os.path.join(prefix, rel)
    c.check(os.path.isfile(os.path.join(site, "nemamorph", "__init__.py")), "the Python module is installed in %s" % site)
    c.check(os.path.join("/usr/local", rel) in sys.path, "/usr/local/%s is on python3's path: %s" % (rel, sys.path))
    work = os.path.join(tmp, "python")
    os.makedirs(work)
    env = {"PYTHONPATH": site, "NEMAMORPH": "", "PATH": "/usr/bin:/bin", "PYTHONDONTWRITEBYTECODE": "1"}
    out = must([sys.executable, "-c", PY_CHECK, prefix, FIG2C], cwd=work, env=env) or ""
    m = re.fullmatch(r"energy (\S+) (\S+) (\d+)\n", out)
    c.check(m is not None and m.group(1) == m.group(2) and m.group(3) == "31",
            "the installed module runs the installed program and reads its file (JSON energy = HDF5 energy, n + 1 = 31 nodes): %r" % out)


with TempDir("nm_install_") as tmp:
    prefix = os.path.join(tmp, "prefix")
    major, minor, patch = project_version()
    if must(["cmake", "--install", BUILD, "--prefix", prefix]) is not None:
        check_headers(prefix)
        check_library(prefix, major, minor, patch)
        check_version(prefix, "%s.%s.%s" % (major, minor, patch))
        check_examples(build_examples(prefix, tmp), tmp)
        check_python(prefix, tmp)
c.finish()
