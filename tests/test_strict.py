#!/usr/bin/python3
"""-strict: a solve whose answer is not a converged minimum exits non-zero, after printing
its summary (which says NOT CONVERGED) and writing its output, with one stderr line;
a converged solve with -strict exits 0. Without -strict the unconverged run exits 0."""
import os
import subprocess
import sys
import tempfile

EXE = sys.argv[1]
UNCONVERGED = ["-n", "50", "-starts", "cone", "-start_phases", "0", "-tao_max_it", "1", "-solve_polish", "false"]
CONVERGED = ["-n", "50", "-starts", "cone", "-start_phases", "0", "-tao_type", "bnls"]
passed = failed = 0


def check(ok, what):
    global passed, failed
    passed += bool(ok)
    failed += not ok
    print(f"{'PASS' if ok else 'FAIL'} {what}")


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "s.h5")
    p = subprocess.run([EXE, *UNCONVERGED, "-strict", "-output", out], capture_output=True, text=True)
    err = [l for l in p.stderr.splitlines() if l.strip()]
    check(p.returncode != 0, f"unconverged with -strict: non-zero exit (got {p.returncode})")
    check("NOT CONVERGED" in p.stdout, "unconverged with -strict: the summary says NOT CONVERGED")
    check(len(err) == 1 and "-strict" in err[0], f"unconverged with -strict: one stderr line naming -strict ({err})")
    check(os.path.exists(out), "unconverged with -strict: the output file is still written")
    p = subprocess.run([EXE, *UNCONVERGED], capture_output=True, text=True)
    check(p.returncode == 0, f"unconverged without -strict: exit 0 (got {p.returncode})")
    p = subprocess.run([EXE, *CONVERGED, "-strict"], capture_output=True, text=True)
    check(p.returncode == 0 and "NOT CONVERGED" not in p.stdout, f"converged with -strict: exit 0 (got {p.returncode})")
print(f"{passed} passed, {failed} failed")
sys.exit(failed != 0)
