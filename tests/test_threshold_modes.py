#!/usr/bin/python3
"""threshold_modes: `nemamorph threshold -stability_modes LIST` (issue 13, item 4).

Scene: the flat aster, kB = 0.1, sigma = 0.1, k2 = 0.1, k3 = 0.4, n = 100, k1 searched
in [0, 1]. Checks, each with a reason independent of the search's own output:
- m = 0 is the same search on the spectrum from the 2-D density, which equals today's
  axisymmetric spectrum to 1e-9 relative (ctest modes_spectrum): its critical k1 equals
  `critical_value` (today's NMThresholdFind) to 1e-8;
- every converged m >= 1: `nemamorph stability -stability_modes m` at k1 = c -+ 1e-4
  gives a lowest shape eigenvalue of mode m of opposite signs (the crossing is there, and
  it is mode m's: another m's eigenvalue has its own sign there);
- first_mode / first_critical_value are the m and value of the lowest converged
  critical value, and the human report names the same m;
- bending and tension alone (k1 = k2 = k3 = 0, kB in [0.05, 1]): the shape energy is a
  sum of squares with the projected cap (docs/stability.md, "The core"), positive at
  every m: no m crosses, first_mode null;
- refused with one line naming the option: -threshold_scan, two core radii,
  -grid uniform with m >= 1.
"""
import json
import subprocess
import sys

EXE = sys.argv[1]
SCENE = ["-kB", "0.1", "-sigma", "0.1", "-k2", "0.1", "-k3", "0.4", "-n", "100"]
MODES = [0, 1, 2, 3]
passed = failed = 0


def check(ok, what):
    global passed, failed
    passed += bool(ok)
    failed += not ok
    print(f"{'PASS' if ok else 'FAIL'} {what}")


def run(*args, fmt="json"):
    p = subprocess.run([EXE, *args, "-summary_format", fmt], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def mode_shape_eigenvalue(m, k1):
    rc, out, err = run("stability", *SCENE, "-k1", repr(k1), "-stability_modes", str(m))
    if rc != 0:
        return None
    d = json.loads(out)
    return next(e["eigenvalues"][0] for e in d["modes"] if e["m"] == m and e["block"] == "shape")


rc, out, err = run("threshold", *SCENE, "-threshold_tol", "1e-10", "-stability_modes", ",".join(map(str, MODES)), "-strict")
check(rc == 0, f"threshold -stability_modes exits 0 ({err.strip()[-300:]})")
d = json.loads(out) if rc == 0 else {"critical_by_mode": [], "critical_value": None, "first_mode": None}
by = {e["m"]: e for e in d["critical_by_mode"]}
check([e["m"] for e in d["critical_by_mode"]] == MODES, f"critical_by_mode lists m = {MODES} in order: {list(by)}")
check(d.get("core_model") == "projected" and d.get("modes_converged") is True, "core_model projected, modes_converged")
if 0 in by and d["critical_value"] is not None:
    c0 = by[0]["critical_value"]
    check(by[0]["status"] == "converged" and abs(c0 - d["critical_value"]) <= 1e-8, f"m = 0: {c0!r} == today's critical_value {d['critical_value']!r} to 1e-8")
for m in MODES[1:]:
    e = by.get(m)
    if not e or e["status"] != "converged":
        check(False, f"m = {m} crosses zero in [0, 1] (status {e and e['status']})")
        continue
    c = e["critical_value"]
    below, above = mode_shape_eigenvalue(m, c - 1e-4), mode_shape_eigenvalue(m, c + 1e-4)
    check(below is not None and above is not None and below * above < 0, f"m = {m}: stability's lowest shape eigenvalue changes sign across k1 = {c:.10f}: {below!r}, {above!r}")
conv = [e for e in d["critical_by_mode"] if e["status"] == "converged"]
if conv:
    low = min(conv, key=lambda e: e["critical_value"])
    check(d["first_mode"] == low["m"] and d["first_critical_value"] == low["critical_value"], f"first_mode {d['first_mode']} is the m of the lowest critical value ({low['m']})")
    rc, human, _ = run("threshold", *SCENE, "-threshold_tol", "1e-10", "-stability_modes", ",".join(map(str, MODES)), fmt="human")
    check(rc == 0 and f"m = {low['m']} at {low['critical_value']:.10f}" in human, f"the human report names m = {low['m']} first")

rc, out, err = run("threshold", "-kB", "0.1", "-sigma", "0.1", "-k1", "0", "-k2", "0", "-k3", "0", "-n", "100", "-threshold_param", "kB", "-threshold_range", "0.05,1", "-stability_modes", "0:3")
d = json.loads(out) if rc == 0 else {"critical_by_mode": []}
check(rc == 0 and len(d["critical_by_mode"]) == 4 and all(e["status"] == "no_crossing" for e in d["critical_by_mode"]) and d["first_mode"] is None,
      f"bending and tension alone: no m crosses, first_mode null ({[e['status'] for e in d['critical_by_mode']]})")

for extra, option in ((["-threshold_scan", "k1:0:1:3"], "-threshold_scan"), (["-threshold_core_radii", "1e-2,1e-3"], "-threshold_core_radii"), (["-grid", "uniform"], "-grid")):
    rc, out, err = run("threshold", *SCENE, "-stability_modes", "0,1", *extra)
    lines = err.strip().splitlines()
    check(rc != 0 and len(lines) == 1 and lines[0].startswith("nemamorph: error:") and option in lines[0], f"refused with one line naming {option}: {lines}")

print(f"{passed} passed, {failed} failed")
sys.exit(failed != 0)
