#!/usr/bin/python3
"""The solver's shortcuts reach the same answers as the direct path (docs/benchmarks.md,
"Skipping what a scene does not need"; docs/model.md, "Stopping"):

- grid sequencing (-grid_sequence k) ends at the same minimum as a direct solve: energy
  to 1e-10 relative, same label, apex height to 1e-8 (both are converged to gatol 1e-9,
  so their energies agree to rounding: the minimum of one discrete problem);
- with a prescribed phase TAO iterates on n + 1 unknowns, not 2 (n + 1), and the answer
  is the one of the full space (the psi unknowns are fixed by equal bounds there);
- one TAO object serves every start: a start's result (iterations, energy) does not
  depend on which starts ran before it with the same TAO;
- at n = 1e5 the converged gradient is above the default gatol (1e-9) but within its
  rounding floor, and the run says converged, classifies the state (an eigen-solve at
  n = 1e5, which used to fail on a Sylvester count inside the rounding of the pencil),
  and matches model.md's Fig. 2c reference F = 7.78099871, zeta(0) = 2.9061272 to the
  reference's printed digits (the discretization error at n = 1e5 is ~1e-10);
- a -grid_sequence that does not divide n is refused with one line."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from testlib import Checker, rel_diff, run  # noqa: E402

EXE = sys.argv[1]
HERE = os.path.dirname(os.path.abspath(__file__))
OPTS = lambda name: ["-options_file", os.path.join(HERE, "..", "options", name + ".opts")]
chk = Checker("solver_paths")


def solve(*args, timeout=120):
    code, out, err = run([EXE, "solve", "-summary_format", "json", *args], timeout=timeout)
    chk.check(code == 0, f"solve {' '.join(args)} exits 0 (got {code}: {err.strip()[:200]})")
    return json.loads(out) if code == 0 else None


# grid sequencing against a direct solve (Fig. 2c, n = 400, Newton: seconds)
direct = solve(*OPTS("fig2c"), "-n", "400", "-tao_type", "bnls")
seq = solve(*OPTS("fig2c"), "-n", "400", "-tao_type", "bnls", "-grid_sequence", "3")
if direct and seq:
    chk.check(direct["converged"] and seq["converged"], "grid sequencing: both runs converged")
    chk.check(rel_diff(direct["energy"], seq["energy"]) <= 1e-10, f"grid sequencing: energy {seq['energy']!r} vs direct {direct['energy']!r}")
    chk.check(seq["state"] == direct["state"], f"grid sequencing: state {seq['state']} vs {direct['state']}")
    chk.check(abs(seq["apex_height"] - direct["apex_height"]) <= 1e-8, "grid sequencing: apex height")
    chk.check(len(seq["minima"]) == len(direct["minima"]), "grid sequencing: as many distinct minima")

# prescribed phase: half the unknowns, the same answer
n = 200
reduced = solve(*OPTS("fig1d"), "-n", str(n))
full = solve(*OPTS("fig1d"), "-n", str(n), "-solve_reduce_phase", "false")
if reduced and full:
    chk.check(reduced["unknowns"] == n + 1, f"prescribed phase: {reduced['unknowns']} TAO unknowns, expected n + 1 = {n + 1}")
    chk.check(full["unknowns"] == 2 * (n + 1), f"-solve_reduce_phase false: {full['unknowns']} unknowns, expected {2 * (n + 1)}")
    chk.check(rel_diff(reduced["energy"], full["energy"]) <= 1e-10, f"prescribed phase: energy {reduced['energy']!r} vs full space {full['energy']!r}")
    chk.check(reduced["state"] == full["state"], "prescribed phase: same state")
field = solve(*OPTS("fig2c"), "-n", "50", "-starts", "cone", "-start_phases", "0")
if field:
    chk.check(field["unknowns"] == 2 * 51, f"field phase: {field['unknowns']} unknowns, expected 2 (n + 1) = 102")

# one TAO for every start: the cone start alone, and after three other starts
alone = solve(*OPTS("fig2c"), "-n", "100", "-starts", "cone", "-start_phases", "0.8", "-solve_stability", "false")
after = solve(*OPTS("fig2c"), "-n", "100", "-starts", "flat,dome,cone", "-start_phases", "0,0.8", "-solve_stability", "false")
if alone and after:
    mine = [m for m in alone["minima"] + alone["failed_starts"] if m["start"] == "cone+/psi=0.8"]
    theirs = [m for m in after["minima"] + after["failed_starts"] if m["start"] == "cone+/psi=0.8"]
    if chk.check(len(mine) == 1, "reuse: the lone start is reported"):
        same = [m for m in theirs if m["iterations"] == mine[0]["iterations"] and m["energy"] == mine[0]["energy"]]
        # the start may be folded into an earlier start's identical minimum: then compare that one
        twin = [m for m in after["minima"] if rel_diff(m["energy"], mine[0]["energy"]) <= 1e-12]
        chk.check(bool(same) or bool(twin), f"reuse: cone+/psi=0.8 after other starts: {theirs} vs alone {mine}")

# n = 1e5: converged at the rounding floor, classified, and on the reference
big = solve(*OPTS("fig2c"), "-n", "100000", "-tao_type", "bnls", "-starts", "cone", "-start_phases", "0", timeout=300)
if big:
    m = big["minima"][0] if big["minima"] else None
    if chk.check(big["converged"] and m is not None, "n = 1e5: converged"):
        chk.check(m["gradient_floor"] > 1e-9, f"n = 1e5: rounding floor {m['gradient_floor']:.2e} above gatol 1e-9 (the regime of the test)")
        chk.check(m["gradient_norm"] <= 10 * m["gradient_floor"], f"n = 1e5: gradient {m['gradient_norm']:.2e} within 10 x floor")
        chk.check(m["lambda_min"] == m["lambda_min"] and m["lambda_min"] > 0, f"n = 1e5: classified stable (lambda_min {m['lambda_min']})")
        chk.check(abs(big["energy"] - 7.78099871) <= 1e-8, f"n = 1e5: F = {big['energy']!r} vs model.md 7.78099871")
        chk.check(abs(big["apex_height"] - 2.9061272) <= 1e-7, f"n = 1e5: zeta(0) = {big['apex_height']!r} vs model.md 2.9061272")

# bad -grid_sequence
for bad in (["-n", "100", "-grid_sequence", "3"], ["-n", "64", "-grid_sequence", "5"], ["-n", "64", "-grid_sequence", "-1"]):
    code, out, err = run([EXE, "solve", *bad])
    lines = [l for l in err.splitlines() if l.strip()]
    chk.check(code != 0 and out == "" and len(lines) == 1 and "-grid_sequence" in lines[0], f"{' '.join(bad)}: one line naming -grid_sequence (exit {code}, stderr {lines})")
chk.finish()
