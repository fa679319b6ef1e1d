"""Helpers shared by the sweep_* tests (run with NM_PYTHON, /usr/bin/python3).

Every test prints what it checked and exits non-zero when a check failed.
"""
import os
import sys
import time

import numpy as np

# Wall-clock limit of one nemamorph run; ctest's TIMEOUT (180 s) bounds the whole test.
RUN_TIMEOUT = 120

# Small and fast: n = 60, four starts, Newton (docs/sweep.md, "Tests").
FAST = ["-n", "60", "-starts", "cone,flat", "-start_phases", "0,1.5", "-tao_type", "bnls"]
# The Fig. 2a-b scene (kB = sigma = 1/10, free edges), whose simplex crosses Eq. 5 and Eq. 6.
SCENE = ["-kB", "0.1", "-sigma", "0.1", "-k1", "0.5", "-k2", "0.1", "-k3", "0.4", "-core_radius", "0.01",
         "-bc_slope", "free", "-bc_phase", "free", "-phase_mode", "field"]

# Datasets that may differ between runs of the same sweep: wall-clock times.
TIMING = {"solve_time"}

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from testlib import Checker, TempDir, mpi_argv, rel_diff  # noqa: E402,F401  (shared with the other test dirs)
import testlib  # noqa: E402


def run(argv, cwd=None, env=None):
    """Run argv; return (returncode, stdout, stderr) as text. A timeout is a failure."""
    return testlib.run(argv, cwd=cwd, env=env, timeout=RUN_TIMEOUT)


def read_sweep(path):
    """Every dataset of /sweep and /minima (an analytic sweep has no /minima), and the
    root attributes, as numpy arrays."""
    import h5py
    out = {}
    with h5py.File(path, "r") as f:
        for g in ("sweep", "minima"):
            for k in (f[g].keys() if g in f else []):
                out[g + "/" + k] = f[g][k][()]
        attrs = {k: f.attrs[k] for k in f.attrs.keys()}
    return out, attrs


def compare_sweeps(chk, a, b, tag):
    """Every dataset (values and labels) identical, bit for bit, timings aside."""
    da, _ = read_sweep(a)
    db, _ = read_sweep(b)
    chk.check(sorted(da) == sorted(db), "%s: same datasets (%s vs %s)" % (tag, sorted(da), sorted(db)))
    ndiff = 0
    for k in sorted(set(da) & set(db)):
        if k.split("/")[-1] in TIMING:
            continue
        x, y = da[k], db[k]
        if x.dtype.kind == "f":
            same = x.shape == y.shape and np.array_equal(x, y, equal_nan=True)
        else:
            same = x.shape == y.shape and np.array_equal(x, y)
        if not chk.check(same, "%s: dataset %s identical" % (tag, k)):
            ndiff += 1
            if x.shape == y.shape:
                bad = np.nonzero(~((x == y) | ((x != x) & (y != y))))[0][:5] if x.dtype.kind == "f" else np.nonzero(x != y)[0][:5]
                for i in bad:
                    print("   entry %d: %r vs %r" % (i, x[i], y[i]))
    return ndiff == 0


def wait_for_records(journal, count, proc, limit=100):
    """Wait until the journal holds `count` complete records, the process `proc` has
    ended, or `limit` seconds have passed."""
    t0 = time.time()
    while journal_records(journal) < count and proc.poll() is None and time.time() - t0 < limit:
        time.sleep(0.02)


def journal_records(journal):
    """The complete records (lines) of a sweep journal so far; 0 while it does not exist."""
    try:
        with open(journal, "rb") as f:
            return sum(1 for line in f if line.startswith(b'{"index":') and line.endswith(b"\n"))
    except FileNotFoundError:
        return 0
