#!/usr/bin/python3
"""Crash safety of -output: a run killed with SIGKILL at any moment leaves the previous
file intact or a complete new one, never a truncated one.

A first run writes out.h5 (the "old" file). Then runs that write a new out.h5 (a
different scene, so the contents differ) are killed with SIGKILL after increasing
delays, some before the write, some while the file is being written, some after. After
each kill out.h5 must be byte-identical to the old file or open with h5py as a complete
new file (its /state energy attribute equal to that of an uninterrupted run).
"""
import hashlib
import os
import signal
import subprocess
import sys
import tempfile
import time

import h5py

EXE = sys.argv[1]
QUICK = ["-n", "100", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"]
# the killed runs: no solve (-tao_max_it 0) on a large grid, so that writing the
# 100 MB file is most of the run and many kills land while it is being written
SLOW = ["-n", "1000000", "-starts", "cone", "-start_phases", "0", "-tao_max_it", "0", "-solve_polish", "false", "-solve_stability", "false", "-k1", "0.7"]
passed = failed = 0


def check(ok, what):
    global passed, failed
    passed += bool(ok)
    failed += not ok
    print(f"{'PASS' if ok else 'FAIL'} {what}")


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "out.h5")
    subprocess.run([EXE, *QUICK, "-output", out], check=True, capture_output=True)
    old = digest(out)
    ref = os.path.join(d, "ref.h5")
    t0 = time.time()
    subprocess.run([EXE, *SLOW, "-output", ref], check=True, capture_output=True)
    full = time.time() - t0
    with h5py.File(ref, "r") as f:
        new_energy = f["state"].attrs["energy"]
    print(f"# uninterrupted slow run: {full:.2f} s")
    outcomes = {"old": 0, "new": 0}
    for k in range(8):
        delay = full * (0.5 + 0.11 * k)  # from before the write to after the end
        p = subprocess.Popen([EXE, *SLOW, "-output", out], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        p.send_signal(signal.SIGKILL)
        p.wait()
        if digest(out) == old:
            outcomes["old"] += 1
            check(True, f"kill after {delay:.2f} s: the old file is intact")
            continue
        try:
            with h5py.File(out, "r") as f:
                ok = abs(f["state"].attrs["energy"] - new_energy) <= 1e-12 * abs(new_energy) and f["state/phi"].shape == (1000001,)
        except Exception as e:  # a truncated or partial file
            ok = False
            print(f"# could not read out.h5: {e}")
        check(ok, f"kill after {delay:.2f} s: out.h5 is the old file or a complete new one")
        if ok:
            outcomes["new"] += 1
            subprocess.run([EXE, *QUICK, "-output", out], check=True, capture_output=True)  # back to the old content
            old = digest(out)
    print(f"# outcomes: {outcomes}")
    leftovers = [n for n in os.listdir(d) if ".tmp-" in n]
    print(f"# temporary files left by killed runs (never the target name): {leftovers}")
print(f"{passed} passed, {failed} failed")
sys.exit(failed != 0)
